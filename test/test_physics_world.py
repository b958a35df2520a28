"""The simulated hand matches the hand model: split into static part + finger chains without moving any link,
light inertials that pybullet actually uses, held joints frozen, object frame kept."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import VerifierConfig, make_object
from unimorph_grasp_ros.physics.parts_builder import build_parts
from unimorph_grasp_ros.physics.sim.bullet import pb
from unimorph_grasp_ros.physics.sim.world import World

pytestmark = pytest.mark.integration


@pytest.mark.parametrize('name', ['shadow_like', 'barrett_like'])
def test_split_world_reproduces_forward_kinematics(name):
    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    cfg = VerifierConfig.paper()
    parts = build_parts(hand, cfg)
    chained = [j for c in parts.chains for j in c.joints]
    assert sorted(chained + sorted(parts.held)) == sorted(hand.joint_names)  # every joint once
    assert len(parts.chains) == len(hand.mapping.fingers)
    obj = make_object(trimesh.creation.box(extents=(0.03, 0.03, 0.03)))
    world = World(parts, cfg, obj)
    world.reset_object()
    rng = np.random.default_rng(0)
    q = hand.expand_mimic(rng.uniform(hand.lower, hand.upper))
    wrist = np.eye(4)
    wrist[:3, :3] = Rotation.from_rotvec((0.3, -0.2, 0.5)).as_matrix()
    wrist[:3, 3] = (0.1, -0.05, 0.2)
    with torch.no_grad():
        T = hand.kinematics.forward(torch.as_tensor(q[None], dtype=torch.float32))[0].double().numpy()
    idx = hand.kinematics.link_index
    world.place_hand(wrist, {s.link: T[idx(s.link)] for s in parts.statics},
                     {c.root_joint: T[idx(c.parent_link)] for c in parts.chains}, q)
    checked = 0
    for body in world.chains.values():
        for i, link in body.link_names.items():
            if i < 0:
                continue
            pos, quat = pb.getLinkState(body.uid, i, computeForwardKinematics=True, physicsClientId=world.client)[4:6]
            expect = wrist @ T[idx(link)]
            np.testing.assert_allclose(pos, expect[:3, 3], atol=1e-5, err_msg=link)
            np.testing.assert_allclose(Rotation.from_quat(quat).as_matrix(), expect[:3, :3], atol=1e-4, err_msg=link)
            mass, _, inertia = pb.getDynamicsInfo(body.uid, i, physicsClientId=world.client)[:3]
            assert cfg.hand_link_min_mass - 1e-9 <= mass <= cfg.hand_link_max_mass + 1e-9
            assert min(inertia) >= cfg.hand_link_min_inertia * (1 - 1e-6)
            checked += 1
    assert checked >= len(chained)
    np.testing.assert_allclose(world.joint_positions()[[hand.joint_names.index(j) for j in chained]],
                               q[[hand.joint_names.index(j) for j in chained]], atol=1e-9)
    world.close()


def test_object_frame_is_kept_with_an_offset_centre_of_mass():
    mesh = trimesh.creation.box(extents=(0.02, 0.03, 0.04))
    mesh.apply_translation((0.1, -0.02, 0.05))
    obj = make_object(mesh)
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    cfg = VerifierConfig.paper()
    world = World(build_parts(hand, cfg), cfg, obj)
    world.reset_object()
    pos, quat = world.object_pose()
    np.testing.assert_allclose(pos, 0.0, atol=1e-9)
    np.testing.assert_allclose(np.abs(quat), (0, 0, 0, 1), atol=1e-9)
    np.testing.assert_allclose(world.object_position(), (0.1, -0.02, 0.05), atol=1e-6)
    assert world.mass == pytest.approx(500 * 0.02 * 0.03 * 0.04)
    # nothing touches, nothing moves: gravity is off
    for _ in range(50):
        world.step()
    np.testing.assert_allclose(world.object_position(), (0.1, -0.02, 0.05), atol=1e-9)
    world.close()


def test_vendor_mesh_hulls_are_thinned(tmp_path, shared_hand):

    hand = load_hand(shared_hand('shadow_hand'))
    parts = build_parts(hand, VerifierConfig.paper())
    assert parts.meshes and all(len(h) <= 32 for _, hulls in parts.meshes for h in hulls)
    assert all('hull_' in c.urdf or '<mesh' not in c.urdf for c in parts.chains)
    unsimplified = build_parts(hand, VerifierConfig.paper(hand_hull_vertices=None))
    assert not unsimplified.meshes


def test_rest_reading_gives_the_object_points_joints_and_the_speed_test():
    """The settle tests' one read per period (world.rest_reading) against pybullet's own matrix and velocities."""
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    cfg = VerifierConfig.robust()
    world = World(build_parts(hand, cfg), cfg, make_object(trimesh.creation.box(extents=(0.03, 0.04, 0.05))))
    world.reset_object()
    c, uid = world.client, world.object_uid
    quat = Rotation.from_rotvec((0.4, -0.7, 1.1)).as_quat()
    pb.resetBasePositionAndOrientation(uid, (0.01, 0.02, -0.03), quat.tolist(), physicsClientId=c)
    q = np.linspace(0.1, 0.5, len(hand.joint_names))
    world.set_joints(q)
    rest, x = world.rest_reading(cfg.settle_speed, cfg.settle_joint_speed)
    R = np.asarray(pb.getMatrixFromQuaternion(quat.tolist())).reshape(3, 3)
    p = np.array([0.01, 0.02, -0.03])
    np.testing.assert_allclose(x[:9], np.concatenate([p, p + 0.05 * R[:, 0], p + 0.05 * R[:, 1]]), atol=1e-12)
    chained = [k for _, _, k in world.joint_slots]
    np.testing.assert_allclose(x[9:], q[chained], atol=1e-12)
    assert rest  # everything was just placed at rest
    pb.resetBaseVelocity(uid, (0, 0, 0), (0, 0, 2 * cfg.settle_speed / 0.05), physicsClientId=c)
    assert not world.rest_reading(cfg.settle_speed, cfg.settle_joint_speed)[0]  # spinning counts
    pb.resetBaseVelocity(uid, (0, 0, 0), (0, 0, 0), physicsClientId=c)
    body, idx, k = world.joint_slots[-1]
    pb.resetJointState(body.uid, idx, float(q[k]), 2 * cfg.settle_joint_speed, physicsClientId=c)
    assert not world.rest_reading(cfg.settle_speed, cfg.settle_joint_speed)[0]  # a moving finger counts
    world.close()


def test_a_run_gives_what_a_fresh_world_gives_whatever_ran_before():
    """Optimizer candidates on a test object where, before every run started from the state saved after loading the
    hand, candidate 22's third perturbed run ended 5 control periods earlier after candidate 4 or 11 had run
    (the solver's warm-start state of the joints survived the object's re-creation). Every run's record must equal
    the fresh world's, after another task and twice in a row."""
    from unimorph_grasp_ros.physics import GraspCandidate
    from unimorph_grasp_ros.physics.sim.protocol import run_task
    from unimorph_grasp_ros.physics.task_builder import make_tasks
    from unimorph_grasp_ros.planning import make_planner
    from unimorph_grasp_ros.synthesis.catalog import objects_in_split, sample_cloud, scaled_mesh

    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    cfg = VerifierConfig.robust()
    parts = build_parts(hand, cfg)
    oid = [o.object_id for o in objects_in_split('test')][1]
    cloud = sample_cloud(scaled_mesh(oid, 0.08), 2048, seed=1)[0].astype(np.float64)
    grasps = make_planner('optimization', steps=75).propose(hand, cloud, 32, 2)
    obj = make_object(cloud).for_worker()
    tasks = make_tasks(hand, parts, obj, [GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps], cfg)

    def record(world, task):
        return [(r.status, r.steps, r.displacement, r.grasp_joints) for r in run_task(world, task)]

    fresh = World(parts, cfg, obj)
    want = record(fresh, tasks[22])
    fresh.close()
    for before in (4, 11, 22):
        world = World(parts, cfg, obj)
        record(world, tasks[before])
        assert record(world, tasks[22]) == want, before
        world.close()


def test_a_variant_hand_loads_in_pybullet(tmp_path):
    """A zero-shot variant (shadow_like with allegro_like's index finger) is a URDF pybullet loads with its joints."""
    import pybullet as p

    from unimorph_grasp_ros.morphology.variants import replace_finger

    shadow, allegro = (load_hand(embedded_hands_dir() / f'{n}.urdf') for n in ('shadow_like', 'allegro_like'))
    variant = load_hand(replace_finger(shadow, 'index', allegro, 'index'))
    path = tmp_path / 'variant.urdf'
    path.write_text(variant.xml)
    cid = p.connect(p.DIRECT)
    try:
        body = p.loadURDF(str(path), physicsClientId=cid)
        count = p.getNumJoints(body, physicsClientId=cid)
        names = {p.getJointInfo(body, j, physicsClientId=cid)[1].decode() for j in range(count)}
    finally:
        p.disconnect(cid)
    assert set(variant.joint_names) <= names

