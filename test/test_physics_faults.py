"""Faults inside the verifier: a worker process killed in the middle of a batch is replaced (with its pool) and the
batch finishes with the verdicts it would have had; workers that keep dying end the batch with WorkerCrashedError,
and the verifier still works afterwards. Real pybullet workers, killed with SIGKILL."""

from __future__ import annotations

import os
import signal
import threading
import time

import numpy as np
import pytest

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_harness.proc_stats import alive

pytestmark = [pytest.mark.integration, pytest.mark.timeout(300)]


@pytest.fixture(scope='module')
def setup():
    from unimorph_grasp_ros.physics import GraspCandidate, make_object
    from unimorph_grasp_ros.planning import make_planner
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    pts, _ = sample_cloud(scaled_mesh('pb_duck', 0.08), 1024, seed=0)
    cands = [GraspCandidate(g.position, g.quaternion, g.joints)
             for g in make_planner('optimization', steps=60).propose(hand, pts.astype(np.float64), 10, seed=1)]
    return hand, make_object(pts.astype(np.float64)), cands


def _kill_after_first(v, kills: list[int], seen: list, times: int = 1):
    """on_result hook: after the first verdict, SIGKILL a worker (`times` times, each of a fresh pool)."""
    def hook(r) -> None:
        seen.append(r)
        if len(kills) < times:
            pool = v._pool
            pid = pool.pids[0]
            kills.append(pid)
            os.kill(pid, signal.SIGKILL)
            end = time.monotonic() + 10
            while not pool.broken and time.monotonic() < end:  # the executor has noticed: later work fails
                time.sleep(0.01)
    return hook


def test_a_killed_worker_is_replaced_and_the_batch_finishes(setup):
    from unimorph_grasp_ros.physics import Verifier, VerifierConfig

    hand, obj, cands = setup
    with Verifier(hand, obj, VerifierConfig.paper(), workers=2) as v:
        v.start()
        reference = [r.success for r in v.verify(cands)]
        before = v.worker_pids
        kills, seen = [], []
        res = v.verify(cands, on_result=_kill_after_first(v, kills, seen))
        assert kills and all(r.checked for r in res)
        assert [r.success for r in res] == reference  # deterministic verdicts, re-run tasks included
        after = v.worker_pids
        assert len(after) == 2 and not set(after) & set(before)  # a fresh pool
        end = time.monotonic() + 5
        while any(alive(p) for p in before) and time.monotonic() < end:
            time.sleep(0.05)
        assert not any(alive(p) for p in before), 'workers of the broken pool still running'
        assert [r.success for r in v.verify(cands[:3])] == reference[:3]


def test_workers_that_keep_dying_fail_the_batch_with_a_reason(setup):
    from unimorph_grasp_ros.physics import Verifier, VerifierConfig
    from unimorph_grasp_ros.physics.sim.pool import WorkerCrashedError

    hand, obj, cands = setup
    with Verifier(hand, obj, VerifierConfig.paper(), workers=2) as v:
        v.start()
        kills, seen = [], []
        killer_done = threading.Event()

        def hook(r) -> None:
            _kill_after_first(v, kills, seen, times=2)(r)
            if len(kills) == 2:
                killer_done.set()
        with pytest.raises(WorkerCrashedError, match='died while checking candidate'):
            # the second pool is killed as soon as it reports its first verdict
            v.verify(cands * 3, on_result=hook)
        assert killer_done.is_set()
        assert all(r.checked for r in v.verify(cands[:2]))  # the next batch gets a new pool
        assert len(v.worker_pids) == 2
