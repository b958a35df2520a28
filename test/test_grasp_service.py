"""The grasp service core without DDS or physics: request rules, status codes, the anytime loop, cancellation, the
planning slot and verifier lifetime. Planner and verifier are stand-ins here (to isolate the loop's logic);
test_grasp_service_real.py runs the same core with the real planner and pybullet."""

from __future__ import annotations

import math
import os
import sys
import threading
import time
from dataclasses import dataclass

import numpy as np
import pytest

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.deadline import Deadline
from unimorph_grasp_ros.grasp_service import GraspRequest, InvalidRequest, Settings, Status
from unimorph_grasp_ros.grasp_service.anytime import MAX_FIRST_PARTS, first_part_size, ready, search
from unimorph_grasp_ros.grasp_service.request import resolve, round_seed
from unimorph_grasp_ros.grasp_service.verifiers import VerifierCache
from unimorph_grasp_ros.planning import PlannedGrasp

pytestmark = pytest.mark.unit

PLANNERS, PROFILES = ['diffusion', 'optimization', 'auto'], ('paper', 'robust')


# -- request rules -------------------------------------------------------------------------------------------------

def test_zeros_take_the_node_defaults():
    p = resolve(GraspRequest(), Settings(), PLANNERS, PROFILES)
    assert (p.num_grasps, p.num_samples, p.timeout, p.planner, p.verifier_profile) == (5, 64, 60.0, 'auto', 'robust')
    assert p.notes == ()


def test_sizes_are_clamped_into_the_parameter_ranges_with_a_note():
    p = resolve(GraspRequest(num_grasps=1000, num_samples=100_000, timeout=1e6), Settings(), PLANNERS, PROFILES)
    assert (p.num_grasps, p.num_samples, p.timeout) == (256, 8192, 3600.0)
    assert len(p.notes) == 3 and 'num_grasps 1000 clamped to 256 (allowed 1 .. 256)' in p.notes


@pytest.mark.parametrize('request_, match', [
    (GraspRequest(planner='magic'), "unknown planner 'magic'; available: diffusion, optimization, auto"),
    (GraspRequest(verifier_profile='lenient'), "unknown verifier profile 'lenient'"),
    (GraspRequest(timeout=-1.0), 'timeout must be a finite'),
    (GraspRequest(timeout=math.nan), 'timeout must be a finite'),
    (GraspRequest(timeout=math.inf), 'timeout must be a finite'),
])
def test_unusable_requests_are_refused_with_the_reason(request_, match):
    with pytest.raises(InvalidRequest, match=match):
        resolve(request_, Settings(), PLANNERS, PROFILES)


def test_round_seeds_differ_and_start_with_the_request_seed():
    seeds = [round_seed(7, k) for k in range(50)]
    assert seeds[0] == 7 and len(set(seeds)) == 50 and all(0 <= s < 2**31 for s in seeds)


def test_status_codes_match_the_interfaces():
    from unimorph_grasp_interfaces.action import PlanGrasps
    from unimorph_grasp_interfaces.srv import GenerateGrasps

    for s in Status:
        assert getattr(PlanGrasps.Result, s.name) == s.value
        if s is not Status.CANCELED:  # the service cannot be cancelled
            assert getattr(GenerateGrasps.Response, s.name) == s.value


# -- the anytime loop ------------------------------------------------------------------------------------------------

class FakePlanner:
    """Proposes `num_samples` candidates; candidate i of round r passes if (r, i) is in `passing`."""

    name = 'fake'

    def __init__(self, passing: set[tuple[int, int]], seconds: float = 0.0):
        self.passing, self.seconds, self.seeds, self.deadlines = passing, seconds, [], []

    def propose(self, hand, cloud, num_samples, seed, deadline=None):
        self.seeds.append(seed)
        self.deadlines.append(deadline)
        r = len(self.seeds) - 1
        end = time.monotonic() + self.seconds
        while time.monotonic() < end:  # a planner honouring its deadline between steps
            if deadline is not None and time.monotonic() > deadline:
                break
            time.sleep(0.01)
        return [PlannedGrasp(np.array([r, i, 0.0]), np.array([0, 0, 0, 1.0]), np.zeros(2), np.zeros(2), score=-i,
                             metrics={'round': r, 'i': i, 'pass': (r, i) in self.passing})
                for i in range(num_samples)]


