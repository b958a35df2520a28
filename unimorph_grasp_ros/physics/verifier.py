"""Verifier: the planner's entry point to the simulation check (one hand, one object, many candidates).

Candidates are checked in the order given; `stop_after=k` stops once k have passed (later ones come back
'unchecked'), `deadline` (time.monotonic() seconds) stops at that time. Results are deterministic: a task's
verdict depends only on its inputs, not on which worker ran it or what ran before, and a candidate counts as
checked only if every candidate before it was, so a pool and one process return the same list.
"""

from __future__ import annotations

import time
from collections import deque

from ..morphology.hand import Hand
from .parts_builder import build_parts
from .shapes.sim_object import SimObject
from .sim.config import VerifierConfig
from .sim.pool import WorldPool
from .sim.protocol import run_task
from .sim.results import GraspCandidate, RunRecord, VerificationResult
from .sim.world import World
from .task_builder import make_tasks


class Verifier:
    """Simulation check of grasp candidates for `hand` on `obj`; `workers` > 1 runs a process pool."""

    def __init__(self, hand: Hand, obj: SimObject, config: VerifierConfig | None = None, workers: int = 1):
        self.hand = hand
        self.obj = obj
        self.config = config or VerifierConfig.robust()
        self.workers = max(1, int(workers))
        self.parts = build_parts(hand, self.config)
        self._world: World | None = None
        self._pool: WorldPool | None = None

    # -- lifecycle ---------------------------------------------------------------------------------------
    @property
    def world(self) -> World:
        """The in-process World (workers == 1), built on first use."""
        if self._world is None:
            self._world = World(self.parts, self.config)
        return self._world

    @property
    def pool(self) -> WorldPool:
        if self._pool is None:
            self._pool = WorldPool(self.parts, self.config, self.workers)
        return self._pool

    def start(self) -> None:
        """Build the world (or start the workers) now rather than on the first verify call."""
        if self.workers == 1:
            self.world.set_object(self.obj)
        else:
            self.pool  # noqa: B018 (the property starts the pool)

    def set_object(self, obj: SimObject) -> None:
        """Check later candidates against `obj`; the hand stays loaded in every world (keep one Verifier per hand)."""
        self.obj = obj

    def close(self) -> None:
        if self._pool is not None:
            self._pool.close()
            self._pool = None
        if self._world is not None:
            self._world.close()
            self._world = None

    def __enter__(self) -> Verifier:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def __del__(self):
        try:
            self.close()
        except Exception:  # interpreter shutdown
            pass

    # -- checking ----------------------------------------------------------------------------------------
    def verify(self, candidates: list[GraspCandidate], stop_after: int | None = None,
               deadline: float | None = None) -> list[VerificationResult]:
        """One result per candidate, in the order given."""
        candidates = list(candidates)
        if not candidates:
            return []
        tasks = make_tasks(self.hand, self.parts, self.obj, candidates, self.config)
        for t in tasks:
            t.deadline = deadline
        if self.workers == 1:
            runs = self._serial(tasks, stop_after, deadline)
        else:
            runs = self._parallel(tasks, stop_after, deadline)
        return self._collect(runs, len(candidates), stop_after)

    def _done(self, passed: int, stop_after: int | None, deadline: float | None) -> str:
        if stop_after is not None and passed >= stop_after:
            return f'stopped after {stop_after} passed'
        if deadline is not None and time.monotonic() >= deadline:
            return 'deadline'
        return ''

    def _serial(self, tasks, stop_after, deadline) -> dict[int, list[RunRecord]]:
        out, passed = {}, 0
        for task in tasks:
            if self._done(passed, stop_after, deadline):
                break
            self.world.set_object(self.obj)
            out[task.index] = run_task(self.world, task)
            passed += all(r.status == 'success' for r in out[task.index])
        return out

    def _parallel(self, tasks, stop_after, deadline) -> dict[int, list[RunRecord]]:
        pool = self.pool
        gen = pool.new_generation()
        for t in tasks:
            t.generation = gen
        obj = self.obj.for_worker()
        pending = deque(tasks)
        inflight: deque = deque()
        out, passed = {}, 0
        lookahead = 2 * pool.workers
        try:
            while pending or inflight:
                while pending and len(inflight) < lookahead and not self._done(passed, stop_after, deadline):
                    inflight.append(pool.submit(pending.popleft(), obj))
                if not inflight:
                    break
                index, runs = inflight.popleft().result()
                out[index] = runs
                passed += all(r.status == 'success' for r in runs)
                if self._done(passed, stop_after, deadline):
                    break
        finally:
            pool.new_generation()  # withdraw whatever is still running
            for f in inflight:
                f.cancel()
        return out

    def _collect(self, runs: dict[int, list[RunRecord]], n: int, stop_after: int | None) -> list[VerificationResult]:
        cfg = self.config
        results, passed, reason = [], 0, ''
        for i in range(n):
            if reason or i not in runs:  # a gap: everything from here on counts as unchecked (deterministic)
                reason = reason or (f'stopped after {stop_after} passed'
                                    if stop_after is not None and passed >= stop_after else 'deadline')
                results.append(VerificationResult.unchecked(i, cfg.profile, reason))
                continue
            res = VerificationResult.from_runs(i, runs[i], cfg.success_threshold, cfg.profile)
            if res.status == 'unchecked':
                reason = res.reason
            results.append(res)
            passed += res.success
            if stop_after is not None and passed >= stop_after:
                reason = f'stopped after {stop_after} passed'
        return results
