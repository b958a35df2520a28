"""The node as a managed (lifecycle) node, driven by the real `ros2 lifecycle set/get` and by the launch file.

`ros2 run unimorph_grasp_ros server -p autostart:=false` starts unconfigured (no service, no action, no worker);
configure makes an inactive node that answers with the reason; activate serves; deactivate while a goal verifies
ends the goal CANCELED with its verified grasps; activate again serves the same hand; cleanup ends every verifier
worker (process table); shutdown ends the process. `ros2 launch ... autostart:=false` configures and activates the
node through lifecycle events, and a shutdown from active ends the node, its workers and the launch. A bad start
value fails configure with its reason (exit code 1 with autostart). The tools come
from ../shared/ros2 (installed into the venv by its script) or a ROS install's PATH; without either the module is
skipped. Tests run in file order against one node.
"""

from __future__ import annotations

import re
import signal
import threading
import time

import pytest
import yaml

from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_harness import proc_stats
from unimorph_harness.node_harness import (
    REPO,
    ClientProc,
    DescriptionPublisher,
    Proc,
    Ros2,
    server_executable,
    wait_for_output,
)

pytestmark = [pytest.mark.system, pytest.mark.timeout(600)]
NODE = 'lc_grasp'
HAND = 'barrett_like'
FRAME = 'camera_depth_optical_frame'
OK, FAILED, CANCELED = 0, 7, 9
GOAL_CANCELED = 5  # action_msgs/GoalStatus
PARAMS = ('-p', 'autostart:=false', '-p', 'verifier.workers:=2', '-p', 'voxel_size:=0.0', '-p', 'timeout:=240.0')
INACTIVE = f'node inactive: activate it (ros2 lifecycle set /{NODE} activate)'


@pytest.fixture(scope='module')
def node(ros2, logs):
    """`ros2 run` of the server, waiting unconfigured; its process tree is checked by the tests."""
    proc = ros2.start('run', 'run', 'unimorph_grasp_ros', 'server', '--ros-args', '-r', f'__node:={NODE}', *PARAMS)
    wait_for_output(proc, 'unconfigured: configure and activate it', 120)
    yield proc
    proc.stop(signal.SIGINT, timeout=30)


@pytest.fixture(scope='module')
def client(node, logs):
    c = ClientProc(logs, args=('--node', NODE))
    c.wait_ready()
    yield c
    c.close()


DISCOVERY_S = '2'  # seconds each `ros2 lifecycle --no-daemon` call spins for discovery; a miss is retried


def lifecycle(ros2: Ros2, verb: str, *args: str, wait: float = 90.0) -> str:
    """`ros2 lifecycle VERB ...` (no daemon), again while discovery has not found the node yet: a `--no-daemon`
    verb spins its whole discovery window, so a short window with a retry costs less than a long one every time."""
    end = time.monotonic() + wait
    while True:
        out = ros2.run('lifecycle', verb, '--no-daemon', '--spin-time', DISCOVERY_S, *args, timeout=240)
        text = out.stdout + out.stderr
        if 'Node not found' not in text or time.monotonic() > end:
            return text


def state(ros2: Ros2, name: str = NODE) -> str:
    text = lifecycle(ros2, 'get', f'/{name}')
    match = re.search(r'^(\w+) \[\d+\]$', text, re.M)
    assert match, text
    return match[1]


def transition(ros2: Ros2, verb: str, name: str = NODE) -> None:
    text = lifecycle(ros2, 'set', f'/{name}', verb)
    assert 'Transitioning successful' in text, text


def servers(ros2: Ros2, name: str = NODE) -> str:
    """The node's service and action servers as `ros2 node info` lists them (its lifecycle services included)."""
    end = time.monotonic() + 60
    while True:
        out = ros2.run('node', 'info', '--no-daemon', '--spin-time', '5', f'/{name}', timeout=120)  # whole lists
        if f'/{name}/get_state' in out.stdout or time.monotonic() > end:
            return out.stdout