@dataclass
class _Verdict:
    index: int
    success: bool
    checked: bool = True
    displacement: float = 0.001
    quality: float = 0.5


class FakeVerifier:
    """Passes the candidates the planner marked; `seconds` per candidate, honouring deadlines between them."""

    class config:  # noqa: N801  (the attribute the loop reads)
        profile = 'robust'

    def __init__(self, planner: FakePlanner, seconds: float = 0.0):
        self.planner, self.seconds, self.batches = planner, seconds, []

    def verify(self, candidates, stop_after=None, deadline=None, on_result=None):
        self.batches.append(len(candidates))
        out, passed = [], 0
        metrics = [self.planner.metrics[int(c.position[0])][int(c.position[1])] for c in candidates]
        for i in range(len(candidates)):
            if (stop_after is not None and passed >= stop_after) or (deadline is not None
                                                                     and time.monotonic() >= deadline):
                out.append(_Verdict(i, False, checked=False))
                continue
            time.sleep(self.seconds)
            v = _Verdict(i, metrics[i]['pass'], quality=0.9 - 0.01 * metrics[i]['i'])
            passed += v.success
            out.append(v)
            if on_result is not None:
                on_result(v)
        return out


class RecordingPlanner(FakePlanner):
    def propose(self, *a, **kw):
        out = super().propose(*a, **kw)
        self.metrics = getattr(self, 'metrics', []) + [[g.metrics for g in out]]
        return out


def _fake(planner):
    """A FakeVerifier for `planner` as the search takes it (a verifier source)."""
    return ready(FakeVerifier(planner))


def _run(planner, verifier, num_grasps=3, num_samples=4, deadline=None, max_rounds=0, progress=None):
    """One search; `verifier` a verifier at hand, or a source (a plain function that returns one)."""
    source = verifier if verifier is None or type(verifier).__name__ == 'function' else ready(verifier)
    return search(planner, None, np.zeros((10, 3)), num_grasps, num_samples, seed=11, verifier=source,
                  deadline=deadline, max_rounds=max_rounds, progress=progress)


def test_rounds_continue_until_enough_passed_with_fresh_seeds():
    planner = RecordingPlanner({(0, 1), (1, 3), (2, 0), (2, 2)})  # one per round, and a spare in round 3
    seen = []
    res = _run(planner, FakeVerifier(planner), progress=seen.append)
    assert res.stop == 'complete' and res.rounds == 3 and len(res.grasps) == 3
    assert planner.seeds == [round_seed(11, k) for k in range(3)] and len(set(planner.seeds)) == 3
    assert all(g.verified and g.verifier_profile == 'robust' for g in res.grasps)
    assert [g.metrics['round'] for g in res.grasps] == [2, 0, 1]  # best quality first across rounds
    assert res.num_candidates == 12 and res.num_verified == 3
    assert {p.stage for p in seen} == {'proposing', 'verifying'} and max(p.num_verified for p in seen) == 3


def test_a_round_that_passes_more_than_needed_stops_at_the_count():
    planner = RecordingPlanner({(0, i) for i in range(4)})
    verifier = FakeVerifier(planner)
    res = _run(planner, verifier, num_grasps=2)
    assert res.rounds == 1 and len(res.grasps) == 2 and res.num_checked == 2


def test_the_deadline_ends_the_search_with_what_passed():
    planner = RecordingPlanner({(0, 0)})
    res = _run(planner, FakeVerifier(planner, seconds=0.02), deadline=Deadline.after(0.5))
    assert res.stop == 'deadline' and len(res.grasps) == 1 and res.rounds >= 2


def test_a_cancel_ends_the_search_within_a_check():
    planner = RecordingPlanner({(0, 0)}, seconds=0.05)
    deadline = Deadline.after(60)
    threading.Timer(0.3, deadline.cancel).start()
    t0 = time.monotonic()
    res = _run(planner, FakeVerifier(planner, seconds=0.05), deadline=deadline)
    assert time.monotonic() - t0 < 1.0
    assert res.stop == 'cancelled' and [g.metrics['i'] for g in res.grasps] == [0]


def test_round_limit_and_an_empty_round_stop_the_search():
    planner = RecordingPlanner(set())
    assert _run(planner, FakeVerifier(planner), max_rounds=2).stop == 'max_rounds'
    assert _run(planner, FakeVerifier(planner), num_samples=0).stop == 'exhausted'


