"""End to end over DDS with real processes: the installed `server` executable (found like `ros2 run` finds it), a
robot_description publisher process (transient local), and a client process that publishes a pybullet_data cloud
and calls ~/generate_grasps. Tests run in file order against one server: error paths that need "no hand yet" or
"no cloud yet" come first.
"""

from __future__ import annotations

import hashlib
import math
import os
import signal
from pathlib import Path

import numpy as np
import pytest
from lxml import etree

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.hand_builder import rpy_matrix
from unimorph_harness.node_harness import (
    CLOUD_CENTER,
    CLOUD_FRAME,
    REPO,
    ClientProc,
    DescriptionPublisher,
    ServerProc,
    server_executable,
)


def _planner_missing() -> str:
    """The e2e tests need the default planner and the verifier; say which is missing rather than fail obscurely."""
    import importlib.util

    from unimorph_grasp_ros.planning import available_planners
    if 'optimization' not in available_planners():
        return "planner 'optimization' is not registered (unimorph_grasp_ros/planning/optimization.py missing)"
    if importlib.util.find_spec('unimorph_grasp_ros.physics.verifier') is None:
        return 'unimorph_grasp_ros.physics is missing'
    return ''


pytestmark = [pytest.mark.system, pytest.mark.timeout(300)]

OK, NO_HAND, NO_CLOUD, INVALID_CLOUD, TIMEOUT, BUSY, INVALID_REQUEST, CANCELED = 0, 1, 2, 3, 5, 6, 8, 9
GOAL_SUCCEEDED, GOAL_CANCELED = 4, 5  # action_msgs/GoalStatus
HANDS = ['barrett_like', 'allegro_like', 'shadow_like']
FAST_HAND = 'barrett_like'  # fewest joints: used where the hand does not matter
FRAME = CLOUD_FRAME
OBJECT_CENTER = np.array(CLOUD_CENTER)  # the cloud_file fixture's duck
NUM_GRASPS, NUM_SAMPLES = 2, 32
SERVER_PARAMS = {'verifier.workers': 2, 'voxel_size': 0.0, 'timeout': 240.0, 'num_samples': NUM_SAMPLES}


def hand_file(name: str) -> Path:
    return embedded_hands_dir() / f'{name}.urdf'


def urdf_actuated_joints(path: Path, mimic: bool = True) -> list[str]:
    """Actuated joints straight from the XML (URDF order, mimic joints included unless `mimic` is False):
    independent of the library."""
    root = etree.parse(str(path)).getroot()
    return [j.get('name') for j in root.findall('joint') if j.get('type') in ('revolute', 'continuous', 'prismatic')
            and (mimic or j.find('mimic') is None)]


def urdf_tip_link(path: Path) -> str:
    """The last link the URDF lists (a fingertip in the embedded hands): a pose_link that moves with the joints."""
    return etree.parse(str(path)).getroot().findall('link')[-1].get('name')


def link_pose_in_frame(path: Path, grasp: dict, link: str) -> np.ndarray:
    """4x4 pose of `link` in the grasp's frame: the returned wrist pose times FK at the returned joints, computed
    with a fresh yourdfpy model in float64 (not the node's FK)."""
    import yourdfpy
    from scipy.spatial.transform import Rotation

    model = yourdfpy.URDF.load(str(path), build_scene_graph=True, load_meshes=False)
    model.update_cfg({k: v for k, v in grasp['joints'].items() if model.joint_map[k].mimic is None})
    W = np.eye(4)
    W[:3, :3] = Rotation.from_quat(grasp['wrist']['quaternion']).as_matrix()
    W[:3, 3] = grasp['wrist']['position']
    return W @ model.get_transform(link, model.base_link)


def pose_matrix(pose: dict) -> np.ndarray:
    from scipy.spatial.transform import Rotation

    T = np.eye(4)
    T[:3, :3], T[:3, 3] = Rotation.from_quat(pose['quaternion']).as_matrix(), pose['position']
    return T


@pytest.fixture(scope='module')
def server(ros_domain, logs):
    if _planner_missing():
        pytest.skip(_planner_missing())
    srv = ServerProc(logs, SERVER_PARAMS)
    srv.wait_ready()
    yield srv
    if srv.alive():
        srv.stop()


