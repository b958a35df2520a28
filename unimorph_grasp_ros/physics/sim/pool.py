"""Worker processes, one persistent World each; tasks are taken in order with a bounded look-ahead.

Workers are spawned (not forked: the parent has torch threads) and import only pybullet/numpy/scipy/trimesh;
the caller's __main__ is hidden while they start, or spawn would re-import it (a node's main pulls in torch and
ROS: seconds per worker).
A shared generation counter lets the caller withdraw a batch: running tasks notice it at their next checkpoint.
"""

from __future__ import annotations

import contextlib
import multiprocessing as mp
import os
import sys
import threading
import time
from concurrent.futures import Future, ProcessPoolExecutor
from typing import TYPE_CHECKING

from .config import VerifierConfig
from .parts import HandParts
from .protocol import SimTask, run_task
from .verdicts import RunRecord
from .world import World

if TYPE_CHECKING:  # the object arrives pickled; sim/ itself imports only sim/
    from ..shapes.sim_object import SimObject

_WORLD: World | None = None
_GENERATION = None


def _exit_with_parent() -> None:
    """A worker whose parent was killed (not closed) would wait on its queue forever holding ~160 MB: a daemon
    thread leaves when the parent is gone."""
    parent = os.getppid()

    def watch() -> None:
        while os.getppid() == parent:
            time.sleep(1.0)
        os._exit(0)
    threading.Thread(target=watch, name='exit-with-parent', daemon=True).start()


def _init_worker(parts: HandParts, cfg: VerifierConfig, generation) -> None:
    global _WORLD, _GENERATION
    _exit_with_parent()
    os.environ.setdefault('OMP_NUM_THREADS', '1')
    _WORLD = World(parts, cfg)
    _GENERATION = generation


def _run(task: SimTask, obj: SimObject, alternatives: tuple = ()) -> tuple[int, list[RunRecord]]:
    def cancelled() -> bool:
        return _GENERATION.value != task.generation

    _WORLD.set_object(obj)  # a no-op unless the caller switched objects
    return task.index, run_task(_WORLD, task, cancelled, alternatives)


def _ping() -> int:
    return os.getpid()


@contextlib.contextmanager
def _main_hidden():
    """Make spawn skip re-importing __main__ (it looks for __spec__.name, then __file__)."""
    main = sys.modules.get('__main__')
    if main is None:
        yield
        return
    saved = {k: main.__dict__[k] for k in ('__file__', '__spec__') if k in main.__dict__}
    main.__dict__.pop('__file__', None)
    main.__spec__ = None
    try:
        yield
    finally:
        main.__dict__.pop('__spec__', None)
        main.__dict__.update(saved)


class WorldPool:
    """`workers` processes with a World each (the hand loaded once); `submit` returns futures of (index, runs).
    The object travels with each task (a few kB) so one pool serves every object the caller brings."""

    def __init__(self, parts: HandParts, cfg: VerifierConfig, workers: int):
        ctx = mp.get_context('spawn')
        self.generation = ctx.Value('l', 0, lock=False)
        self.workers = workers
        self.executor = ProcessPoolExecutor(max_workers=workers, mp_context=ctx, initializer=_init_worker,
                                            initargs=(parts, cfg, self.generation))
        # start every worker now (building its World) so the first batch is not charged for it; the executor
        # spawns no further processes afterwards
        with _main_hidden():
            pings = [self.executor.submit(_ping) for _ in range(workers)]
        for f in pings:
            f.result()

    @property
    def pids(self) -> list[int]:
        """Worker process ids (what a fault test kills, and what a soak samples)."""
        return [p.pid for p in (self.executor._processes or {}).values()]

    @property
    def broken(self) -> bool:
        """A worker died (killed, crashed): the executor refuses work and has ended the other workers."""
        return bool(getattr(self.executor, '_broken', False))

    def new_generation(self) -> int:
        self.generation.value += 1
        return self.generation.value

    def submit(self, task: SimTask, obj: SimObject, alternatives: tuple = ()) -> Future:
        return self.executor.submit(_run, task, obj, alternatives)

    def close(self) -> None:
        self.new_generation()  # running tasks stop at their next checkpoint
        self.executor.shutdown(wait=True, cancel_futures=True)


class WorkerCrashedError(RuntimeError):
    """Verifier workers died more often than a batch tolerates (each crash replaces the pool once)."""
