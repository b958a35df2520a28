"""The scene around the object: the support plane it stands on and the approach cone a robot can reach it from.

Planners may use both to propose better candidates (`propose(..., support_plane=, approach=)`, planning.interface);
`SceneFilter` drops, whatever the planner, every candidate whose hand crosses the plane or whose approach leaves the
cone before anything is simulated, so a planner that ignores them still returns only grasps that respect them.
"""

from __future__ import annotations

import inspect
from dataclasses import dataclass, field

import numpy as np
import torch
from scipy.spatial import cKDTree
from scipy.spatial.transform import Rotation

from ..morphology import Hand
from ..morphology.closing import closing_directions, move_along
from .interface import PlannedGrasp
from .wrist_rotations import ApproachCone

PLANE_TOLERANCE = 0.005  # m a hand collision point may lie below the plane (the verifier's penetration threshold)
STANDOFF_CLEARANCE = 0.005  # m the hand backed off by the standoff must keep from every cloud point


@dataclass(frozen=True)
class SupportPlane:
    """n . x + offset = 0 in the cloud's frame, unit n pointing to free space (away from the table)."""

    normal: np.ndarray
    offset: float
    tolerance: float = PLANE_TOLERANCE

    @classmethod
    def from_coefficients(cls, coef, tolerance: float = PLANE_TOLERANCE) -> SupportPlane | None:
        """a, b, c, d as shape_msgs/Plane holds them; all zero = no plane (None); ValueError for a zero normal
        with a non-zero d, or a non-finite value."""
        c = np.asarray(coef, dtype=float).reshape(-1)
        if c.shape != (4,) or not np.isfinite(c).all():
            raise ValueError(f'support plane needs 4 finite coefficients a b c d, got {c.tolist()}')
        if not c.any():
            return None
        norm = float(np.linalg.norm(c[:3]))
        if norm < 1e-9:
            raise ValueError(f'support plane {c.tolist()} has no normal (a = b = c = 0)')
        return cls(c[:3] / norm, float(c[3] / norm), float(tolerance))

    @property
    def coefficients(self) -> np.ndarray:
        return np.append(self.normal, self.offset)

    def signed_distance(self, points: np.ndarray) -> np.ndarray:
        """Height of points (..., 3) above the plane (negative below)."""
        return np.asarray(points) @ self.normal + self.offset


def approach_cone(axis, half_angle: float) -> ApproachCone | None:
    """The cone of a request (axis in the cloud frame, half angle in rad); None for 0 (any direction) or pi and
    more; ValueError for a zero or non-finite axis, or a negative angle."""
    a = np.asarray(axis, dtype=float).reshape(-1)
    if not np.isfinite(half_angle) or half_angle < 0:
        raise ValueError(f'approach half angle must be >= 0 rad (0 = any direction), got {half_angle}')
    if half_angle == 0 or half_angle >= np.pi:
        return None
    if a.shape != (3,) or not np.isfinite(a).all() or np.linalg.norm(a) < 1e-9:
        raise ValueError(f'an approach half angle of {half_angle:g} rad needs a non-zero approach axis, got '
                         f'{a.tolist()}')
    return ApproachCone(a / np.linalg.norm(a), float(half_angle))


@dataclass(frozen=True)
class Scene:
    """What a request says about the scene; all None / 0 = the object alone (behaviour unchanged)."""

    support_plane: SupportPlane | None = None
    approach: ApproachCone | None = None
    standoff: float = 0.0  # m of free travel along the approach before the grasp (0 = not checked)
    plane_source: str = ''  # 'request', 'table' (estimated by table removal), 'parameter'

    @property
    def empty(self) -> bool:
        return self.support_plane is None and self.approach is None and self.standoff <= 0


