"""Ray for the commands that spread their work over a cluster (`--ray [ADDRESS]`): join or start a cluster, run keyed
tasks with bounded retries, hand each result back to the driver as it finishes.

Only the `--ray` paths import this module's functions, and `ray` is imported inside them: the node, the planner and
the default (process-pool) commands never load Ray (test/test_layout.py). The driver does all the writing, so a cluster
needs no shared filesystem; tasks only compute and return.
"""

from __future__ import annotations

import os
import threading
from collections.abc import Callable, Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

LOCAL = 'local'  # `--ray` without an address: RAY_ADDRESS if set, else a local instance of `--workers` CPUs
#: test hook: 'exit-once:KEY:MARKER' makes the first attempt of task KEY end its worker process (os._exit) at its
#: fault point, leaving MARKER so the retry runs through; 'hang:KEY' makes every attempt of KEY block there.
FAULT_ENV = 'UNIMORPH_RAY_FAULT'


@contextmanager
def cluster(address: str | None, num_cpus: int | None = None) -> Iterator[int]:
    """Connected to a Ray cluster for the block; yields its CPU count (how many one-CPU tasks run at once).

    `address`: 'local' or None starts a local instance with `num_cpus` (or joins RAY_ADDRESS when that is set, as
    inside `ray job submit`); 'auto', 'HOST:PORT' or 'ray://HOST:10001' join an existing cluster, whose size is its
    own. The local instance is ended on leaving; a joined cluster is only disconnected from."""
    import ray

    if address in (None, '', LOCAL) and not os.environ.get('RAY_ADDRESS'):
        os.environ.setdefault('RAY_USAGE_STATS_ENABLED', '0')  # a local instance reports nothing anywhere
        # its workers at this process's priority, as the local pool's (Ray's default, nice 15, hands the cores
        # to anything else running: measured half the pool's speed beside other work, docs/scale.md)
        os.environ.setdefault('RAY_worker_niceness', '0')
        ray.init(num_cpus=num_cpus, include_dashboard=False, log_to_driver=False)
    else:
        ray.init(address=None if address in (None, '', LOCAL) else address, log_to_driver=False)
    try:
        yield max(1, int(ray.cluster_resources().get('CPU', 1)))
    finally:
        ray.shutdown()


def map_unordered(fn: Callable, items: Iterable[tuple[Any, tuple]], retries: int = 3, in_flight: int = 2,
                  may_submit: Callable[[], bool] = lambda: True) -> Iterator[tuple[Any, Any]]:
    """Run `fn(*args)` as a one-CPU Ray task for each `(key, args)` of `items`, at most `in_flight` at a time, and
    yield `(key, result)` in the order they finish (callers merge by key, so the order never matters).

    A task whose worker process dies (killed, out of memory, a lost node) is run again, up to `retries` times
    (Ray's task retries); an exception raised by `fn` itself is a bug and is not retried: it ends the run, as in
    the local pool. No task is submitted once `may_submit()` is false (a time limit); leaving the loop early (an
    error, Ctrl-C) cancels the tasks still running."""
    import ray

    remote = ray.remote(num_cpus=1, max_retries=retries, retry_exceptions=False)(fn)
    pending: dict = {}
    todo = iter(items)
    exhausted = False
    try:
        while True:
            while not exhausted and len(pending) < in_flight and may_submit():
                item = next(todo, None)
                if item is None:
                    exhausted = True
                    break
                key, args = item
                pending[remote.remote(*args)] = key
            if not pending:
                return
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                key = pending.pop(ref)
                yield key, ray.get(ref)
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)


def fault_point(key: str) -> None:
    """Where a task may be made to fail for a test (FAULT_ENV); does nothing unless that variable names `key`."""
    spec = os.environ.get(FAULT_ENV, '')
    mode, _, rest = spec.partition(':')
    if mode == 'exit-once':
        target, _, marker = rest.rpartition(':')
        if target == key and marker and not Path(marker).exists():
            Path(marker).write_text(f'{os.getpid()}\n')
            os._exit(1)  # the worker process dies mid-task, as a killed or crashed one does
    elif mode == 'hang' and rest == key:
        threading.Event().wait()
