"""Training hands in random root frames: a copy drawn for a grasp is the same hand in the same place (every link
where the original's is), its frame is visible to the morphology encoder, copies are seeded, and exports carry
the training hands' frame, which the diffusion planner then uses instead of the shipped network's constants."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch

from unimorph_grasp_ros.model.checkpoint import SPREAD_TOLERANCE, TRAINING_APPROACH, TRAINING_SPREAD, load_model
from unimorph_grasp_ros.model.pose import decode, world_position
from unimorph_grasp_ros.morphology.rerooting import FRAME_LINK
from unimorph_grasp_ros.planning.diffusion import DiffusionPlanner
from unimorph_grasp_ros.training.batches import ObjectGroupedSampler
from unimorph_grasp_ros.training.root_variants import random_rotations, training_frame, with_root_variants
from unimorph_grasp_ros.training.train import TrainConfig, Trainer
from unimorph_harness.paths import REPO
from unimorph_harness.training_sets import SMALL, tiny_set

pytestmark = pytest.mark.integration


def _world_links(hand, position, rotation, q):
    """(L, 3) world positions of the hand's links for a root pose and its joints."""
    T = hand.kinematics.forward(torch.as_tensor(q[None], dtype=torch.float32))[0].double().numpy()
    return {n: rotation @ T[i, :3, 3] + position for i, n in enumerate(hand.kinematics.link_names)}


def test_random_rotations_stay_within_the_angle_and_are_seeded():
    R = random_rotations(200, math.radians(40), np.random.default_rng(0))
    angles = np.degrees(np.arccos(np.clip((np.trace(R, axis1=1, axis2=2) - 1) / 2, -1, 1)))
    assert angles.max() <= 40 + 1e-6 and angles.max() > 35 and angles.min() < 5
    assert np.allclose(np.einsum('nij,nkj->nik', R, R), np.eye(3), atol=1e-9)
    assert np.array_equal(R, random_rotations(200, math.radians(40), np.random.default_rng(0)))


def test_a_drawn_copy_puts_every_link_where_the_original_grasp_has_it():
    data = tiny_set(8)
    varied = with_root_variants(data, 2, math.radians(90), seed=3)
    assert len(varied.hands) == 3 * len(data.hands) and len(varied) == len(data)
    for h, copies in enumerate(varied.root_variants):
        for k, _ in copies:
            copy = varied.hands[k]
            assert copy.tree.root_link == FRAME_LINK and copy.joint_names == data.hands[h].joint_names
            assert not np.allclose(copy.graph.features, data.hands[h].graph.features)  # the encoder sees the frame
    again = with_root_variants(data, 2, math.radians(90), seed=3)
    assert all(np.array_equal(a[1], b[1]) for ca, cb in zip(varied.root_variants, again.root_variants)
               for a, b in zip(ca, cb))

    plain = ObjectGroupedSampler(varied, 2, 4, SMALL.num_points, seed=5)(_encoder())
    turned = ObjectGroupedSampler(varied, 2, 4, SMALL.num_points, seed=5, variant_share=1.0)(_encoder())
    assert (plain.hand_idx < len(data.hands)).all() and (turned.hand_idx >= len(data.hands)).all()
    # the same grasps in the same order (a copy is drawn after the grasps, once per hand of the batch)
    centre = torch.zeros(3)
    for i in range(len(plain.hand_idx)):
        h, k = int(plain.hand_idx[i]), int(turned.hand_idx[i])
        R = dict(varied.root_variants[h])[k]
        assert np.allclose(turned.rotation[i].double().numpy(), plain.rotation[i].double().numpy() @ R.T, atol=1e-5)
        poses = []
        for b, hand in ((plain, varied.hands[h]), (turned, varied.hands[k])):
            t_prime, q24 = decode(b.x0[i:i + 1], b.mask[i:i + 1], b.lower[i:i + 1], b.upper[i:i + 1])
            p = world_position(t_prime[0], centre, b.rotation[i]).double().numpy()
            poses.append(_world_links(hand, p, b.rotation[i].double().numpy(),
                                      hand.canonical_to_joints(q24[0].numpy())))
        assert poses[0].keys() <= poses[1].keys()
        assert all(np.allclose(poses[0][n], poses[1][n], atol=1e-4) for n in poses[0])


