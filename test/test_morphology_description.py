"""Hands inside full robot descriptions: the hand's subtree cut from an arm + hand URDF, arm joints reported as
ignored, rigid offsets to links outside the hand, and errors that name the candidate hand roots."""

from __future__ import annotations

import numpy as np
import pytest
from lxml import etree

from unimorph_grasp_ros.morphology import UnsupportedHandError, embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.description import RobotDescription
from unimorph_grasp_ros.morphology.hand_builder import rpy_matrix
from unimorph_harness.arm_description import (
    ARM_JOINTS,
    FLANGE_TO_HAND_RPY,
    FLANGE_TO_HAND_XYZ,
    arm_with_hand,
    hand_root_link,
)

pytestmark = pytest.mark.unit


def _flange_to_hand() -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = rpy_matrix(FLANGE_TO_HAND_RPY), FLANGE_TO_HAND_XYZ
    return T


@pytest.mark.parametrize('hand', ['barrett_like', 'allegro_like', 'shadow_like'])
def test_the_hand_subtree_is_the_embedded_hand(hand):
    d = RobotDescription(arm_with_hand(hand))
    root = hand_root_link(hand)
    assert d.root_link == 'arm_base' and d.ignored_joints(root) == ARM_JOINTS
    cut = etree.fromstring(d.subtree_urdf(root).encode())
    original = etree.parse(str(embedded_hands_dir() / f'{hand}.urdf')).getroot()
    names = lambda r, tag: sorted(e.get('name') for e in r.findall(tag))  # noqa: E731
    assert names(cut, 'link') == names(original, 'link') and names(cut, 'joint') == names(original, 'joint')
    assert cut.find('transmission') is None  # it names an arm joint
    h = load_hand(d.subtree_urdf(root))
    assert h.joint_names == load_hand(embedded_hands_dir() / f'{hand}.urdf').joint_names
    assert not set(h.joint_names) & set(ARM_JOINTS)


def test_rigid_offsets_to_links_outside_the_hand():
    d = RobotDescription(arm_with_hand('barrett_like'))
    T = d.rigid_transform('palm', 'flange')
    assert np.allclose(T, np.linalg.inv(_flange_to_hand()), atol=1e-12)
    tool = d.rigid_transform('palm', 'tool0')  # a sibling of the hand on the flange
    T_flange_tool = np.eye(4)
    T_flange_tool[:3, :3], T_flange_tool[:3, 3] = rpy_matrix((0.3, 0.0, 0.0)), (0.0, 0.05, 0.1)
    assert np.allclose(tool, np.linalg.inv(_flange_to_hand()) @ T_flange_tool, atol=1e-12)
    assert np.allclose(d.rigid_transform('palm', 'palm'), np.eye(4))
    with pytest.raises(UnsupportedHandError, match=r"joint\(s\) \['arm_joint_6'\] move"):
        d.rigid_transform('palm', 'arm_link_5')


def test_candidates_name_the_hand_roots_an_arm_makes_ambiguous():
    d = RobotDescription(arm_with_hand('barrett_like'))
    cands = d.hand_root_candidates()
    assert [(c.link, c.wrist) for c in cands] == [('palm', ()), ('arm_link_5', ('arm_joint_6',)),
                                                  ('arm_link_4', ('arm_joint_5', 'arm_joint_6'))]
    assert cands[0].same_body == ('flange', 'arm_link_6')
    shadow = RobotDescription(arm_with_hand('shadow_like'))
    assert [c.link for c in shadow.hand_root_candidates()] == ['palm', 'wrist', 'forearm']
    with pytest.raises(UnsupportedHandError, match="'gripper' is not a link of robot 'arm_with_barrett_like'.*'palm'"):
        d.subtree_urdf('gripper')


def test_two_hands_on_one_torso_are_both_candidates():
    """A bimanual description: each arm ends in a hand; the torso is no palm (its branches branch again)."""
    left = etree.fromstring(arm_with_hand('barrett_like').encode())
    right = etree.fromstring(arm_with_hand('barrett_like').encode())
    robot = etree.Element('robot', name='two_arms')
    etree.SubElement(robot, 'link', name='torso')
    for side, tree in (('l', left), ('r', right)):
        for el in tree:
            if el.tag in ('link', 'joint'):
                el.set('name', f'{side}_{el.get("name")}')
                for ref in el.findall('parent') + el.findall('child'):
                    ref.set('link', f'{side}_{ref.get("link")}')
                for m in el.findall('mimic'):
                    m.set('joint', f'{side}_{m.get("joint")}')
                robot.append(el)
        j = etree.SubElement(robot, 'joint', name=f'torso_to_{side}', type='fixed')
        etree.SubElement(j, 'parent', link='torso')
        etree.SubElement(j, 'child', link=f'{side}_arm_base')
    d = RobotDescription(etree.tostring(robot, encoding='unicode'))
    zero_wrist = [c.link for c in d.hand_root_candidates() if not c.wrist]
    assert zero_wrist == ['l_palm', 'r_palm']


def test_an_arm_without_hand_root_link_is_rejected_naming_the_candidates():
    from unimorph_grasp_ros.grasp_service.hands import HandOptions, load_entry

    with pytest.raises(UnsupportedHandError, match=r"set parameter hand_root_link.*'palm': 0 wrist joints"):
        load_entry(arm_with_hand('barrett_like'), HandOptions())
    entry = load_entry(arm_with_hand('barrett_like'), HandOptions(hand_root_link='palm', pose_link='flange'))
    assert entry.root_link == 'palm' and entry.ignored_joints == ARM_JOINTS
    assert np.allclose(entry.pose_offset, np.linalg.inv(_flange_to_hand()))
    with pytest.raises(UnsupportedHandError, match='not rigidly attached'):
        load_entry(arm_with_hand('barrett_like'), HandOptions(hand_root_link='palm', pose_link='arm_link_2'))