def use_hand(descriptions: DescriptionPublisher, client: ClientProc) -> None:
    seen = client.send('status_count')['n']
    sha1 = descriptions.publish(embedded_hands_dir() / f'{HAND}.urdf')
    assert client.send('wait_hand', state='loaded', sha1=sha1, after=seen, wait=120).get('state') == 'loaded'


def test_unconfigured_at_start_serves_nothing(ros2, node):
    assert state(ros2) == 'unconfigured'
    info = servers(ros2)
    assert f'/{NODE}/change_state' in info and 'generate_grasps' not in info and 'plan_grasps' not in info, info
    get = ros2.run('param', 'get', '--no-daemon', '--spin-time', '5', f'/{NODE}', 'autostart')
    assert 'Boolean value is: False' in get.stdout, get.stdout + get.stderr  # parameters work in every state
    put = ros2.run('param', 'set', '--no-daemon', '--spin-time', '5', f'/{NODE}', 'hand_root_link', 'palm')
    assert 'Set parameter successful' in put.stdout, put.stdout + put.stderr  # a hand parameter, no hand to reload
    put = ros2.run('param', 'set', '--no-daemon', '--spin-time', '5', f'/{NODE}', 'hand_root_link', '')
    assert 'Set parameter successful' in put.stdout and node.alive(), put.stdout + put.stderr
    assert proc_stats.worker_pids(node.p.pid) == []


def test_configured_but_inactive_answers_with_the_reason(ros2, node, client, cloud_file):
    transition(ros2, 'configure')
    assert state(ros2) == 'inactive'
    info = servers(ros2)
    assert f'/{NODE}/generate_grasps' in info and f'/{NODE}/plan_grasps' in info, info
    out = client.send('call', request={'num_grasps': 1, 'verify': False}, cloud=str(cloud_file), frame_id=FRAME)
    assert out['status'] == FAILED and out['message'] == INACTIVE, out
    goal = client.send('goal', request={'num_grasps': 1, 'verify': False}, cloud=str(cloud_file), frame_id=FRAME)
    assert goal['accepted'] is False, goal
    assert f'plan_grasps goal rejected: {INACTIVE}' in node.stderr() + node.stdout()
    assert proc_stats.worker_pids(node.p.pid) == []  # no hand taken, no verifier started while inactive


def test_activate_serves(ros2, node, client, descriptions, cloud_file):
    transition(ros2, 'activate')
    assert state(ros2) == 'active'
    use_hand(descriptions, client)
    proc_stats.wait_for_workers(node.p.pid, 2)  # the hand's verifier started with it
    out = client.send('call', request={'num_grasps': 1, 'num_samples': 4, 'verify': False}, cloud=str(cloud_file),
                      frame_id=FRAME)
    assert out['status'] == OK and out['hand_name'] == HAND, out


def test_deactivate_with_a_goal_running_cancels_it_and_keeps_its_grasps(ros2, node, client, cloud_file, logs):
    mark = logs / 'verified'
    box: list[dict] = []
    goal = threading.Thread(target=lambda: box.append(client.send(
        'goal', request={'num_grasps': 60, 'num_samples': 16, 'verify': True, 'seed': 5, 'timeout': 200.0},
        cloud=str(cloud_file), frame_id=FRAME, mark_verified=str(mark))), daemon=True)
    goal.start()
    end = time.monotonic() + 200
    while not mark.exists() and goal.is_alive() and time.monotonic() < end:
        time.sleep(0.05)
    assert mark.exists(), box
    before = proc_stats.worker_pids(node.p.pid)
    transition(ros2, 'deactivate')
    goal.join(60)
    out = box[0]
    assert out['accepted'] and out['goal_status'] == GOAL_CANCELED, out
    res = out['result']
    assert res['status'] == CANCELED and res['message'].startswith('canceled:'), res
    assert res['grasps'] and all(g['verified'] for g in res['grasps']), res
    assert state(ros2) == 'inactive'
    assert proc_stats.worker_pids(node.p.pid) == before  # the hand and its workers stay for the next activate
    again = client.send('call', request={'num_grasps': 1, 'verify': False}, cloud=str(cloud_file), frame_id=FRAME)
    assert again['status'] == FAILED and again['message'] == INACTIVE, again


