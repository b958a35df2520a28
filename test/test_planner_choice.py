"""The 'auto' planner (grasp_service.choice): which planner gets each part, learned from the verifier's verdicts.
Planners and verifier are stand-ins that pass a fixed share of their candidates, to isolate the choice's logic;
test_grasp_service_real.py runs 'auto' with the real planners and pybullet."""

from __future__ import annotations

import time

import numpy as np
import pytest

from unimorph_grasp_ros.grasp_service.anytime import ready, search
from unimorph_grasp_ros.grasp_service.choice import AUTO, PLANNER_KEY, PlannerChoice, Record, planners_of
from unimorph_grasp_ros.grasp_service.core import planner_names
from unimorph_grasp_ros.planning import PlannedGrasp

pytestmark = pytest.mark.unit


class _Hand:
    def __init__(self, sha1: str):
        self.sha1 = sha1


class SharePlanner:
    """Candidates of which every k-th passes (metrics['pass']); `seconds` per call."""

    def __init__(self, every: int, seconds: float = 0.0):
        self.every, self.seconds, self.calls = every, seconds, 0

    def propose(self, hand, cloud, num_samples, seed, deadline=None):
        self.calls += 1
        if self.seconds:
            time.sleep(self.seconds)
        rng = np.random.default_rng(seed)
        return [PlannedGrasp(np.zeros(3), np.array([0, 0, 0, 1.0]), np.zeros(2), np.zeros(2), score=-i,
                             metrics={'pass': self.every > 0 and rng.integers(self.every) == 0})
                for i in range(num_samples)]


class _Verdict:
    def __init__(self, index: int, success: bool, checked: bool = True):
        self.index, self.success, self.checked, self.displacement, self.quality = index, success, checked, 0.0, 0.5


class PassVerifier:
    """Passes what the proposing planner marked, stopping at `stop_after` like the real one."""

    class config:  # noqa: N801
        profile = 'robust'

    def __init__(self):
        self.marks: list[bool] = []

    def verify(self, candidates, stop_after=None, deadline=None, on_result=None):
        out, passed = [], 0
        for i, ok in enumerate(self.marks[:len(candidates)]):
            if stop_after is not None and passed >= stop_after:
                out.append(_Verdict(i, False, checked=False))
                continue
            v = _Verdict(i, ok)
            passed += ok
            out.append(v)
            if on_result:
                on_result(v)
        return out


def _search(choice: PlannerChoice, hand, num_grasps: int, seed: int):
    verifier = PassVerifier()

    class Marking:  # hands the verifier the marks of the candidates it is about to check
        def propose(self, *a, **kw):
            out = choice.propose(*a, **kw)
            verifier.marks = [g.metrics['pass'] for g in out]
            return out

    return search(Marking(), hand, np.zeros((10, 3)), num_grasps, 64, seed, verifier=ready(verifier), part_size=16,
                  observe=lambda c, p: choice.observe(hand, c, p))


def test_a_new_hand_tries_every_planner_and_the_better_one_takes_over():
    good, bad = SharePlanner(2), SharePlanner(0)  # half pass / none pass
    choice = PlannerChoice({'bad': bad, 'good': good})
    hand = _Hand('h')
    for seed in range(12):
        res = _search(choice, hand, 5, seed)
        assert res.stop == 'complete' and len(res.grasps) == 5
        assert all(g.metrics[PLANNER_KEY] == 'good' for g in res.grasps)
    rec = choice.records(hand)
    assert rec['bad'].proposed >= 16 and rec['bad'].passed == 0  # tried
    assert rec['good'].proposed > 3 * rec['bad'].proposed  # and then left alone
    assert choice.expected(hand) == 'good'
    assert choice.records(_Hand('other'))['good'].proposed == 0  # per hand


def test_the_choice_weighs_proposal_time_per_candidate():
    """Same pass rate, one planner 30x slower per candidate than a failing check: the fast one wins."""
    choice = PlannerChoice({'slow': SharePlanner(4), 'fast': SharePlanner(4)})
    hand = _Hand('h')
    choice._records[(hand.sha1, 'slow')] = Record(passed=25, failed=75, proposed=100, seconds=240.0)
    choice._records[(hand.sha1, 'fast')] = Record(passed=25, failed=75, proposed=100, seconds=2.0)
    picks = [choice.choose(hand, s) for s in range(50)]
    assert picks.count('fast') >= 45
    assert choice.expected(hand) == 'fast'


def test_choices_are_seeded_and_a_new_hand_starts_with_the_preferred_planner():
    choice = PlannerChoice({'a': SharePlanner(2), 'b': SharePlanner(2)})
    hand = _Hand('h')
    assert {choice.choose(hand, s) for s in range(40)} == {'a'}  # nothing proposed yet: the first one
    choice._records[(hand.sha1, 'a')] = Record(passed=3, failed=3, proposed=6, seconds=0.3)
    picks = [choice.choose(hand, s) for s in range(40)]
    assert picks == [choice.choose(hand, s) for s in range(40)]
    assert set(picks) == {'a', 'b'}  # 'b' untried: its speed counts as fast, so it gets calls


def test_candidates_name_their_planner_and_count_in_its_record():
    choice = PlannerChoice({'only': SharePlanner(1)})
    hand = _Hand('h')
    out = choice.propose(hand, np.zeros((10, 3)), 8, seed=3)
    assert [g.metrics[PLANNER_KEY] for g in out] == ['only'] * 8 and planners_of(out) == {'only': 8}
    choice.observe(hand, out[:5], [True, False, True, True, False])
    r = choice.records(hand)['only']
    assert (r.passed, r.failed, r.proposed) == (3, 2, 8) and r.seconds >= 0


def test_a_call_cut_by_its_deadline_does_not_count_as_proposal_speed():
    choice = PlannerChoice({'p': SharePlanner(1, seconds=0.05)})
    hand = _Hand('h')
    choice.propose(hand, np.zeros((10, 3)), 4, seed=0, deadline=time.monotonic() + 0.01)
    assert choice.records(hand)['p'].proposed == 0


def test_scene_keywords_reach_only_planners_that_take_them():
    class Scened(SharePlanner):
        def propose(self, hand, cloud, num_samples, seed, deadline=None, *, support_plane=None, approach=None):
            self.got = (support_plane, approach)
            return super().propose(hand, cloud, num_samples, seed, deadline)

    plain, scened = SharePlanner(1), Scened(1)
    for planner in (plain, scened):
        PlannerChoice({'p': planner}).propose(_Hand('h'), np.zeros((10, 3)), 2, 0, None, support_plane='plane',
                                               approach='cone')
    assert scened.got == ('plane', 'cone') and plain.calls == 1


def test_auto_is_a_planner_name_and_needs_a_planner():
    assert AUTO in planner_names() and 'optimization' in planner_names()
    with pytest.raises(ValueError):
        PlannerChoice({})
