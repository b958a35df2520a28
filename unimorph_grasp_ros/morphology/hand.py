"""A mapped hand: URDF, canonical mapping, morphology graph, FK and surface points, built once per URDF."""

from __future__ import annotations

import hashlib
import json
import os
from collections import OrderedDict
from functools import cached_property
from pathlib import Path

import numpy as np
import torch

from .canonical import NUM_SLOTS
from .features import MorphologyGraph, build_graph
from .kinematics import HandKinematics
from .mapping import CanonicalMapping, map_hand
from .surface import SurfacePoints, adjacent_body_pairs, sample_surface
from .tree import HandTree
from .urdf_loader import LoadedURDF, load_urdf


class Hand:
    """Everything the planner, verifier and model need about one hand; conversions between joint layouts."""

    def __init__(self, urdf: LoadedURDF, override: dict | None = None, num_surface_points: int = 1024):
        self.urdf = urdf
        self.override = override  # kept so that a derived hand (planning.hand_frame) maps the same way
        self.tree = HandTree(urdf.model)
        self.mapping: CanonicalMapping = map_hand(self.tree, override)
        self.graph: MorphologyGraph = build_graph(self.tree, self.mapping)
        self.num_surface_points = num_surface_points
        self.joint_names: list[str] = self.tree.joint_names
        self.dof_names: list[str] = self.tree.dof_names
        j = self.tree.joints
        self.lower = np.array([j[n].lower for n in self.joint_names])
        self.upper = np.array([j[n].upper for n in self.joint_names])
        # q_full = q_full[src] * mult + offset for mimic rows (mimic-of-mimic resolved to the independent joint)
        sources = [self.tree.mimic_source(n) for n in self.joint_names]
        self._src = np.array([self.joint_names.index(src) for src, _, _ in sources])
        self._mult = np.array([m for _, m, _ in sources])
        self._off = np.array([o for _, _, o in sources])
        self._slot_rows = np.array([self.joint_names.index(s) if s else -1 for s in self.mapping.slot_joint])

    # -- identity ---------------------------------------------------------------------------------------
    @property
    def name(self) -> str:
        return self.urdf.name

    @property
    def sha1(self) -> str:
        return self.urdf.sha1

    @property
    def xml(self) -> str:
        """URDF with absolute mesh paths (for pybullet and pytorch-kinematics)."""
        return self.urdf.xml

    @property
    def hand_id(self) -> str:
        return f'{self.name}-{self.sha1[:10]}'

    # -- lazily built, heavier parts -------------------------------------------------------------------------
    @cached_property
    def kinematics(self) -> HandKinematics:
        return HandKinematics(self.xml, self.tree)

    @cached_property
    def surface(self) -> SurfacePoints:
        return sample_surface(self.tree, self.kinematics.link_names, self.num_surface_points)

    @cached_property
    def self_collision_pairs(self) -> set[tuple[int, int]]:
        """Body-index pairs that touch by construction (joined by a joint): self-collision checks skip them."""
        return adjacent_body_pairs(self.tree)

    # -- conversions ---------------------------------------------------------------------------------------
    def expand_mimic(self, q):
        """Fill mimic joints from their masters in a (..., J) joint vector (numpy or torch)."""
        if isinstance(q, torch.Tensor):
            mult = torch.as_tensor(self._mult, dtype=q.dtype)
            off = torch.as_tensor(self._off, dtype=q.dtype)
            return q[..., torch.as_tensor(self._src)] * mult + off
        q = np.asarray(q, dtype=float)
        return q[..., self._src] * self._mult + self._off

    def canonical_to_joints(self, q24):
        """(..., 24) canonical angles -> (..., J) the hand's joints in URDF order, mimic joints filled in."""
        is_t = isinstance(q24, torch.Tensor)
        lib = torch if is_t else np
        shape = q24.shape[:-1] + (len(self.joint_names),)
        q = lib.zeros(shape, dtype=q24.dtype) if is_t else np.zeros(shape)
        active = np.flatnonzero(self._slot_rows >= 0)
        rows = self._slot_rows[active]
        if is_t:
            q = q.clone()
            q[..., torch.as_tensor(rows)] = q24[..., torch.as_tensor(active)]
        else:
            q[..., rows] = np.asarray(q24)[..., active]
        return self.expand_mimic(q)

    def joints_to_canonical(self, q):
        """(..., J) joints in URDF order -> (..., 24) canonical angles, 0 in inactive slots."""
        is_t = isinstance(q, torch.Tensor)
        shape = q.shape[:-1] + (NUM_SLOTS,)
        active = np.flatnonzero(self._slot_rows >= 0)
        if is_t:
            out = torch.zeros(shape, dtype=q.dtype)
            out[..., torch.as_tensor(active)] = q[..., torch.as_tensor(self._slot_rows[active])]
            return out
        out = np.zeros(shape)
        out[..., active] = np.asarray(q, dtype=float)[..., self._slot_rows[active]]
        return out

    def zero_joints(self) -> np.ndarray:
        """(J,) the zero configuration (HandTree.zero_configuration) as a joint vector, mimic joints filled in."""
        return self.joints_from_dict(self.tree.zero_configuration())

    def joints_from_dict(self, values: dict[str, float], default: float | None = None) -> np.ndarray:
        """Joint vector in URDF order from {name: angle}; mimic joints may be omitted (they are recomputed)."""
        q = np.zeros(len(self.joint_names))
        for i, n in enumerate(self.joint_names):
            if n in values:
                q[i] = values[n]
            elif not self.tree.joints[n].is_mimic:
                if default is None:
                    raise KeyError(f'joint {n!r} of hand {self.name!r} has no value')
                q[i] = default
        return self.expand_mimic(q)

    def summary(self) -> dict:
        from .canonical import SLOT_NAMES
        return {'name': self.name, 'dof': len(self.dof_names),
                'slots': [{'index': i, 'slot': s, 'joint': j, 'active': j is not None}
                          for i, (s, j) in enumerate(zip(SLOT_NAMES, self.mapping.slot_joint))]}