def use_hand(descriptions: DescriptionPublisher, client: ClientProc, path: Path) -> dict:
    """Publish `path` on robot_description and wait until the node reports it in service."""
    seen = client.send('status_count')['n']
    sha1 = descriptions.publish(path)
    st = client.send('wait_hand', state='loaded', sha1=sha1, after=seen, wait=120)
    assert st.get('state') == 'loaded', st
    return st


def call(client: ClientProc, **request) -> dict:
    cloud = request.pop('cloud', None)
    extra = {k: request.pop(k) for k in ('empty', 'nan') if k in request}
    out = client.send('call', request=request, cloud=str(cloud) if cloud else None, frame_id=FRAME, **extra)
    assert 'error' not in out, out
    return out


def reverify(hand_path: Path, points: np.ndarray, grasps: list[dict]) -> list:
    """Check the returned grasps again in this process with a fresh verifier (robust profile, as the node)."""
    from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object

    hand = load_hand(hand_path)
    cands = [GraspCandidate(np.array(g['wrist']['position']), np.array(g['wrist']['quaternion']),
                            hand.joints_from_dict(g['joints'])) for g in grasps]
    with Verifier(hand, make_object(points), VerifierConfig.robust(), workers=2) as v:
        return v.verify(cands)


# -- resolution and parameters (no planning) ----------------------------------------------------------------

def test_server_executable_resolves_through_the_ament_index():
    """What `ros2 run unimorph_grasp_ros server` does: package marker in share/ament_index, executable under
    <prefix>/lib/unimorph_grasp_ros/ (ros2cli is not on PyPI, so the look-up is reproduced here)."""
    from ament_index_python.packages import get_package_prefix, get_packages_with_prefixes

    prefix = Path(get_package_prefix('unimorph_grasp_ros'))
    assert 'unimorph_grasp_ros' in get_packages_with_prefixes()
    assert (prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / 'unimorph_grasp_ros').is_file()
    lib = prefix / 'lib' / 'unimorph_grasp_ros'
    executables = sorted(p.name for p in lib.iterdir() if p.is_file() and os.access(p, os.X_OK))
    assert 'server' in executables
    exe = server_executable()
    assert exe == lib / 'server' and os.access(exe, os.X_OK)
    text = exe.read_text()  # the console-script wrapper of entry point `server = unimorph_grasp_ros.server:main`
    assert "'console_scripts', 'server'" in text or 'unimorph_grasp_ros.server' in text, text[:400]


def test_params_yaml_holds_the_declared_defaults():
    import yaml

    from unimorph_grasp_ros.grasp_service.parameters import PARAMETERS

    data = yaml.safe_load((REPO / 'config' / 'params.yaml').read_text())['/**']['ros__parameters']

    def flat(d, prefix=''):
        for k, v in d.items():
            if isinstance(v, dict):
                yield from flat(v, prefix + k + '.')
            else:
                yield prefix + k, v
    yaml_params = dict(flat(data))
    declared = {p.name: p.default for p in PARAMETERS}
    assert yaml_params == declared
    assert all(p.description for p in PARAMETERS)


def test_no_hand_before_any_robot_description(client):
    out = call(client, verify=False)
    assert out['status'] == NO_HAND, out
    assert 'robot_description' in out['message']


def test_parameters_have_descriptions_and_ranges(client):
    out = client.send('describe_params', names=['num_samples', 'timeout', 'verifier.profile', 'cloud_topic',
                                                'optimization.steps'])
    d = {x['name']: x for x in out['descriptors']}
    assert all(x['description'] for x in d.values())
    assert d['num_samples']['integer_range'] == [[1, 8192]]
    assert d['optimization.steps']['read_only'] and d['optimization.steps']['integer_range'] == [[1, 2000]]
    assert d['timeout']['floating_point_range'][0][1] == 3600.0
    assert d['cloud_topic']['read_only']
    res = client.send('set_params', params={'num_samples': 0, 'max_points': 1})['results']
    assert not any(r['successful'] for r in res), res  # out of range: rejected by rclpy


@pytest.mark.parametrize('params, reason', [
    ({'planner': 'magic'}, "unknown planner 'magic'"),
    ({'verifier.profile': 'lenient'}, "unknown verifier profile 'lenient'"),
    ({'crop_box.min': [0.0, 0.0, 2.0]}, 'crop_box.min [0.0, 0.0, 2.0] exceeds crop_box.max'),
    ({'crop_box.max': [1.0, 1.0]}, 'need 3 values'),
    ({'approach.min_distance': 0.5}, 'approach.min_distance exceeds approach.desired_distance'),
])
def test_bad_parameter_values_are_refused_with_the_reason(client, params, reason):
    """The set-parameters callback checks names and relations: the change is refused, not failed on later."""
    (res,) = client.send('set_params', params=params)['results']
    assert not res['successful'] and reason in res['reason'], res


