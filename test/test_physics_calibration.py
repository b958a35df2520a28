"""Calibration of the simulation check: verdicts that must come out one way, for every embedded hand.

A hand-built enveloping grasp of a box sized to the hand must pass (both profiles); the same hand far away, or open
around the object, must fail; a hand placed inside the object must be refused as penetrating; and a verdict must
not depend on what ran before it, on the process that ran it, or on how many workers there are.
"""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.closing import closing_directions
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_harness.calibration_grasps import GraspBuilder

pytestmark = pytest.mark.integration

# box edge per hand: the three-finger hand spans wider, and closes one finger short on a 4 cm box; on a 4 cm box
# allegro_like's built grasp is marginal (paper displacement 14 mm of the 20 allowed, one robust perturbation lost
# the object on some machines), on 4.5 cm it holds to 1 mm in both profiles
HANDS = {'barrett_like': 0.05, 'allegro_like': 0.045, 'shadow_like': 0.04}
X = np.array([1.0, 0.0, 0.0])


@pytest.fixture(scope='module')
def boxes():
    return {name: make_object(trimesh.creation.box(extents=(edge,) * 3)) for name, edge in HANDS.items()}


@pytest.fixture(scope='module')
def cases(boxes):
    """Per hand: the built grasp, the open hand around the box, the hand inside it, the hand far away."""
    out = {}
    for name in HANDS:
        box = boxes[name]
        hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
        builder = GraspBuilder(hand, box)
        grasp = builder.build(X)
        assert grasp is not None, f'{name}: no grasp could be built'
        assert builder.contact_score(grasp) >= 2, f'{name}: the built grasp touches with fewer than two fingers'
        wrist = builder.approach(X, standoff=0.005)
        com_local = (np.linalg.inv(wrist) @ np.append(box.com, 1.0))[:3]
        d = closing_directions(hand, builder.q_open, com_local)
        fully_open = hand.expand_mimic(np.where(d > 0, hand.lower, np.where(d < 0, hand.upper, builder.q_open)))
        quat = Rotation.from_matrix(wrist[:3, :3]).as_quat()
        inside = builder.wrist_for(X, 0.0, 0.0)  # palm centre at the object's centre
        builder.close()
        out[name] = (hand, {
            'built': grasp,
            'open': GraspCandidate(wrist[:3, 3], quat, fully_open),
            'inside': GraspCandidate(inside[:3, 3], Rotation.from_matrix(inside[:3, :3]).as_quat(), builder.q_open),
            'far': GraspCandidate(grasp.position + (0.5, 0.0, 0.0), grasp.quaternion, grasp.joints),
        })
    return out


@pytest.mark.parametrize('profile', ['paper', 'robust'])
@pytest.mark.parametrize('name', HANDS)
def test_calibration_verdicts(cases, boxes, name, profile):
    hand, grasps = cases[name]
    box = boxes[name]
    with Verifier(hand, box, VerifierConfig.from_profile(profile)) as v:
        built, opened, inside, far = v.verify([grasps[k] for k in ('built', 'open', 'inside', 'far')])
    assert built.success, f'{name}/{profile}: built grasp failed: {built.reason}'
    assert built.displacement <= 0.02 and built.contacts > 0 and built.penetration <= 0.005
    assert built.quality > 0
    if profile == 'robust':
        assert built.perturbation_success == (True,) * VerifierConfig.robust().perturbations
    assert not opened.success and opened.status == 'failed'
    assert inside.status == 'penetrating' and not inside.success and inside.penetration > 0.005
    assert inside.penetration_links and inside.quality == 0.0
    assert not far.success and far.contacts == 0 and far.early_exit


