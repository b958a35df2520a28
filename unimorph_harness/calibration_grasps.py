"""Calibration grasps for the verifier's tests and benchmarks: hand-built enveloping grasps for any hand.

The palm goes against the object and the fingers close until contact; used for grasps that must pass
(test_physics_calibration, test_physics_cli) and for the grasp sets of benchmarks/bench_verifier.py, without a
learned model. Everything is derived from the hand's geometry:
- open pose: every joint at the in-limit value nearest zero (URDF zero is the flat hand for the common hands);
- approach axis (root frame): candidates are the direction from the palm centre toward where the closing fingers
  gather (centroid of the finger links with every joint half-way closed) and the six root axes; each is tried on a
  probe sphere sized to the hand, and the one whose closed fingers touch it with the most fingers wins (cached
  per hand);
- placement: the hand slides along the approach axis toward the object (sphere tracing on pybullet's distance,
  same collision shapes as the verifier) until it is `standoff` away;
- closing: all free joints step toward their closing limits together; a joint stops when a link it moves
  touches the object (a step that would penetrate is undone), or at its limit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology.closing import closing_directions, joint_span, move_along
from unimorph_grasp_ros.morphology.hand import Hand
from unimorph_grasp_ros.physics.parts_builder import build_parts
from unimorph_grasp_ros.physics.shapes.sim_object import SimObject, make_object
from unimorph_grasp_ros.physics.sim.config import VerifierConfig
from unimorph_grasp_ros.physics.sim.verdicts import GraspCandidate
from unimorph_grasp_ros.physics.sim.world import World
from unimorph_grasp_ros.physics.task_builder import relative_poses


@dataclass(frozen=True)
class HandFrame:
    """Where a hand grasps, in its root frame."""

    palm_centre: np.ndarray
    approach: np.ndarray  # unit: from the palm toward the grasped object
    up: np.ndarray  # unit, orthogonal to approach: toward the open fingers


def _points(hand: Hand, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    with torch.no_grad():
        pts, _ = hand.surface.world(hand.kinematics.forward(torch.as_tensor(q[None], dtype=torch.float32)))
    return pts[0].double().numpy(), hand.surface.link_index


def _finger_links(hand: Hand) -> dict[str, str]:
    """URDF link -> canonical finger it belongs to."""
    return {ln: f for f, chain in hand.mapping.fingers.items() for j in chain
            for ln in hand.tree.body_links(hand.tree.joints[j].child_link)}


def candidate_frames(hand: Hand) -> list[HandFrame]:
    """Approach axes to try: the finger-gathering direction first, then the six root axes."""
    q0 = hand.zero_joints()
    pts0, link = _points(hand, q0)
    palm_links = {hand.kinematics.link_index(n) for n in hand.tree.body_links(hand.mapping.palm_link)}
    finger_links = {hand.kinematics.link_index(ln) for chain in hand.mapping.fingers.values() for j in chain
                    for ln in hand.tree.body_links(hand.tree.joints[j].child_link)}
    in_palm, in_finger = np.isin(link, list(palm_links)), np.isin(link, list(finger_links))
    palm = pts0[in_palm].mean(0) if in_palm.any() else pts0.mean(0)
    dirs = closing_directions(hand, q0)
    q_half = move_along(hand, q0, dirs, 0.5)
    pts1, _ = _points(hand, q_half)
    approach = pts1[in_finger].mean(0) - palm
    approach /= np.linalg.norm(approach)
    extension = pts0[in_finger].mean(0) - palm
    frames = []
    for a in [approach, *np.eye(3), *-np.eye(3)]:
        up = extension - a * (extension @ a)
        if np.linalg.norm(up) < 1e-3 * np.linalg.norm(extension):
            up = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
        frames.append(HandFrame(palm, a, up / np.linalg.norm(up)))
    return frames


_FRAME_CACHE: dict[str, HandFrame] = {}


def hand_frame(hand: Hand) -> HandFrame:
    """The approach axis that makes the most fingers touch a probe sphere (see module doc)."""
    if hand.sha1 in _FRAME_CACHE:
        return _FRAME_CACHE[hand.sha1]
    import trimesh

    q0 = hand.zero_joints()
    pts, _ = _points(hand, q0)
    size = float(np.max(np.ptp(pts[np.isin(hand.surface.link_index, [hand.kinematics.link_index(n) for n in
                                                                        _finger_links(hand)])], axis=0)))
    probe = make_object(trimesh.creation.icosphere(subdivisions=2, radius=0.3 * size), shape='hull')
    best, best_score = None, -1.0
    for frame in candidate_frames(hand):
        builder = GraspBuilder(hand, probe, frame=frame)
        try:
            grasp = builder.build(np.array([1.0, 0.0, 0.0]))
            score = builder.contact_score(grasp) if grasp is not None else -1.0
        finally:
            builder.close()
        if score > best_score:
            best, best_score = frame, score
    _FRAME_CACHE[hand.sha1] = best
    return best


def _frame(a: np.ndarray, u: np.ndarray) -> np.ndarray:
    """Rotation whose columns are (a, u, a x u)."""
    return np.stack([a, u, np.cross(a, u)], axis=1)


class GraspBuilder:
    """Builds enveloping grasps of one object with one hand (a private World for the distance queries)."""

    def __init__(self, hand: Hand, obj: SimObject, config: VerifierConfig | None = None,
                 frame: HandFrame | None = None):
        self.hand = hand
        self.obj = obj
        self.cfg = config or VerifierConfig.paper()
        self.parts = build_parts(hand, self.cfg)
        self.world = World(self.parts, self.cfg, obj)
        self.world.reset_object()
        self.frame = frame or hand_frame(hand)
        self.q_open = hand.zero_joints()
        self._rel_cache: dict = {}
        self._held_rows = np.array([hand.joint_names.index(j) for j in sorted(self.parts.held)], dtype=int)

    def close(self) -> None:
        self.world.close()

    def wrist_for(self, direction: np.ndarray, roll: float, distance: float) -> np.ndarray:
        """Wrist pose with the palm centre `distance` from the object COM along `direction` (object frame),
        approach axis pointing back at the COM, rolled by `roll` about it."""
        d = np.asarray(direction, dtype=float)
        d /= np.linalg.norm(d)
        ref = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
        u = ref - d * (ref @ d)
        u = Rotation.from_rotvec(-d * roll).apply(u / np.linalg.norm(u))
        R = _frame(-d, u) @ _frame(self.frame.approach, self.frame.up).T
        T = np.eye(4)
        T[:3, :3] = R
        T[:3, 3] = self.obj.com + d * distance - R @ self.frame.palm_centre
        return T

    def _rel_poses(self, q: np.ndarray) -> tuple[dict, dict]:
        """Static-body and chain-base poses relative to the wrist; they depend only on the held joints, so FK runs
        once per held configuration, not once per closing step."""
        key = q[self._held_rows].tobytes()
        if key not in self._rel_cache:
            self._rel_cache = {key: relative_poses(self.hand, self.parts, q[None])[0]}
        return self._rel_cache[key]

    def _place(self, wrist: np.ndarray, q: np.ndarray) -> None:
        self.world.place_hand(wrist, *self._rel_poses(np.asarray(q, dtype=float)), q)

    def _distance(self, uid: int | None = None, link: int | None = None, reach: float = 1.0) -> float:
        return min([reach, *(d for _, d in self.world.closest_points(reach, uid, link))])

    def approach(self, direction: np.ndarray, roll: float = 0.0, standoff: float = 0.002,
                 q: np.ndarray | None = None) -> np.ndarray | None:
        """Slide the open hand toward the object until `standoff` away; None if it never gets near."""
        q = self.q_open if q is None else q
        s = self.obj.extent + 0.3
        for _ in range(60):
            wrist = self.wrist_for(direction, roll, s)
            self._place(wrist, q)
            gap = self._distance()
            if abs(gap - standoff) < 2e-4:
                return wrist
            s -= gap - standoff
            if s < -self.obj.extent:
                return None
        return wrist if abs(gap - standoff) < 2e-3 else None

    def close_fingers(self, wrist: np.ndarray, steps: int = 100, contact: float = 1e-3,
                      max_penetration: float = 1e-3) -> np.ndarray:
        """Joints after closing every free joint until contact (see module doc)."""
        hand, w = self.hand, self.world
        com_local = (np.linalg.inv(wrist) @ np.append(self.obj.com, 1.0))[:3]
        dirs = closing_directions(hand, self.q_open, com_local, min_effect=self.cfg.closing_min_effect)
        names = hand.joint_names
        free = {n for n, d in zip(names, dirs) if d != 0 and not hand.tree.joints[n].is_mimic}
        free -= set(self.parts.held)
        rng = joint_span(hand)
        q = self.q_open.copy()
        self._place(wrist, q)
        # links each joint moves, as (body uid, link index) pairs in the world
        moved: dict[str, list[tuple[int, int]]] = {}
        for chain in self.parts.chains:
            body = w.chains[chain.root_joint]
            idx_of = {v: k for k, v in body.link_names.items()}
            for j in chain.joints:
                links = {ln for sub in hand.tree.subtree_joints(j)
                         for ln in hand.tree.body_links(hand.tree.joints[sub].child_link)}
                moved[j] = [(body.uid, idx_of[ln]) for ln in links if ln in idx_of]
        for _ in range(steps):
            if not free:
                break
            trial = q.copy()
            for n in free:
                i = names.index(n)
                trial[i] = np.clip(q[i] + dirs[i] * rng[i] / steps * 2, hand.lower[i], hand.upper[i])
            trial = hand.expand_mimic(trial)
            w.set_joints(trial)
            stop, undo = set(), set()
            for n in free:
                i = names.index(n)
                if trial[i] == q[i]:
                    stop.add(n)  # at its limit
                    continue
                d = min((self._distance(uid, link, 0.01) for uid, link in moved[n]), default=1.0)
                if d < -max_penetration:
                    stop.add(n)
                    undo.add(n)
                elif d < contact:
                    stop.add(n)
            for n in free - undo:
                q[names.index(n)] = trial[names.index(n)]
            q = hand.expand_mimic(q)
            w.set_joints(q)
            free -= stop
        return q

    def touching(self, grasp: GraspCandidate, tol: float = 1e-3) -> set[str]:
        """URDF links within `tol` of the object at `grasp`."""
        self._place(grasp.matrix(), grasp.joints)
        return {name for name, _ in self.world.closest_points(tol)}

    def contact_score(self, grasp: GraspCandidate) -> float:
        """Distinct fingers touching, plus a half for the palm (rigid part) touching."""
        links = self.touching(grasp)
        fingers = _finger_links(self.hand)
        palm = any(ln not in fingers for ln in links)
        return len({fingers[ln] for ln in links if ln in fingers}) + 0.5 * palm

    def build(self, direction: np.ndarray, roll: float = 0.0, standoff: float = 0.002) -> GraspCandidate | None:
        """An enveloping grasp from `direction` (object frame, COM toward the palm), or None if unreachable."""
        wrist = self.approach(direction, roll, standoff)
        if wrist is None:
            return None
        q = self.close_fingers(wrist)
        return GraspCandidate(wrist[:3, 3], Rotation.from_matrix(wrist[:3, :3]).as_quat(), q)