def test_no_cloud_before_any_cloud(client, descriptions):
    st = use_hand(descriptions, client, hand_file(FAST_HAND))
    assert st['joints'] == urdf_actuated_joints(hand_file(FAST_HAND))
    out = call(client, verify=False)
    assert out['status'] == NO_CLOUD, out
    assert out['hand_name'] == FAST_HAND


def test_invalid_clouds(client):
    assert call(client, verify=False, empty=True)['status'] == INVALID_CLOUD
    nan = call(client, verify=False, nan=True)
    assert nan['status'] == INVALID_CLOUD and 'finite' in nan['message']
    client.send('publish_cloud', empty=True, frame_id=FRAME)  # a segmenter that found nothing
    out = call(client, verify=False)
    assert out['status'] == INVALID_CLOUD, out
    client.send('publish_cloud', nan=True, frame_id=FRAME, best_effort=True)  # a best-effort camera driver
    out = call(client, verify=False)
    assert out['status'] == INVALID_CLOUD and 'finite' in out['message'], out


@pytest.mark.parametrize('hand', HANDS)
def test_verified_grasps_for_each_embedded_hand(client, descriptions, cloud_file, hand):
    """SUCCESS, the requested count, the URDF's joint names, finite poses near the object in the cloud's frame,
    every grasp verified, and the same grasps pass again in an independent verifier. MoveIt shape: postures name
    exactly the actuated non-mimic joints, grasp_pose is the pose of pose_link (set to a fingertip here) by FK of
    the returned wrist pose, the approach points from the palm toward the object. Parametrised in sequence, so
    hands 2 and 3 are also run-time hand switches."""
    path = hand_file(hand)
    use_hand(descriptions, client, path)
    tip = urdf_tip_link(path)
    seen = client.send('status_count')['n']
    assert all(r['successful'] for r in client.send('set_params', params={'pose_link': tip})['results'])
    st = client.send('wait_hand', state='loaded', sha1=hashlib.sha1(path.read_bytes()).hexdigest(), after=seen,
                     pose_link=tip, wait=60)
    assert st.get('pose_link') == tip, st
    client.send('publish_cloud', cloud=str(cloud_file), frame_id=FRAME)
    out = call(client, num_grasps=NUM_GRASPS, num_samples=NUM_SAMPLES, verify=True, seed=7)
    assert out['status'] == OK, out
    assert out['hand_name'] == hand and len(out['grasps']) == NUM_GRASPS
    assert out['num_points'] == 2048 and out['time_total'] > 0 and out['rounds'] >= 1
    names = urdf_actuated_joints(path)
    dofs = urdf_actuated_joints(path, mimic=False)
    palm = 'palm'  # every embedded hand names its palm link so
    for g in out['grasps']:
        assert g['frame_id'] == FRAME
        assert list(g['joints']) == names and list(g['pre_grasp']) == names
        p, q = np.array(g['wrist']['position']), np.array(g['wrist']['quaternion'])
        assert np.isfinite(p).all() and np.isfinite(q).all() and abs(np.linalg.norm(q) - 1) < 1e-9
        assert np.linalg.norm(p - OBJECT_CENTER) < 0.3, p  # in the cloud's frame, at the object
        assert all(math.isfinite(v) for v in g['joints'].values())
        assert g['verified'] and g['verifier_profile'] == 'robust' and g['displacement'] <= 0.02
        m = g['moveit']
        assert m['grasp_posture']['names'] == dofs and m['pre_grasp_posture']['names'] == dofs
        assert m['grasp_posture']['time'] > 0 and m['id'].startswith(f'{hand}/')
        assert m['pose_link'] == tip and m['grasp_pose']['frame_id'] == FRAME
        want = link_pose_in_frame(path, g, tip)
        assert np.allclose(pose_matrix(m['grasp_pose']), want, atol=1e-6), (m['grasp_pose'], want)
        palm_at = link_pose_in_frame(path, g, palm)[:3, 3]
        approach = np.array(m['approach']['direction'])
        assert abs(np.linalg.norm(approach) - 1) < 1e-9 and m['approach']['frame_id'] == FRAME
        assert approach @ (OBJECT_CENTER - palm_at) > 0, (approach, OBJECT_CENTER - palm_at)
        assert np.allclose(m['retreat']['direction'], -approach)
        assert m['approach']['desired_distance'] == pytest.approx(0.1) and m['grasp_quality'] == g['score']
    scores = [g['score'] for g in out['grasps']]
    assert scores == sorted(scores, reverse=True)
    sent = np.load(cloud_file).astype(np.float32).astype(np.float64)  # the cloud as it went over the wire (FLOAT32)
    again = reverify(path, sent, out['grasps'])
    assert [r.success for r in again] == [True] * NUM_GRASPS, [r.reason for r in again]
    pub = client.send('outputs')
    assert pub['grasps']['n'] == NUM_GRASPS and pub['grasps']['hand_name'] == hand
    assert pub['grasp_poses']['n'] == NUM_GRASPS and pub['grasp_poses']['frame_id'] == FRAME
    assert pub['joint_states']['name'] == names
    assert pub['joint_states']['position'] == pytest.approx(list(out['grasps'][0]['joints'].values()))
    assert pub['markers']['first_action'] == 3 and pub['markers']['frames'] == [FRAME]  # DELETEALL first
    assert len(pub['markers']['namespaces']) == NUM_GRASPS
    assert all(r['successful'] for r in client.send('set_params', params={'pose_link': ''})['results'])


