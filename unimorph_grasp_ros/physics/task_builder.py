"""Grasp candidates -> sim/protocol.SimTask: part poses from FK, closing directions, outer and inner poses.

Done in the calling process, batched (one FK call for all candidates), so worker processes need neither torch
nor the hand model: a task is plain numpy.
"""

from __future__ import annotations

import numpy as np
import torch

from ..morphology.closing import closing_directions, move_along
from ..morphology.hand import Hand
from .shapes.sim_object import SimObject
from .sim.config import VerifierConfig
from .sim.parts import HandParts
from .sim.protocol import SimTask, perturbation_set
from .sim.verdicts import GraspCandidate


def outer_inner(hand: Hand, q: np.ndarray, closing: np.ndarray, cfg: VerifierConfig) -> tuple[np.ndarray, np.ndarray]:
    """Outer pose `open_fraction` of each joint's span more open, target `close_fraction` further closed."""
    return move_along(hand, q, closing, -cfg.open_fraction), move_along(hand, q, closing, cfg.close_fraction)


def make_tasks(hand: Hand, parts: HandParts, obj: SimObject, candidates: list[GraspCandidate],
               cfg: VerifierConfig, start_index: int = 0) -> list[SimTask]:
    if not candidates:
        return []
    J = len(hand.joint_names)
    for i, c in enumerate(candidates):
        if c.joints.shape != (J,):
            raise ValueError(f'candidate {start_index + i}: {c.joints.shape[0]} joints, hand {hand.name!r} has {J} '
                             f'({", ".join(hand.joint_names)})')
    q = hand.expand_mimic(np.clip(np.stack([c.joints for c in candidates]), hand.lower, hand.upper))
    wrists = np.stack([c.matrix() for c in candidates])
    com_local = np.einsum('bij,bj->bi', np.linalg.inv(wrists), np.append(obj.com, 1.0)[None].repeat(len(q), 0))[:, :3]
    closing = closing_directions(hand, q, com_local, override=cfg.closing_override, min_effect=cfg.closing_min_effect)
    for j in parts.held:
        closing[:, hand.joint_names.index(j)] = 0.0  # held joints are baked into static bodies
    rel = relative_poses(hand, parts, q)
    offsets = perturbation_set(cfg)
    tasks = []
    for b in range(len(candidates)):
        outer, inner = outer_inner(hand, q[b], closing[b], cfg)
        tasks.append(SimTask(index=start_index + b, wrist=wrists[b], static_rel=rel[b][0], chain_rel=rel[b][1],
                             q=q[b], q_outer=outer, q_inner=inner, closing=closing[b], perturbations=offsets))
    return tasks


def relative_poses(hand: Hand, parts: HandParts, q: np.ndarray) -> list[tuple[dict[str, np.ndarray],
                                                                          dict[str, np.ndarray]]]:
    """Per joint vector in q (B, J): static-body and chain-base poses relative to the wrist (one batched FK),
    what World.place_hand takes."""
    with torch.no_grad():
        poses = hand.kinematics.forward(torch.as_tensor(q, dtype=torch.float32)).double().numpy()
    link_idx = hand.kinematics.link_index
    return [({s.link: poses[b, link_idx(s.link)] for s in parts.statics},
             {c.root_joint: poses[b, link_idx(c.parent_link)] for c in parts.chains}) for b in range(len(q))]