def test_unverified_search_takes_the_planner_ranking():
    planner = RecordingPlanner(set())
    res = _run(planner, None, num_grasps=2, num_samples=5)
    assert res.rounds == 1 and [g.metrics['i'] for g in res.grasps] == [0, 1] and res.num_verified == 0


def test_a_lazy_verifier_is_started_only_when_a_round_needs_it():
    planner = RecordingPlanner({(0, 0), (0, 1), (0, 2)})
    calls = []

    def start():
        calls.append(time.monotonic())
        return FakeVerifier(planner)
    res = _run(planner, start)
    assert len(calls) == 1 and len(res.grasps) == 3 and res.verifier is not None
    assert _run(planner, lambda: None, deadline=Deadline.after(60)).stop == 'deadline'


def test_parts_of_a_round_are_seeded_like_planner_chunks_and_prefetch_changes_nothing_but_timing():
    passing = {(1, 0), (3, 1), (4, 0)}  # call index (part), candidate
    runs = {}
    for prefetch in (False, True):
        planner = RecordingPlanner(passing)
        res = search(planner, None, np.zeros((10, 3)), 3, 4, seed=11, verifier=_fake(planner), part_size=2,
                     prefetch=prefetch)
        runs[prefetch] = (res, planner)
        rs0, rs1 = round_seed(11, 0), round_seed(11, 1)
        assert planner.seeds[:5] == [rs0, round_seed(rs0, 1001), rs1, round_seed(rs1, 1001), round_seed(11, 2)]
        assert res.stop == 'complete' and res.rounds == 3 and res.num_candidates == 10
    a, b = runs[False][0], runs[True][0]
    assert [g.metrics for g in a.grasps] == [g.metrics for g in b.grasps] and a.num_checked == b.num_checked
    assert len(runs[False][1].seeds) == 5 and len(runs[True][1].seeds) >= 5  # a part proposed ahead at the end


def test_first_part_size_follows_the_hands_pass_rate_in_whole_parts():
    assert first_part_size(5, 0, 0, 16, 64) == 16  # no history: one part
    assert first_part_size(5, 100, 50, 16, 64) == 16  # passes often: one part is enough
    assert first_part_size(5, 100, 17, 16, 64) == 32  # ~29 needed at 18 / 102
    assert first_part_size(5, 100, 4, 16, 64) == 16 * MAX_FIRST_PARTS  # ~102 needed: capped
    assert first_part_size(5, 100, 4, 16, 20) == 20  # never more than the round
    assert first_part_size(5, 100, 4, 0, 64) == 0 and first_part_size(5, 100, 4, 16, 16) == 0  # nothing to size


def test_only_planners_whose_calls_cost_the_same_whatever_their_size_get_longer_first_parts():
    from unimorph_grasp_ros.planning.registry import planner_class

    assert planner_class('optimization').fixed_call_cost  # ~0.4 s per call + 0.025 s per candidate
    assert not getattr(planner_class('diffusion'), 'fixed_call_cost', False)  # cost grows with the samples


def test_a_longer_first_part_is_one_planner_call_and_the_rest_of_the_round_comes_in_parts():
    class SizePlanner(RecordingPlanner):
        def propose(self, hand, cloud, num_samples, seed, deadline=None):
            self.sizes = getattr(self, 'sizes', []) + [num_samples]
            return super().propose(hand, cloud, num_samples, seed, deadline)

    planner = SizePlanner(passing={(1, 0)})  # the second call's first candidate
    res = search(planner, None, np.zeros((10, 3)), 1, 7, seed=11, verifier=_fake(planner), part_size=2,
                 first_part=4)
    rs0 = round_seed(11, 0)
    assert planner.sizes == [4, 2] and planner.seeds == [rs0, round_seed(rs0, 1001)]
    assert res.stop == 'complete' and res.num_candidates == 6 and res.num_checked == 5
    short = SizePlanner(passing=set())  # a first part no longer than a part changes nothing
    search(short, None, np.zeros((10, 3)), 1, 5, seed=11, verifier=_fake(short), part_size=2, first_part=2,
           max_rounds=1)
    assert short.sizes == [2, 2, 1]