def test_hand_switch_at_run_time(client, descriptions, cloud_file):
    for hand in ('allegro_like', FAST_HAND):
        use_hand(descriptions, client, hand_file(hand))
        out = call(client, cloud=cloud_file, num_grasps=1, num_samples=4, verify=False)
        assert out['status'] == OK and out['hand_name'] == hand, out
        assert list(out['grasps'][0]['joints']) == urdf_actuated_joints(hand_file(hand))


def test_auto_planner_over_dds(client, descriptions, cloud_file):
    """planner 'auto' (request field and parameter): verified grasps, the message names their planners."""
    use_hand(descriptions, client, hand_file(FAST_HAND))
    out = call(client, cloud=cloud_file, num_grasps=NUM_GRASPS, num_samples=NUM_SAMPLES, verify=True, seed=3,
               planner='auto')
    assert out['status'] == OK and len(out['grasps']) == NUM_GRASPS, out
    assert all(g['verified'] for g in out['grasps']) and '(auto: ' in out['message'], out['message']
    (res,) = client.send('set_params', params={'planner': 'auto'})['results']
    assert res['successful'], res
    (res,) = client.send('set_params', params={'planner': 'optimization'})['results']
    assert res['successful'], res


def test_malformed_urdf_keeps_the_old_hand(client, descriptions, cloud_file, logs):
    bad = logs / 'broken.urdf'
    bad.write_text('<robot name="broken"><link name="palm"/><joint name="j" type="revolute">'
                   '<parent link="palm"/><child link="missing"/></joint>')
    seen = client.send('status_count')['n']
    sha1 = descriptions.publish(bad)
    st = client.send('wait_hand', state='rejected', sha1=sha1, after=seen, wait=60)
    assert st.get('state') == 'rejected' and st['hand'] == FAST_HAND, st
    out = call(client, cloud=cloud_file, num_grasps=1, num_samples=4, verify=False)
    assert out['status'] == OK and out['hand_name'] == FAST_HAND, out
    assert 'rejected' in out['message']
    use_hand(descriptions, client, hand_file(FAST_HAND))  # back to a good description


def test_concurrent_request_gets_busy(client, cloud_file):
    req = {'num_grasps': 1, 'num_samples': NUM_SAMPLES, 'verify': True}
    out = client.send('calls', requests=[{'request': req, 'cloud': str(cloud_file), 'frame_id': FRAME},
                                         {'request': {'verify': False}, 'cloud': str(cloud_file),
                                          'frame_id': FRAME}], stagger=0.3)
    first, second = out['responses']
    assert second['status'] == BUSY, second
    assert first['status'] != BUSY, first


