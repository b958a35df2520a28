"""Kinematic tree of a hand: actuated joints, mimic couplings, rigid bodies (links fused by fixed joints).

Everything downstream (mapping, features, FK, physics) works on this view rather than on raw URDF elements, and
takes each of these facts from here: which joint types move, how a mimic joint follows its independent joint,
the numbering of rigid bodies, the zero configuration, and link poses at a configuration (computed here, so
nobody has to set the shared yourdfpy model's configuration).
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
import trimesh.transformations as tra
import yourdfpy

ACTUATED_TYPES = ('revolute', 'continuous', 'prismatic')
# the widest limits a joint keeps: a URDF that writes "unlimited" as +-1e30 would give the graph features and the
# planners' normalised joints infinite spans (a revolute joint past two turns either way is as good as continuous)
MAX_SPAN = {'revolute': 2 * np.pi, 'prismatic': 1.0}  # rad, m


@dataclass
class JointInfo:
    """One actuated joint (revolute, continuous or prismatic)."""

    name: str
    type: str
    parent_link: str
    child_link: str
    origin: np.ndarray  # 4x4, parent link -> joint frame
    axis: np.ndarray  # unit 3-vector in the joint frame
    lower: float
    upper: float
    mimic_of: str | None = None
    mimic_multiplier: float = 1.0
    mimic_offset: float = 0.0
    parent_joint: str | None = None  # nearest actuated ancestor (mimic joints included)
    children: list[str] = field(default_factory=list)

    @property
    def is_mimic(self) -> bool:
        return self.mimic_of is not None


class HandTree:
    """The actuated structure of a URDF, with helpers to walk it across fixed joints."""

    def __init__(self, model: yourdfpy.URDF):
        robot = model.robot
        self.model = model
        self.root_link: str = model.base_link
        self.link_parent_joint: dict[str, yourdfpy.Joint] = {j.child: j for j in robot.joints}
        self.link_child_joints: dict[str, list[yourdfpy.Joint]] = {ln.name: [] for ln in robot.links}
        for j in robot.joints:
            self.link_child_joints[j.parent].append(j)
        self.joints: dict[str, JointInfo] = {}
        for j in robot.joints:  # URDF order
            if j.type not in ACTUATED_TYPES:
                continue
            if j.type == 'continuous':
                lo, hi = -np.pi, np.pi
            else:
                span = MAX_SPAN[j.type]
                lo, hi = (float(np.clip(v, -span, span)) for v in (j.limit.lower, j.limit.upper))
            axis = np.asarray(j.axis if j.axis is not None else (1.0, 0.0, 0.0), dtype=float)
            axis = axis / max(np.linalg.norm(axis), 1e-12)
            info = JointInfo(j.name, j.type, j.parent, j.child, np.asarray(j.origin, dtype=float), axis, lo, hi)
            if j.mimic is not None:
                info.mimic_of = j.mimic.joint
                info.mimic_multiplier = float(j.mimic.multiplier if j.mimic.multiplier is not None else 1.0)
                info.mimic_offset = float(j.mimic.offset if j.mimic.offset is not None else 0.0)
            self.joints[j.name] = info
        for info in self.joints.values():
            info.parent_joint = self._actuated_ancestor(info.parent_link)
            if info.parent_joint is not None:
                self.joints[info.parent_joint].children.append(info.name)
        # A mimic chain must end at an independent joint.
        for info in self.joints.values():
            if info.is_mimic and info.mimic_of not in self.joints:
                from .errors import MalformedURDFError
                raise MalformedURDFError(f'joint {info.name!r} mimics unknown joint {info.mimic_of!r}')

    # -- structure -----------------------------------------------------------------------------------
    @property
    def joint_names(self) -> list[str]:
        """All actuated joints in URDF order, mimic joints included (what a JointState carries)."""
        return list(self.joints)

    @property
    def dof_names(self) -> list[str]:
        """Independent actuated joints in URDF order (mimic joints excluded)."""
        return [n for n, j in self.joints.items() if not j.is_mimic]

    def _actuated_ancestor(self, link: str) -> str | None:
        cur = link
        while cur in self.link_parent_joint:
            j = self.link_parent_joint[cur]
            if j.type in ACTUATED_TYPES:
                return j.name
            cur = j.parent
        return None

    def body_links(self, link: str) -> list[str]:
        """The link and every link rigidly attached below it through fixed joints (one rigid body)."""
        out, stack = [], [link]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack += [j.child for j in self.link_child_joints[cur] if j.type not in ACTUATED_TYPES]
        return out

    def branches(self, link: str) -> list[str]:
        """Actuated joints that hang directly off the rigid body of `link` (walking through fixed joints)."""
        out = []
        for ln in self.body_links(link):
            out += [j.name for j in self.link_child_joints[ln] if j.type in ACTUATED_TYPES]
        return out

    def subtree_joints(self, joint: str) -> list[str]:
        """`joint` and all actuated joints below it, depth first."""
        out, stack = [], [joint]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack += reversed(self.joints[cur].children)
        return out

    def mimic_source(self, name: str) -> tuple[str, float, float]:
        """(independent joint, multiplier, offset) with q[name] = multiplier * q[independent] + offset, composed
        along a mimic-of-mimic chain (itself, 1, 0 for an independent joint)."""
        mult, off, cur, seen = 1.0, 0.0, name, set()
        while self.joints[cur].is_mimic:
            if cur in seen:
                from .errors import MalformedURDFError
                raise MalformedURDFError(f'mimic loop through joint {name!r}')
            seen.add(cur)
            j = self.joints[cur]
            mult, off = mult * j.mimic_multiplier, mult * j.mimic_offset + off
            cur = j.mimic_of
        return cur, mult, off

    def independent(self, name: str) -> str:
        """The independent joint that drives `name` (itself unless mimic)."""
        return self.mimic_source(name)[0]

    # -- rigid bodies ---------------------------------------------------------------------------------
    @cached_property
    def body_roots(self) -> list[str]:
        """Top link of each rigid body, in body-index order: the root, then the child of every actuated joint."""
        return [self.root_link] + [j.child_link for j in self.joints.values()]

    @cached_property
    def link_body(self) -> dict[str, int]:
        """Link name -> rigid-body index (the numbering of SurfacePoints.body_index and self-collision pairs)."""
        return {ln: b for b, root in enumerate(self.body_roots) for ln in self.body_links(root)}

    def body_root(self, link: str) -> str:
        """The link at the top of the rigid body that contains `link`."""
        return self.body_roots[self.link_body[link]]

    # -- configurations ---------------------------------------------------------------------------------
    def zero_configuration(self) -> dict[str, float]:
        """Every independent joint at the in-limit value nearest zero (the flat hand of the common hands)."""
        return {n: float(np.clip(0.0, j.lower, j.upper)) for n, j in self.joints.items() if not j.is_mimic}

    def link_poses(self, values: Mapping[str, float] | None = None) -> dict[str, np.ndarray]:
        """Root-frame 4x4 pose of every link with the independent joints at `values` (default: the zero
        configuration) and mimic joints following them; the shared URDF model is not touched."""
        values = self.zero_configuration() if values is None else values
        poses = {self.root_link: np.eye(4)}
        stack = [self.root_link]
        while stack:
            parent = stack.pop()
            for j in self.link_child_joints[parent]:
                poses[j.child] = poses[parent] @ self._joint_transform(j, values)
                stack.append(j.child)
        return poses

    def _joint_transform(self, joint: yourdfpy.Joint, values: Mapping[str, float]) -> np.ndarray:
        origin = np.eye(4) if joint.origin is None else np.asarray(joint.origin, dtype=float)
        if joint.type not in ACTUATED_TYPES:  # fixed, and floating / planar held at their origin
            return origin
        src, mult, off = self.mimic_source(joint.name)
        q = mult * float(values[src]) + off
        if joint.type == 'prismatic':
            return origin @ tra.translation_matrix(q * np.asarray(joint.axis, dtype=float))
        return origin @ tra.rotation_matrix(q, joint.axis)