def test_prefetch_proposes_the_next_part_while_the_verifier_checks_and_cancels_it_when_done():
    class Timed(RecordingPlanner):
        def propose(self, *a, **kw):
            self.starts = getattr(self, 'starts', []) + [time.monotonic()]
            self.seconds = 0.3 if len(self.starts) == 1 else 5.0  # the part proposed ahead would take long
            return super().propose(*a, **kw)

    planner = Timed({(0, 0), (0, 1)}, seconds=0.3)
    verifier = FakeVerifier(planner, seconds=0.3)  # long enough for the helper thread to have started part 2
    verified_at = []
    res = search(planner, None, np.zeros((10, 3)), 2, 4, seed=3, verifier=ready(verifier), part_size=2,
                 prefetch=True,
                 progress=lambda p: verified_at.append(time.monotonic()) if p.num_verified else None)
    assert res.stop == 'complete' and len(res.grasps) == 2
    assert len(planner.starts) == 2 and planner.starts[1] < verified_at[0]  # part 2 started before part 1 was checked
    assert planner.deadlines[1].cancelled  # the part nobody needed was cancelled ...
    assert time.monotonic() < planner.starts[1] + 2.5  # ... and not waited for (it would have taken 5 s)


def test_with_prefetch_the_verifier_gets_ready_while_the_first_part_is_proposed():
    planner = RecordingPlanner({(0, 0)}, seconds=0.5)
    started = []

    def start():
        started.append(time.monotonic())
        return FakeVerifier(planner)
    t0 = time.monotonic()
    res = search(planner, None, np.zeros((10, 3)), 1, 2, seed=3, verifier=start, part_size=2, prefetch=True)
    assert res.stop == 'complete' and len(started) == 1 and started[0] - t0 < 0.4  # not after the 0.5 s proposal
    none = search(planner, None, np.zeros((10, 3)), 1, 2, seed=3, verifier=lambda: None, part_size=2, prefetch=True,
                  deadline=Deadline.after(60))
    assert none.stop == 'deadline' and none.grasps == [] and none.verifier is None


def test_a_cancel_reaches_a_part_proposed_ahead():
    planner = RecordingPlanner(set(), seconds=30.0)
    deadline = Deadline.after(60)
    threading.Timer(0.3, deadline.cancel).start()
    t0 = time.monotonic()
    res = search(planner, None, np.zeros((10, 3)), 2, 4, seed=3, verifier=_fake(planner),
                 deadline=deadline, part_size=2, prefetch=True)
    assert res.stop == 'cancelled' and time.monotonic() - t0 < 1.0 and all(d.cancelled for d in planner.deadlines)


@pytest.mark.skipif(not sys.platform.startswith('linux'), reason='threads are reniced alone on Linux only')
def test_the_thread_proposing_ahead_runs_at_lower_priority_than_the_rest():
    from unimorph_grasp_ros.grasp_service.anytime import PREFETCH_NICENESS

    class Nice(RecordingPlanner):
        def propose(self, *a, **kw):
            tid = threading.get_native_id()
            self.nice = getattr(self, 'nice', []) + [(tid, os.getpriority(os.PRIO_PROCESS, tid))]
            return super().propose(*a, **kw)

    planner = Nice({(0, 0), (1, 0)})
    base = os.getpriority(os.PRIO_PROCESS, threading.get_native_id())
    search(planner, None, np.zeros((10, 3)), 2, 4, seed=3, verifier=_fake(planner), part_size=2,
           prefetch=True)
    assert PREFETCH_NICENESS > 0 and {n for _, n in planner.nice} == {min(base + PREFETCH_NICENESS, 19)}
    assert os.getpriority(os.PRIO_PROCESS, threading.get_native_id()) == base  # the caller's thread is untouched


# -- deadline ----------------------------------------------------------------------------------------------------------

def test_a_child_deadline_ends_with_its_parent_or_alone():
    parent = Deadline.after(60)
    child = Deadline.within(parent)
    assert float(child) == float(parent) and not child.cancelled
    assert child.wait(0.05) is False  # times out, not cancelled
    threading.Timer(0.1, parent.cancel).start()
    t0 = time.monotonic()
    assert child.wait(5.0) is True and time.monotonic() - t0 < 1.0  # woken by the parent's cancel
    assert child.cancelled and time.monotonic() > child
    alone = Deadline.within(None)
    alone.cancel()
    assert alone.cancelled and not Deadline.within(Deadline.after(60)).cancelled


