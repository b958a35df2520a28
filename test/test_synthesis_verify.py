"""Synthesized grasps verify in simulation: each embedded hand on a primitive, and the planner on a point cloud."""

from __future__ import annotations

import numpy as np
import pytest

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.planning import available_planners, make_planner
from unimorph_grasp_ros.synthesis import EngineConfig, OptimizerConfig, synthesize_object
from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

pytestmark = pytest.mark.integration

FAST = EngineConfig(candidates=24, grasps_per_object=1, optimizer=OptimizerConfig(steps=120))


@pytest.mark.parametrize('name', ['barrett_like', 'allegro_like', 'shadow_like'])
def test_synthesized_grasp_of_a_primitive_verifies(name):
    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    res = synthesize_object(hand, 'cyl_03', seed=0, cfg=FAST)
    assert res.verified >= 1, f'{name}: none of {res.plausible} plausible candidates verified'
    rec = res.records
    assert rec['joints'].shape == (res.verified, len(hand.joint_names))
    assert np.all(rec['displacement'] <= 0.02) and np.all(rec['penetration'] <= 0.005)
    # the canonical pose round-trips to the hand's own joints
    np.testing.assert_allclose(hand.canonical_to_joints(rec['angles'].astype(float)), rec['joints'], atol=1e-5)


def test_optimization_planner_plans_verified_grasps_from_a_cloud():
    from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings

    assert 'optimization' in available_planners()
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    pts, _ = sample_cloud(scaled_mesh('box_05', 0.09), 2048, seed=0)
    cloud = pts + np.array([0.3, -0.1, 0.2], dtype=np.float32)  # the cloud's frame is not the object's centre
    svc = GraspService(lambda name: make_planner(name, steps=120))
    try:
        assert svc.set_description((embedded_hands_dir() / 'barrett_like.urdf').read_text(), HandOptions()).loaded
        job = svc.begin()
        with job:
            out = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=2, num_samples=24, seed=1, planner='optimization',
                                             verifier_profile='paper'), Settings(part_size=0))
    finally:
        svc.close()
    assert out.status.name == 'SUCCESS' and out.num_candidates == 24 and out.num_verified >= 2, out.message
    g = out.grasps[0].grasp
    assert g.verified and g.joints.shape == (len(hand.joint_names),) and g.pre_grasp.shape == g.joints.shape
    assert np.linalg.norm(g.position - cloud.mean(0)) < 0.3  # placed at the cloud, in its frame
    assert np.all(g.pre_grasp >= hand.lower - 1e-6) and np.all(g.pre_grasp <= hand.upper + 1e-6)
