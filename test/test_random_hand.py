"""Random morphologies: valid in every library, mapped as drawn, varied, deterministic per seed."""

from __future__ import annotations

import os
import tempfile
from collections import Counter

import numpy as np
import pytest
import pytorch_kinematics as pk
import yourdfpy

from unimorph_grasp_ros.morphology import FINGER_RANGES, load_hand
from unimorph_grasp_ros.morphology.random_hand import coupled_hand, random_hand, random_hand_with_fingers
from unimorph_grasp_ros.synthesis.generate import resolve_hands
from unimorph_harness.self_collision import overlaps

pytestmark = pytest.mark.integration

SEEDS = range(30)


@pytest.fixture(scope='module')
def hands():
    return {s: random_hand_with_fingers(s) for s in SEEDS}


@pytest.fixture(scope='module')
def loaded(hands):
    return {s: load_hand(text) for s, (text, _) in hands.items()}


def test_deterministic_per_seed(hands):
    assert random_hand(7) == hands[7][0]
    assert len({text for text, _ in hands.values()}) == len(SEEDS)


def test_valid_and_mapped_as_drawn(hands, loaded):
    for seed, (_, fingers) in hands.items():
        hand = loaded[seed]
        assert hand.name == f'random_hand_{seed}'
        assert hand.mapping.fingers == fingers, seed
        assert 2 <= len(fingers) <= 5 and 'thumb' in fingers
        assert all(2 <= len(chain) <= 4 for chain in fingers.values())
        wrist = [j for j in hand.mapping.slot_joint[:2] if j is not None]
        assert len(wrist) <= 2 and wrist == [j for j in hand.dof_names if j.startswith('wrist_')]
        for finger, chain in fingers.items():  # filled from the base, excess distal slots masked
            rng = list(FINGER_RANGES[finger])
            assert [hand.mapping.slot_joint[i] for i in rng] == chain + [None] * (len(rng) - len(chain))
        assert hand.mapping.mask.sum() == len(hand.dof_names)


def test_loads_in_yourdfpy_and_pytorch_kinematics(hands):
    for text, _ in hands.values():
        with tempfile.NamedTemporaryFile('w', suffix='.urdf', delete=False) as f:
            f.write(text)
        try:
            model = yourdfpy.URDF.load(f.name)
        finally:
            os.unlink(f.name)
        chain = pk.build_chain_from_urdf(text)
        assert sorted(chain.get_joint_parameter_names()) == sorted(model.actuated_joint_names)


def _pybullet_log(hands: dict, tmp_path) -> str:
    """Load every hand in pybullet (inertia from the file, as the verifier does); what pybullet printed."""
    import pybullet as p
    cid = p.connect(p.DIRECT)
    log = tmp_path / 'pybullet.log'
    try:
        with open(log, 'w') as sink:
            saved = os.dup(1), os.dup(2)
            os.dup2(sink.fileno(), 1)
            os.dup2(sink.fileno(), 2)
            try:
                for seed, (text, _) in hands.items():
                    path = tmp_path / f'random_{seed}.urdf'
                    path.write_text(text)
                    body = p.loadURDF(str(path), flags=p.URDF_USE_INERTIA_FROM_FILE, physicsClientId=cid)
                    n = p.getNumJoints(body, physicsClientId=cid)
                    assert n == len(yourdfpy.URDF.load(str(path)).robot.joints)
                    masses = [p.getDynamicsInfo(body, k, physicsClientId=cid)[0] for k in range(-1, n)]
                    assert all(0 < m < 1.0 for m in masses), (seed, masses)
            finally:
                os.dup2(saved[0], 1)
                os.dup2(saved[1], 2)
                os.close(saved[0])
                os.close(saved[1])
    finally:
        p.disconnect(cid)
    return log.read_text().lower()


def _overlaps_at_rest(hands: dict, loaded: dict, tmp_path) -> dict:
    import pybullet as p
    cid = p.connect(p.DIRECT)
    try:
        found = {}
        for seed, (text, _) in hands.items():
            path = tmp_path / f'random_{seed}.urdf'
            path.write_text(text)
            found_here = overlaps(path, loaded[seed], cid=cid)
            if found_here:
                found[seed] = found_here
        return found
    finally:
        p.disconnect(cid)


def test_loads_in_pybullet_without_warnings(hands, tmp_path):
    text = _pybullet_log(hands, tmp_path)
    assert 'inertia' not in text and 'warning' not in text, text