def test_a_cancelled_deadline_compares_as_passed_and_pickles_as_its_time():
    import pickle

    d = Deadline.after(100)
    assert not time.monotonic() > d and not d.passed() and d.remaining() > 99
    d.cancel()
    assert time.monotonic() > d and time.monotonic() >= d and d.passed() and d.remaining() == 0.0
    copy = pickle.loads(pickle.dumps(d))
    assert type(copy) is float and copy > time.monotonic() + 99


# -- verifier lifetime -----------------------------------------------------------------------------------------------

@dataclass
class _Hand:
    sha1: str


class _V:
    def __init__(self, key):
        self.key, self.closed = key, False

    def close(self):
        self.closed = True


def _cache(started: list, delay: float = 0.0) -> VerifierCache:
    def factory(hand, profile, workers):
        time.sleep(delay)
        v = _V((hand.sha1, profile, workers))
        started.append(v)
        return v
    return VerifierCache(factory)


def test_a_new_hand_never_closes_the_verifier_a_request_holds():
    started: list[_V] = []
    cache = _cache(started)
    lease = cache.lease(_Hand('a'), 'robust', 2)
    cache.retire_except('b')  # a URDF update arrives mid-request
    new = cache.lease(_Hand('b'), 'robust', 2)
    assert not lease.verifier.closed and new.verifier is not lease.verifier
    lease.release()
    assert lease.verifier.closed and not new.verifier.closed
    new.release()
    assert not new.verifier.closed  # the current one stays warm for the next request
    again = cache.lease(_Hand('b'), 'robust', 2)
    assert again.verifier is new.verifier and len(started) == 2
    again.release()
    cache.close()
    assert all(v.closed for v in started) and cache.live == 0


def test_a_profile_change_retires_the_idle_verifier():
    started: list[_V] = []
    cache = _cache(started)
    cache.lease(_Hand('a'), 'robust', 2).release()
    cache.lease(_Hand('a'), 'paper', 2).release()
    assert started[0].closed and not started[1].closed and cache.live == 1
    cache.close()


def test_waiting_for_a_starting_verifier_can_be_cancelled():
    started: list[_V] = []
    cache = _cache(started, delay=1.0)
    deadline = Deadline.after(60)
    threading.Timer(0.2, deadline.cancel).start()
    t0 = time.monotonic()
    assert cache.lease(_Hand('a'), 'robust', 2, deadline) is None
    assert time.monotonic() - t0 < 0.6
    cache.close()
    time.sleep(1.2)  # the start finishes after close: the verifier is closed then, not leaked
    assert started and started[0].closed and cache.live == 0


def test_a_failed_start_is_reported_and_retried_next_time():
    calls = []

    def factory(hand, profile, workers):
        calls.append(1)
        if len(calls) == 1:
            raise RuntimeError('no pybullet today')
        return _V(hand.sha1)
    cache = VerifierCache(factory)
    with pytest.raises(RuntimeError, match='no pybullet'):
        cache.lease(_Hand('a'), 'robust', 2)
    cache.lease(_Hand('a'), 'robust', 2).release()
    assert len(calls) == 2
    cache.close()


# -- the service slot and statuses without a hand -------------------------------------------------------------------

def test_one_plan_at_a_time_and_answers_without_a_hand():
    from unimorph_grasp_ros.grasp_service import GraspService

    svc = GraspService(lambda name: RecordingPlanner(set()))
    job = svc.begin()
    assert job is not None and svc.begin() is None and svc.busy
    out = svc.plan(job, GraspRequest(cloud=np.zeros((50, 3))), Settings(hand_wait=0.2))
    assert out.status == Status.NO_HAND and "no URDF arrived on 'robot_description'" in out.message
    assert 'descriptions received: 0' in out.message and not out.planned and out.time_total >= 0.2
    job.end()
    assert not svc.busy and svc.begin() is not None
    bad = svc.set_description('<robot name="x"><link name="a"/>', _options())
    assert not bad.loaded and bad.error_type == 'MalformedURDFError'
    svc.close()


def _options():
    from unimorph_grasp_ros.grasp_service import HandOptions
    return HandOptions()


def _embedded(name: str) -> str:
    from unimorph_grasp_ros.morphology import embedded_hands_dir
    return (embedded_hands_dir() / f'{name}.urdf').read_text()


