"""Two everyday set-ups through the installed node over loopback DDS: a stack that starts with the node and calls
right after publishing robot_description (the request waits for the hand instead of answering NO_HAND), and full
object clouds published in the object's own frame, whose origin sits at the base or a corner (a full cloud, not a
camera's view)."""

from __future__ import annotations

from pathlib import Path

import node_harness
import numpy as np
import pytest
import trimesh
from node_harness import ClientProc, DescriptionPublisher, ServerProc

from unimorph_grasp_ros.morphology import embedded_hands_dir

pytestmark = pytest.mark.timeout(600)
ros_domain = node_harness.ros_domain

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


@pytest.fixture(scope='module')
def logs(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp('node_setups')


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


@pytest.fixture(scope='module')
def client(server, logs):
    c = ClientProc(logs)
    c.wait_ready()
    yield c
    c.close()


@pytest.fixture(scope='module')
def descriptions(ros_domain, logs):
    d = DescriptionPublisher(logs)
    yield d
    d.stop()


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