_CACHE: OrderedDict[str, Hand] = OrderedDict()
_CACHE_SIZE = 16


def load_hand(source: str | os.PathLike, mesh_search_paths: list[str | os.PathLike] | None = None,
              override: dict | None = None, num_surface_points: int = 1024) -> Hand:
    """Load and map a hand from URDF text or a path; cached by URDF content, search paths and override.
    Without an explicit override, a mapping the URDF carries (<unimorph_mapping>, e.g. a variant) is used.
    The key holds the text's own hash too: two texts that resolve to the same XML (a comment, other mesh paths)
    are two hands by sha1, and a cached one must not hand out the other's identity (datasets, weights by hash)."""
    urdf = load_urdf(source, mesh_search_paths)
    override = override or urdf.embedded_mapping
    key = hashlib.sha1(json.dumps([urdf.sha1, urdf.xml, override or {}, num_surface_points], sort_keys=True,
                                  default=str).encode()).hexdigest()
    if key in _CACHE:
        _CACHE.move_to_end(key)
        return _CACHE[key]
    hand = Hand(urdf, override, num_surface_points)
    _CACHE[key] = hand
    while len(_CACHE) > _CACHE_SIZE:
        _CACHE.popitem(last=False)
    return hand


EMBEDDED_HANDS = ('barrett_like', 'allegro_like', 'shadow_like')  # the hands this project ships, hands/<name>.urdf
# the grippers it ships beside them (hands/<name>.urdf): a mimic-coupled four-bar two-finger gripper and a
# prismatic parallel-jaw gripper; kept apart so that what trains and evaluates on EMBEDDED_HANDS is unchanged
EMBEDDED_GRIPPERS = ('two_finger_like', 'parallel_jaw_like')


def embedded_hands_dir() -> Path:
    """Folder with the hand models this project ships."""
    return Path(__file__).resolve().parent.parent / 'hands'
