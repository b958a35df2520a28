"""`plan`: propose with any planner, verify in pybullet until enough grasps passed, rank. The node's one call."""

from __future__ import annotations

import time

import numpy as np

from ..morphology import Hand
from .interface import PlannedGrasp, Planner, PlanResult


def plan(planner: Planner, hand: Hand, cloud: np.ndarray, num_grasps: int, num_samples: int, *,
         verify: bool = True, verifier=None, seed: int = 0, deadline: float | None = None) -> PlanResult:
    """Propose, verify (stop once `num_grasps` passed) and rank. `verifier` is a physics.Verifier for this
    hand and object (the caller keeps it alive across calls to reuse its worlds)."""
    t0 = time.monotonic()
    candidates = planner.propose(hand, cloud, num_samples, seed, deadline)
    t1 = time.monotonic()
    result = PlanResult(grasps=[], num_candidates=len(candidates), time_sampling=t1 - t0)
    if deadline is not None and t1 > deadline:
        result.timed_out = True
    if not verify or not candidates:
        result.grasps = sorted(candidates, key=lambda g: -g.score)[:num_grasps]
        return result
    from ..physics import GraspCandidate
    checks = verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in candidates],
                             stop_after=num_grasps, deadline=deadline)
    passed: list[PlannedGrasp] = []
    for g, r in zip(candidates, checks):
        if getattr(r, 'checked', True) and r.success:
            g.verified, g.displacement = True, float(r.displacement)
            g.verifier_profile = verifier.config.profile
            g.score = float(r.quality)
            passed.append(g)
        if not getattr(r, 'checked', True):
            result.timed_out = True
    result.num_verified = len(passed)
    passed.sort(key=lambda g: -g.score)
    result.grasps = passed[:num_grasps]
    result.time_verification = time.monotonic() - t1
    return result