def test_timeout_returns_what_was_found(client, cloud_file):
    """The deadline falls inside verification: sampling time is measured first (same seed, so the same candidates),
    then the request gets that plus a few seconds, far too little to check 64 candidates for 64 grasps."""
    probe = call(client, cloud=cloud_file, num_grasps=1, num_samples=64, verify=False, seed=3)
    timeout = 1.3 * probe['time_total'] + 4.0
    out = call(client, cloud=cloud_file, num_grasps=64, num_samples=64, verify=True, seed=3, timeout=timeout)
    assert out['status'] == TIMEOUT, out
    assert out['time_total'] < timeout + 10.0, (out['time_total'], timeout)
    assert out['num_candidates'] > 0 and len(out['grasps']) < 64
    assert all(g['verified'] for g in out['grasps'])
    assert out['message'].startswith(f'timeout: {len(out["grasps"])} of 64 verified')
    print(f'TIMEOUT after {out["time_total"]:.1f} s (limit {timeout:.1f} s) with {len(out["grasps"])} verified grasps')


def test_invalid_requests_and_clamped_sizes(client, cloud_file):
    bad = call(client, cloud=cloud_file, planner='magic', verify=False)
    assert bad['status'] == INVALID_REQUEST and "unknown planner 'magic'" in bad['message'], bad
    prof = call(client, cloud=cloud_file, verifier_profile='lenient')
    assert prof['status'] == INVALID_REQUEST and 'lenient' in prof['message'], prof
    neg = call(client, cloud=cloud_file, timeout=-1.0, verify=False)
    assert neg['status'] == INVALID_REQUEST and 'timeout' in neg['message'], neg
    big = call(client, cloud=cloud_file, num_grasps=1, num_samples=100_000, verify=False, timeout=30.0)
    assert 'num_samples 100000 clamped to 8192' in big['message'], big
    assert big['status'] in (OK, TIMEOUT), big


def test_action_feedback_during_the_search(client, cloud_file):
    out = client.send('goal', request={'num_grasps': 2, 'num_samples': 8, 'verify': True, 'seed': 4},
                      cloud=str(cloud_file), frame_id=FRAME)
    assert out['accepted'], out
    fb = out['feedback']
    assert out['goal_status'] == GOAL_SUCCEEDED and out['result']['status'] == OK, out['result']
    assert fb and fb[0]['t'] < out['t_result'] and {f['stage'] for f in fb} >= {0, 1, 2}, fb
    assert [f['num_checked'] for f in fb] == sorted(f['num_checked'] for f in fb)
    dofs = urdf_actuated_joints(hand_file(FAST_HAND), mimic=False)
    assert any(f['n_best'] for f in fb) and all(n == dofs for f in fb for n in f['best_joint_names'])
    assert len(out['result']['grasps']) == 2 and all(g['verified'] for g in out['result']['grasps'])
    print(f"action: accepted after {out['t_accept']:.2f} s, first feedback {fb[0]['t'] - out['t_accept']:.2f} s "
          f"after acceptance, result after {out['t_result']:.2f} s")


def test_action_cancel_returns_what_was_verified(client, cloud_file):
    out = client.send('goal', request={'num_grasps': 60, 'num_samples': 16, 'verify': True, 'seed': 5,
                                       'timeout': 200.0},
                      cloud=str(cloud_file), frame_id=FRAME, cancel_on_stage='verifying')
    assert out['accepted'] and out['cancel_accepted'], out
    res = out['result']
    assert out['goal_status'] == GOAL_CANCELED and res['status'] == CANCELED, res
    assert res['message'].startswith('canceled:') and all(g['verified'] for g in res['grasps'])
    assert out['t_result'] - out['t_cancel'] < 3.0, out
    print(f"action cancel: result {out['t_result'] - out['t_cancel']:.2f} s after the cancel request")


def test_service_and_action_side_by_side_follow_the_busy_rule(client, cloud_file):
    """One plan at a time: while a goal runs, a service call is answered BUSY and a second goal is rejected."""
    out = client.send('goal', request={'num_grasps': 60, 'num_samples': 16, 'verify': True, 'timeout': 200.0},
                      cloud=str(cloud_file), frame_id=FRAME,
                      during={'call': {'request': {'verify': False}}, 'goal': {'request': {'verify': False}}},
                      cancel_after_feedback=1)
    assert out['accepted'] and 'error' not in out, out
    assert out['during']['call']['status'] == BUSY and 'busy' in out['during']['call']['message']
    assert out['during']['goal_accepted'] is False
    assert out['result']['status'] == CANCELED
    after = call(client, cloud=cloud_file, num_grasps=1, num_samples=4, verify=False)
    assert after['status'] == OK, after  # the slot is free again