def approach_directions(hand: Hand, positions: np.ndarray, quaternions: np.ndarray, joints: np.ndarray,
                        centre: np.ndarray) -> np.ndarray:
    """(B, 3) unit approach directions (cloud frame) of grasps: the palm's facing axis (palm centre -> the hand
    model's grasp centre, synthesis.handinfo) carried with the palm body, or palm centre -> object centroid where
    the palm faces away from it. The approach cone and the returned grasps' `approach` use this one rule."""
    from ..synthesis.handinfo import hand_info

    info = hand_info(hand)
    kin = hand.kinematics
    palm = kin.link_index(hand.mapping.palm_link)
    rest = info.full_joints(info.rest[None]).numpy()
    with torch.no_grad():
        T_q = kin.forward(torch.as_tensor(np.asarray(joints), dtype=torch.float32)).double().numpy()[:, palm]
        T_rest = kin.forward(torch.as_tensor(rest, dtype=torch.float32)).double().numpy()[0, palm]
    # palm centre and facing axis are computed at rest in the root frame: carry them with the palm body
    rel = T_q @ np.linalg.inv(T_rest)
    R = Rotation.from_quat(np.asarray(quaternions)).as_matrix()
    p = np.asarray(positions, dtype=float)
    axis = np.einsum('bij,bjk,k->bi', R, rel[:, :3, :3], info.approach_axis)
    palm_centre = p + np.einsum('bij,bj->bi', R, (rel @ np.append(info.palm_center, 1.0))[:, :3])
    to_object = np.asarray(centre, float) - palm_centre
    to_object = to_object / np.maximum(np.linalg.norm(to_object, axis=1, keepdims=True), 1e-9)
    away = np.einsum('bi,bi->b', axis, to_object) <= 0.0
    axis[away] = to_object[away]
    return axis / np.linalg.norm(axis, axis=1, keepdims=True)


def hand_points(hand: Hand, positions: np.ndarray, quaternions: np.ndarray, joints: np.ndarray) -> np.ndarray:
    """(B, N, 3) the hand's collision surface sample (morphology.surface) at each grasp, cloud frame."""
    R = torch.as_tensor(Rotation.from_quat(np.asarray(quaternions)).as_matrix(), dtype=torch.float32)
    t = torch.as_tensor(np.asarray(positions), dtype=torch.float32)
    with torch.no_grad():
        poses = hand.kinematics.forward(torch.as_tensor(np.asarray(joints), dtype=torch.float32), t, R)
        return hand.surface.world(poses)[0].double().numpy()


@dataclass
class FilterReport:
    """How many candidates each rule dropped."""

    below_plane: int = 0
    outside_cone: int = 0
    standoff: int = 0
    reasons: dict[int, str] = field(default_factory=dict)  # candidate index -> why it was dropped

    @property
    def dropped(self) -> int:
        return self.below_plane + self.outside_cone + self.standoff


def filter_grasps(hand: Hand, grasps: list[PlannedGrasp], scene: Scene, cloud: np.ndarray,
                  open_fraction: float = 0.25) -> tuple[list[PlannedGrasp], FilterReport]:
    """The candidates that respect the scene, in their order, and what was dropped.

    Plane: no hand surface point deeper than the plane's tolerance below it, at the contact posture nor at the
    opened posture the verifier's controller starts from (the pre-grasp). Cone: the approach direction inside it.
    Standoff: the hand in its pre-grasp posture, backed off by `standoff` along the approach, above the plane and
    at least STANDOFF_CLEARANCE from every cloud point."""
    report = FilterReport()
    if scene.empty or not grasps:
        return list(grasps), report
    pts = np.asarray(cloud, dtype=float)[:, :3]
    centre = pts.mean(0)
    pos = np.stack([g.position for g in grasps])
    quat = np.stack([g.quaternion for g in grasps])
    q = np.stack([g.joints for g in grasps])
    R = Rotation.from_quat(quat).as_matrix()
    target = np.einsum('bji,bj->bi', R, centre - pos)  # object centroid in each root frame
    opened = move_along(hand, q, closing_directions(hand, q, target), -open_fraction)
    keep = np.ones(len(grasps), dtype=bool)
    plane = scene.support_plane
    if plane is not None:
        for posture in (q, opened):
            low = plane.signed_distance(hand_points(hand, pos, quat, posture)).min(1) < -plane.tolerance
            for i in np.flatnonzero(low & keep):
                report.reasons[int(i)] = 'hand below the support plane'
            report.below_plane += int((low & keep).sum())
            keep &= ~low
    approach = approach_directions(hand, pos, quat, q, centre) if (scene.approach or scene.standoff > 0) else None
    if scene.approach is not None:
        out = ~scene.approach.contains(approach) & keep
        for i in np.flatnonzero(out):
            report.reasons[int(i)] = 'approach outside the cone'
        report.outside_cone += int(out.sum())
        keep &= ~out
    if scene.standoff > 0 and keep.any():
        idx = np.flatnonzero(keep)
        back = pos[idx] - scene.standoff * approach[idx]
        hp = hand_points(hand, back, quat[idx], opened[idx])
        near = cKDTree(pts).query(hp.reshape(-1, 3))[0].reshape(len(idx), -1).min(1) < STANDOFF_CLEARANCE
        if plane is not None:
            near |= plane.signed_distance(hp).min(1) < -plane.tolerance
        for i in idx[near]:
            report.reasons[int(i)] = f'no free {scene.standoff:g} m approach'
        report.standoff += int(near.sum())
        keep[idx[near]] = False
    return [g for g, k in zip(grasps, keep) if k], report


