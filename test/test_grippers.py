"""The two authored grippers: a mimic-coupled four-bar two-finger gripper and a prismatic parallel-jaw gripper.

They map (thumb = the finger with the actuated joint, one finger without slots, linkage bars beside it), load in
pybullet, yourdfpy and pytorch-kinematics with the same FK, close their jaws toward the object (prismatic joints
included), and a hand-built centred grasp of a box passes the force test in both profiles.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
import pytorch_kinematics as pk
import torch
import trimesh
import yourdfpy

from unimorph_grasp_ros.morphology import EMBEDDED_GRIPPERS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.closing import closing_directions
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object

pytestmark = pytest.mark.integration

ACTUATED = {'two_finger_like': 'left_knuckle_joint', 'parallel_jaw_like': 'left_jaw_joint'}
PADS = {'two_finger_like': ('left_pad', 'right_pad'), 'parallel_jaw_like': ('left_jaw', 'right_jaw')}


def _path(name: str):
    return embedded_hands_dir() / f'{name}.urdf'


@pytest.mark.parametrize('name', EMBEDDED_GRIPPERS)
def test_maps_to_thumb_and_one_finger(name):
    hand = load_hand(_path(name))
    assert hand.dof_names == [ACTUATED[name]]
    assert set(hand.mapping.fingers) == {'thumb', 'index'}
    assert hand.mapping.fingers['thumb'][0] == ACTUATED[name]
    assert all(hand.tree.joints[j].is_mimic for j in hand.mapping.fingers['index'])
    assert hand.mapping.as_dict()['THJ5'] == ACTUATED[name] and hand.mapping.mask.sum() == 1
    if name == 'two_finger_like':  # the inner bars of the four-bar fingers are linkages, not fingers
        assert hand.mapping.linkages == {'thumb': ['left_inner_knuckle_joint'], 'index': ['right_inner_knuckle_joint']}
    else:
        assert hand.tree.joints['right_jaw_joint'].type == 'prismatic'


@pytest.mark.parametrize('name', EMBEDDED_GRIPPERS)
def test_cli_hand_maps_the_gripper(name, capsys):
    from unimorph_grasp_ros.cli import main  # the command's own entry, in this process (test_cli_hand runs the script)

    assert main(['hand', str(_path(name)), '--json']) == 0
    slots = {s['slot']: s['joint'] for s in json.loads(capsys.readouterr().out)['slots'] if s['active']}
    assert slots == {'THJ5': ACTUATED[name]}
    assert main(['hand', str(_path(name))]) == 0
    assert 'mimic (coupled, not slots)' in capsys.readouterr().out


@pytest.mark.parametrize('name', EMBEDDED_GRIPPERS)
def test_loads_in_pybullet_yourdfpy_and_pytorch_kinematics(name):
    import pybullet as p
    cid = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(str(_path(name)), physicsClientId=cid)
        infos = [p.getJointInfo(body, k, physicsClientId=cid) for k in range(p.getNumJoints(body, physicsClientId=cid))]
        types = {info[1].decode(): info[2] for info in infos}
    finally:
        p.disconnect(cid)
    hand = load_hand(_path(name))
    for j in hand.joint_names:
        want = p.JOINT_PRISMATIC if hand.tree.joints[j].type == 'prismatic' else p.JOINT_REVOLUTE
        assert types[j] == want, j
    text = _path(name).read_text()
    assert sorted(pk.build_chain_from_urdf(text).get_joint_parameter_names()) == sorted(hand.joint_names)
    model = yourdfpy.URDF.load(str(_path(name)))
    assert set(model.actuated_joint_names) == set(hand.dof_names)
    for value in np.linspace(hand.lower[0], hand.upper[0], 4):
        q = hand.joints_from_dict({ACTUATED[name]: value})
        poses = hand.kinematics.forward(torch.as_tensor(q[None]))
        model.update_cfg({ACTUATED[name]: value})
        for k, link in enumerate(hand.kinematics.link_names):
            np.testing.assert_allclose(poses[0, k].numpy(), model.get_transform(link, model.base_link), atol=1e-5)


def _pad_gap(hand, value: float) -> tuple[float, np.ndarray]:
    """Distance between the pads' inner faces along x and the pads' mean centre (palm frame) at `value`."""
    poses = hand.tree.link_poses({ACTUATED[hand.name]: value})
    left, right = (poses[n] for n in PADS[hand.name])
    geo = [hand.tree.model.link_map[n].collisions[0] for n in PADS[hand.name]]
    faces, centres = [], []
    for T, g, side in zip((left, right), geo, (-1.0, 1.0)):
        c = T @ np.asarray(g.origin)
        half = np.asarray(g.geometry.box.size) / 2
        faces.append(c[0, 3] + side * half[0])
        centres.append(c[:3, 3])
    return faces[0] - faces[1], np.mean(centres, axis=0)


def test_four_bar_pads_stay_parallel():
    hand = load_hand(_path('two_finger_like'))
    for value in np.linspace(0.0, hand.upper[0], 5):
        poses = hand.tree.link_poses({'left_knuckle_joint': value})
        for pad in PADS['two_finger_like']:
            np.testing.assert_allclose(poses[pad][:3, :3], np.eye(3), atol=1e-9)
    gaps = [_pad_gap(hand, v)[0] for v in np.linspace(0.0, hand.upper[0], 5)]
    assert gaps[0] > 0.09 and np.all(np.diff(gaps) < 0) and gaps[-1] > 0.0  # a ~9 cm stroke that never collides


@pytest.mark.parametrize('name', EMBEDDED_GRIPPERS)
def test_jaws_close_toward_the_object(name):
    hand = load_hand(_path(name))
    q = hand.joints_from_dict({ACTUATED[name]: 0.5 * (hand.lower[0] + hand.upper[0])})
    _, centre = _pad_gap(hand, q[0])
    dirs = closing_directions(hand, q, centre)
    gap0 = _pad_gap(hand, q[0])[0]
    step = q[0] + 0.1 * (hand.upper[0] - hand.lower[0]) * dirs[0]
    assert dirs[0] != 0 and _pad_gap(hand, step)[0] < gap0  # closing narrows the jaws
    for j in hand.joint_names[1:]:  # followers close with their master (or against it, as their multiplier says)
        src, mult, _ = hand.tree.mimic_source(j)
        assert dirs[hand.joint_names.index(j)] == dirs[0] * np.sign(mult)


def _centred_grasp(hand, width: float) -> tuple[GraspCandidate, float]:
    """Jaws on a box `width` wide along x, centred between the pads (object at the origin, hand below it)."""
    lo, hi = hand.lower[0], hand.upper[0]
    for _ in range(50):  # bisection on the actuated joint for a pad gap of `width`
        mid = 0.5 * (lo + hi)
        gap = _pad_gap(hand, mid)[0]
        closes = _pad_gap(hand, hand.upper[0])[0] < _pad_gap(hand, hand.lower[0])[0]
        if (gap > width) == closes:
            lo = mid
        else:
            hi = mid
    _, centre = _pad_gap(hand, mid)
    joints = hand.joints_from_dict({ACTUATED[hand.name]: mid})
    return GraspCandidate(-centre, np.array([0.0, 0.0, 0.0, 1.0]), joints), mid


@pytest.mark.parametrize('profile', ['paper', 'robust'])
@pytest.mark.parametrize('name', EMBEDDED_GRIPPERS)
def test_centred_box_grasp_is_verified(name, profile):
    hand = load_hand(_path(name))
    width = 0.04
    obj = make_object(trimesh.creation.box(extents=(width, 0.05, 0.05)), mass=0.1)
    grasp, _ = _centred_grasp(hand, width)
    far = GraspCandidate(grasp.position - np.array([0.0, 0.0, 0.12]), grasp.quaternion, grasp.joints)
    with Verifier(hand, obj, VerifierConfig.from_profile(profile)) as v:
        held, missed = v.verify([grasp, far])
    assert held.success, held.reason
    assert set(held.contact_links) >= set(PADS[name])
    assert not missed.success


def test_parallel_jaw_optimizer_starts_open():
    """A gripper closed at 0 starts its optimization from the open side (otherwise the jaws start shut)."""
    from unimorph_grasp_ros.synthesis.energy import ObjectField
    from unimorph_grasp_ros.synthesis.handinfo import hand_info
    from unimorph_grasp_ros.synthesis.optimizer import OptimizerConfig, initial_poses

    hand = load_hand(_path('parallel_jaw_like'))
    info = hand_info(hand)
    pts = trimesh.creation.box(extents=(0.04, 0.04, 0.04)).sample(512)
    field = ObjectField.from_cloud(pts, pts / np.linalg.norm(pts, axis=1, keepdims=True), resolution=16)
    _, _, q = initial_poses(info, field, 64, OptimizerConfig(), torch.Generator().manual_seed(0))
    assert float(q.mean()) > 0.5 * float(info.upper[0]) and float(q.min()) > 0.2 * float(info.upper[0])
    assert float(info.dof_scale[0]) == pytest.approx(info.length)

