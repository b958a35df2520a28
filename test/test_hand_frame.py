"""Re-rooting a hand whose palm faces outside the training hands' spread: the approach axis turned onto their
mean, the same joints and mapping, and root poses that map back to the URDF's root; hands inside the spread are
left as they are."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.random_hand import random_hand
from unimorph_grasp_ros.planning.hand_frame import (
    FRAME_LINK,
    TRAINING_APPROACH,
    TRAINING_SPREAD,
    approach_alignment,
    reframed,
    root_pose,
)
from unimorph_grasp_ros.synthesis.handinfo import hand_info

pytestmark = pytest.mark.unit

A = TRAINING_APPROACH / np.linalg.norm(TRAINING_APPROACH)


def test_training_hands_lie_inside_the_spread_and_are_left_alone():
    hands = [load_hand(embedded_hands_dir() / f'{h}.urdf') for h in ('barrett_like', 'allegro_like', 'shadow_like')]
    hands += [load_hand(random_hand(s)) for s in (0, 10, 20)]
    for hand in hands:
        a = hand_info(hand).approach_axis
        assert np.arccos(np.clip(a @ A, -1, 1)) <= TRAINING_SPREAD
        assert np.array_equal(approach_alignment(hand), np.eye(3))
        same, R = reframed(hand)
        assert same is hand and np.array_equal(R, np.eye(3))


def test_a_re_rooted_hand_faces_the_mean_keeps_its_joints_and_its_links_move_as_one():
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    R = approach_alignment(hand, spread=0.0)  # spread 0: every hand is turned
    a = hand_info(hand).approach_axis
    assert np.allclose(R @ a, A, atol=1e-9) and np.allclose(R.T @ R, np.eye(3), atol=1e-9)
    new, R2 = reframed(hand, spread=0.0)
    assert np.allclose(R2, R) and new.tree.root_link == FRAME_LINK
    assert new.joint_names == hand.joint_names and new.mapping.slot_joint == hand.mapping.slot_joint
    assert np.allclose(hand_info(new).approach_axis, A, atol=1e-5)
    q = torch.as_tensor(np.random.default_rng(0).uniform(hand.lower, hand.upper)[None], dtype=torch.float32)
    old_T, new_T = hand.kinematics.forward(q)[0].double().numpy(), new.kinematics.forward(q)[0].double().numpy()
    names = new.kinematics.link_names
    Rw = Rotation.from_euler('xyz', [0.3, -1.1, 2.0]).as_matrix()  # a pose of the new root ...
    pw = np.array([0.1, -0.2, 0.3])
    p_old, R_old = root_pose(pw[None], Rw[None], R)  # ... mapped to the old root puts every link in one place
    for i, link in enumerate(hand.kinematics.link_names):
        assert np.allclose(R @ old_T[i, :3, 3], new_T[names.index(link), :3, 3], atol=1e-6)
        assert np.allclose(R_old[0] @ old_T[i, :3, 3] + p_old[0], Rw @ new_T[names.index(link), :3, 3] + pw,
                           atol=1e-6)