def propose_in_scene(planner, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline=None,
                     scene: Scene | None = None) -> list[PlannedGrasp]:
    """`planner.propose` with the scene keywords it accepts (support_plane=, approach=); a planner written before
    them is called as before (the filter still applies the scene to what it returns)."""
    if scene is None:
        return planner.propose(hand, cloud, num_samples, seed, deadline)
    return propose_with(planner, hand, cloud, num_samples, seed, deadline, support_plane=scene.support_plane,
                        approach=scene.approach)


def propose_with(planner, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline=None, *,
                 support_plane=None, approach=None) -> list[PlannedGrasp]:
    """`planner.propose` given those of `support_plane` and `approach` that are set and that it accepts."""
    kwargs = {}
    if support_plane is not None or approach is not None:
        accepted = _keywords(planner)
        if support_plane is not None and 'support_plane' in accepted:
            kwargs['support_plane'] = support_plane
        if approach is not None and 'approach' in accepted:
            kwargs['approach'] = approach
    return planner.propose(hand, cloud, num_samples, seed, deadline, **kwargs)


def _keywords(planner) -> set[str]:
    try:
        params = inspect.signature(planner.propose).parameters
    except (TypeError, ValueError):
        return set()
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values()):
        return {'support_plane', 'approach'}
    return set(params)


#: with a support plane and no cone, starting palms face at most this far from straight down into the plane:
#: a hand comes from above the table, or from the side and slightly below the horizontal
ABOVE_PLANE_HALF_ANGLE = np.pi / 2 + 0.2


def optimizer_scene(hand: Hand, n: int, seed: int, support_plane: SupportPlane | None = None,
                    approach: ApproachCone | None = None):
    """(synthesis.energy.SceneTerms or None, (n, 3, 3) starting wrist rotations or None) for the optimization
    planner: the plane and cone as energy terms, and wrist rotations drawn inside the cone
    (planning.wrist_rotations) or, with only a plane, from above it."""
    from ..synthesis.energy import SceneTerms
    from ..synthesis.handinfo import hand_info
    from .wrist_rotations import rotation_proposals

    if support_plane is None and approach is None:
        return None, None
    info = hand_info(hand)
    terms = SceneTerms(
        plane_normal=None if support_plane is None else np.asarray(support_plane.normal, dtype=float),
        plane_offset=0.0 if support_plane is None else float(support_plane.offset),
        cone_axis=None if approach is None else np.asarray(approach.axis, dtype=float) / np.linalg.norm(approach.axis),
        cone_cos=-1.0 if approach is None else float(np.cos(approach.half_angle)))
    cone = approach or ApproachCone(-np.asarray(support_plane.normal, dtype=float), ABOVE_PLANE_HALF_ANGLE)
    rng = np.random.default_rng([int(seed), 0x5CE7E])
    return terms, rotation_proposals(n, rng, info.approach_axis, cone)
