"""The anytime search: propose in rounds of `num_samples` and verify until `num_grasps` passed or the deadline.

One round with a fixed sample count returns short whenever a hand/object pair verifies less often than the
sample count assumed; rounds with fresh seeds turn the unused part of the deadline into more grasps. Planners are
called only through `propose(hand, cloud, num_samples, seed, deadline)`, so any registered planner (a new
diffusion model included) runs here unchanged; a cancel reaches them as a passed Deadline. With a scene (support
plane, approach cone, standoff) planners get the keywords they accept, and every round's candidates that violate it
are dropped before verification, whatever the planner (planning.scene).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..morphology import Hand
from ..planning import PlannedGrasp, Planner
from ..planning.scene import Scene, filter_grasps, propose_in_scene
from .request import round_seed

PROPOSING, VERIFYING = 'proposing', 'verifying'
PROGRESS_PERIOD_S = 0.2  # progress reports at most this often, except when a grasp passed or the stage changed
#: candidates asked of a planner per call: a round of more is proposed in chunks, with the deadline checked
#: between them. Memory and the time of one uninterruptible optimizer step grow with the batch (measured: 2048
#: shadow_like candidates took 1.5 GB and 3.8 s per energy evaluation on the loaded 2-core machine), so a request
#: for 8192 samples must not become one batch.
MAX_PROPOSAL_BATCH = 256


@dataclass
class Progress:
    stage: str
    round: int
    num_candidates: int
    num_checked: int
    num_verified: int
    best: list[PlannedGrasp]  # verified (or, unverified search, proposed) so far, best first


@dataclass
class SearchResult:
    grasps: list[PlannedGrasp]  # best first, at most num_grasps
    num_candidates: int = 0
    num_checked: int = 0
    num_verified: int = 0
    rounds: int = 0
    num_dropped: int = 0  # candidates the scene filter removed (below the support plane, outside the cone, ...)
    stop: str = ''  # 'complete' | 'deadline' | 'cancelled' | 'max_rounds' | 'exhausted'
    time_sampling: float = 0.0
    time_verification: float = 0.0
    verifier: object = None  # the verifier that checked the grasps (None: unverified, or never started)


def _passed(deadline: float | None) -> bool:
    return deadline is not None and time.monotonic() >= deadline


def _stop_reason(deadline: float | None) -> str:
    return 'cancelled' if getattr(deadline, 'cancelled', False) else 'deadline'


def search(planner: Planner, hand: Hand, cloud: np.ndarray, num_grasps: int, num_samples: int, seed: int, *,
           verifier=None, deadline: float | None = None, max_rounds: int = 0,
           progress: Callable[[Progress], None] | None = None, scene: Scene | None = None) -> SearchResult:
    """Rounds of propose (+ verify, when `verifier` is given) until `num_grasps` grasps are in hand.

    Round k proposes with `round_seed(seed, k)`; the verifier stops each round once the missing number passed.
    `verifier` may also be a callable that returns it (or None: cancelled while it started), called before the
    first verification, so that starting the verifier's workers overlaps the first proposal. Stops early on the
    deadline (or a cancel, through a cancellable Deadline), after `max_rounds` rounds (0 = no limit), or when a
    round proposes nothing (the planner has nothing more to offer)."""
    res = SearchResult(grasps=[])
    found: list[PlannedGrasp] = []
    last_report = [0.0]

    def report(stage: str, current: list[PlannedGrasp], force: bool = False) -> None:
        now = time.monotonic()
        if progress is None or (not force and now - last_report[0] < PROGRESS_PERIOD_S):
            return
        last_report[0] = now
        progress(Progress(stage, res.rounds, res.num_candidates, res.num_checked, len(current),
                          sorted(current, key=lambda g: -g.score)[:num_grasps]))

    while True:
        if len(found) >= num_grasps:
            res.stop = 'complete'
            break
        if _passed(deadline):
            res.stop = _stop_reason(deadline)
            break
        if max_rounds and res.rounds >= max_rounds:
            res.stop = 'max_rounds'
            break
        res.rounds += 1
        report(PROPOSING, found, force=True)
        t0 = time.monotonic()
        candidates = propose_chunked(planner, hand, cloud, num_samples, round_seed(seed, res.rounds - 1), deadline,
                                     scene)
        res.num_candidates += len(candidates)
        if not candidates:
            res.time_sampling += time.monotonic() - t0
            res.stop = _stop_reason(deadline) if _passed(deadline) else 'exhausted'
            break
        if scene is not None and not scene.empty:
            candidates, dropped = filter_grasps(hand, candidates, scene, cloud)
            res.num_dropped += dropped.dropped
        res.time_sampling += time.monotonic() - t0
        if not candidates:
            continue  # nothing of this round fits the scene; the next round proposes afresh
        if verifier is None:
            found += candidates
            continue
        if not hasattr(verifier, 'verify'):
            verifier = verifier()
            if verifier is None:
                res.stop = _stop_reason(deadline)
                break
        report(VERIFYING, found, force=True)
        t1 = time.monotonic()
        found += _verify_round(verifier, candidates, found, num_grasps, deadline, res, report)
        res.time_verification += time.monotonic() - t1
    found.sort(key=lambda g: -g.score)
    res.grasps = found[:num_grasps]
    res.num_verified = len(found) if verifier is not None else 0
    res.verifier = verifier if hasattr(verifier, 'verify') else None
    return res


def propose_chunked(planner: Planner, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                    deadline: float | None, scene: Scene | None = None) -> list[PlannedGrasp]:
    """`num_samples` candidates in calls of at most MAX_PROPOSAL_BATCH; the first call uses `seed` (so a round of
    up to MAX_PROPOSAL_BATCH is exactly one planner call), later ones derived seeds. Stops between calls once the
    deadline passed, with what was proposed so far."""
    out: list[PlannedGrasp] = []
    for chunk, start in enumerate(range(0, max(int(num_samples), 1), MAX_PROPOSAL_BATCH)):
        if chunk and _passed(deadline):
            break
        n = min(MAX_PROPOSAL_BATCH, int(num_samples) - start) if num_samples > 0 else num_samples
        out += propose_in_scene(planner, hand, cloud, n, seed if chunk == 0 else round_seed(seed, 1000 + chunk),
                                deadline, scene)
    return out


def _verify_round(verifier, candidates: list[PlannedGrasp], found: list[PlannedGrasp], num_grasps: int,
                  deadline: float | None, res: SearchResult, report) -> list[PlannedGrasp]:
    """Verify one round's candidates until the missing number passed; the grasps that passed."""
    from ..physics import GraspCandidate

    live: list[PlannedGrasp] = []

    def on_result(r) -> None:
        res.num_checked += 1
        if r.success:
            live.append(_mark_verified(candidates[r.index], r, verifier.config.profile))
        report(VERIFYING, found + live, force=r.success)

    checks = verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in candidates],
                             stop_after=num_grasps - len(found), deadline=deadline, on_result=on_result)
    # the returned verdicts are the authority (a candidate after an unchecked one counts as unchecked)
    return [_mark_verified(g, r, verifier.config.profile) for g, r in zip(candidates, checks)
            if r.checked and r.success]


def _mark_verified(g: PlannedGrasp, r, profile: str) -> PlannedGrasp:
    """The candidate with the verifier's verdict: its quality becomes the score (what ranks verified grasps)."""
    g.verified, g.displacement, g.verifier_profile, g.score = True, float(r.displacement), profile, float(r.quality)
    return g
