"""Zero-shot hand variants (paper Table 4): remove, scale and replace fingers of embedded and vendor hands."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest
import torch
from lxml import etree

from unimorph_grasp_ros.morphology import FINGER_RANGES, SLOT_NAMES, embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.variants import (
    MAPPING_TAG,
    finger_frame,
    fingertip,
    mapping_override,
    remove_fingers,
    replace_finger,
    scale_fingers,
    strip_mapping,
)
from unimorph_harness.urdf_reference import fresh_urdf_model

pytestmark = pytest.mark.unit


def embedded(name: str):
    return load_hand(embedded_hands_dir() / f'{name}.urdf')


def slots(hand, finger: str) -> list[str | None]:
    return [hand.mapping.slot_joint[i] for i in FINGER_RANGES[finger]]


def joint_positions(hand, chain: list[str]) -> np.ndarray:
    t = hand.tree
    poses = t.link_poses()
    return np.array([(poses[t.joints[j].parent_link] @ t.joints[j].origin)[:3, 3] for j in chain])


def tip_link_position(hand, finger: str) -> np.ndarray:
    t = hand.tree
    last = hand.mapping.fingers[finger][-1]
    return t.link_poses()[t.body_links(t.joints[last].child_link)[-1]][:3, 3]


# -- remove ----------------------------------------------------------------------------------------------------
def test_shadow_like_without_middle_keeps_the_other_slots():
    hand = embedded('shadow_like')
    text = remove_fingers(hand, ['middle'])
    variant = load_hand(text)
    assert variant.name == 'shadow_like__no_middle'
    for finger in ('index', 'ring', 'pinky', 'thumb', 'wrist'):
        assert slots(variant, finger) == slots(hand, finger)
    assert slots(variant, 'middle') == [None] * 4
    assert not variant.mapping.mask[list(FINGER_RANGES['middle'])].any()
    assert [SLOT_NAMES[variant.mapping.slot_of(j)] for j in ('ff_j4', 'rf_j4', 'lf_j5')] == ['FFJ4', 'RFJ4', 'LFJ5']
    assert not [n for n in variant.tree.model.link_map if n.startswith('mf_')]
    assert len(variant.dof_names) == 20
    # the variant is also valid for tools that do not know the mapping element
    root = etree.fromstring(strip_mapping(text).encode())
    assert root.find(MAPPING_TAG) is None and root.get('name') == 'shadow_like__no_middle'


def test_remove_drops_an_unused_mount_and_dangling_mimic():
    hand = embedded('barrett_like')
    variant = load_hand(remove_fingers(hand, ['thumb']))
    links = set(variant.tree.model.link_map)
    assert not {n for n in links if n.startswith('f3_')}  # f3_mount went with the finger
    assert slots(variant, 'thumb') == [None] * 5
    assert slots(variant, 'index')[:2] == ['f1_spread', 'f1_prox']
    assert variant.tree.joints['f1_dist'].mimic_of == 'f1_prox'


def test_remove_rejects_bad_requests():
    hand = embedded('barrett_like')
    with pytest.raises(ValueError, match='two'):
        remove_fingers(hand, ['index', 'middle'])
    with pytest.raises(ValueError, match='no finger'):
        remove_fingers(hand, ['pinky'])


# -- scale -----------------------------------------------------------------------------------------------------
@pytest.mark.parametrize('name,finger', [('shadow_like', 'index'), ('shadow_like', 'pinky'), ('shadow_like', 'thumb'),
                                         ('allegro_like', 'middle'), ('barrett_like', 'index')])
@pytest.mark.parametrize('factor', [1.5, 0.8])
def test_scale_changes_link_lengths_by_the_factor(name, finger, factor):
    hand = embedded(name)
    chain = hand.mapping.fingers[finger]
    before = joint_positions(hand, chain)
    tip_before = tip_link_position(hand, finger)
    others = {f: tip_link_position(hand, f) for f in hand.mapping.fingers if f != finger}
    variant = load_hand(scale_fingers(hand, {finger: factor}))
    assert variant.name == f'{name}__{finger}_x{factor:g}'
    after = joint_positions(variant, chain)
    assert np.allclose(after[0], before[0], atol=1e-9)  # the base stays where it was mounted
    assert np.allclose(np.linalg.norm(np.diff(after, axis=0), axis=1),
                       factor * np.linalg.norm(np.diff(before, axis=0), axis=1), atol=1e-6)
    assert np.linalg.norm(tip_link_position(variant, finger) - after[0]) == pytest.approx(
        factor * np.linalg.norm(tip_before - before[0]), abs=1e-6)
    for f, p in others.items():
        assert np.allclose(tip_link_position(variant, f), p, atol=1e-9)
    # geometry and inertia scale too: the tip sphere radius by s, its mass by s^3
    tip = hand.tree.body_links(hand.tree.joints[chain[-1]].child_link)[-1]
    r0 = hand.tree.model.link_map[tip].collisions[0].geometry.sphere.radius
    r1 = variant.tree.model.link_map[tip].collisions[0].geometry.sphere.radius
    assert r1 == pytest.approx(factor * r0, rel=1e-8)
    m0, m1 = (h.tree.model.link_map[tip].inertial.mass for h in (hand, variant))
    assert m1 == pytest.approx(factor ** 3 * m0, rel=1e-7)
    # scaling keeps the geometry the automatic mapping uses: it agrees with the carried mapping
    assert load_hand(strip_mapping(scale_fingers(hand, {finger: factor}))).mapping.slot_joint == \
        variant.mapping.slot_joint


def test_scale_rejects_bad_factors():
    with pytest.raises(ValueError, match='positive'):
        scale_fingers(embedded('allegro_like'), {'index': 0.0})


# -- replace ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize('target,finger,donor,donor_finger', [
    ('shadow_like', 'index', 'allegro_like', 'index'),
    ('shadow_like', 'middle', 'allegro_like', 'ring'),
    ('shadow_like', 'thumb', 'allegro_like', 'thumb'),
    ('shadow_like', 'middle', 'barrett_like', 'index'),
    ('allegro_like', 'index', 'shadow_like', 'index'),
    ('barrett_like', 'thumb', 'shadow_like', 'thumb'),
])
def test_replace_finger_maps_with_the_donor_joints(target, finger, donor, donor_finger):
    hand, donor_hand = embedded(target), embedded(donor)
    variant = load_hand(replace_finger(hand, finger, donor_hand, donor_finger))
    assert variant.name == f'{target}__{finger}_from_{donor}_{donor_finger}'
    donor_dofs = [j for j in donor_hand.mapping.fingers[donor_finger] if not donor_hand.tree.joints[j].is_mimic]
    got = [j for j in slots(variant, finger) if j is not None]
    assert len(got) == len(donor_dofs)
    assert got == [f'{finger}__{donor}__{j}' for j in donor_dofs]
    for f in hand.mapping.fingers:
        if f != finger:
            assert slots(variant, f) == slots(hand, f)
    # turned so that it points and closes the way the replaced finger did, from the same base
    assert np.allclose(finger_frame(variant, finger), finger_frame(hand, finger), atol=1e-6)
    assert len(variant.joint_names) == len(hand.joint_names) - len(hand.mapping.fingers[finger]) + len(
        donor_hand.mapping.fingers[donor_finger])


def test_replacing_a_finger_by_itself_reproduces_the_hand():
    hand = embedded('shadow_like')
    variant = load_hand(replace_finger(hand, 'pinky', hand, 'pinky'))
    rename = {n: (f'pinky__shadow_like__{n}' if n.startswith('lf_') else n) for n in
              [*hand.joint_names, *hand.tree.model.link_map]}
    q = np.random.default_rng(1).uniform(hand.lower, hand.upper)
    before = hand.tree.link_poses(dict(zip(hand.joint_names, q)))
    after = variant.tree.link_poses({rename[n]: v for n, v in zip(hand.joint_names, q)})
    for link in hand.tree.model.link_map:
        assert np.allclose(before[link], after[rename[link]], atol=1e-9), link


def test_replace_keeps_mimic_couplings_and_checks_slot_room():
    barrett, shadow = embedded('barrett_like'), embedded('shadow_like')
    variant = load_hand(replace_finger(shadow, 'ring', barrett, 'index'))
    j = variant.tree.joints['ring__barrett_like__f1_dist']
    assert j.mimic_of == 'ring__barrett_like__f1_prox' and j.mimic_multiplier == pytest.approx(1 / 3)
    with pytest.raises(ValueError, match='independent joints'):
        replace_finger(barrett, 'index', shadow, 'pinky')  # 5 joints do not fit 4 index slots


def test_variant_fk_matches_yourdfpy():
    """(That the variant also loads in pybullet: test_physics_world.py.)"""
    variant = load_hand(replace_finger(embedded('shadow_like'), 'index', embedded('allegro_like'), 'index'))
    q = np.random.default_rng(2).uniform(variant.lower, variant.upper)
    q = variant.expand_mimic(q)
    poses = variant.kinematics.forward(torch.as_tensor(q[None]))
    model = fresh_urdf_model(variant)
    model.update_cfg({n: v for n, v in zip(variant.joint_names, q) if n in variant.dof_names})
    for k, link in enumerate(variant.kinematics.link_names):
        assert np.allclose(poses[0, k].numpy(), model.get_transform(link, variant.tree.root_link), atol=1e-5)


def test_chained_variants_keep_the_carried_mapping():
    hand = embedded('shadow_like')
    no_mid = load_hand(remove_fingers(hand, ['middle']))
    longer = load_hand(scale_fingers(no_mid, {'ring': 1.5}))
    assert longer.name == 'shadow_like__no_middle__ring_x1.5'
    assert slots(longer, 'middle') == [None] * 4 and slots(longer, 'ring') == slots(hand, 'ring')
    assert mapping_override(strip_mapping(remove_fingers(hand, ['ring']))) is None
    assert load_hand(strip_mapping(scale_fingers(hand, {'index': 1.1}))).mapping.slot_joint == \
        hand.mapping.slot_joint  # no element: automatic mapping


# -- vendor hands (meshes) -------------------------------------------------------------------------------------
VENDOR = ('shadow_hand', 'allegro_hand', 'barrett_hand')


def _meshes_absolute(text: str) -> None:
    files = [m.get('filename') for m in etree.fromstring(text.encode()).iter('mesh')]
    assert files and all(os.path.isabs(f) and Path(f).is_file() for f in files)


@pytest.mark.parametrize('name', VENDOR)
def test_vendor_hand_variants_map(name, shared_hand):
    hand = load_hand(shared_hand(name))
    fingers = list(hand.mapping.fingers)
    removed = 'middle' if 'middle' in fingers else fingers[-1]
    text = remove_fingers(hand, [removed])
    _meshes_absolute(text)
    variant = load_hand(text)
    assert slots(variant, removed) == [None] * len(FINGER_RANGES[removed])
    for f in fingers:
        if f != removed:
            assert slots(variant, f) == slots(hand, f)

    chain = hand.mapping.fingers['index']
    before = joint_positions(hand, chain)
    tip = fingertip(hand, 'index')
    for factor in (1.5, 0.8):
        scaled = load_hand(scale_fingers(hand, {'index': factor}))
        assert scaled.mapping.slot_joint == hand.mapping.slot_joint
        after = joint_positions(scaled, chain)
        assert np.allclose(np.linalg.norm(np.diff(after, axis=0), axis=1),
                           factor * np.linalg.norm(np.diff(before, axis=0), axis=1), atol=1e-6)
        assert np.linalg.norm(fingertip(scaled, 'index') - after[0]) == pytest.approx(
            factor * np.linalg.norm(tip - before[0]), abs=1e-6)

    grafted = load_hand(replace_finger(hand, 'index', embedded('shadow_like'), 'index'))
    assert [j for j in slots(grafted, 'index') if j] == [f'index__shadow_like__ff_j{k}' for k in (4, 3, 2, 1)]
    donor_text = replace_finger(embedded('allegro_like'), 'index', hand, 'index')
    _meshes_absolute(donor_text)
    donated = load_hand(donor_text)
    assert len([j for j in slots(donated, 'index') if j]) == len(
        [j for j in chain if not hand.tree.joints[j].is_mimic])
    assert np.allclose(finger_frame(donated, 'index'), finger_frame(embedded('allegro_like'), 'index'), atol=1e-6)
