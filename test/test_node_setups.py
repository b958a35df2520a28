"""Two everyday set-ups through the installed node over loopback DDS: a stack that starts with the node and calls
right after publishing robot_description (the request waits for the hand instead of answering NO_HAND), and full
object clouds published in the object's own frame, whose origin sits at the base or a corner (a full cloud, not a
camera's view)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import trimesh

from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_harness.node_harness import ClientProc, DescriptionPublisher, ServerProc

pytestmark = [pytest.mark.system, pytest.mark.timeout(600)]

OK, NO_HAND = 0, 1
STAGE_WAITING_FOR_HAND = 3  # PlanGrasps.Feedback
HAND = 'barrett_like'
PARAMS = {'verifier.workers': 2, 'voxel_size': 0.0, 'timeout': 240.0, 'num_samples': 32}
FULL_CLOUDS = {  # shape, where the frame origin is
    'sphere at its base': (lambda: trimesh.creation.icosphere(radius=0.032), 'base'),
    'box 5 mm above its origin': (lambda: trimesh.creation.box(extents=(0.05, 0.04, 0.07)), 'below'),
    'cylinder at its base': (lambda: trimesh.creation.cylinder(radius=0.03, height=0.08, sections=48), 'base'),
    'box at a corner': (lambda: trimesh.creation.box(extents=(0.05, 0.04, 0.07)), 'corner'),
}


def object_cloud(logs: Path, name: str) -> Path:
    """2048 points all round the shape, in a frame whose origin is at the base (on the lowest point), 5 mm below
    it, or at the bounding box's lower corner."""
    make, where = FULL_CLOUDS[name]
    pts = make().sample(2048)
    lo, hi = pts.min(0), pts.max(0)
    mid = 0.5 * (lo[:2] + hi[:2])
    origin = {'base': np.array([*mid, lo[2]]), 'below': np.array([*mid, lo[2] - 0.005]), 'corner': lo}[where]
    path = logs / f'{name.replace(" ", "_")}.npy'
    np.save(path, pts - origin)
    return path


def test_a_call_as_soon_as_the_service_appears_gets_the_hands_grasps(ros_domain, logs):
    """A launch file with robot_state_publisher and a pick pipeline: the description is published (transient local)
    as the node starts, and the first call goes out the moment the service appears."""
    client = ClientProc(logs, 'race_client')
    descriptions = DescriptionPublisher(logs)
    server = None
    try:
        client.wait_ready()
        descriptions.publish(embedded_hands_dir() / f'{HAND}.urdf')
        server = ServerProc(logs, PARAMS, name='race_server')
        out = client.send('call', cloud=str(object_cloud(logs, 'sphere at its base')), wait=300,
                          request={'num_grasps': 2, 'seed': 1})
        assert out.get('status') == OK, out
        assert out['hand_name'] == HAND and len(out['grasps']) == 2
    finally:
        client.close()
        descriptions.stop()
        if server is not None:
            server.stop()


@pytest.fixture(scope='module')
def server(ros_domain, logs):
    srv = ServerProc(logs, {**PARAMS, 'hand_wait': 2.0})
    srv.wait_ready()
    yield srv
    if srv.alive():
        srv.stop()


def test_without_any_description_the_goal_waits_then_says_why(client, logs):
    out = client.send('goal', cloud=str(object_cloud(logs, 'sphere at its base')), request={'num_grasps': 1})
    assert out['accepted'] and 'error' not in out, out
    assert out['result']['status'] == NO_HAND, out
    assert "no URDF arrived on 'robot_description'" in out['result']['message']
    assert 'hand_wait 2 s' in out['result']['message']
    assert any(f['stage'] == STAGE_WAITING_FOR_HAND for f in out['feedback']), out['feedback']


def test_a_goal_sent_with_the_description_plans_for_that_hand(client, descriptions, logs):
    res = client.send('set_params', params={'hand_wait': 120.0})['results']
    assert res[0]['successful'], res
    descriptions.publish(embedded_hands_dir() / f'{HAND}.urdf')  # the goal goes out while it travels and loads
    out = client.send('goal', cloud=str(object_cloud(logs, 'sphere at its base')),
                      request={'num_grasps': 2, 'seed': 2})
    assert 'error' not in out and out['result']['status'] == OK, out
    assert out['result']['hand_name'] == HAND


@pytest.mark.parametrize('name', FULL_CLOUDS)
def test_full_clouds_in_the_objects_own_frame_get_verified_grasps(client, descriptions, logs, name):
    descriptions.publish(embedded_hands_dir() / f'{HAND}.urdf')  # a repeat of the hand in service: no reload
    out = client.send('call', cloud=str(object_cloud(logs, name)), request={'num_grasps': 2, 'seed': 3})
    assert out.get('status') == OK, out
    assert 'full cloud' in out['message'] and 'hidden-side' not in out['message'], out['message']


def test_the_cli_and_the_node_return_the_same_grasps(client, descriptions, logs, tmp_path):
    """`unimorph-grasp plan` runs the node's request path: the same hand, cloud, seed and settings give the same
    grasps (one verifier process on both sides, so the order of checks is the same)."""
    import json
    import subprocess
    import sys

    from unimorph_grasp_ros.grasp_service.parameters import defaults

    # the CLI plans with Settings(), whose defaults are the node parameters' (voxel_size included)
    res = client.send('set_params', params={'verifier.workers': 1, 'voxel_size': defaults()['voxel_size'],
                                            'num_samples': 64, 'hand_wait': 120.0})['results']
    assert all(r['successful'] for r in res), res
    descriptions.publish(embedded_hands_dir() / f'{HAND}.urdf')
    cloud = np.load(object_cloud(logs, 'box 5 mm above its origin')) + [0.3, -0.1, 0.5]
    path = tmp_path / 'cloud.npy'
    np.save(path, cloud.astype(np.float32).astype(np.float64))  # what the node decodes from PointCloud2 (float32)
    node = client.send('call', cloud=str(path), request={'num_grasps': 2, 'seed': 7, 'planner': 'optimization'})
    assert node.get('status') == OK, node
    out = tmp_path / 'grasps.json'
    cli = subprocess.run([sys.executable, '-m', 'unimorph_grasp_ros.cli', 'plan', '--urdf',
                          str(embedded_hands_dir() / f'{HAND}.urdf'), '--object', str(path), '--planner',
                          'optimization', '--num-grasps', '2', '--seed', '7', '--workers', '1', '--out', str(out)],
                         capture_output=True, text=True, timeout=600)
    assert cli.returncode == 0, cli.stderr[-3000:]
    mine = json.loads(out.read_text())['grasps']
    assert len(mine) == len(node['grasps']) == 2
    for a, b in zip(mine, node['grasps']):
        np.testing.assert_allclose(a['wrist']['position'], b['wrist']['position'], atol=1e-6)
        np.testing.assert_allclose(a['wrist']['quaternion'], b['wrist']['quaternion'], atol=1e-6)
        assert a['joints'].keys() == b['joints'].keys()
        np.testing.assert_allclose(list(a['joints'].values()), [b['joints'][k] for k in a['joints']], atol=1e-6)
        assert a['score'] == pytest.approx(b['score'], abs=1e-6)
    assert node['message'].split(' (')[0] in cli.stdout  # the same result line: "2 of 2 verified grasps from ..."
