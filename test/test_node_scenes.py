"""Real scenes and real grippers through the installed node over loopback DDS: the two authored grippers return
verified grasps with their URDF's joint names; a single camera view of a pybullet_data object on a table (table
pixels included, `remove_table` on) gives verified grasps above the table and inside an approach cone; a cloud with
normal fields is planned on with them."""

from __future__ import annotations

import json
import subprocess
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from unimorph_grasp_ros.morphology import EMBEDDED_GRIPPERS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.planning.scene import SupportPlane, approach_cone, hand_points
from unimorph_harness.node_harness import REPO, ServerProc, harness_command

pytestmark = [pytest.mark.system, pytest.mark.timeout(600)]
SERVER_PARAMS = {'verifier.workers': 2, 'voxel_size': 0.003, 'timeout': 240.0, 'num_samples': 32,
                 'remove_table': True, 'verifier.profile': 'paper'}


@pytest.fixture(scope='module')
def server(ros_domain, logs):
    srv = ServerProc(logs, SERVER_PARAMS)
    srv.wait_ready()
    yield srv
    if srv.alive():
        srv.stop()


@pytest.fixture(scope='module')
def view():
    from unimorph_grasp_ros.physics.camera import render_table_scene
    from unimorph_grasp_ros.synthesis.catalog import scaled_mesh

    return render_table_scene(scaled_mesh('pb_duck', 0.07), distance=0.5, elevation=np.radians(45), azimuth=0.6)


def call(server, descriptions, logs: Path, hand: str, cloud: np.ndarray, **spec) -> dict:
    descriptions.publish(embedded_hands_dir() / f'{hand}.urdf')
    np.save(logs / f'{hand}_cloud.npy', cloud)
    path = logs / f'{hand}_request.json'
    path.write_text(json.dumps({'hand': hand, 'cloud': str(logs / f'{hand}_cloud.npy'), 'num_grasps': 2,
                                'seed': 4, **spec}))
    out = subprocess.run(harness_command('scene_client', str(path)), capture_output=True, text=True, timeout=580,
                         cwd=REPO)
    assert out.returncode == 0, out.stderr[-3000:]
    assert server.alive(), server.stderr()[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


def urdf_joints(hand: str, mimic: bool) -> list[str]:
    root = etree.parse(str(embedded_hands_dir() / f'{hand}.urdf')).getroot()
    return [j.get('name') for j in root.findall('joint') if j.get('type') in ('revolute', 'prismatic')
            and (mimic or j.find('mimic') is None)]


@pytest.mark.parametrize('hand', EMBEDDED_GRIPPERS)
def test_grippers_get_verified_grasps_with_their_joint_names(server, descriptions, logs, hand):
    import trimesh

    box = trimesh.creation.box(extents=(0.045, 0.05, 0.06)).sample(2048) + [0.1, -0.05, 0.6]
    out = call(server, descriptions, logs, hand, box)
    assert out['status'] == 0, out['message']
    assert out['hand_name'] == hand and len(out['grasps']) == 2
    for g in out['grasps']:
        assert g['verified'] and list(g['joints']) == urdf_joints(hand, mimic=True)
        assert g['moveit']['grasp_posture']['names'] == urdf_joints(hand, mimic=False)


def test_single_camera_view_on_a_table(server, descriptions, logs, view):
    """The camera's whole depth image: the node finds the table, keeps every hand point above it, and every
    approach inside a cone around straight down."""
    down = -view.table_plane[:3]
    out = call(server, descriptions, logs, 'parallel_jaw_like', view.points, approach_axis=down.tolist(),
               approach_half_angle=float(np.radians(60)))
    assert out['status'] == 0, out['message']
    assert 'support plane from the table' in out['message'] and 'single view' in out['message']
    hand = load_hand(embedded_hands_dir() / 'parallel_jaw_like.urdf')
    grasps = out['grasps']
    pos = np.array([g['wrist']['position'] for g in grasps])
    quat = np.array([g['wrist']['quaternion'] for g in grasps])
    q = np.array([[g['joints'][n] for n in hand.joint_names] for g in grasps])
    plane = SupportPlane.from_coefficients(view.table_plane)
    assert plane.signed_distance(hand_points(hand, pos, quat, q)).min() >= -plane.tolerance
    cone = approach_cone(down, np.radians(60))
    dirs = [g['moveit']['approach']['direction'] for g in grasps]  # in the cloud's frame
    assert cone.contains(np.array(dirs)).all()
    assert all(g['verified'] for g in grasps)


def test_a_cloud_with_normal_fields_is_planned_with_them(server, descriptions, logs, view):
    from unimorph_grasp_ros.clouds.normals import estimate_normals
    from unimorph_grasp_ros.clouds.viewpoint import orient_toward

    obj = view.object_points
    cloud = np.hstack([obj, orient_toward(obj, estimate_normals(obj), np.zeros(3))])
    # inside the camera test's cone from above: without one, two_finger_like took ~50 s of rounds on this view
    out = call(server, descriptions, logs, 'parallel_jaw_like', cloud, support_plane=view.table_plane.tolist(),
               approach_axis=(-view.table_plane[:3]).tolist(), approach_half_angle=float(np.radians(60)))
    assert out['status'] == 0, out['message']
    assert "normals from the cloud's fields" in out['message'] and 'support plane from the request' in out['message']
