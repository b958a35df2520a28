"""The planning package: planners by name, and one pre-grasp rule shared with the verifier's controller."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, VerifierConfig, make_object
from unimorph_grasp_ros.physics.parts_builder import build_parts
from unimorph_grasp_ros.physics.task_builder import make_tasks
from unimorph_grasp_ros.planning import available_planners, make_planner, planner_class
from unimorph_grasp_ros.planning.pregrasp import object_in_root_frames, pre_grasp

pytestmark = pytest.mark.integration


def test_planners_by_name():
    assert 'optimization' in available_planners()
    assert planner_class('optimization').name == 'optimization'
    assert make_planner('optimization', steps=3).config.steps == 3
    with pytest.raises(ValueError, match='optimization'):  # the message lists what exists
        planner_class('no_such_planner')


@pytest.mark.parametrize('name', EMBEDDED_HANDS)
def test_pre_grasp_is_the_verifiers_outer_pose(name):
    """What a planner returns as the approach posture is what the verifier's controller opens the hand to."""
    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    obj = make_object(trimesh.creation.box(extents=(0.05, 0.04, 0.03)))
    rng = np.random.default_rng(0)
    q = hand.expand_mimic(rng.uniform(hand.lower, hand.upper, size=(4, len(hand.joint_names))))
    R = Rotation.random(4, random_state=1).as_matrix()
    position = rng.normal(scale=0.05, size=(4, 3))
    cfg = VerifierConfig.paper()
    tasks = make_tasks(hand, build_parts(hand, cfg), obj,
                       [GraspCandidate(p, Rotation.from_matrix(r).as_quat(), j) for p, r, j in zip(position, R, q)],
                       cfg)
    pre = pre_grasp(hand, q, object_in_root_frames(position, R, obj.com))
    np.testing.assert_allclose(pre, np.stack([t.q_outer for t in tasks]), atol=1e-9)
    assert np.all(pre >= hand.lower - 1e-9) and np.all(pre <= hand.upper + 1e-9)


def test_cloud_normals_are_estimated_once_per_cloud_and_handed_out_as_copies():
    """Every part of an anytime search asks for the same cloud's normals: the cache must give what a fresh
    estimate gives (subsampled clouds per seed), and writing into the normals handed out must not change the cache."""
    from unimorph_grasp_ros.clouds.normals import estimate_normals
    from unimorph_grasp_ros.planning import optimization

    rng = np.random.default_rng(3)
    d = rng.normal(size=(600, 3))
    cloud = 0.04 * d / np.linalg.norm(d, axis=1, keepdims=True)
    for orientation in ('centroid', 'visibility'):
        p, n = optimization.cloud_points_normals(cloud, 2048, 1, orientation)
        assert np.array_equal(p, cloud) and np.array_equal(n, estimate_normals(cloud, orientation=orientation))
        n[:] = 0.0  # a caller writing into its normals must not change the cached ones
        p2, n2 = optimization.cloud_points_normals(cloud, 2048, 1, orientation)
        assert np.array_equal(p2, cloud) and np.array_equal(n2, estimate_normals(cloud, orientation=orientation))
        for seed in (4, 5):
            sub = cloud[np.random.default_rng(seed).choice(len(cloud), 200, replace=False)]
            p, n = optimization.cloud_points_normals(cloud, 200, seed, orientation)
            assert np.array_equal(p, sub) and np.array_equal(n, estimate_normals(sub, orientation=orientation))
    assert len(optimization.CLOUDS) <= 2


def test_the_object_field_started_early_is_the_one_the_planner_waits_for():
    from unimorph_grasp_ros.planning import optimization

    rng = np.random.default_rng(4)
    d = rng.normal(size=(400, 3))
    cloud = 0.03 * d / np.linalg.norm(d, axis=1, keepdims=True)
    pts, nrm = optimization.cloud_points_normals(cloud, 2048, 0)
    key, future = optimization.start_object_field(pts, nrm)
    assert optimization.start_object_field(pts, nrm) == (key, future)  # under way or built: not started twice
    assert optimization.object_field(pts, nrm) is future.result()


def test_both_planners_propose_finite_grasps_for_a_hand_written_with_huge_limits():
    """A URDF that writes "unlimited" as +-1e30 (found by the hand fuzzer: the diffusion planner decoded infinite
    joints): with the limits clipped to finite spans (test_morphology.py), both planners propose finite grasps."""
    import re

    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    text = (embedded_hands_dir() / 'barrett_like.urdf').read_text()
    hand = load_hand(re.sub(r'lower="[^"]*" upper="[^"]*"', 'lower="-1e30" upper="1e30"', text, count=2))
    assert hand.upper.max() == pytest.approx(2 * np.pi)
    cloud = sample_cloud(scaled_mesh('pb_duck', 0.08), 1024, seed=0)[0].astype(np.float64)
    for name in ('diffusion', 'optimization'):
        grasps = make_planner(name).propose(hand, cloud, 4, seed=1)
        assert grasps and all(np.isfinite(g.joints).all() and np.isfinite(g.position).all() for g in grasps), name
