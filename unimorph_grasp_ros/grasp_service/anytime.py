"""The anytime search: propose in rounds of `num_samples` and verify until `num_grasps` passed or the deadline.

One round with a fixed sample count returns short whenever a hand/object pair verifies less often than the
sample count assumed; rounds with fresh seeds turn the unused part of the deadline into more grasps.

A round is proposed in parts of `part_size` candidates (0: the whole round, in planner calls of at most
MAX_PROPOSAL_BATCH) and each part is verified as it comes, best first within the part. With `prefetch` the next
part is proposed on a helper thread while the verifier checks the current one: the optimizer runs on one core while
the verifier's workers wait, and the first grasps need only the first part's proposals. A part proposed ahead and
not needed is cancelled; the result is the same as without `prefetch` (parts are verified in the same order), only
sooner. `first_part` > `part_size` makes each round's first part that long (one planner call pays its fixed cost
once for more candidates; `first_part_size` sizes it to a hand's pass rate). Planners are
called only through `propose(hand, cloud, num_samples, seed, deadline)`, so any registered planner (a new
diffusion model included) runs here unchanged; a cancel reaches them as a passed Deadline. With a scene (support
plane, approach cone, standoff) planners get the keywords they accept, and every round's candidates that violate it
are dropped before verification, whatever the planner (planning.scene).
"""

from __future__ import annotations

import math
import os
import sys
import threading
import time
from collections.abc import Callable
from concurrent.futures import Future, ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from ..deadline import Deadline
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
#: niceness of the thread that proposes a part ahead (Linux schedules threads, so only it is lowered): the part in
#: hand is being verified and gives grasps sooner, so its worker processes come first and the speculative part takes
#: what they leave (docs/decisions.md; 0 = same priority)
PREFETCH_NICENESS = 10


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


def ready(verifier) -> Callable[[], object]:
    """The verifier source of a verifier at hand (search's `verifier`)."""
    return lambda: verifier


def search(planner: Planner, hand: Hand, cloud: np.ndarray, num_grasps: int, num_samples: int, seed: int, *,
           verifier: Callable[[], object] | None = None, deadline: float | None = None, max_rounds: int = 0,
           progress: Callable[[Progress], None] | None = None, scene: Scene | None = None,
           part_size: int = 0, prefetch: bool = False, first_part: int = 0,
           observe: Callable[[list[PlannedGrasp], list[bool]], None] | None = None) -> SearchResult:
    """Rounds of propose -> scene filter -> verify (when `verifier` is given) until `num_grasps` grasps are in hand.

    Round k proposes with `round_seed(seed, k)`, in parts (module docstring: `part_size`, `prefetch`,
    `first_part`); the verifier stops each part once the missing number passed. `verifier` is a source: a callable
    that returns the verifier (None: cancelled while it started; `ready(v)` for one at hand), called once before
    the first verification (with `prefetch`, at once), so that the verifier's start overlaps the first proposal.
    Stops on the deadline (or a cancel, through a cancellable Deadline), after `max_rounds` rounds (0 = no
    limit), or when a round proposes nothing. `observe(candidates, passed)` gets the verdicts of each part's
    checked candidates (the 'auto' planner learns from them, grasp_service.choice)."""
    res, found = SearchResult(grasps=[]), []
    report = _Throttled(progress, res, num_grasps)
    parts = Proposals(planner, hand, cloud, num_samples, seed, deadline, scene, part_size, max_rounds,
                      prefetch and verifier is not None, first_part)
    round_size = 0  # candidates the current round has proposed so far
    source, verifier = verifier, None
    try:
        if parts.ahead and source is not None:
            verifier = source()  # the first part is being proposed on the helper: get the verifier ready meanwhile
            if verifier is None:
                res.stop = _stop_reason(deadline)
                return _finish(res, found, num_grasps, None, True)
        while not (stop := _stop_before_part(found, num_grasps, deadline, parts)):
            if parts.next_part_starts_round:
                res.rounds, round_size = res.rounds + 1, 0
            report(PROPOSING, found, force=True)
            part = parts.take()
            res.time_sampling += part.seconds
            res.num_candidates += len(part.candidates)
            round_size += len(part.candidates)
            if part.last_of_round and round_size == 0:
                stop = _stop_reason(deadline) if _passed(deadline) else 'exhausted'
                break
            candidates = _in_scene(hand, part.candidates, scene, cloud, res)
            if not candidates:
                continue  # nothing of this part fits the scene; the next part proposes afresh
            if source is None:
                found += candidates
                continue
            if verifier is None and (verifier := source()) is None:
                stop = _stop_reason(deadline)
                break
            report(VERIFYING, found, force=True)
            t1 = time.monotonic()
            found += _verify_round(verifier, candidates, found, num_grasps, deadline, res, report, observe)
            res.time_verification += time.monotonic() - t1
        res.stop = stop
    finally:
        parts.close()
    return _finish(res, found, num_grasps, verifier, source is not None)