def test_no_link_overlaps_at_rest(hands, loaded, tmp_path):
    assert _overlaps_at_rest(hands, loaded, tmp_path) == {}


def test_morphologies_vary(hands, loaded):
    n_fingers = Counter(len(f) for _, f in hands.values())
    assert set(n_fingers) == {2, 3, 4, 5}
    n_wrist, abduction, chain_lengths, palms = Counter(), Counter(), Counter(), set()
    for seed, (_, fingers) in hands.items():
        hand = loaded[seed]
        n_wrist[sum(j is not None for j in hand.mapping.slot_joint[:2])] += 1
        abduction[any(c[0].endswith('_j0') for f, c in fingers.items() if f != 'thumb')] += 1
        chain_lengths.update(len(c) for c in fingers.values())
        palms.add(tuple(hand.tree.model.link_map['palm'].collisions[0].geometry.box.size.round(4)))
    assert set(n_wrist) == {0, 1, 2}
    assert set(abduction) == {True, False}
    assert set(chain_lengths) == {2, 3, 4}
    assert len(palms) == len(SEEDS)


def _palm_y(hand, values: dict, link: str) -> float:
    """y of `link` in the palm frame with the independent joints at `values`."""
    poses = hand.tree.link_poses(values)
    return float((np.linalg.inv(poses['palm']) @ poses[link])[1, 3])


def test_flexion_closes_toward_the_palm_front(hands, loaded):
    """From the straight pose, a small flexion of a non-thumb finger moves its tip to the palm side (-y)."""
    for seed, (_, fingers) in hands.items():
        hand = loaded[seed]
        base = hand.tree.zero_configuration()
        for finger, chain in fingers.items():
            if finger == 'thumb':
                continue
            tip = hand.tree.body_links(hand.tree.joints[chain[-1]].child_link)[-1]
            y0 = _palm_y(hand, base, tip)
            for joint in chain:
                if joint.endswith('_j0'):
                    continue
                assert _palm_y(hand, {**base, joint: 0.1}, tip) < y0, (seed, joint)


COUPLED_SEEDS = range(12)


@pytest.fixture(scope='module')
def coupled():
    return {s: random_hand_with_fingers(s, coupled=True) for s in COUPLED_SEEDS}


def test_coupled_hands_follow_their_leaders_within_limits(coupled):
    """Coupled distal joints are URDF mimics of the flexion joint before them: no slot of their own, limits the
    leader's scaled (the coupling never clips), mapped as drawn, loadable by pytorch-kinematics."""
    followers = 0
    for seed, (text, fingers) in coupled.items():
        assert text == coupled_hand(seed) and text != random_hand(seed)
        hand = load_hand(text)
        assert hand.name == f'coupled_hand_{seed}' and hand.mapping.fingers == fingers
        for name, joint in hand.tree.joints.items():
            if not joint.is_mimic:
                continue
            followers += 1
            lead, mult, _ = hand.tree.mimic_source(name)
            chain = next(c for c in fingers.values() if name in c)
            assert chain[-1] == name and chain[chain.index(name) - 1] == lead and 0.3 <= mult <= 1.0
            assert name not in hand.mapping.slot_joint and lead in hand.mapping.slot_joint
            q = hand.expand_mimic(np.asarray(hand.upper))
            i, k = hand.joint_names.index(name), hand.joint_names.index(lead)
            assert q[i] == pytest.approx(mult * q[k]) and hand.tree.joints[name].upper == pytest.approx(q[i], abs=1e-6)
        assert hand.mapping.mask.sum() == len(hand.dof_names)
        assert len(pk.build_chain_from_urdf(text).get_joint_parameter_names()) == len(hand.joint_names)
    assert followers >= len(COUPLED_SEEDS)  # 70 % of the fingers with two flexion joints


def test_coupled_hands_load_in_pybullet_and_rest_without_overlaps(coupled, tmp_path):
    text = _pybullet_log(coupled, tmp_path)
    assert 'inertia' not in text and 'warning' not in text, text
    assert _overlaps_at_rest(coupled, {s: load_hand(t) for s, (t, _) in coupled.items()}, tmp_path) == {}


def test_synthesis_names_coupled_hands_by_seed():
    sources = resolve_hands(['random:2', 'coupled:2-3'])
    assert [s.source for s in sources] == ['random_hand:2', 'coupled_hand:2', 'coupled_hand:3']
    assert sources[1].urdf == coupled_hand(2) != sources[0].urdf
