"""Verifier: the planner's entry point to the simulation check (one hand, one object, many candidates).

Candidates are checked in the order given; `stop_after=k` stops once k have passed (later ones come back
'unchecked'), `deadline` (time.monotonic() seconds) stops at that time. Results are deterministic: a task's
verdict depends only on its inputs, not on which worker ran it or what ran before, and a candidate counts as
checked only if every candidate before it was, so a pool and one process return the same list.
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Callable
from concurrent.futures import FIRST_COMPLETED, wait
from concurrent.futures.process import BrokenProcessPool

import numpy as np

from ..morphology.hand import Hand
from .parts_builder import build_parts
from .shapes.sim_object import SimObject
from .sim.config import VerifierConfig
from .sim.pool import WorkerCrashedError, WorldPool
from .sim.protocol import run_task
from .sim.verdicts import GraspCandidate, RunRecord, VerificationResult
from .sim.world import World
from .task_builder import make_tasks

POLL_S = 0.05  # how often a waiting batch looks at its deadline (a cancel ends it within this + one checkpoint)
MAX_POOL_RESTARTS = 1  # per batch: a worker that dies is replaced (with the whole pool) and its tasks re-run once


class Verifier:
    """Simulation check of grasp candidates for `hand` on `obj`; `workers` > 1 runs a process pool."""

    def __init__(self, hand: Hand, obj: SimObject, config: VerifierConfig | None = None, workers: int = 1):
        self.hand = hand
        self.obj = obj
        self.alternatives: tuple[SimObject, ...] = ()
        self.config = config or VerifierConfig.robust()
        self.workers = max(1, int(workers))
        self.parts = build_parts(hand, self.config)
        self._world: World | None = None
        self._pool: WorldPool | None = None
        self.refill_behind_head = True  # False: the look-ahead counts finished tasks too (the rule before; for A/B)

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

    def set_object(self, obj: SimObject, alternatives: tuple[SimObject, ...] = ()) -> None:
        """Check later candidates against `obj`; the hand stays loaded in every world (keep one Verifier per hand).
        A grasp that passes on `obj` must also hold each of `alternatives` (other guesses of the same object, e.g.
        of a single view's hidden back; one nominal run each) to pass."""
        self.obj = obj
        self.alternatives = tuple(alternatives)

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
               deadline: float | None = None,
               on_result: Callable[[VerificationResult], None] | None = None) -> list[VerificationResult]:
        """One result per candidate, in the order given. `on_result(result)` is called as each checked
        candidate's verdict arrives, in order (progress reports). A cancellable `deadline.Deadline` ends the batch
        within POLL_S plus one worker checkpoint once cancelled."""
        candidates = list(candidates)
        if not candidates:
            return []
        tasks = make_tasks(self.hand, self.parts, self.obj, candidates, self.config)
        for t in tasks:
            t.deadline = deadline
        if self.workers == 1:
            runs = self._serial(tasks, stop_after, deadline, on_result)
        else:
            runs = self._parallel(tasks, stop_after, deadline, on_result)
        return self._collect(runs, len(candidates), stop_after)

    def commanded_postures(self, candidates: list[GraspCandidate]) -> tuple[np.ndarray, np.ndarray]:
        """(B, J) outer and (B, J) inner postures the controller commands for `candidates` on the current
        object: the tested grasp is "open to outer, drive to inner", not the candidate's own joints."""
        tasks = make_tasks(self.hand, self.parts, self.obj, list(candidates), self.config)
        J = len(self.hand.joint_names)
        if not tasks:
            return np.zeros((0, J)), np.zeros((0, J))
        return np.stack([t.q_outer for t in tasks]), np.stack([t.q_inner for t in tasks])

    def _done(self, passed: int, stop_after: int | None, deadline: float | None) -> str:
        if stop_after is not None and passed >= stop_after:
            return f'stopped after {stop_after} passed'
        if deadline is not None and time.monotonic() >= deadline:
            return 'deadline'
        return ''

    def _serial(self, tasks, stop_after, deadline, on_result) -> dict[int, list[RunRecord]]:
        out, passed = {}, 0
        for task in tasks:
            if self._done(passed, stop_after, deadline):
                break
            self.world.set_object(self.obj)
            out[task.index] = run_task(self.world, task, alternatives=self.alternatives)
            passed += self._report(task.index, out[task.index], on_result)
        return out

    @property
    def worker_pids(self) -> list[int]:
        return self._pool.pids if self._pool is not None else []

    def _parallel(self, tasks, stop_after, deadline, on_result) -> dict[int, list[RunRecord]]:
        """The batch on the worker pool. A worker that dies (killed, or pybullet crashing on a task) breaks the
        pool: it is replaced and the tasks without a verdict run again, in order, at most MAX_POOL_RESTARTS times
        per batch; verdicts are deterministic, so a re-run task gives the verdict it would have given."""
        out: dict[int, list[RunRecord]] = {}
        passed = 0
        for attempt in range(MAX_POOL_RESTARTS + 1):
            try:
                return self._parallel_once([t for t in tasks if t.index not in out], stop_after, deadline,
                                           on_result, out, passed)
            except BrokenProcessPool as exc:
                lost = min((t.index for t in tasks if t.index not in out), default=-1)
                self._drop_pool()
                if attempt == MAX_POOL_RESTARTS:
                    raise WorkerCrashedError(
                        f'a verifier worker process died while checking candidate {lost}, again after the pool was '
                        f'replaced ({exc}); the pool is replaced for the next batch') from None
                passed = sum(all(r.status == 'success' for r in runs) for runs in out.values())
                if self._done(passed, stop_after, deadline):
                    return out
        return out

    def _drop_pool(self) -> None:
        """Forget a broken pool (its surviving workers were ended by the executor); the next use starts one."""
        pool, self._pool = self._pool, None
        if pool is not None:
            try:
                pool.executor.shutdown(wait=True, cancel_futures=True)
            except Exception:  # noqa: BLE001  a broken executor may complain; its processes are gone either way
                pass

    def _parallel_once(self, tasks, stop_after, deadline, on_result, out, passed) -> dict[int, list[RunRecord]]:
        pool = self.pool
        gen = pool.new_generation()
        for t in tasks:
            t.generation = gen
        obj = self.obj.for_worker()
        alts = tuple(a.for_worker() for a in self.alternatives)
        pending = deque(tasks)
        inflight: deque = deque()
        lookahead = 2 * pool.workers
        try:
            while pending or inflight:
                # the look-ahead bounds the tasks not yet finished: finished ones waiting behind a long task at the
                # head (a passing candidate's 5 runs) no longer hold a worker idle (`refill_behind_head`)
                busy = sum(not f.done() for f in inflight) if self.refill_behind_head else len(inflight)
                while pending and busy < lookahead and not self._done(passed, stop_after, deadline):
                    inflight.append(pool.submit(pending.popleft(), obj, alts))
                    busy += 1
                if not inflight:
                    break
                # results are taken in order (determinism); waiting in short slices lets a deadline or a cancel
                # end the batch without waiting for the task at the head to finish
                if not inflight[0].done():
                    waiting = [f for f in inflight if not f.done()] if self.refill_behind_head else [inflight[0]]
                    wait(waiting, timeout=POLL_S, return_when=FIRST_COMPLETED)
                    if self._done(passed, stop_after, deadline):
                        break
                    continue
                index, runs = inflight.popleft().result()
                out[index] = runs
                passed += self._report(index, runs, on_result)
                if self._done(passed, stop_after, deadline):
                    break
        finally:
            if not pool.broken:
                pool.new_generation()  # withdraw whatever is still running
            for f in inflight:
                f.cancel()
        return out

    def _report(self, index: int, runs: list[RunRecord], on_result) -> bool:
        """Whether the candidate passed; its verdict goes to `on_result` (unchecked ones only end a batch)."""
        ok = all(r.status == 'success' for r in runs)
        if on_result is not None and not any(r.status == 'unchecked' for r in runs):
            on_result(VerificationResult.from_runs(index, runs, self.config.success_threshold, self.config.profile))
        return ok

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