def _plan_in_thread(svc, request: GraspRequest, settings: Settings):
    """Start a plan on its own thread; returns (thread, job, box) with the Outcome in box[0] once it ends, and the
    feedback stages it reported in box[1]."""
    job, box = svc.begin(), [None, []]

    def run():
        with job:
            box[0] = svc.plan(job, request, settings, feedback=lambda f: box[1].append(f.stage))
    t = threading.Thread(target=run)
    t.start()
    return t, job, box


def test_a_request_before_the_hand_waits_for_the_description_being_loaded():
    """robot_description published with the node's start and a request right after: the request waits for the
    hand (feedback 'waiting for hand') and plans for it, even when loading outlasts the grace."""
    from unimorph_grasp_ros.grasp_service import GraspService

    svc = GraspService(lambda name: RecordingPlanner(set()))
    try:
        t, job, box = _plan_in_thread(svc, GraspRequest(cloud=np.random.default_rng(0).normal(size=(64, 3)) * 0.03,
                                                        planner='optimization', verify=False, num_grasps=1),
                                      Settings(hand_wait=60.0, timeout=120.0))
        assert _wait_until(lambda: 'waiting for hand' in box[1])
        assert svc.set_description(_embedded('barrett_like'), _options()).loaded
        t.join(60)
        out = box[0]
        assert out.status != Status.NO_HAND and out.entry.hand.name == 'barrett_like', out.message
        # a description still loading when the grace ends is waited for (up to the request's timeout)
        svc2 = GraspService(lambda name: RecordingPlanner(set()))
        loader = threading.Thread(target=svc2.set_description, args=(_embedded('shadow_like'), _options()))
        loader.start()
        assert _wait_until(lambda: svc2._hands.loading == 1 or svc2.entry is not None)
        t2, _, box2 = _plan_in_thread(svc2, GraspRequest(cloud=np.zeros((64, 3)), planner='optimization',
                                                         verify=False), Settings(hand_wait=0.0, timeout=120.0))
        t2.join(120)
        loader.join(60)
        assert box2[0].status != Status.NO_HAND and box2[0].entry.hand.name == 'shadow_like', box2[0].message
        svc2.close()
    finally:
        svc.close()


def test_waiting_for_a_hand_ends_at_the_grace_the_timeout_or_a_cancel():
    from unimorph_grasp_ros.grasp_service import GraspService

    svc = GraspService(lambda name: RecordingPlanner(set()))
    try:
        t0 = time.monotonic()
        t, job, box = _plan_in_thread(svc, GraspRequest(cloud=np.zeros((50, 3)), timeout=0.3), Settings(hand_wait=30))
        t.join(30)
        assert box[0].status == Status.NO_HAND and 'no URDF arrived' in box[0].message
        assert time.monotonic() - t0 < 25  # the request's 0.3 s timeout bounds the 30 s grace
        t, job, box = _plan_in_thread(svc, GraspRequest(cloud=np.zeros((50, 3))), Settings(hand_wait=300))
        assert _wait_until(lambda: 'waiting for hand' in box[1])
        job.cancel()
        t.join(30)
        assert box[0].status == Status.CANCELED and 'waiting for a hand' in box[0].message
        # a rejected description with none in service answers at once, with the reason
        assert not svc.set_description('<robot name="x"><link name="a"/>', _options()).loaded
        t, job, box = _plan_in_thread(svc, GraspRequest(cloud=np.zeros((50, 3))), Settings(hand_wait=300))
        t.join(30)
        assert box[0].status == Status.NO_HAND and 'robot_description rejected' in box[0].message
    finally:
        svc.close()


def _wait_until(condition, timeout: float = 60.0) -> bool:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if condition():
            return True
        time.sleep(0.01)
    return condition()


def test_settings_defaults_match_the_node_parameters():
    from unimorph_grasp_ros.grasp_service.parameters import PARAMETERS

    params = {p.name: p for p in PARAMETERS}
    s = Settings()
    assert (s.num_grasps, s.num_samples, s.timeout, s.planner, s.verifier_profile) == (
        params['num_grasps'].default, params['num_samples'].default, params['timeout'].default,
        params['planner'].default, params['verifier.profile'].default)
    assert (s.max_rounds, s.part_size, s.prefetch, s.adaptive_first_part) == (
        params['anytime.max_rounds'].default, params['anytime.part_size'].default, params['anytime.prefetch'].default,
        params['anytime.adaptive_first_part'].default)
    assert s.num_grasps_range == params['num_grasps'].range and s.timeout_range == params['timeout'].range
    assert isinstance(s.cloud, CloudConfig)
