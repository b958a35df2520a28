"""Morphology library: URDF loading, automatic canonical mapping, graph features, conversions, FK, surface points."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import yourdfpy

from unimorph_grasp_ros.morphology import (
    SLOT_NAMES,
    MalformedURDFError,
    MeshNotFoundError,
    UnsupportedHandError,
    load_hand,
)
from unimorph_grasp_ros.morphology.features import UNREACHABLE
from unimorph_harness.paths import SHARED_HANDS
from unimorph_harness.urdf_reference import fresh_urdf_model

pytestmark = pytest.mark.unit

EXPECTED = {
    'shadow_hand': {n: n for n in SLOT_NAMES},  # vendor joint names are the Shadow slot names
    'allegro_hand': {
        'FFJ4': 'joint_0.0', 'FFJ3': 'joint_1.0', 'FFJ2': 'joint_2.0', 'FFJ1': 'joint_3.0',
        'MFJ4': 'joint_4.0', 'MFJ3': 'joint_5.0', 'MFJ2': 'joint_6.0', 'MFJ1': 'joint_7.0',
        'RFJ4': 'joint_8.0', 'RFJ3': 'joint_9.0', 'RFJ2': 'joint_10.0', 'RFJ1': 'joint_11.0',
        'THJ5': 'joint_12.0', 'THJ4': 'joint_13.0', 'THJ3': 'joint_14.0', 'THJ2': 'joint_15.0',
    },
    'barrett_hand': {  # paper App. A: thumb 2 DoF, index 3, middle 3
        'FFJ4': 'finger_1_prox_joint', 'FFJ3': 'finger_1_med_joint', 'FFJ2': 'finger_1_dist_joint',
        'MFJ4': 'finger_2_prox_joint', 'MFJ3': 'finger_2_med_joint', 'MFJ2': 'finger_2_dist_joint',
        'THJ5': 'finger_3_med_joint', 'THJ4': 'finger_3_dist_joint',
    },
}


def _box_link(name: str, size=(0.02, 0.02, 0.04), z=0.02) -> str:
    return (f'<link name="{name}"><collision><origin xyz="0 0 {z}"/><geometry><box size="{size[0]} {size[1]} '
            f'{size[2]}"/></geometry></collision></link>')


def _rev(name, parent, child, xyz='0 0 0.04', axis='1 0 0', lo=0.0, hi=1.5, mimic=''):
    return (f'<joint name="{name}" type="revolute"><parent link="{parent}"/><child link="{child}"/>'
            f'<origin xyz="{xyz}"/><axis xyz="{axis}"/><limit lower="{lo}" upper="{hi}" effort="1" velocity="1"/>'
            f'{mimic}</joint>')


def mimic_gripper() -> str:
    """Three fingers on a palm; each distal joint mimics its proximal joint (like a coupled Barrett finger)."""
    parts = [_box_link('palm', (0.08, 0.08, 0.02), 0.0)]
    for i, (x, y) in enumerate([(0.03, 0.02), (-0.03, 0.02), (0.0, -0.03)]):
        parts += [_box_link(f'p{i}'), _box_link(f'd{i}')]
        parts.append(_rev(f'prox{i}', 'palm', f'p{i}', xyz=f'{x} {y} 0.01'))
        mimic = f'<mimic joint="prox{i}" multiplier="0.5" offset="0.1"/>'
        parts.append(_rev(f'dist{i}', f'p{i}', f'd{i}', mimic=mimic))
    return '<robot name="mimic_gripper">' + ''.join(parts) + '</robot>'


@pytest.mark.parametrize('name', sorted(EXPECTED))
def test_shared_hands_map_without_override(name, shared_hand):
    hand = load_hand(shared_hand(name))
    got = {s: j for s, j in hand.mapping.as_dict().items() if j is not None}
    assert got == EXPECTED[name]
    assert hand.graph.mask.sum() == len(hand.dof_names)
    # inactive slots carry zero features
    assert np.all(hand.graph.features[~hand.graph.mask] == 0)


def test_every_shared_hand_is_covered():
    names = {p.name for p in SHARED_HANDS.iterdir() if p.is_dir()} if SHARED_HANDS.is_dir() else set()
    assert names <= set(EXPECTED), f'add expected slots for {names - set(EXPECTED)}'


def _fk_check(hand, n=8, seed=0):
    rng = np.random.default_rng(seed)
    q_dof = rng.uniform(hand.lower, hand.upper, size=(n, len(hand.joint_names)))
    q = hand.expand_mimic(q_dof)
    T = hand.kinematics.forward(torch.as_tensor(q, dtype=torch.float64)).double().numpy()
    model = fresh_urdf_model(hand)
    for b in range(n):
        model.update_cfg({name: q[b, i] for i, name in enumerate(hand.joint_names)
                          if not hand.tree.joints[name].is_mimic})
        for li, link in enumerate(hand.kinematics.link_names):
            ref = model.get_transform(link, hand.tree.root_link)
            assert np.abs(T[b, li, :3, 3] - ref[:3, 3]).max() < 1e-5, link
            assert np.abs(T[b, li, :3, :3] - ref[:3, :3]).max() < 1e-5, link


@pytest.mark.parametrize('name', sorted(EXPECTED))
def test_fk_matches_yourdfpy(name, shared_hand):
    _fk_check(load_hand(shared_hand(name)))


def test_mimic_joints_are_coupled_not_slots(tmp_path):
    hand = load_hand(mimic_gripper())
    assert hand.dof_names == ['prox0', 'prox1', 'prox2']
    assert [j for j in hand.mapping.slot_joint if j] == sorted(hand.dof_names, key=hand.mapping.slot_of)
    assert not any(j and j.startswith('dist') for j in hand.mapping.slot_joint)
    q24 = np.zeros(24)
    for i, j in enumerate(hand.mapping.slot_joint):
        if j:
            q24[i] = 0.4
    q = hand.canonical_to_joints(q24)
    for k in range(3):
        assert q[hand.joint_names.index(f'dist{k}')] == pytest.approx(0.4 * 0.5 + 0.1)
    _fk_check(hand)


@pytest.mark.parametrize('name', sorted(EXPECTED))
def test_canonical_round_trip_is_exact(name, shared_hand):
    hand = load_hand(shared_hand(name))
    rng = np.random.default_rng(1)
    q = hand.expand_mimic(rng.uniform(hand.lower, hand.upper, size=(5, len(hand.joint_names))))
    q24 = hand.joints_to_canonical(q)
    assert np.array_equal(hand.canonical_to_joints(q24), q)
    assert np.all(q24[:, ~hand.graph.mask] == 0)
    qt = torch.as_tensor(q)
    assert torch.equal(hand.canonical_to_joints(hand.joints_to_canonical(qt)), qt)


def test_graph_matrices_and_loss_weights(shared_hand):
    hand = load_hand(shared_hand('shadow_hand'))
    g = hand.graph
    idx = {n: i for i, n in enumerate(SLOT_NAMES)}
    assert g.descendants[idx['WRJ2']] == 23 and g.descendants[idx['WRJ1']] == 22
    assert g.descendants[idx['FFJ4']] == 3 and g.descendants[idx['FFJ1']] == 0
    assert g.descendants[idx['THJ5']] == 4 and g.descendants[idx['LFJ5']] == 4
    assert g.parent[idx['FFJ3'], idx['FFJ4']] == 1 and g.child[idx['FFJ4'], idx['FFJ3']] == 1
    assert g.parent[idx['FFJ4'], idx['WRJ1']] == 1
    assert np.array_equal(g.spatial, g.spatial.T)
    assert g.spatial[idx['FFJ1'], idx['MFJ1']] == 8  # FFJ1-FFJ2-FFJ3-FFJ4-WRJ1-MFJ4-MFJ3-MFJ2-MFJ1
    w = g.loss_weights[g.mask]
    assert np.exp(np.log(w ** 2).mean()) == pytest.approx(1.0, abs=1e-5)  # geometric mean of w^2 is 1
    assert g.loss_weights[idx['WRJ2']] > g.loss_weights[idx['FFJ4']] > g.loss_weights[idx['FFJ1']]

    barrett = load_hand(shared_hand('barrett_hand')).graph
    assert np.all(barrett.spatial[~barrett.mask] == UNREACHABLE)
    assert barrett.spatial[idx['FFJ4'], idx['MFJ4']] == 2  # siblings through the palm
    assert np.all(barrett.loss_weights[~barrett.mask] == 0)


def test_features_are_the_papers_11_numbers(shared_hand):
    hand = load_hand(shared_hand('allegro_hand'))
    f = hand.graph.features[SLOT_NAMES.index('FFJ3')]
    joint = hand.tree.joints['joint_1.0']
    assert f[3:5] == pytest.approx([joint.lower, joint.upper])
    assert np.linalg.norm(f[8:11]) == pytest.approx(1.0)
    assert np.all(f[0:3] > 0.005)  # a real link bounding box in metres


def test_override_pins_the_mapping(tmp_path, shared_hand):
    from unimorph_grasp_ros.morphology import load_override
    path = tmp_path / 'swap.yaml'
    path.write_text('fingers:\n  thumb: [finger_1_prox_joint, finger_1_med_joint, finger_1_dist_joint]\n'
                    '  index: [finger_3_med_joint, finger_3_dist_joint]\n'
                    '  middle: [finger_2_prox_joint, finger_2_med_joint, finger_2_dist_joint]\n')
    hand = load_hand(shared_hand('barrett_hand'), override=load_override(path))
    assert hand.mapping.as_dict()['THJ5'] == 'finger_1_prox_joint'
    assert hand.mapping.as_dict()['FFJ4'] == 'finger_3_med_joint'
    bad = tmp_path / 'bad.yaml'
    bad.write_text('slots:\n  FFJ9: finger_1_prox_joint\n')
    with pytest.raises(UnsupportedHandError, match='unknown slot'):
        load_hand(shared_hand('barrett_hand'), override=load_override(bad))


def test_surface_points_are_deterministic_with_link_ids(shared_hand):
    a = load_hand(shared_hand('allegro_hand'), num_surface_points=512).surface
    b = load_hand(shared_hand('allegro_hand'), num_surface_points=500).surface
    assert len(a.points) == 512 and len(b.points) == 500
    hand = load_hand(shared_hand('allegro_hand'), num_surface_points=512)
    from unimorph_grasp_ros.morphology.surface import sample_surface
    again = sample_surface(hand.tree, hand.kinematics.link_names, 512)
    assert np.array_equal(a.points, again.points) and np.array_equal(a.link_index, again.link_index)
    assert len(np.unique(a.link_index)) >= 16
    T = hand.kinematics.forward(torch.zeros(2, len(hand.joint_names)))
    pts, nrm = a.world(T)
    assert pts.shape == (2, 512, 3) and torch.allclose(nrm.norm(dim=-1), torch.ones(2, 512), atol=1e-4)


# -- errors ------------------------------------------------------------------------------------------------
@pytest.mark.parametrize('text, match', [
    ('<robot name="x"><link name="a"/>', 'well-formed'),
    ('<robot name="x"><link name="a"/><joint name="j" type="revolute"><parent link="a"/><child link="b"/>'
     '<limit lower="0" upper="1"/></joint></robot>', 'unknown link'),
    ('<robot name="x"><link name="a"/><link name="b"/><joint name="j" type="revolute"><parent link="a"/>'
     '<child link="b"/><limit lower="2" upper="1"/></joint></robot>', 'lower limit'),
    ('<robot name="x"><link name="a"/><link name="b"/></robot>', 'one tree'),
    ('<notarobot/>', 'expected <robot>'),
    ('/no/such/file.urdf', 'does not exist'),
])
def test_malformed_urdf_raises_clear_error(text, match):
    with pytest.raises(MalformedURDFError, match=match):
        load_hand(text)


def test_hand_without_fingers_is_unsupported():
    chain = ('<robot name="arm">' + _box_link('a') + _box_link('b') + _box_link('c') + _rev('j1', 'a', 'b')
             + _rev('j2', 'b', 'c') + '</robot>')
    with pytest.raises(UnsupportedHandError, match='no branching'):
        load_hand(chain)
    fixed_only = '<robot name="rigid">' + _box_link('a') + '</robot>'
    with pytest.raises(UnsupportedHandError, match='no actuated joints'):
        load_hand(fixed_only)


def test_missing_mesh_and_search_paths(tmp_path):
    text = ('<robot name="m"><link name="a"><collision><geometry><mesh filename="package://pkg/meshes/x.stl"/>'
            '</geometry></collision></link></robot>')
    with pytest.raises(MeshNotFoundError, match='x.stl'):
        load_hand(text)
    import trimesh
    (tmp_path / 'pkg' / 'meshes').mkdir(parents=True)
    trimesh.creation.box(extents=(0.01, 0.02, 0.03)).export(tmp_path / 'pkg' / 'meshes' / 'x.stl')
    from unimorph_grasp_ros.morphology.urdf_loader import load_urdf
    loaded = load_urdf(text, mesh_search_paths=[tmp_path])
    assert str(tmp_path / 'pkg' / 'meshes' / 'x.stl') in loaded.xml
    assert isinstance(loaded.model, yourdfpy.URDF)


def test_string_and_path_give_the_same_hand(shared_hand):
    path = shared_hand('barrett_hand')
    by_path = load_hand(path)
    by_text = load_hand(path.read_text(), mesh_search_paths=[path.parent])
    assert by_path.mapping.slot_joint == by_text.mapping.slot_joint
    assert np.array_equal(by_path.graph.features, by_text.graph.features)


def test_load_hand_reads_a_carried_mapping():
    """A finger-removed variant cannot be mapped from geometry alone (its ring finger would read as the middle);
    the mapping it carries in <unimorph_mapping> is used by load_hand and stripped from the XML."""
    from unimorph_grasp_ros.morphology import embedded_hands_dir
    from unimorph_grasp_ros.morphology.variants import remove_fingers
    hand = load_hand(embedded_hands_dir() / 'shadow_like.urdf')
    text = remove_fingers(hand, ['middle'])
    variant = load_hand(text)
    slots = variant.mapping.as_dict()
    assert slots['MFJ4'] is None and slots['RFJ4'] == hand.mapping.as_dict()['RFJ4']
    assert slots['LFJ5'] == hand.mapping.as_dict()['LFJ5']
    assert 'unimorph_mapping' not in variant.xml and variant.mapping.source.startswith('<unimorph_mapping>')


def huge_limits_hand_text() -> str:
    """barrett_like with two joints' limits written as +-1e30 ("unlimited", as some exporters write it)."""
    import re

    from unimorph_grasp_ros.morphology import embedded_hands_dir

    text = (embedded_hands_dir() / 'barrett_like.urdf').read_text()
    text = re.sub(r'lower="[^"]*" upper="[^"]*"', 'lower="-1e30" upper="1e30"', text, count=2)
    assert text.count('1e30') == 4
    return text


def test_unlimited_limits_written_as_huge_numbers_become_finite_spans():
    """A URDF that writes "unlimited" as +-1e30 (found by the hand fuzzer: the diffusion planner decoded infinite
    joints): revolute limits keep at most two turns either way, prismatic ones a metre (that both planners then
    propose finite grasps for it: test_planning.py)."""
    hand = load_hand(huge_limits_hand_text())
    assert np.isfinite(hand.lower).all() and np.isfinite(hand.upper).all()
    assert hand.lower.min() == pytest.approx(-2 * np.pi) and hand.upper.max() == pytest.approx(2 * np.pi)
    assert np.isfinite(hand.graph.features).all()
