"""Antipodal starting poses for two-finger hands (parallel jaws, mimic grippers).

A gripper holds an object between two pads: the grasp is stable when the line between the contacts lies inside both
friction cones (the classic antipodal condition), and an off-centre chord of a round object squeezes it out. The
random approach of `optimizer.initial_poses` rarely starts near such a chord, and the energy's descent does not find
one from far away (25 % of parallel-jaw proposals verified from random starts: docs/decisions.md). So two-finger
hands start from surface point pairs that satisfy the condition on the cloud's normals: the pads' closing axis along
the pair, their midpoint on the pair's midpoint, the palm on the side where the object extends least toward it (or
inside the caller's approach cone), jaws open.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from .handinfo import HandInfo

# where the pads are aimed: their midpoint part-way toward closed, since curling fingers meet the object there and
# not where they start (two_finger_like: 36 % -> 44 % of proposals verified; parallel jaws, whose pads only slide
# toward each other: 87 % -> 84 %, within the noise of 320 proposals; docs/scenes.md)
PAD_CLOSURE = 0.3
# with an approach direction given, pairs this close to perpendicular to it qualify (rad)
PERPENDICULAR = np.radians(10.0)


@dataclass(frozen=True)
class PadFrame:
    """Where a two-finger hand's pads are in its root frame at the open posture."""

    center: np.ndarray  # (3,) midpoint between the two pads' contact candidates
    axis: np.ndarray  # (3,) unit, from the first finger's pad to the second's
    width: float  # distance between the pads (m) when open
    depth: float  # distance from the palm's front (its surface nearest the pads) to `center` along the approach (m)
    surface: np.ndarray  # (P, 3) the hand's penetration points at that posture (root frame)


def open_posture(info: HandInfo) -> torch.Tensor:
    """(D,) the posture `initial_poses` opens from: each DoF at its rest value, or at its open limit when rest is
    (nearly) the closed limit (a gripper closed at 0)."""
    close_lim = torch.where(info.closing > 0, info.upper, info.lower)
    open_lim = torch.where(info.closing > 0, info.lower, info.upper)
    closed_at_rest = (close_lim - info.rest).abs() < 0.1 * (info.upper - info.lower)
    return torch.where(closed_at_rest, open_lim, info.rest)


def pad_frame(info: HandInfo, q_dof: torch.Tensor) -> PadFrame:
    """The pads of a two-finger hand (info.fingers has two entries) at posture `q_dof` (D,)."""
    if len(info.fingers) != 2:
        raise ValueError(f'antipodal poses need a two-finger hand, this one has {len(info.fingers)} fingers')
    with torch.no_grad():
        T = info.hand.kinematics.forward(info.full_joints(q_dof[None].float()))
        pts, _ = info.contacts.world(T)
        surface, _ = info.pen.world(T)
    pts, group = pts[0].double().numpy(), info.contacts.group.numpy()
    pads = [pts[group == k].mean(0) for k in (0, 1)]
    v = pads[1] - pads[0]
    center = 0.5 * (pads[0] + pads[1])
    a = np.asarray(info.approach_axis, dtype=float)
    palm = surface[0].double().numpy()[info.pen.group.numpy() == info.hand.tree.link_body[info.hand.mapping.palm_link]]
    front = float((palm @ a).max()) if len(palm) else float(info.palm_center @ a)
    return PadFrame(center, v / max(np.linalg.norm(v), 1e-9), float(np.linalg.norm(v)), float(center @ a - front),
                    surface[0].double().numpy())


def antipodal_pairs(points: np.ndarray, normals: np.ndarray, max_width: float, rng: np.random.Generator,
                    anchors: int = 256, friction_deg: float = 15.0, min_width: float = 0.004) -> np.ndarray:
    """(P, 2) index pairs (i, j) of cloud points a gripper can pinch: |p_j - p_i| within [min_width, max_width] and
    the line p_i -> p_j within `friction_deg` of both inward normals (-n_i and n_j). Anchors are drawn at random;
    for each, its best-aligned partner is kept. Empty when the cloud has none (a shape wider than the jaws)."""
    n = len(points)
    if n < 2:
        return np.zeros((0, 2), dtype=int)
    a = rng.choice(n, size=min(anchors, n), replace=False)
    rel = points[None] - points[a, None]  # (A, N, 3)
    dist = np.linalg.norm(rel, axis=-1)
    u = rel / np.maximum(dist, 1e-12)[..., None]
    cos_i = -(u * normals[a, None]).sum(-1)  # the line leaves p_i into the object
    cos_j = (u * normals[None]).sum(-1)  # ... and reaches p_j from inside
    c = np.cos(np.radians(friction_deg))
    ok = (dist >= min_width) & (dist <= max_width) & (cos_i >= c) & (cos_j >= c)
    score = np.where(ok, np.minimum(cos_i, cos_j), -np.inf)
    best = score.argmax(1)
    keep = np.isfinite(score[np.arange(len(a)), best])
    return np.stack([a[keep], best[keep]], 1)


