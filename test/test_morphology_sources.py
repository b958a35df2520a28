"""Each morphology fact has one source (tree.py) and nothing mutates a cached hand's URDF model.

Link poses at a configuration, the zero configuration, mimic expansion through chained multipliers and offsets,
and the rigid-body numbering are checked against independent references (a fresh yourdfpy model, hand algebra).
"""

from __future__ import annotations

import numpy as np
import pytest

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.closing import closing_directions
from unimorph_grasp_ros.morphology.variants import finger_frame, fingertip, replace_finger
from unimorph_harness.urdf_reference import fresh_urdf_model

pytestmark = pytest.mark.unit

HANDS = ('barrett_like', 'allegro_like', 'shadow_like')

CHAIN = """<robot name="mimic_chain">
  <link name="base"><collision><geometry><box size="0.04 0.04 0.01"/></geometry></collision></link>
  <link name="a"><collision><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <link name="b"><collision><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <link name="c"><collision><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <link name="d"><collision><geometry><box size="0.01 0.01 0.02"/></geometry></collision></link>
  <joint name="ja" type="revolute"><parent link="base"/><child link="a"/><origin xyz="0 0 0.01"/>
    <axis xyz="0 1 0"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="jb" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.02"/>
    <axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="1" velocity="1"/>
    <mimic joint="ja" multiplier="2" offset="0.1"/></joint>
  <joint name="jc" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0 0 0.02"/>
    <axis xyz="0 1 0"/><limit lower="-9" upper="9" effort="1" velocity="1"/>
    <mimic joint="jb" multiplier="-3" offset="0.2"/></joint>
  <joint name="jd" type="prismatic"><parent link="base"/><child link="d"/><origin xyz="0.05 0 0"/>
    <axis xyz="1 0 0"/><limit lower="0.01" upper="0.04" effort="1" velocity="1"/></joint>
</robot>"""


def _embedded(name: str):
    return load_hand(embedded_hands_dir() / f'{name}.urdf')


@pytest.mark.parametrize('name', HANDS)
def test_link_poses_match_yourdfpy(name):
    hand = _embedded(name)
    model = fresh_urdf_model(hand)
    rng = np.random.default_rng(0)
    for _ in range(3):
        values = dict(zip(hand.dof_names, rng.uniform(hand.lower, hand.upper)[[hand.joint_names.index(n)
                                                                                for n in hand.dof_names]]))
        model.update_cfg(values)
        poses = hand.tree.link_poses(values)
        for link in model.link_map:
            np.testing.assert_allclose(poses[link], model.get_transform(link, hand.tree.root_link), atol=1e-12)


def test_mimic_chains_compose_multipliers_and_offsets():
    hand = load_hand(CHAIN)
    assert hand.tree.mimic_source('jc') == ('ja', -6.0, pytest.approx(-0.1))  # -3 (2 qa + 0.1) + 0.2
    q = hand.joints_from_dict({'ja': 0.3, 'jd': 0.02})
    assert q[hand.joint_names.index('jb')] == pytest.approx(0.7)
    assert q[hand.joint_names.index('jc')] == pytest.approx(-6 * 0.3 - 0.1)
    # FK and closing directions read the same composition
    poses = hand.tree.link_poses({'ja': 0.3, 'jd': 0.02})
    import torch
    T = hand.kinematics.forward(torch.as_tensor(q[None]))[0].double().numpy()
    for k, link in enumerate(hand.kinematics.link_names):
        np.testing.assert_allclose(T[k], poses[link], atol=1e-6)
    dirs = dict(zip(hand.joint_names, closing_directions(hand, override={'ja': 1})))
    assert dirs['jb'] == 1 and dirs['jc'] == -1


def test_zero_configuration_and_rigid_bodies_have_one_source():
    hand = load_hand(CHAIN)
    assert hand.tree.zero_configuration() == {'ja': 0.0, 'jd': 0.01}  # in-limit value nearest zero
    np.testing.assert_allclose(hand.zero_joints(), hand.expand_mimic(np.clip(0.0, hand.lower, hand.upper)))
    shadow = _embedded('shadow_like')
    body = shadow.tree.link_body
    assert [body[r] for r in shadow.tree.body_roots] == list(range(len(shadow.tree.body_roots)))
    surf = shadow.surface
    names = shadow.kinematics.link_names
    assert all(body[names[li]] == bi for li, bi in zip(surf.link_index, surf.body_index))


def test_nothing_mutates_the_cached_urdf_model():
    """Mapping, features, variants and FK read poses from HandTree.link_poses: the shared model keeps its state."""
    shadow, allegro = _embedded('shadow_like'), _embedded('allegro_like')
    before = {h.name: np.array(h.tree.model.cfg, copy=True) for h in (shadow, allegro)}
    fingertip(shadow, 'index')
    finger_frame(allegro, 'thumb')
    load_hand(replace_finger(shadow, 'index', allegro, 'index'))
    load_hand(CHAIN)
    for h in (shadow, allegro):
        np.testing.assert_array_equal(h.tree.model.cfg, before[h.name])
        np.testing.assert_array_equal(h.tree.model.cfg, fresh_urdf_model(h).cfg)


def test_the_cache_never_gives_one_text_another_texts_identity():
    """Two texts that resolve to the same XML (here a comment apart) are two hands by sha1: the cache keyed by the
    resolved XML once handed the first text's sha1 (and URDF) to the second, so a dataset or a weights lookup by
    hash saw another hand's identity depending on what the process had loaded before."""
    text = (embedded_hands_dir() / 'barrett_like.urdf').read_text()
    other = load_hand(text.replace('<robot', '<!-- the same hand --><robot', 1))
    hand = load_hand(text)
    assert other.urdf.xml == hand.urdf.xml and other.sha1 != hand.sha1
    assert hand.urdf.source_xml == text and hand.sha1 == load_hand(embedded_hands_dir() / 'barrett_like.urdf').sha1