def _encoder():
    """The sampler asks the point encoder only for its FPS/kNN indices."""
    from unimorph_grasp_ros.model.network import UniMorphGrasp
    return UniMorphGrasp(SMALL).point_encoder


def test_a_re_rooted_hand_can_be_re_rooted_again():
    from scipy.spatial.transform import Rotation

    from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
    from unimorph_grasp_ros.morphology.rerooting import rerooted
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    R1, R2 = (Rotation.from_euler('xyz', a).as_matrix() for a in ([0.4, 0.0, 0.2], [0.0, -0.7, 0.1]))
    twice = rerooted(rerooted(hand, R1), R2)
    assert twice.tree.root_link == f'{FRAME_LINK}_2' and twice.joint_names == hand.joint_names
    q = torch.zeros(1, len(hand.joint_names))
    a, b = hand.kinematics.forward(q)[0].double().numpy(), twice.kinematics.forward(q)[0].double().numpy()
    names = twice.kinematics.link_names
    for i, n in enumerate(hand.kinematics.link_names):  # the old root sits at R2 R1 in the newest root's frame
        assert np.allclose(R2 @ R1 @ a[i, :3, 3], b[names.index(n), :3, 3], atol=1e-6)


def test_exports_carry_the_training_frame_and_the_planner_uses_it(tmp_path):
    """Exports carry the training hands' frame, with and without their turned copies; the planner re-roots a hand
    that faces outside the hands' own frames (re-rooting outside the copies' 103 degrees re-rooted nothing, and
    outside the own 37 degrees the shipped weights verify the real Allegro 46 -> 68 %, docs/evaluation.md)."""
    data = tiny_set(8)
    trainer = Trainer(data, tmp_path / 'run', SMALL, TrainConfig(steps=1, objects_per_batch=2, grasps_per_object=4,
                                                                 root_variants=2, root_max_angle=120.0))
    assert len(trainer.data.hands) == 3 * len(data.hands) and len(trainer.geometry) == len(trainer.data.hands)
    trainer.fit(progress=False)
    path = trainer.export(tmp_path / 'w.pt')
    frame = load_model(path).meta['training_frame']
    own = training_frame(data.hands)
    assert frame == training_frame(trainer.data.hands, len(data.hands)) and frame['hands'] == 6
    assert frame['own_spread'] == own['spread'] and frame['own_approach'] == own['approach']
    assert frame['spread'] > frame['own_spread']  # turned copies widen it
    planner = DiffusionPlanner(checkpoint=path, steps=2, refine_steps=0)
    assert np.allclose(planner.align_target, own['approach'])
    assert planner.align_spread == pytest.approx(own['spread'] + SPREAD_TOLERANCE)
    shipped = DiffusionPlanner(steps=2, refine_steps=0)  # trained with root variants: its own hands
    frame = load_model().meta['training_frame']
    assert shipped.align_spread == pytest.approx(frame['own_spread'] + SPREAD_TOLERANCE)
    assert frame['own_spread'] < math.radians(40) < math.pi / 2 < frame['spread']
    assert np.allclose(shipped.align_target, TRAINING_APPROACH)  # the same 33 hands as the step-6000 weights
    # the step-6000 weights predate the meta: the constants
    old = DiffusionPlanner(checkpoint=REPO / 'data' / 'checkpoints' / 'unimorph_v2_step6000.pt', steps=2,
                           refine_steps=0)
    assert np.array_equal(old.align_target, TRAINING_APPROACH) and old.align_spread == TRAINING_SPREAD
