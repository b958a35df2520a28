"""What every planner returns and promises: `PlannedGrasp` and the `Planner` protocol."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from ..morphology import Hand


@dataclass
class PlannedGrasp:
    """One grasp in the cloud's frame: wrist (root link) pose and the hand's joints in URDF order."""

    position: np.ndarray  # (3,)
    quaternion: np.ndarray  # (4,) x, y, z, w
    joints: np.ndarray  # (J,) hand.joint_names order, mimic joints filled in
    pre_grasp: np.ndarray  # (J,) opened posture to approach with (planning.pregrasp)
    score: float = 0.0  # higher is better
    verified: bool = False
    displacement: float = float('nan')
    verifier_profile: str = ''
    metrics: dict = field(default_factory=dict)


class Planner(Protocol):
    """Anything that can propose grasp candidates for a hand and an object cloud.

    Optional attribute `fixed_call_cost` (default False): True when one call costs about the same whatever
    `num_samples` (per-step overhead), so that the anytime search may ask it for two parts in one call
    (grasp_service.anytime.first_part_size)."""

    name: str

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                deadline: float | None = None, *, support_plane=None, approach=None) -> list[PlannedGrasp]:
        """Return up to `num_samples` candidates, best first by the planner's own score.

        `cloud` is (N, 3) points or (N, 6) points + outward unit normals, in the cloud's frame. The scene keywords
        are optional (a planner may leave them out of its signature: it is then called without them):
        `support_plane` (planning.scene.SupportPlane: unit `normal` toward free space, `offset`, `tolerance`;
        `signed_distance(points)`) is the surface the object stands on: propose hands above it. `approach`
        (planning.wrist_rotations.ApproachCone: `axis`, `half_angle`, `contains(directions)`) bounds the approach
        direction (palm toward the object, planning.scene.approach_directions): draw wrist rotations inside it
        (planning.wrist_rotations.rotation_proposals). Either may be None (no constraint). Whatever the planner does,
        the search drops candidates that cross the plane or leave the cone before verification
        (planning.scene.filter_grasps), so honouring them only saves proposals.

        `deadline` (time.monotonic() seconds, or None) may be a cancellable `unimorph_grasp_ros.deadline.Deadline`:
        check `time.monotonic() > deadline` between steps (at least every few hundred ms) and return what you
        have once it passed; that is how a cancelled action goal stops the search. Never copy it to a plain
        float (`float(deadline)`, `deadline - now`): the copy cannot see a cancel."""
        ...