def _perpendicular_basis(d: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    helper = np.array([1.0, 0.0, 0.0]) if abs(d[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
    b = np.cross(d, helper)
    b /= np.linalg.norm(b)
    return b, np.cross(d, b)


def _frame(first: np.ndarray, second: np.ndarray) -> np.ndarray:
    """Right-handed frame (3, 3) with columns first, second (made orthogonal to first), first x second."""
    a = first / np.linalg.norm(first)
    b = second - (second @ a) * a
    b /= max(np.linalg.norm(b), 1e-12)
    return np.stack([a, b, np.cross(a, b)], 1)


def antipodal_poses(info: HandInfo, points: np.ndarray, normals: np.ndarray, n: int, rng: np.random.Generator,
                    faces: np.ndarray | None = None, plane: tuple[np.ndarray, float, float] | None = None,
                    rolls: int = 12, tries: int = 4,
                    clearance: float = 0.006) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Root rotations (n, 3, 3), root translations (n, 3) and a mask (n,) of the candidates that got an antipodal
    start (the others keep whatever the caller had).

    `faces` (n, 3): approach directions (palm toward object) the candidates must keep, e.g. drawn in an approach
    cone; then only pairs nearly perpendicular to a candidate's face are used for it. Without `faces`, the palm comes
    from the side where the object reaches least far past the pads' midpoint, among `rolls` directions around the
    pair. `plane` (unit normal toward free space, offset, margin): a start with any hand point below the plane plus
    half the margin is drawn again, up to `tries` times, then left to the caller."""
    opened = open_posture(info)
    close_lim = torch.where(info.closing > 0, info.upper, info.lower)
    pads = pad_frame(info, opened)
    closing = pad_frame(info, opened + PAD_CLOSURE * (close_lim - opened))
    pads = PadFrame(closing.center, closing.axis, pads.width, closing.depth, pads.surface)
    pairs = antipodal_pairs(points, normals, pads.width - 2 * clearance, rng)
    R = np.tile(np.eye(3), (n, 1, 1))
    t = np.zeros((n, 3))
    ok = np.zeros(n, dtype=bool)
    if not len(pairs):
        return R, t, ok
    p1, p2 = points[pairs[:, 0]], points[pairs[:, 1]]
    d_all = (p2 - p1) / np.linalg.norm(p2 - p1, axis=1, keepdims=True)
    mid_all = 0.5 * (p1 + p2)
    hand = _frame(pads.axis, np.asarray(info.approach_axis, dtype=float))  # closing axis, approach, their cross
    phis = 2 * np.pi * np.arange(rolls) / rolls
    for k in range(n):
        for _ in range(tries):
            if faces is None:
                j = int(rng.integers(len(pairs)))
                b, c = _perpendicular_basis(d_all[j])
                f = np.cos(phis)[:, None] * b + np.sin(phis)[:, None] * c  # (rolls, 3) possible approach directions
                reach = -((points - mid_all[j]) @ f.T).min(0)  # how far the object extends toward the palm
                face = f[np.argsort(reach)[int(rng.integers(min(3, rolls)))]]  # one of the three best sides
            else:
                face = faces[k] / np.linalg.norm(faces[k])
                perp = np.flatnonzero(np.abs(d_all @ face) < np.sin(PERPENDICULAR))
                if not len(perp):
                    break
                j = int(rng.choice(perp))
            d = d_all[j] if rng.random() < 0.5 else -d_all[j]  # either pad may take either point
            if faces is None:
                Rk = _frame(d, face) @ hand.T  # R pads.axis = d, R approach = face
            else:  # the caller's approach is kept exactly, the closing axis leaves the pair's line by < PERPENDICULAR
                w = _frame(face, d)
                Rk = np.stack([w[:, 1], w[:, 0], -w[:, 2]], 1) @ hand.T
            reach = float(-((points - mid_all[j]) @ face).min())  # object beyond the midpoint on the palm's side
            back = max(0.0, reach + clearance - pads.depth)  # keep the palm off the object: hold nearer the tips
            tk = mid_all[j] - Rk @ pads.center - back * face
            if plane is not None:
                normal, offset, margin = plane
                if ((pads.surface @ Rk.T + tk) @ normal + offset).min() < 0.5 * margin:
                    continue
            R[k], t[k], ok[k] = Rk, tk, True
            break
    return R, t, ok