def test_late_joiners_get_the_last_result(client, cloud_file):
    out = call(client, cloud=cloud_file, num_grasps=1, num_samples=4, verify=False)
    assert out['status'] == OK
    late = client.send('late_subscribe', topics=['grasps', 'grasp_poses', 'markers', 'hand_status'], wait=30)
    assert all(v['received'] >= 1 for v in late.values()), late
    assert late['grasps']['ids'] == [g['moveit']['id'] for g in out['grasps']]


def test_a_full_robot_description_with_hand_root_link(client, descriptions, cloud_file, logs):
    """An authored 6-joint arm with the Barrett-like hand under its flange: hand_root_link selects the hand;
    no arm joint appears anywhere, and pose_link = the flange reports the flange's pose."""
    from unimorph_harness.arm_description import ARM_JOINTS, FLANGE_TO_HAND_RPY, FLANGE_TO_HAND_XYZ, arm_with_hand

    arm = logs / 'arm_with_barrett.urdf'
    arm.write_text(arm_with_hand(FAST_HAND))
    seen = client.send('status_count')['n']
    sha1 = descriptions.publish(arm)  # without hand_root_link: refused, naming the candidates; the hand stays
    st = client.send('wait_hand', state='rejected', sha1=sha1, after=seen, wait=60)
    assert 'hand_root_link' in st['error'] and "'palm'" in st['error'] and st['hand'] == FAST_HAND, st
    res = client.send('set_params', params={'hand_root_link': 'palm', 'pose_link': 'flange'})['results']
    assert not all(r['successful'] for r in res)  # 'flange' is not in the bare hand in service: refused
    res = client.send('set_params', params={'hand_root_link': 'palm'})['results']
    assert all(r['successful'] for r in res), res
    use_hand(descriptions, client, hand_file(FAST_HAND))
    seen = client.send('status_count')['n']
    descriptions.publish(arm)
    st = client.send('wait_hand', state='loaded', sha1=sha1, after=seen, wait=120)
    assert st.get('state') == 'loaded' and st['ignored_joints'] == ARM_JOINTS and st['hand_root_link'] == 'palm', st
    assert not set(st['joints']) & set(ARM_JOINTS)
    assert all(r['successful'] for r in client.send('set_params', params={'pose_link': 'flange'})['results'])
    st = client.send('wait_hand', state='loaded', sha1=sha1, after=seen, pose_link='flange', wait=60)
    assert st.get('pose_link') == 'flange', st
    out = call(client, cloud=cloud_file, num_grasps=1, num_samples=8, verify=True, seed=3)
    assert out['status'] == OK, out
    T_flange_hand = np.eye(4)
    T_flange_hand[:3, :3], T_flange_hand[:3, 3] = rpy_matrix(FLANGE_TO_HAND_RPY), FLANGE_TO_HAND_XYZ
    for g in out['grasps']:
        assert not set(g['joints']) & set(ARM_JOINTS)
        assert not set(g['moveit']['grasp_posture']['names']) & set(ARM_JOINTS)
        assert g['moveit']['pose_link'] == 'flange' and g['wrist_link'] == 'palm'
        flange = pose_matrix(g['wrist']) @ np.linalg.inv(T_flange_hand)
        assert np.allclose(pose_matrix(g['moveit']['grasp_pose']), flange, atol=1e-6)
    # back to the bare hand: pose_link first ('flange' is not in it), hand_root_link ('palm' is) afterwards
    assert all(r['successful'] for r in client.send('set_params', params={'pose_link': ''})['results'])
    use_hand(descriptions, client, hand_file(FAST_HAND))
    assert all(r['successful'] for r in client.send('set_params', params={'hand_root_link': ''})['results'])


def test_streaming_publishes_results_for_new_clouds(client, cloud_file):
    before = client.send('outputs', settle=0.0)['counts']['grasps']
    res = client.send('set_params', params={'streaming.enabled': True, 'verify': False, 'num_samples': 4})
    assert all(r['successful'] for r in res['results']), res
    client.send('publish_cloud', cloud=str(cloud_file), frame_id=FRAME)
    got = client.send('wait_grasps', after=before, wait=60)
    client.send('set_params', params={'streaming.enabled': False, 'verify': True, 'num_samples': NUM_SAMPLES})
    assert 'error' not in got, got
    assert got['frame_id'] == FRAME and got['hand_name'] == FAST_HAND and got['grasps']


def test_sigint_stops_cleanly(server, client):
    client.close()
    rc = server.stop(signal.SIGINT, timeout=30)
    err = server.stderr()
    assert rc == 0, err[-2000:]
    assert 'Traceback' not in err, err[-3000:]