class _Throttled:
    """Progress reports at most every PROGRESS_PERIOD_S, except forced ones (a stage change, a pass)."""

    def __init__(self, progress: Callable[[Progress], None] | None, res: SearchResult, num_grasps: int):
        self.progress, self.res, self.num_grasps, self.last = progress, res, num_grasps, 0.0

    def __call__(self, stage: str, current: list[PlannedGrasp], force: bool = False) -> None:
        now = time.monotonic()
        if self.progress is None or (not force and now - self.last < PROGRESS_PERIOD_S):
            return
        self.last, r = now, self.res
        self.progress(Progress(stage, r.rounds, r.num_candidates, r.num_checked, len(current),
                               sorted(current, key=lambda g: -g.score)[:self.num_grasps]))


def _stop_before_part(found: list[PlannedGrasp], num_grasps: int, deadline: float | None, parts: Proposals) -> str:
    """Why the search ends before its next part ('' if it goes on)."""
    if len(found) >= num_grasps:
        return 'complete'
    if _passed(deadline):
        return _stop_reason(deadline)
    return 'max_rounds' if parts.done else ''


def _in_scene(hand: Hand, candidates: list[PlannedGrasp], scene: Scene | None, cloud: np.ndarray,
              res: SearchResult) -> list[PlannedGrasp]:
    """The candidates the scene allows (planning.scene.filter_grasps); the filter's time counts as sampling."""
    if scene is None or scene.empty or not candidates:
        return candidates
    t0 = time.monotonic()
    kept, dropped = filter_grasps(hand, candidates, scene, cloud)
    res.num_dropped += dropped.dropped
    res.time_sampling += time.monotonic() - t0
    return kept


def _finish(res: SearchResult, found: list[PlannedGrasp], num_grasps: int, verifier, verified: bool) -> SearchResult:
    """Rank: best first, at most `num_grasps`."""
    found.sort(key=lambda g: -g.score)
    res.grasps = found[:num_grasps]
    res.num_verified = len(found) if verified else 0
    res.verifier = verifier
    return res


MAX_FIRST_PARTS = 2  # a first part of 4 x 16 (a whole round) delayed shadow_like's first checks by ~1.4 s (node.md)


def first_part_size(num_grasps: int, checked: int, passed: int, part_size: int, num_samples: int) -> int:
    """How many candidates a round's first part should hold for a hand whose earlier requests passed `passed` of
    `checked` verified candidates: the expected number needed for `num_grasps` passes, (passed + 1) / (checked + 2)
    as the pass rate, rounded up to whole parts, at least one part and at most MAX_FIRST_PARTS parts and the round.
    A planner call costs ~0.4 s whatever its size plus ~0.025 s per candidate (75 steps; docs/decisions.md), so a
    hand that needs several parts gets two from one call instead of waiting for a proposing thread that the
    verifier's workers starve; with no history (a rate of 0.5) it stays one part."""
    if part_size <= 0 or num_samples <= part_size:
        return 0
    rate = (passed + 1) / (checked + 2)
    parts = min(MAX_FIRST_PARTS, max(1, math.ceil(math.ceil(num_grasps / rate) / part_size)))
    return int(min(num_samples, parts * part_size))


@dataclass
class Part:
    candidates: list[PlannedGrasp]
    last_of_round: bool
    seconds: float  # planner time (on the helper thread with prefetch: it overlaps verification)


