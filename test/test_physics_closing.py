"""Closing directions from geometry: the rule, held joints, mimic followers, overrides."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.closing import closing_directions, grasp_centre, multi_finger_joints

pytestmark = pytest.mark.unit


def _hand(name: str):
    return load_hand(embedded_hands_dir() / f'{name}.urdf')


def _mean_distance(hand, q, target, joint):
    """Mean distance to target of the surface points on links that `joint` moves."""
    tree = hand.tree
    links = {ln for j in tree.joints if tree.independent(j) == joint for s in tree.subtree_joints(j)
             for ln in tree.body_links(tree.joints[s].child_link)}
    idx = [hand.kinematics.link_index(n) for n in links]
    with torch.no_grad():
        pts, _ = hand.surface.world(hand.kinematics.forward(torch.as_tensor(q[None], dtype=torch.float32)))
    sel = np.isin(hand.surface.link_index, idx)
    return float(np.linalg.norm(pts[0].numpy()[sel] - target, axis=1).mean())


@pytest.mark.parametrize('name', ['barrett_like', 'allegro_like', 'shadow_like'])
def test_a_step_along_the_closing_direction_brings_moved_links_closer(name):
    hand = _hand(name)
    rng = np.random.default_rng(0)
    target = grasp_centre(hand)
    for _ in range(3):
        q = hand.expand_mimic(rng.uniform(hand.lower, hand.upper))
        dirs = closing_directions(hand, q, target)
        for i, n in enumerate(hand.joint_names):
            if dirs[i] == 0 or hand.tree.joints[n].is_mimic:
                continue
            step = q.copy()
            step[i] += 0.02 * dirs[i]
            step = hand.expand_mimic(step)
            assert _mean_distance(hand, step, target, n) < _mean_distance(hand, q, target, n), n


def test_wrist_joints_are_held_and_finger_joints_close():
    hand = _hand('shadow_like')
    held = multi_finger_joints(hand)
    assert {'wr_j1', 'wr_j2'} <= held
    assert not held & set(hand.mapping.fingers['index'])
    dirs = dict(zip(hand.joint_names, closing_directions(hand)))
    assert dirs['wr_j1'] == 0 and dirs['wr_j2'] == 0
    flexion = [j for f in ('index', 'middle', 'ring') for j in hand.mapping.fingers[f][1:]]
    assert all(dirs[j] != 0 for j in flexion)


def test_batched_directions_match_single_calls():
    hand = _hand('allegro_like')
    rng = np.random.default_rng(1)
    q = hand.expand_mimic(rng.uniform(hand.lower, hand.upper, size=(4, len(hand.joint_names))))
    targets = rng.normal(scale=0.05, size=(4, 3)) + grasp_centre(hand)
    batch = closing_directions(hand, q, targets)
    for b in range(4):
        np.testing.assert_array_equal(batch[b], closing_directions(hand, q[b], targets[b]))


def test_mimic_followers_take_their_masters_direction():
    hand = _hand('barrett_like')
    mimic = [n for n in hand.joint_names if hand.tree.joints[n].is_mimic]
    assert mimic, 'barrett_like couples its spread joints'
    dirs = dict(zip(hand.joint_names, closing_directions(hand)))
    for n in mimic:
        j = hand.tree.joints[n]
        assert dirs[n] == dirs[hand.tree.independent(n)] * np.sign(j.mimic_multiplier)


def test_override_wins_and_unknown_joints_are_rejected():
    hand = _hand('allegro_like')
    base = dict(zip(hand.joint_names, closing_directions(hand)))
    j = hand.mapping.fingers['index'][1]
    flipped = dict(zip(hand.joint_names, closing_directions(hand, override={j: -base[j], 'index_j0': 'hold'})))
    assert flipped[j] == -base[j] and flipped['index_j0'] == 0
    assert closing_directions(hand, override={j: 'lower'})[hand.joint_names.index(j)] == -1
    with pytest.raises(KeyError):
        closing_directions(hand, override={'no_such_joint': 1})
    with pytest.raises(ValueError):
        closing_directions(hand, override={j: 'sideways'})
