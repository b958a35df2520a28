"""The diffusion planner: rotation proposals (uniform, approach cone), ranking by contact, refinement, guidance,
and the device check. Run on a tiny untrained export, so the test checks plumbing and geometry, not quality."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.planning.diffusion import (
    PURE_GUIDANCE,
    PURE_STEPS,
    REFINED_STEPS,
    DiffusionPlanner,
    contact_gap,
)
from unimorph_grasp_ros.planning.wrist_rotations import ApproachCone, rotation_proposals, uniform_rotations
from unimorph_grasp_ros.synthesis.handinfo import hand_info
from unimorph_grasp_ros.training.train import TrainConfig, Trainer
from unimorph_harness.training_sets import SMALL, tiny_set

pytestmark = pytest.mark.integration


@pytest.fixture(scope='module')
def tiny_checkpoint(tmp_path_factory):
    d = tmp_path_factory.mktemp('ck')
    trainer = Trainer(tiny_set(), d / 'run', SMALL, TrainConfig(steps=1, objects_per_batch=2, grasps_per_object=2))
    return trainer.export(d / 'w.pt')


def test_rotation_proposals_are_rotations_and_respect_the_cone():
    rng = np.random.default_rng(0)
    R = uniform_rotations(256, rng)
    assert np.allclose(R @ R.transpose(0, 2, 1), np.eye(3), atol=1e-9) and np.allclose(np.linalg.det(R), 1)
    assert abs(R[:, :, 0].mean(0)).max() < 0.15  # spread over the sphere
    hand_axis = np.array([0.0, 0.3, 0.95])
    hand_axis /= np.linalg.norm(hand_axis)
    cone = ApproachCone(np.array([0.0, 0.0, -1.0]), 0.4)
    Rc = rotation_proposals(256, rng, hand_axis, cone)
    assert np.allclose(np.linalg.det(Rc), 1)
    faces = Rc @ hand_axis
    assert cone.contains(faces).all()
    assert np.arccos(np.clip(faces @ cone.axis, -1, 1)).max() > 0.3  # fills the cone, not just its axis
    with pytest.raises(ValueError, match='approach axis'):
        rotation_proposals(4, rng, None, cone)


def test_planner_ranks_touching_first_and_honours_the_cone(tiny_checkpoint):
    obj = torch.rand(1, 200, 3) * 0.05
    gap = contact_gap(torch.cat([obj[:, :16] + 0.002, obj[:, :16] + 0.3]), obj.expand(2, -1, -1))
    assert gap[0] < 0.004 < 0.25 < gap[1]

    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0] + 0.3
    planner = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=4, refine_steps=0)
    plain = planner.propose(hand, cloud, 6, seed=0)
    assert len(plain) == 6 and all(np.isfinite(g.metrics['gap']) for g in plain)
    scores = [g.score for g in plain]
    assert scores == sorted(scores, reverse=True) and all(-s >= g.metrics['gap'] for s, g in zip(scores, plain))
    again = planner.propose(hand, cloud, 6, seed=0)
    assert all(np.allclose(a.position, b.position) for a, b in zip(plain, again))  # seeded
    for g in plain:
        assert np.all(g.joints >= hand.lower - 1e-6) and np.all(g.joints <= hand.upper + 1e-6)
    cone = ApproachCone(np.array([1.0, 0.0, 0.0]), 0.3)
    coned = planner.propose(hand, cloud, 8, seed=1, approach=cone)
    R = Rotation.from_quat([g.quaternion for g in coned]).as_matrix()
    assert cone.contains(R @ hand_info(hand).approach_axis).all()


def test_refinement_and_guidance_run_and_cuda_is_checked(tiny_checkpoint):
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    refined = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=4, refine_steps=5).propose(hand, cloud, 6, seed=0)
    assert len(refined) == 6 and {'energy', 'plausible'} <= set(refined[0].metrics)
    guided = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=4, refine_steps=0, guidance=50.0).propose(
        hand, cloud, 4, seed=0)
    plain = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=4, refine_steps=0, guidance=0.0).propose(
        hand, cloud, 4, seed=0)
    assert not np.allclose(sorted(g.score for g in guided), sorted(g.score for g in plain))
    # guidance by default only where it was measured to pay: pure sampling
    assert DiffusionPlanner(checkpoint=tiny_checkpoint, refine_steps=0).guidance == PURE_GUIDANCE
    assert DiffusionPlanner(checkpoint=tiny_checkpoint, refine_steps=5).guidance == 0.0
    assert DiffusionPlanner(checkpoint=tiny_checkpoint, refine_steps=0, guidance=0).guidance == 0.0
    # the paper's 20 DDIM steps for pure sampling, fewer before refinement (measured level there, and faster)
    assert DiffusionPlanner(checkpoint=tiny_checkpoint, refine_steps=0).steps == PURE_STEPS
    assert DiffusionPlanner(checkpoint=tiny_checkpoint, refine_steps=5).steps == REFINED_STEPS < PURE_STEPS
    assert DiffusionPlanner(checkpoint=tiny_checkpoint, refine_steps=5, steps=7).steps == 7
    with pytest.raises(ValueError, match='sampler'):
        DiffusionPlanner(checkpoint=tiny_checkpoint, sampler='euler')
    if not torch.cuda.is_available():  # the node's `device` parameter: a clear error, not a silent CPU fallback
        with pytest.raises(ValueError, match='no CUDA device'):
            DiffusionPlanner(checkpoint=tiny_checkpoint, device='cuda')


def test_a_support_plane_keeps_approaches_off_the_table(tiny_checkpoint):
    from unimorph_grasp_ros.planning.diffusion import PLANE_CONE
    from unimorph_grasp_ros.planning.scene import SupportPlane
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    plane = SupportPlane(np.array([0.0, 0.0, 1.0]), 0.04)  # the table under the box, z = -0.04
    grasps = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=3, refine_steps=0).propose(hand, cloud, 12, seed=2,
                                                                          support_plane=plane)
    R = Rotation.from_quat([g.quaternion for g in grasps]).as_matrix()
    down = (R @ hand_info(hand).approach_axis) @ np.array([0.0, 0.0, -1.0])
    assert np.all(down >= np.cos(PLANE_CONE) - 1e-6)


def test_denoising_stops_at_the_deadline(tiny_checkpoint):
    """The sampling loop asks the deadline after every denoiser pass (the fuzzer found a cancelled 8192-sample goal
    answered 5 s after its cancel): a passed deadline ends it after one pass and proposes nothing."""
    import time

    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    planner = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=50, refine_steps=0)
    t0 = time.monotonic()
    assert planner.propose(hand, cloud, 8, seed=0, deadline=time.monotonic() - 1.0) == []
    one_pass = time.monotonic() - t0
    full = planner.propose(hand, cloud, 8, seed=0, deadline=time.monotonic() + 600.0)
    assert len(full) == 8 and one_pass < 0.5 * (time.monotonic() - t0 - one_pass)


def test_sampling_can_start_from_the_optimizers_hands(tiny_checkpoint):
    """init_t > 0 noises the optimization planner's starting hands (palm toward the object) to that level and
    denoises from there: at init_t = 1 the proposals are those hands (to the noise of one step), while pure
    sampling from this barely trained network lands anywhere."""
    from unimorph_grasp_ros.planning.optimization import object_field
    from unimorph_grasp_ros.synthesis.optimizer import OptimizerConfig, initial_poses

    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    with pytest.raises(ValueError, match='init_t'):
        DiffusionPlanner(checkpoint=tiny_checkpoint, init_t=100)

    def offsets(init_t: int) -> np.ndarray:
        grasps = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=10, refine_steps=0, guidance=0,
                                  init_t=init_t).propose(hand, cloud, 8, seed=3)
        assert len(grasps) == 8
        for g in grasps:
            assert np.all(g.joints >= hand.lower - 1e-6) and np.all(g.joints <= hand.upper + 1e-6)
        R = Rotation.from_quat([g.quaternion for g in grasps]).as_matrix()
        field = object_field(cloud, np.zeros_like(cloud) + [0.0, 0.0, 1.0])
        start, _, _ = initial_poses(hand_info(hand), field, 8, OptimizerConfig(), torch.Generator().manual_seed(0),
                                    R)
        # the same rotations give the same palm placement along them whatever the stand-off drawn: compare the
        # wrist's offset from that placement's line (the stand-off is along d = -R a)
        d = -(R @ hand_info(hand).approach_axis)
        rel = np.array([g.position for g in grasps]) - start.double().numpy()
        return np.linalg.norm(rel - (rel * d).sum(1, keepdims=True) * d, axis=1)
    near = offsets(1)  # measured 1.5-9 mm: one step's noise (2.5 mm per axis at t = 1) and the untrained output
    assert np.median(near) < 0.01 and near.max() < 0.02
    assert np.median(offsets(0)) > 0.05  # measured 0.12 m


def test_a_re_rooted_hands_poses_come_back_for_the_urdfs_root(tiny_checkpoint):
    """align_approach: a hand turned onto the training hands' mean is planned re-rooted and its wrist comes back
    as the URDF root's, so a cone stated for the real palm still holds; a hand inside the spread is planned as
    it is (the same proposals as without alignment)."""
    hand = load_hand(embedded_hands_dir() / 'allegro_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    cone = ApproachCone(np.array([0.0, 1.0, 0.0]), 0.3)
    turned = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=3, refine_steps=0, align_spread=0.0).propose(
        hand, cloud, 8, seed=0, approach=cone)
    assert len(turned) == 8 and all(len(g.joints) == len(hand.joint_names) for g in turned)
    R = Rotation.from_quat([g.quaternion for g in turned]).as_matrix()
    assert cone.contains(R @ hand_info(hand).approach_axis).all()
    kept, plain = (DiffusionPlanner(checkpoint=tiny_checkpoint, steps=3, refine_steps=0, align_approach=a).propose(
        hand, cloud, 8, seed=0) for a in (True, False))
    assert all(np.array_equal(k.position, p.position) and np.array_equal(k.quaternion, p.quaternion)
               for k, p in zip(kept, plain))


def test_proposing_caps_torchs_threads_and_restores_them(tiny_checkpoint, monkeypatch):
    """In the node a part is proposed beside the verifier's workers: torch's pool is capped while proposing."""
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    planner = DiffusionPlanner(checkpoint=tiny_checkpoint, steps=2, refine_steps=0)
    seen = []
    inner = planner._propose
    monkeypatch.setattr(planner, '_propose', lambda *a, **kw: (seen.append(torch.get_num_threads()),
                                                               inner(*a, **kw))[1])
    before = torch.get_num_threads()
    torch.set_num_threads(2)
    try:
        assert len(planner.propose(hand, cloud, 4, seed=0)) == 4
        assert seen == [1] and torch.get_num_threads() == 2
        planner.threads = 0  # torch's own setting
        planner.propose(hand, cloud, 4, seed=0)
        assert seen[-1] == 2
    finally:
        torch.set_num_threads(before)