class Proposals:
    """The search's stream of proposal parts: round k, part j proposes with `round_seed(seed, k)` for j = 0 and
    `round_seed(round_seed(seed, k), 1000 + j)` after, at most `max_rounds` rounds. With
    `prefetch`, the part after the one taken is proposed at once on a helper thread, under a deadline of its own
    that `close` cancels (and a cancel of the request's ends)."""

    def __init__(self, planner: Planner, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                 deadline: float | None, scene: Scene | None, part_size: int, max_rounds: int, prefetch: bool,
                 first_part: int = 0):
        self.planner, self.hand, self.cloud, self.scene = planner, hand, cloud, scene
        self.num_samples, self.seed, self.max_rounds = int(num_samples), int(seed), int(max_rounds)
        size = min(int(part_size), MAX_PROPOSAL_BATCH) if part_size > 0 else MAX_PROPOSAL_BATCH
        first = min(int(first_part), MAX_PROPOSAL_BATCH, self.num_samples) if first_part > size else 0
        rest = self.num_samples - first
        self.sizes = ([first] if first else []) + [min(size, rest - s) for s in range(0, rest, size)] \
            if self.num_samples > 0 else [self.num_samples]
        self.deadline = Deadline.within(deadline)
        self._order = self._plan()
        self._upcoming = next(self._order, None)
        self._executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix='proposals',
                                            initializer=_lower_priority, initargs=(PREFETCH_NICENESS,)) \
            if prefetch else None
        self._ahead: Future | None = None
        self._start_ahead()

    @property
    def ahead(self) -> bool:
        """Parts are proposed on the helper thread (the first one is under way)."""
        return self._executor is not None

    @property
    def done(self) -> bool:
        """Every part of `max_rounds` rounds was taken."""
        return self._upcoming is None

    @property
    def next_part_starts_round(self) -> bool:
        return self._upcoming is not None and self._upcoming[1] == 0

    def _plan(self):
        k = 0
        while not self.max_rounds or k < self.max_rounds:
            rs = round_seed(self.seed, k)
            for j, n in enumerate(self.sizes):
                yield k, j, n, rs if j == 0 else round_seed(rs, 1000 + j)
            k += 1

    def _propose(self, k: int, j: int, n: int, s: int) -> Part:
        t0 = time.monotonic()
        out = [] if (j and _passed(self.deadline)) else propose_in_scene(self.planner, self.hand, self.cloud, n, s,
                                                                           self.deadline, self.scene)
        return Part(out, j == len(self.sizes) - 1, time.monotonic() - t0)

    def _start_ahead(self) -> None:
        if self._executor is not None and self._upcoming is not None:
            self._ahead = self._executor.submit(self._propose, *self._upcoming)

    def take(self) -> Part:
        """The next part (waiting for it if it is being proposed ahead); the one after starts at once."""
        if self._ahead is not None:
            part, self._ahead = self._ahead.result(), None
        else:
            part = self._propose(*self._upcoming)
        self._upcoming = next(self._order, None)
        self._start_ahead()
        return part

    def close(self) -> None:
        """Cancel and wait for a part proposed ahead (the planner stops at its next deadline check)."""
        self.deadline.cancel()
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)


def _lower_priority(niceness: int) -> None:
    """Raise this thread's niceness (a no-op where threads cannot be reniced alone or niceness is 0)."""
    if niceness > 0 and hasattr(os, 'setpriority') and sys.platform.startswith('linux'):
        try:
            tid = threading.get_native_id()
            os.setpriority(os.PRIO_PROCESS, tid, os.getpriority(os.PRIO_PROCESS, tid) + niceness)
        except OSError:
            pass


def _verify_round(verifier, candidates: list[PlannedGrasp], found: list[PlannedGrasp], num_grasps: int,
                  deadline: float | None, res: SearchResult, report, observe=None) -> list[PlannedGrasp]:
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
    if observe is not None:
        checked = [(g, bool(r.success)) for g, r in zip(candidates, checks) if r.checked]
        observe([g for g, _ in checked], [ok for _, ok in checked])
    return [_mark_verified(g, r, verifier.config.profile) for g, r in zip(candidates, checks)
            if r.checked and r.success]


def _mark_verified(g: PlannedGrasp, r, profile: str) -> PlannedGrasp:
    """The candidate with the verifier's verdict: its quality becomes the score (what ranks verified grasps)."""
    g.verified, g.displacement, g.verifier_profile, g.score = True, float(r.displacement), profile, float(r.quality)
    return g
