"""End to end with the real ROS 2 command-line tools, as a user types them: `ros2 launch` of the package's launch
file (with a cloud-topic remap), `ros2 run`, `ros2 service call`, `ros2 action send_goal --feedback`, `ros2 topic
echo` started after a result, `ros2 param get/set`, `ros2 interface show`. The tools come from ../shared/ros2
(installed into the venv by its script) or a ROS install's PATH; without either the module is skipped."""

from __future__ import annotations

import re
import signal

import pytest
import yaml

from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_harness.node_harness import (
    REPO,
    ClientProc,
    DescriptionPublisher,
    wait_for_output,
)

pytestmark = [pytest.mark.system, pytest.mark.timeout(600)]
HAND = 'barrett_like'
CLOUD_TOPIC = '/camera/object/points'
FRAME = 'camera_depth_optical_frame'


@pytest.fixture(scope='module')
def launched(ros2, logs, cloud_file):
    """`ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py` with a params file of the test's own (the
    shipped one plus 2 workers and no voxel grid) and the cloud topic remapped, a hand on robot_description and a
    cloud on the remapped topic."""
    params = yaml.safe_load((REPO / 'config' / 'params.yaml').read_text())
    params['/**']['ros__parameters'].update({'voxel_size': 0.0, 'timeout': 120.0})
    params['/**']['ros__parameters']['verifier']['workers'] = 2
    params_file = logs / 'params.yaml'
    params_file.write_text(yaml.safe_dump(params))
    launch = ros2.start('launch', 'launch', 'unimorph_grasp_ros', 'unimorph_grasp.launch.py',
                        f'params_file:={params_file}', f'cloud_topic:={CLOUD_TOPIC}')
    descriptions = DescriptionPublisher(logs)
    client = None
    try:
        wait_for_output(launch, 'ready:', 120)
        client = ClientProc(logs, args=('--cloud-topic', CLOUD_TOPIC))
        client.wait_ready()
        seen = client.send('status_count')['n']
        sha1 = descriptions.publish(embedded_hands_dir() / f'{HAND}.urdf')
        assert client.send('wait_hand', state='loaded', sha1=sha1, after=seen, wait=120).get('state') == 'loaded'
        assert client.send('publish_cloud', cloud=str(cloud_file), frame_id=FRAME)['subscribers'] >= 1
        yield launch
    finally:
        if client is not None:
            client.close()
        descriptions.stop()
        rc = launch.stop(signal.SIGINT, timeout=30)
        assert rc == 0, launch.stderr()[-3000:]


def test_interface_show_names_the_action_fields(ros2):
    out = ros2.run('interface', 'show', 'unimorph_grasp_interfaces/action/PlanGrasps')
    assert out.returncode == 0, out.stderr
    for field in ('num_grasps', 'verifier_profile', 'uint8 CANCELED=9', 'best_grasps', 'num_checked'):
        assert field in out.stdout, out.stdout


def test_service_call_on_the_launched_node(ros2, launched):
    out = ros2.run('service', 'call', '/unimorph_grasp/generate_grasps',
                   'unimorph_grasp_interfaces/srv/GenerateGrasps', '{num_grasps: 1, num_samples: 4, verify: false}')
    assert out.returncode == 0, out.stderr
    assert 'status=0' in out.stdout and f"hand_name='{HAND}'" in out.stdout, out.stdout[-3000:]
    assert f"frame_id='{FRAME}'" in out.stdout  # the cloud came over the remapped topic


def test_action_send_goal_with_feedback(ros2, launched):
    out = ros2.run('action', 'send_goal', '--feedback', '/unimorph_grasp/plan_grasps',
                   'unimorph_grasp_interfaces/action/PlanGrasps', '{num_grasps: 1, num_samples: 8, verify: true}',
                   timeout=300)
    assert out.returncode == 0, out.stderr
    text = out.stdout
    assert 'Goal accepted' in text and 'Feedback:' in text, text[-3000:]
    assert 'Goal finished with status: SUCCEEDED' in text, text[-3000:]
    assert re.search(r'status: 0\b', text) and 'verified: true' in text, text[-3000:]


def test_topic_echo_started_after_the_result_gets_it(ros2, launched):
    """A late joiner by the CLI: ~/grasps is transient local, so `ros2 topic echo` started now sees the last result."""
    out = ros2.run('topic', 'echo', '--once', '--no-daemon', '--spin-time', '5', '/unimorph_grasp/grasps',
                   'unimorph_grasp_interfaces/msg/GraspArray', timeout=90)
    assert out.returncode == 0, out.stderr
    assert f'hand_name: {HAND}' in out.stdout and 'grasp_posture' in out.stdout, out.stdout[-2000:]


def test_ros2_run_and_parameters(ros2, logs):
    """`ros2 run unimorph_grasp_ros server`; parameters through `ros2 param`: a bad value is refused with its
    reason by the node's set-parameters check; SIGINT ends it with exit code 0. `--spin-time` is the discovery
    window that `--no-daemon` verbs spin in full: 5 s costs 5 s per call, but 1 s missed the node 2 times in 6."""
    server = ros2.start('run', 'run', 'unimorph_grasp_ros', 'server', '--ros-args', '-r', '__node:=cli_grasp',
                        '-p', 'verifier.workers:=1')
    try:
        wait_for_output(server, 'ready:', 120)
        get = ros2.run('param', 'get', '--no-daemon', '--spin-time', '5', '/cli_grasp', 'planner')
        assert get.returncode == 0 and 'String value is: auto' in get.stdout, (get.stdout, get.stderr)
        bad = ros2.run('param', 'set', '--no-daemon', '--spin-time', '5', '/cli_grasp', 'planner', 'magic')
        assert "Setting parameter failed: unknown planner 'magic'" in bad.stdout + bad.stderr, (bad.stdout,
                                                                                                 bad.stderr)
        good = ros2.run('param', 'set', '--no-daemon', '--spin-time', '5', '/cli_grasp', 'anytime.max_rounds', '3')
        assert 'Set parameter successful' in good.stdout, (good.stdout, good.stderr)
    finally:
        rc = server.stop(signal.SIGINT, timeout=30)
    assert rc == 0 and 'Traceback' not in server.stderr(), server.stderr()[-3000:]
