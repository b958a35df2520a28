"""Antipodal starts for two-finger hands (synthesis.antipodal): the pairs satisfy the friction-cone condition, the
jaws are placed across them (inside an approach cone and above a support plane when asked), the optimizer holds
those wrists while the jaws close, and the resulting parallel-jaw proposals pass the force test in pybullet."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.rotations import matrix_to_rot6d
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.synthesis.antipodal import antipodal_pairs, antipodal_poses, open_posture, pad_frame
from unimorph_grasp_ros.synthesis.energy import ObjectField, hand_state, self_penetration
from unimorph_grasp_ros.synthesis.handinfo import hand_info
from unimorph_grasp_ros.synthesis.optimizer import OptimizerConfig, optimize

pytestmark = pytest.mark.integration


def _info(name: str):
    return hand_info(load_hand(embedded_hands_dir() / f'{name}.urdf'))


def _box_cloud(extents, n=1500, seed=0):
    mesh = trimesh.creation.box(extents=extents)
    pts, face = trimesh.sample.sample_surface(mesh, n, seed=seed)
    return np.asarray(pts), np.asarray(mesh.face_normals[face])


def test_pairs_lie_in_both_friction_cones():
    pts, nrm = _box_cloud((0.05, 0.03, 0.08))
    pairs = antipodal_pairs(pts, nrm, max_width=0.06, rng=np.random.default_rng(0), friction_deg=15.0)
    assert len(pairs) > 50
    u = pts[pairs[:, 1]] - pts[pairs[:, 0]]
    width = np.linalg.norm(u, axis=1)
    u /= width[:, None]
    c = np.cos(np.radians(15.0))
    assert (width <= 0.06 + 1e-9).all()
    assert ((-u * nrm[pairs[:, 0]]).sum(1) >= c - 1e-9).all() and ((u * nrm[pairs[:, 1]]).sum(1) >= c - 1e-9).all()
    # a box side is 5 or 3 cm; only those (not the 8 cm one) fit a 6 cm opening
    assert np.allclose(np.sort(np.round(width, 3))[[0, -1]], [0.03, 0.05], atol=2e-3)


def test_no_pairs_when_the_object_is_wider_than_the_jaws():
    pts, nrm = _box_cloud((0.12, 0.12, 0.12))
    assert len(antipodal_pairs(pts, nrm, max_width=0.08, rng=np.random.default_rng(0))) == 0
    info = _info('parallel_jaw_like')
    R, t, ok = antipodal_poses(info, pts, nrm, 8, np.random.default_rng(0))
    assert not ok.any()


@pytest.mark.parametrize('name', ['parallel_jaw_like', 'two_finger_like'])
def test_jaws_are_placed_across_a_pair(name):
    info = _info(name)
    pts, nrm = _box_cloud((0.04, 0.06, 0.07))
    R, t, ok = antipodal_poses(info, pts, nrm, 16, np.random.default_rng(1))
    assert ok.all()
    opened = open_posture(info)
    pads = pad_frame(info, opened)
    axis = np.einsum('nij,j->ni', R, pads.axis)
    # the closing axis runs between opposite faces: along a box axis, within the friction cone
    assert (np.abs(axis).max(1) > np.cos(np.radians(15.0)) - 1e-6).all()
    # the palm stays out of the box: none of its points is inside beyond a millimetre
    palm = (info.pen.group == info.hand.tree.link_body[info.hand.mapping.palm_link]).numpy()
    surface = np.einsum('nij,pj->npi', R, pads.surface[palm]) + t[:, None]
    inside = (np.abs(surface) < np.array([0.02, 0.03, 0.035]) - 1e-3).all(-1)
    assert not inside.any()


def test_faces_and_plane_are_respected():
    info = _info('parallel_jaw_like')
    pts, nrm = _box_cloud((0.04, 0.05, 0.06))
    pts[:, 2] += 0.03  # standing on z = 0
    faces = np.tile([0.0, 0.0, -1.0], (12, 1))  # from straight above
    plane = (np.array([0.0, 0.0, 1.0]), 0.0, 0.005)
    R, t, ok = antipodal_poses(info, pts, nrm, 12, np.random.default_rng(2), faces=faces, plane=plane)
    assert ok.all()
    approach = np.einsum('nij,j->ni', R, info.approach_axis)
    # kept up to the hand's own skew between its approach and closing axes (2 deg for this gripper)
    assert (approach @ np.array([0.0, 0.0, -1.0]) > np.cos(np.radians(3.0))).all()
    surface = np.einsum('nij,pj->npi', R, pad_frame(info, open_posture(info)).surface) + t[:, None]
    assert surface[..., 2].min() >= 0.0025 - 1e-9


def test_optimizer_holds_antipodal_wrists_and_closes_the_jaws():
    info = _info('parallel_jaw_like')
    pts, nrm = _box_cloud((0.04, 0.05, 0.06))
    field = ObjectField.from_cloud(pts, nrm, resolution=32)
    cfg = OptimizerConfig()
    a = optimize(info, field, 8, 3, cfg)
    b = optimize(info, field, 8, 3, OptimizerConfig(steps=0))  # the starts themselves
    assert np.allclose(a.position, b.position, atol=1e-6) and np.allclose(a.rotation, b.rotation, atol=1e-5)
    assert (a.joints[:, 0] < b.joints[:, 0] - 1e-3).all()  # the jaws moved in from open
    assert (a.contact < cfg.max_contact).all() and np.median(a.contact) < 0.008


def test_parallel_jaw_proposals_hold_a_cylinder():
    """Measured: 32 of 32 on cyl_10 (docs/scenes.md); the random starts managed 4-6 of 16."""
    info = _info('parallel_jaw_like')
    mesh = trimesh.creation.cylinder(radius=0.025, height=0.06, sections=48)
    pts, face = trimesh.sample.sample_surface(mesh, 2048, seed=0)
    field = ObjectField.from_cloud(np.asarray(pts), np.asarray(mesh.face_normals[face]))
    c = optimize(info, field, 12, 5, OptimizerConfig())
    cands = [GraspCandidate(c.position[i], c.quaternion[i], c.joints[i]) for i in range(len(c))]
    with Verifier(info.hand, make_object(mesh), VerifierConfig.paper()) as v:
        ok = sum(r.success for r in v.verify(cands))
    assert ok >= 8, f'{ok} of 12 verified'


def test_a_gripper_palm_is_not_inside_itself():
    """The palm of a parallel-jaw gripper has no non-adjacent body: it found its own points as "other" bodies and
    read 4.8 mm of self-penetration at every posture, so every proposal was implausible."""
    info = _info('parallel_jaw_like')
    r6 = matrix_to_rot6d(torch.eye(3)[None])
    depth = {q: float(self_penetration(info, hand_state(info, torch.zeros(1, 3), r6, torch.tensor([[q]])),
                                       torch.arange(len(info.pen.points)))[1]) for q in (0.0, 0.02, 0.04, -0.004)}
    assert depth[0.0] == depth[0.02] == depth[0.04] == 0.0
    assert depth[-0.004] > 0.002  # the jaws pushed through each other (beyond the limit) still count


def test_a_passed_deadline_costs_no_optimizer_step():
    """The fuzzer's tiny-timeout requests with 8192 samples were answered 2.2-4.3 s late on a loaded machine: the
    step loop asked the deadline only after a step (256 candidates: about a second each, loaded), and the planner
    optimized on a cached field after its deadline. Now the loop asks before each step, the planner returns none."""
    import time

    from unimorph_grasp_ros.planning.optimization import OptimizationPlanner

    info = _info('barrett_like')
    pts, nrm = _box_cloud((0.05, 0.05, 0.07))
    field = ObjectField.from_cloud(pts, nrm, resolution=24)
    late = optimize(info, field, 6, 1, OptimizerConfig(), deadline=time.monotonic() - 1.0)
    start = optimize(info, field, 6, 1, OptimizerConfig(steps=0))
    assert np.allclose(late.position, start.position) and np.allclose(late.joints, start.joints)
    planner = OptimizationPlanner()
    cloud = np.hstack([pts, nrm])
    assert planner.propose(info.hand, cloud, 64, 1, deadline=time.monotonic() + 600.0)  # builds the field
    assert planner.propose(info.hand, cloud, 64, 1, deadline=time.monotonic() - 1.0) == []  # cached field, too late
