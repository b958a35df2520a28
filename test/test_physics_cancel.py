"""Cancellation reaches the simulation and the optimizer through a cancellable Deadline: a running verifier batch
(worker pool) and a running optimization both return soon after the cancel, with what they had."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from unimorph_grasp_ros.deadline import Deadline
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand

pytestmark = [pytest.mark.integration, pytest.mark.timeout(300)]


@pytest.fixture(scope='module')
def hand():
    return load_hand(embedded_hands_dir() / 'barrett_like.urdf')


@pytest.fixture(scope='module')
def duck():
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    pts, _ = sample_cloud(scaled_mesh('pb_duck', 0.08), 1024, seed=0)
    return pts.astype(np.float64)


def _candidates(hand, duck, n: int):
    """Optimized candidates (they reach the force phases, so each run takes a while)."""
    from unimorph_grasp_ros.physics import GraspCandidate
    from unimorph_grasp_ros.planning import make_planner

    return [GraspCandidate(g.position, g.quaternion, g.joints)
            for g in make_planner('optimization', steps=60).propose(hand, duck, n, seed=1)]


def test_a_cancel_ends_a_pool_batch_promptly(hand, duck):
    from unimorph_grasp_ros.physics import Verifier, VerifierConfig, make_object

    cands = _candidates(hand, duck, 24)
    with Verifier(hand, make_object(duck), VerifierConfig.robust(), workers=2) as v:
        v.start()
        deadline = Deadline.after(300)
        seen = []
        cancelled_at = []

        def cancel():
            cancelled_at.append(time.monotonic())
            deadline.cancel()
        threading.Timer(1.0, cancel).start()
        res = v.verify(cands, deadline=deadline, on_result=seen.append)
        done = time.monotonic()
        assert done - cancelled_at[0] < 1.0, f'{done - cancelled_at[0]:.2f} s from cancel to return'
        checked = [r for r in res if r.checked]
        assert len(checked) < len(cands) and [r.index for r in seen] == [r.index for r in checked]
        assert all(r.reason for r in res if not r.checked)
        # the pool is fine afterwards: withdrawn tasks do not leak into the next batch
        again = v.verify(cands[:2])
        assert all(r.checked for r in again)


def test_a_cancel_ends_the_optimizer_within_a_step(hand, duck):
    from unimorph_grasp_ros.planning import make_planner

    planner = make_planner('optimization', steps=100_000)
    make_planner('optimization', steps=1).propose(hand, duck, 4, seed=0)  # builds the cached field and hand info
    deadline = Deadline.after(300)
    threading.Timer(0.5, deadline.cancel).start()
    t0 = time.monotonic()
    out = planner.propose(hand, duck, 16, seed=2, deadline=deadline)
    assert time.monotonic() - t0 < 1.5 and len(out) == 16


def test_a_cancel_while_the_distance_field_builds_returns_nothing_at_once(hand, duck, monkeypatch):
    """A new cloud's distance field takes about a second to build (one numpy call, on a helper thread): the planner
    stops waiting for it at a cancel and returns no candidate; the field is still cached for the next request. The
    build is held until the cancel was answered (however fast this machine builds it), then let go."""
    from unimorph_grasp_ros.planning import make_planner, optimization

    building, release = threading.Event(), threading.Event()
    real = optimization.ObjectField.from_cloud

    def held_build(*args, **kwargs):
        building.set()
        release.wait(60)
        return real(*args, **kwargs)
    monkeypatch.setattr(optimization.ObjectField, 'from_cloud', held_build)
    other = duck + 0.5  # a cloud the planner has not seen
    planner = make_planner('optimization', steps=10)
    deadline = Deadline.after(300)
    threading.Thread(target=lambda: building.wait(60) and deadline.cancel(), daemon=True).start()
    t0 = time.monotonic()
    try:
        assert planner.propose(hand, other, 8, seed=0, deadline=deadline) == []
        assert building.is_set() and time.monotonic() - t0 < 30  # answered while the build was still held
    finally:
        release.set()
    assert len(planner.propose(hand, other, 8, seed=0)) == 8