def test_activate_again_serves_the_same_hand(ros2, node, client, cloud_file):
    transition(ros2, 'activate')
    out = client.send('call', request={'num_grasps': 1, 'num_samples': 8, 'verify': True}, cloud=str(cloud_file),
                      frame_id=FRAME)
    assert out['status'] == OK and out['hand_name'] == HAND and out['grasps'][0]['verified'], out


def test_cleanup_ends_every_worker(ros2, node):
    transition(ros2, 'deactivate')
    assert len(proc_stats.worker_pids(node.p.pid)) == 2
    transition(ros2, 'cleanup')
    assert state(ros2) == 'unconfigured'
    proc_stats.wait_for_workers(node.p.pid, 0, wait=30)
    info = servers(ros2)
    assert 'generate_grasps' not in info and 'plan_grasps' not in info, info


def test_shutdown_ends_the_process(ros2, node):
    tree = proc_stats.descendants(node.p.pid)
    transition(ros2, 'shutdown')
    node.p.wait(60)
    assert node.p.returncode == 0, node.stderr()[-3000:]
    assert not [p for p in tree if proc_stats.alive(p)]
    assert 'Traceback' not in node.stderr(), node.stderr()[-3000:]


def test_a_bad_start_value_fails_configure_with_its_reason(ros2, logs):
    """With autostart the process ends with exit code 1 and the reason; managed, the transition fails with the
    reason in the log and the node stays unconfigured."""
    bad = Proc([str(server_executable()), '--ros-args', '-p', 'planner:=magic'], logs, 'bad_autostart')
    rc = bad.p.wait(120)
    assert rc == 1 and "cannot start: unknown planner 'magic'" in bad.stderr(), bad.stderr()[-3000:]
    assert 'Traceback' not in bad.stderr()
    managed = ros2.start('bad_managed', 'run', 'unimorph_grasp_ros', 'server', '--ros-args', '-r', '__node:=lc_bad',
                         '-p', 'autostart:=false', '-p', 'planner:=magic')
    try:
        wait_for_output(managed, 'unconfigured: configure and activate it', 120)
        assert 'Transitioning failed' in lifecycle(ros2, 'set', '/lc_bad', 'configure')
        assert state(ros2, 'lc_bad') == 'unconfigured'
        assert "configure failed: unknown planner 'magic'" in managed.stderr() + managed.stdout()
    finally:
        managed.stop(signal.SIGINT, timeout=30)


def test_the_launch_file_manages_the_node_and_a_shutdown_from_active_ends_it(ros2, logs, descriptions):
    """`autostart:=false`: the launch file configures the node at start and activates it when it reached inactive
    (launch_ros lifecycle events); `ros2 lifecycle set shutdown` from active then ends the node, its verifier
    workers and the launch."""
    params = yaml.safe_load((REPO / 'config' / 'params.yaml').read_text())
    params['/**']['ros__parameters']['verifier']['workers'] = 2
    params_file = logs / 'params.yaml'
    params_file.write_text(yaml.safe_dump(params))
    launch = ros2.start('launch', 'launch', 'unimorph_grasp_ros', 'unimorph_grasp.launch.py', 'autostart:=false',
                        f'params_file:={params_file}')
    client = None
    try:
        wait_for_output(launch, 'ready:', 180)
        text = launch.stdout() + launch.stderr()
        assert text.index('unconfigured: configure and activate it') < text.index('configured: planner') \
            < text.index('ready:'), text[-3000:]
        assert state(ros2, 'unimorph_grasp') == 'active'
        client = ClientProc(logs, name='launch_client')
        client.wait_ready()
        use_hand(descriptions, client)
        proc_stats.wait_for_workers(launch.p.pid, 2)
        tree = proc_stats.descendants(launch.p.pid)
        transition(ros2, 'shutdown', 'unimorph_grasp')
        launch.p.wait(60)
        assert launch.p.returncode == 0, launch.stderr()[-3000:]
        assert not [p for p in tree if proc_stats.alive(p)]
        assert 'Traceback' not in launch.stdout() + launch.stderr()
    finally:
        if client is not None:
            client.close()
        launch.stop(signal.SIGINT, timeout=30)