def test_paper_and_robust_profiles_differ_where_the_issue_says():
    p, r = VerifierConfig.paper(), VerifierConfig.robust()
    assert (p.hand_friction, p.object_friction, p.force_scale, p.perturbations) == (3.0, 3.0, 0.5, 0)
    assert r.hand_friction == 1.0 and r.force_is_weight and r.perturbations > 0
    assert r.force_magnitude(0.1) == pytest.approx(0.981) and p.force_magnitude(0.1) == pytest.approx(0.05)
    assert p.penetration_threshold == r.penetration_threshold == 0.005
    with pytest.raises(ValueError):
        VerifierConfig.from_profile('lenient')


def _comparable(r) -> dict:
    d = r.to_dict()
    d.pop('seconds')
    return d


def test_same_input_same_result_whatever_ran_before(cases, boxes):
    hand, grasps = cases['allegro_like']
    box = boxes['allegro_like']
    a, b = grasps['built'], grasps['open']
    with Verifier(hand, box, VerifierConfig.paper()) as v:
        first = v.verify([a, b, a])
        again = v.verify([b, a])
    with Verifier(hand, box, VerifierConfig.paper()) as fresh:
        new = fresh.verify([a])
    assert _comparable(first[0]) == {**_comparable(first[2]), 'index': 0}
    assert _comparable(again[1]) == {**_comparable(first[0]), 'index': 1}
    assert _comparable(new[0]) == _comparable(first[0])


def test_pool_gives_the_serial_results_and_honours_stop_after(cases, boxes):
    hand, grasps = cases['barrett_like']
    box = boxes['barrett_like']
    order = [grasps['built'], grasps['far'], grasps['built'], grasps['open'], grasps['built'], grasps['built']]
    with Verifier(hand, box, VerifierConfig.paper()) as serial:
        expect = serial.verify(order)
        stopped = serial.verify(order, stop_after=2)
    with Verifier(hand, box, VerifierConfig.paper(), workers=2) as pool:
        got = pool.verify(order)
        pooled_stop = pool.verify(order, stop_after=2)
    assert [_comparable(r) for r in got] == [_comparable(r) for r in expect]
    assert [r.status for r in stopped] == ['success', 'failed', 'success'] + ['unchecked'] * 3
    assert [r.status for r in pooled_stop] == [r.status for r in stopped]


def test_deadline_marks_the_rest_unchecked(cases, boxes):
    import time

    hand, grasps = cases['barrett_like']
    box = boxes['barrett_like']
    with Verifier(hand, box, VerifierConfig.paper()) as v:
        v.verify([grasps['far']])  # world built outside the timed part
        t0 = time.monotonic()
        res = v.verify([grasps['built']] * 20, deadline=t0 + 0.3)
    elapsed = time.monotonic() - t0
    assert res[-1].status == 'unchecked' and res[-1].reason == 'deadline'
    assert elapsed < 1.5
    statuses = [r.status for r in res]
    first_unchecked = statuses.index('unchecked')
    assert all(s == 'unchecked' for s in statuses[first_unchecked:])


def test_candidate_with_wrong_joint_count_is_rejected(cases, boxes):
    hand, grasps = cases['barrett_like']
    box = boxes['barrett_like']
    g = grasps['built']
    with Verifier(hand, box, VerifierConfig.paper()) as v, pytest.raises(ValueError):
        v.verify([GraspCandidate(g.position, g.quaternion, g.joints[:-1])])


def test_shortcuts_keep_the_verdict(cases, boxes):
    """Early exit and skipping settled phases only save time: same verdicts as the full 7 s runs."""
    hand, grasps = cases['shadow_like']
    box = boxes['shadow_like']
    order = [grasps[k] for k in ('built', 'open', 'far')]
    with Verifier(hand, box, VerifierConfig.paper()) as fast:
        short = fast.verify(order)
    with Verifier(hand, box, VerifierConfig.paper(early_exit=False, skip_settled=False)) as full:
        long = full.verify(order)
    assert [r.success for r in short] == [r.success for r in long] == [True, False, False]
    assert abs(short[0].displacement - long[0].displacement) < 1e-3
    assert sum(r.runs[0].steps for r in short) < 0.7 * sum(r.runs[0].steps for r in long)
