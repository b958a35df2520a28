"""Closing direction of every joint, derived from the hand's geometry (no per-hand annotation).

Rule (used by the grasp controller of the simulation check): a joint closes toward the limit for which a small
move brings its child links (everything the joint moves, mimic followers included) closer to a target point
(the sign of the derivative of their surface points' mean distance, from one forward-kinematics pass):
the object's centroid when a grasp is checked, the hand's own grasp centre otherwise. Joints that move several
fingers at once (wrist joints above the palm, a palm joint carrying two fingers) are held (direction 0), and so
is a joint whose move barely changes that distance. A dict override {joint: +1 | -1 | 0 | 'upper' | 'lower' |
'hold'} wins over the rule.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import torch

from .hand import Hand

# Below this many metres of mean distance change per radian (or per metre for prismatic joints) a joint is held.
MIN_EFFECT = 2e-3
MAX_SPAN = np.pi  # a continuous joint's 2 pi range would make "25 % more open" a half turn
_WORDS = {'upper': 1, 'close_upper': 1, 'lower': -1, 'close_lower': -1, 'hold': 0, 'held': 0}


def multi_finger_joints(hand: Hand) -> set[str]:
    """Joints that move the palm or more than one finger: the controller holds them at their value."""
    tree = hand.tree
    finger_of = {j: f for f, chain in hand.mapping.fingers.items() for j in chain}
    palm_movers = set()
    link = hand.mapping.palm_link
    while link in tree.link_parent_joint:
        joint = tree.link_parent_joint[link]
        if joint.name in tree.joints:
            palm_movers.add(joint.name)
        link = joint.parent
    out = set(palm_movers)
    for name in tree.joints:
        fingers = {finger_of[j] for j in tree.subtree_joints(name) if j in finger_of}
        if len(fingers) >= 2:
            out.add(name)
    return out


def _moved_links(hand: Hand, dof: str) -> list[int]:
    """Link indices (kinematics order) moved by an independent joint and by the joints that mimic it."""
    tree = hand.tree
    joints = [n for n in tree.joints if tree.independent(n) == dof]
    names = set()
    for j in joints:
        for sub in tree.subtree_joints(j):
            names.update(tree.body_links(tree.joints[sub].child_link))
    return [hand.kinematics.link_index(n) for n in names if n in hand.kinematics.link_names]


def grasp_centre(hand: Hand) -> np.ndarray:
    """Centroid of the hand's surface points at mid-range joints, root frame: in front of the palm for a hand
    whose fingers curl over it, so it stands in for an object when no object is given."""
    q = hand.expand_mimic(0.5 * (hand.lower + hand.upper))
    poses = hand.kinematics.forward(torch.as_tensor(q[None], dtype=torch.float32))
    pts, _ = hand.surface.world(poses)
    return pts[0].mean(0).double().numpy()


def _mimic_sign(hand: Hand, name: str) -> float:
    """Whether a follower turns with its master (+1) or against it (-1): the sign of its chained multiplier."""
    return float(np.sign(hand.tree.mimic_source(name)[1])) or 1.0


def _distance_slopes(hand: Hand, q: np.ndarray, target: np.ndarray, dofs: list[str]) -> np.ndarray:
    """d/dq_d of the mean distance from the points a dof moves to the target, (B, D), from one FK per grasp:
    a point p on a link below revolute joint j moves with a_j x (p - o_j) per radian (a_j along p for prismatic),
    scaled by the mimic multiplier for joints that follow the dof."""
    tree, kin = hand.tree, hand.kinematics
    with torch.no_grad():
        poses = kin.forward(torch.as_tensor(q, dtype=torch.float32))
        pts = hand.surface.world(poses)[0].double().numpy()  # (B, N, 3)
    poses = poses.double().numpy()
    u = pts - target[:, None, :]
    u /= np.maximum(np.linalg.norm(u, axis=-1, keepdims=True), 1e-12)
    link_of_point = hand.surface.link_index
    out = np.zeros((q.shape[0], len(dofs)))
    for k, dof in enumerate(dofs):
        sel = np.isin(link_of_point, _moved_links(hand, dof))
        if not sel.any():
            continue
        vel = np.zeros((q.shape[0], int(sel.sum()), 3))
        for j in (n for n in tree.joints if tree.independent(n) == dof):
            info = tree.joints[j]
            below = [kin.link_index(ln) for sub in tree.subtree_joints(j)
                     for ln in tree.body_links(tree.joints[sub].child_link) if ln in kin.link_names]
            mask = np.isin(link_of_point[sel], below)
            T = poses[:, kin.link_index(info.child_link)]  # the joint frame moves with the child link
            axis = np.einsum('bij,j->bi', T[:, :3, :3], info.axis)
            gain = tree.mimic_source(j)[1]  # how far j turns per unit of the dof
            if info.type == 'prismatic':
                v = np.broadcast_to(axis[:, None, :], vel.shape)
            else:
                v = np.cross(axis[:, None, :], pts[:, sel] - T[:, None, :3, 3])
            vel += gain * v * mask[None, :, None]
        out[:, k] = np.einsum('bni,bni->bn', u[:, sel], vel).mean(-1)
    return out


def _parse_override(value) -> int:
    if isinstance(value, str):
        if value.lower() not in _WORDS:
            raise ValueError(f'closing override {value!r}: use +1, -1, 0, upper, lower or hold')
        return _WORDS[value.lower()]
    v = int(np.sign(float(value)))
    return v


def closing_directions(hand: Hand, q: np.ndarray | None = None, target: np.ndarray | None = None,
                       override: Mapping[str, object] | None = None, min_effect: float = MIN_EFFECT) -> np.ndarray:
    """Per-joint closing direction (+1 toward the upper limit, -1 toward the lower, 0 held), shape (J,) or (B, J).

    q: joints in `hand.joint_names` order, (J,) or (B, J); mid-range when omitted. target: point(s) in the hand's
    root frame, (3,) or (B, 3); `grasp_centre(hand)` when omitted. Mimic joints get their master's direction
    times the sign of their multiplier.
    """
    single = q is None or np.ndim(q) == 1
    if q is None:
        q = hand.expand_mimic(0.5 * (hand.lower + hand.upper))
    qb = np.atleast_2d(np.asarray(q, dtype=float))
    B, J = qb.shape
    tgt = grasp_centre(hand) if target is None else np.asarray(target, dtype=float)
    tgt = np.broadcast_to(np.atleast_2d(tgt), (B, 3))
    held = multi_finger_joints(hand)
    names = hand.joint_names
    dofs = [n for n in hand.dof_names if n not in held]
    dirs = np.zeros((B, J))
    if dofs:
        slope = _distance_slopes(hand, qb, tgt, dofs)  # (B, D) d(mean distance)/dq
        rows = [names.index(d) for d in dofs]
        dirs[:, rows] = np.where(np.abs(slope) >= min_effect, -np.sign(slope), 0.0)
    for name, value in (override or {}).items():
        if name not in names:
            raise KeyError(f'closing override names joint {name!r}, which hand {hand.name!r} does not have')
        dirs[:, names.index(name)] = _parse_override(value)
    tree = hand.tree
    for i, n in enumerate(names):  # mimic joints follow their master (unless overridden themselves)
        if tree.joints[n].is_mimic and n not in (override or {}):
            dirs[:, i] = dirs[:, names.index(tree.independent(n))] * _mimic_sign(hand, n)
    return dirs[0] if single else dirs


def joint_span(hand: Hand) -> np.ndarray:
    """(J,) range of each joint that fractions of "more open" / "further closed" refer to (at most MAX_SPAN)."""
    return np.minimum(hand.upper - hand.lower, MAX_SPAN)


def move_along(hand: Hand, q: np.ndarray, directions: np.ndarray, fraction: float) -> np.ndarray:
    """q moved `fraction` of each joint's span along `directions` (negative: toward opening), clipped to the
    limits, mimic joints refilled from their masters. The verifier's outer and inner poses and the planners'
    pre-grasp are this one rule."""
    moved = np.clip(q + fraction * joint_span(hand) * directions, hand.lower, hand.upper)
    return hand.expand_mimic(moved)
