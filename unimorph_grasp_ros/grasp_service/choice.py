"""The 'auto' planner: each part of the anytime search goes to the planner that verifies best on this hand so far.

Which planner gets a hand's grasps verified soonest depends on the hand and is known only by trying (docs/decisions.md:
the optimizer for barrett_like, allegro_like and the real Allegro and Shadow, the diffusion
model for shadow_like and the real Barrett, whose optimizer candidates pass rarely; the model fails the real Shadow).
`PlannerChoice` keeps, per hand, how many of each planner's candidates the verifier passed and failed and how long
each planner took per candidate, and gives each call to the planner whose *sampled* rate of passes per second is
highest (Thompson sampling over a Beta posterior of the pass rate): a planner that does badly on a hand costs a part
or two before the other takes over, and one that was unlucky early still gets the odd part. A new hand's first call
goes to the preferred planner (the optimizer), the others are tried from the next call on. Choices are seeded by the
call's seed, so the same history and request give the same parts.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from ..morphology import Hand
from ..planning import PlannedGrasp, Planner
from ..planning.scene import propose_with

AUTO = 'auto'
PREFERRED = 'optimization'  # first for a new hand (no weights, serves any hand: docs/planners.md)
#: verifier CPU seconds of a failing candidate (docs/node.md "Performance": 0.025-0.08 s): every candidate costs at
#: least this on top of its proposal, so a planner cannot look fast by proposing junk quickly
CHECK_SECONDS = 0.08
PLANNER_KEY = 'planner'  # PlannedGrasp.metrics key naming the planner that proposed a candidate


@dataclass
class Record:
    """One planner's history on one hand: verdicts of its checked candidates and its proposal time."""

    passed: int = 0
    failed: int = 0
    proposed: int = 0
    seconds: float = 0.0  # proposal wall-clock seconds over `proposed` candidates

    @property
    def seconds_per_candidate(self) -> float:
        return self.seconds / self.proposed if self.proposed else 0.0  # unknown: optimistic, so it gets tried

    def rate(self, pass_rate: float) -> float:
        """Passes per second of proposing and checking at `pass_rate`."""
        return pass_rate / (self.seconds_per_candidate + CHECK_SECONDS)

    def mean_rate(self) -> float:
        return self.rate((self.passed + 1) / (self.passed + self.failed + 2))

    def sampled_rate(self, rng: np.random.Generator) -> float:
        return self.rate(float(rng.beta(1 + self.passed, 1 + self.failed)))


class PlannerChoice:
    """A Planner over named planners (`planners`, the preferred one first: it takes a new hand's first call and
    wins ties): see the module docstring."""

    name = AUTO

    def __init__(self, planners: Mapping[str, Planner]):
        if not planners:
            raise ValueError('auto needs at least one planner')
        self.planners = dict(planners)
        self._records: dict[tuple[str, str], Record] = {}
        self._lock = threading.Lock()  # parts are proposed on the search's helper thread, verdicts come on another

    def _record(self, hand: Hand, name: str) -> Record:
        return self._records.setdefault((hand.sha1, name), Record())

    def choose(self, hand: Hand, seed: int) -> str:
        """The planner for a call with this seed: the highest sampled rate of passes per second; on a hand none
        has proposed for yet, the first planner (the preferred one: its first part is on every request's
        critical path, and the others are tried from the next part on, their unknown speed counting as fast)."""
        first = next(iter(self.planners))
        if len(self.planners) == 1:
            return first
        rng = np.random.default_rng([int(seed) & 0xFFFFFFFF, 0x6175746F])
        with self._lock:
            records = {n: self._record(hand, n) for n in self.planners}
            if not any(r.proposed for r in records.values()):
                return first
            rates = {n: r.sampled_rate(rng) for n, r in records.items()}
        return max(rates, key=rates.get)

    def expected(self, hand: Hand) -> str:
        """The planner with the best posterior-mean rate (what a call would most likely get)."""
        with self._lock:
            rates = {n: self._record(hand, n).mean_rate() for n in self.planners}
        return max(rates, key=rates.get)

    def fixed_call_cost_for(self, hand: Hand) -> bool:
        """Whether a call for `hand` most likely costs the same whatever its size (planning.interface.Planner)."""
        return bool(getattr(self.planners[self.expected(hand)], 'fixed_call_cost', False))

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline: float | None = None, *,
                support_plane=None, approach=None) -> list[PlannedGrasp]:
        """The chosen planner's candidates, each tagged with its name (metrics['planner'])."""
        name = self.choose(hand, seed)
        t0 = time.monotonic()
        out = propose_with(self.planners[name], hand, cloud, num_samples, seed, deadline,
                           support_plane=support_plane, approach=approach)
        seconds = time.monotonic() - t0
        if out and not (deadline is not None and time.monotonic() > deadline):  # a cut call says nothing of speed
            with self._lock:
                r = self._record(hand, name)
                r.proposed, r.seconds = r.proposed + len(out), r.seconds + seconds
        for g in out:
            g.metrics[PLANNER_KEY] = name
        return out

    def observe(self, hand: Hand, candidates: Sequence[PlannedGrasp], passed: Sequence[bool]) -> None:
        """Verdicts of checked candidates (the search calls this after each verified part)."""
        with self._lock:
            for g, ok in zip(candidates, passed):
                name = g.metrics.get(PLANNER_KEY)
                if name in self.planners:
                    r = self._record(hand, name)
                    r.passed, r.failed = r.passed + bool(ok), r.failed + (not ok)

    def prior(self, hand: Hand, name: str, checked: int, passed: int) -> None:
        """Start planner `name`'s record on `hand` from verdicts measured elsewhere (a specialized checkpoint's
        held-out evaluation), unless the hand has a history already."""
        with self._lock:
            r = self._record(hand, name)
            if name in self.planners and not (r.passed or r.failed or r.proposed):
                r.passed, r.failed = int(passed), int(checked) - int(passed)

    def records(self, hand: Hand) -> dict[str, Record]:
        """A copy of each planner's history on `hand`."""
        with self._lock:
            return {n: Record(**vars(self._record(hand, n))) for n in self.planners}


def planners_of(grasps: Sequence[PlannedGrasp]) -> dict[str, int]:
    """How many of `grasps` each planner proposed (for the answer's message)."""
    out: dict[str, int] = {}
    for g in grasps:
        name = g.metrics.get(PLANNER_KEY)
        if name:
            out[name] = out.get(name, 0) + 1
    return out
