"""Helper ROS processes for the end-to-end tests (run as separate processes, talking to the node over DDS).

  python -m unimorph_harness.ros_tools publish-description URDF_FILE [--topic T] [--stdin]
      Publishes the file's text on robot_description with transient-local QoS (as robot_state_publisher does)
      and stays alive so late subscribers still receive it; with --stdin, each further line names a file to
      publish next through the same writer. Prints `published <sha1>` each time.

  python -m unimorph_harness.ros_tools client [--node unimorph_grasp] [--cloud-topic object_cloud]
      Reads one JSON command per line on stdin and answers one JSON line on stdout:
        {"op": "call", "request": {...}, "cloud": "x.npy"|null, "frame_id": "f", "wait": s}
        {"op": "calls", "requests": [{...}, ...]}             concurrent calls (BUSY behaviour)
        {"op": "publish_cloud", "cloud": "x.npy"|null, "frame_id": "f", "empty": bool, "nan": bool,
         "best_effort": bool}
        {"op": "status_count"}                                  hand_status messages seen so far
        {"op": "wait_hand", "state": "loaded"|"rejected", "sha1": "...", "after": n, "wait": s, "pose_link": ..}
        {"op": "wait_grasps", "after": n, "wait": s}          a GraspArray on ~/grasps newer than count n
        {"op": "outputs"}                                     what arrived on the node's output topics
        {"op": "set_params", "params": {name: value}} / {"op": "describe_params", "names": [...]}
        {"op": "goal", "request": {...}, "cloud": .., "cancel_after_feedback": n, "cancel_on_stage": "verifying",
         "during": {"call": {...}, "goal": {...}}, "mark_verified": "file"}   ~/plan_grasps with feedback, cancel,
                                                              what a service call / second goal get meanwhile, and
                                                              a file touched once a grasp passed
        {"op": "late_subscribe", "topics": ["grasps", ...], "wait": s}   new latched subscribers, after the fact
        {"op": "quit"}
"""

from __future__ import annotations

import argparse
import hashlib
import json
import sys
import threading
import time
from pathlib import Path

import numpy as np
import rclpy
from geometry_msgs.msg import PoseArray
from rcl_interfaces.srv import DescribeParameters, SetParameters
from rclpy.action import ActionClient
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

import msg_adapters as ma
from msg_adapters.moveit import executable_record
from msg_adapters.results import hand_status_record
from unimorph_grasp_interfaces.action import PlanGrasps
from unimorph_grasp_interfaces.msg import GraspArray, HandStatus
from unimorph_grasp_interfaces.srv import GenerateGrasps

# how long a request's acknowledgement (goal response, cancel response, a BUSY answer) may take on a loaded machine
ANSWER_S = 120.0
LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)


def publish_description(path: str, topic: str, follow_stdin: bool) -> None:
    """Publish the URDF; with `follow_stdin`, publish each further file named on stdin through the same writer
    (as robot_state_publisher does when its parameter changes: no rediscovery, the node gets it at once)."""
    rclpy.init()
    node = Node('test_description_publisher')
    pub = node.create_publisher(String, topic, LATCHED)

    def send(p: str) -> None:
        text = Path(p).read_text()
        pub.publish(String(data=text))
        print(f'published {hashlib.sha1(text.encode()).hexdigest()}', flush=True)

    send(path)
    executor = MultiThreadedExecutor(num_threads=2)
    executor.add_node(node)
    try:
        if follow_stdin:
            threading.Thread(target=executor.spin, daemon=True).start()
            for line in sys.stdin:
                if line.strip():
                    send(line.strip())
        else:
            executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()


def grasp_to_json(g) -> dict:
    """The hand's own fields (GraspRecord) and the MoveIt-shaped ones under 'moveit'."""
    return {**ma.from_grasp(g).to_json(), 'moveit': executable_record(g),
            'stamp': [int(g.header.stamp.sec), int(g.header.stamp.nanosec)]}  # the cloud's: which cloud was used


def response_to_json(resp) -> dict:
    """A GenerateGrasps response or a PlanGrasps result (same fields)."""
    return {'status': int(resp.status), 'status_name': ma.status_name(resp.status), 'message': resp.message,
            'hand_name': resp.hand_name, 'grasps': [grasp_to_json(g) for g in resp.grasps],
            'num_points': resp.num_points, 'num_candidates': resp.num_candidates, 'num_verified': resp.num_verified,
            'rounds': resp.rounds, 'time_preprocess': resp.time_preprocess, 'time_sampling': resp.time_sampling,
            'time_verification': resp.time_verification, 'time_total': resp.time_total}


class Client(Node):
    """Calls the node's service, publishes clouds, and records what the node publishes."""

    def __init__(self, target: str, cloud_topic: str = 'object_cloud'):
        super().__init__('test_grasp_client')
        self.target = target
        self.srv = self.create_client(GenerateGrasps, f'/{target}/generate_grasps')
        self.action = ActionClient(self, PlanGrasps, f'/{target}/plan_grasps')
        self.set_srv = self.create_client(SetParameters, f'/{target}/set_parameters')
        self.describe_srv = self.create_client(DescribeParameters, f'/{target}/describe_parameters')
        self.cloud_pub = self.create_publisher(PointCloud2, cloud_topic, 10)
        # camera drivers often publish best effort (sensor data QoS): the node must accept both
        self.cloud_pub_best_effort = self.create_publisher(PointCloud2, cloud_topic, qos_profile_sensor_data)
        self.lock = threading.Lock()
        self.hand_status: list[dict] = []
        self.outputs: dict[str, list] = {'grasps': [], 'grasp_poses': [], 'joint_states': [], 'markers': []}
        self.create_subscription(HandStatus, f'/{target}/hand_status', self._on_status, LATCHED)
        self.create_subscription(GraspArray, f'/{target}/grasps', lambda m: self._rec('grasps', m), LATCHED)
        self.create_subscription(PoseArray, f'/{target}/grasp_poses', lambda m: self._rec('grasp_poses', m),
                                 LATCHED)
        self.create_subscription(JointState, f'/{target}/best_grasp/joint_states',
                                 lambda m: self._rec('joint_states', m), 10)
        self.create_subscription(MarkerArray, f'/{target}/markers', lambda m: self._rec('markers', m), LATCHED)
        self.late: dict[str, list] = {}
        self._late_subscriptions: list = []  # see op_late_subscribe

    def _on_status(self, msg: HandStatus) -> None:
        with self.lock:
            self.hand_status.append(hand_status_record(msg))

    def _rec(self, key: str, msg) -> None:
        with self.lock:
            self.outputs[key].append(msg)

    # -- ops ---------------------------------------------------------------------------------------------------
    def _request(self, spec: dict) -> GenerateGrasps.Request:
        req = GenerateGrasps.Request()
        for k, v in (spec.get('request') or {}).items():
            setattr(req, k, v)
        if spec.get('cloud'):
            req.cloud = ma.xyz_to_pointcloud2(np.load(spec['cloud']), frame_id=spec.get('frame_id', 'object'))
        if spec.get('empty'):
            req.cloud = ma.empty_cloud(frame_id=spec.get('frame_id', 'object'))
        if spec.get('nan'):
            req.cloud = ma.xyz_to_pointcloud2(np.full((500, 3), np.nan), frame_id=spec.get('frame_id', 'object'))
        return req

    def _await(self, future, wait: float, what: str = 'answer'):
        end = time.monotonic() + wait
        while not future.done() and time.monotonic() < end:
            time.sleep(0.01)
        if not future.done():
            raise TimeoutError(f'no {what} within {wait} s')
        return future.result()

    def op_call(self, cmd: dict) -> dict:
        if not self.srv.wait_for_service(timeout_sec=cmd.get('wait', 60)):
            return {'error': 'service not available'}
        t0 = time.monotonic()
        resp = self._await(self.srv.call_async(self._request(cmd)), cmd.get('wait', 600))
        out = response_to_json(resp)
        out['client_seconds'] = time.monotonic() - t0
        return out

    def op_calls(self, cmd: dict) -> dict:
        if not self.srv.wait_for_service(timeout_sec=60):
            return {'error': 'service not available'}
        futures = []
        for spec in cmd['requests']:
            futures.append(self.srv.call_async(self._request(spec)))
            time.sleep(cmd.get('stagger', 0.2))
        return {'responses': [response_to_json(self._await(f, cmd.get('wait', 600))) for f in futures]}

    def op_publish_cloud(self, cmd: dict) -> dict:
        header = Header(frame_id=cmd.get('frame_id', 'object'), stamp=self.get_clock().now().to_msg())
        if cmd.get('empty'):
            msg = ma.empty_cloud(header=header)
        elif cmd.get('nan'):
            msg = ma.xyz_to_pointcloud2(np.full((500, 3), np.nan), header=header)
        else:
            msg = ma.xyz_to_pointcloud2(np.load(cmd['cloud']), header=header)
        pub = self.cloud_pub_best_effort if cmd.get('best_effort') else self.cloud_pub
        end = time.monotonic() + cmd.get('wait', 20)
        while pub.get_subscription_count() == 0 and time.monotonic() < end:
            time.sleep(0.05)
        # sensor-data (best effort) subscribers: send a few copies, as a camera would keep publishing
        for _ in range(cmd.get('copies', 3)):
            pub.publish(msg)
            time.sleep(0.1)
        return {'subscribers': pub.get_subscription_count()}

    def op_status_count(self, cmd: dict) -> dict:
        with self.lock:
            return {'n': len(self.hand_status)}

    def op_wait_hand(self, cmd: dict) -> dict:
        end = time.monotonic() + cmd.get('wait', 60)
        while time.monotonic() < end:
            with self.lock:
                for st in reversed(self.hand_status[cmd.get('after', 0):]):
                    if st.get('state') == cmd['state'] and st.get('sha1') == cmd['sha1'] and (
                            'pose_link' not in cmd or st.get('pose_link') == cmd['pose_link']):
                        return st
            time.sleep(0.05)
        with self.lock:
            return {'error': 'timeout', 'seen': self.hand_status[-3:]}

    def op_wait_grasps(self, cmd: dict) -> dict:
        end = time.monotonic() + cmd.get('wait', 60)
        while time.monotonic() < end:
            with self.lock:
                if len(self.outputs['grasps']) > cmd.get('after', 0):
                    m = self.outputs['grasps'][-1]
                    return {'count': len(self.outputs['grasps']), 'hand_name': m.hand_name,
                            'frame_id': m.header.frame_id, 'grasps': [grasp_to_json(g) for g in m.grasps]}
            time.sleep(0.05)
        return {'error': 'timeout'}

    def op_outputs(self, cmd: dict) -> dict:
        time.sleep(cmd.get('settle', 0.5))
        with self.lock:
            o = {k: v[-1] if v else None for k, v in self.outputs.items()}
            counts = {k: len(v) for k, v in self.outputs.items()}
        out: dict = {'counts': counts}
        if o['grasps'] is not None:
            out['grasps'] = {'n': len(o['grasps'].grasps), 'frame_id': o['grasps'].header.frame_id,
                             'hand_name': o['grasps'].hand_name}
        if o['grasp_poses'] is not None:
            out['grasp_poses'] = {'n': len(o['grasp_poses'].poses), 'frame_id': o['grasp_poses'].header.frame_id}
        if o['joint_states'] is not None:
            out['joint_states'] = {'name': list(o['joint_states'].name),
                                   'position': list(o['joint_states'].position)}
        if o['markers'] is not None:
            ms = o['markers'].markers
            out['markers'] = {'n': len(ms), 'first_action': ms[0].action if ms else None,
                              'frames': sorted({m.header.frame_id for m in ms[1:]}),
                              'namespaces': sorted({m.ns for m in ms[1:]})}
        return out

    def op_goal(self, cmd: dict) -> dict:
        """Send a PlanGrasps goal; record feedback times; cancel on a condition; meanwhile (after the first
        feedback) make a service call and send a second goal if asked. Times are seconds since the goal was sent."""
        if not self.action.wait_for_server(timeout_sec=cmd.get('wait_server', 60)):
            return {'error': 'action server not available'}
        goal = PlanGrasps.Goal()
        req = self._request(cmd)
        for name in PlanGrasps.Goal.get_fields_and_field_types():
            setattr(goal, name, getattr(req, name))
        feedback: list[dict] = []
        t0 = time.monotonic()
        first_feedback = threading.Event()

        def on_feedback(msg) -> None:
            f = msg.feedback
            feedback.append({'t': time.monotonic() - t0, 'stage': int(f.stage), 'round': f.round,
                             'num_candidates': f.num_candidates, 'num_checked': f.num_checked,
                             'num_verified': f.num_verified, 'elapsed': f.elapsed, 'n_best': len(f.best_grasps),
                             'best_joint_names': [list(g.grasp_posture.joint_names) for g in f.best_grasps]})
            first_feedback.set()
            if cmd.get('mark_verified') and f.num_verified > 0:  # the test acts once a grasp passed
                Path(cmd['mark_verified']).touch()
        handle = self._await(self.action.send_goal_async(goal, feedback_callback=on_feedback), ANSWER_S,
                             'goal response')
        out: dict = {'accepted': bool(handle.accepted), 't_accept': time.monotonic() - t0, 'feedback': feedback}
        if not handle.accepted:
            return out
        try:
            return self._follow_goal(cmd, handle, out, feedback, first_feedback, t0)
        except Exception as exc:
            # a failed check must not leave the goal running: the node would answer BUSY to the next tests
            handle.cancel_goal_async()
            try:
                self._await(handle.get_result_async(), ANSWER_S, 'result after the cancel')
                left = ''
            except TimeoutError:
                left = ', still running'
            out['error'] = f'{type(exc).__name__}: {exc} (goal cancelled{left})'
            return out

    def _follow_goal(self, cmd: dict, handle, out: dict, feedback: list, first_feedback, t0: float) -> dict:
        result_future = handle.get_result_async()
        during = cmd.get('during') or {}
        if during and first_feedback.wait(60):
            out['during'] = {}
            if 'call' in during:
                resp = self._await(self.srv.call_async(self._request(during['call'])), ANSWER_S, 'service response')
                out['during']['call'] = response_to_json(resp)
            if 'goal' in during:
                g2 = PlanGrasps.Goal()
                for name in PlanGrasps.Goal.get_fields_and_field_types():
                    setattr(g2, name, getattr(self._request(during['goal']), name))
                h2 = self._await(self.action.send_goal_async(g2), ANSWER_S, 'second goal response')
                out['during']['goal_accepted'] = bool(h2.accepted)
        stage = {'preprocessing': 0, 'proposing': 1, 'verifying': 2}.get(cmd.get('cancel_on_stage', ''), None)
        n_cancel = cmd.get('cancel_after_feedback')
        end = time.monotonic() + cmd.get('wait', 600)
        while not result_future.done() and time.monotonic() < end:
            want = (n_cancel is not None and len(feedback) >= n_cancel) or (
                stage is not None and any(f['stage'] == stage for f in feedback))
            if want and 't_cancel' not in out:
                out['t_cancel'] = time.monotonic() - t0
                cancel = self._await(handle.cancel_goal_async(), ANSWER_S, 'cancel response')
                out['cancel_accepted'] = len(cancel.goals_canceling) > 0
            time.sleep(0.01)
        if not result_future.done():
            handle.cancel_goal_async()
            return {**out, 'error': 'no result (goal cancelled)'}
        wrapped = result_future.result()
        out['t_result'] = time.monotonic() - t0
        out['goal_status'] = int(wrapped.status)
        out['result'] = response_to_json(wrapped.result)
        return out

    def op_late_subscribe(self, cmd: dict) -> dict:
        """Subscribe now (after results were published) and report what arrives: the latched last result."""
        types = {'grasps': GraspArray, 'grasp_poses': PoseArray, 'markers': MarkerArray, 'hand_status': HandStatus}
        got: dict[str, list] = {t: [] for t in cmd['topics']}
        active = [True]

        def keep(topic: str):
            return lambda msg: got[topic].append(msg) if active[0] else None

        # kept, not destroyed: destroying a subscription from this thread while the executor waits on it in the
        # spin thread kills the spin thread (rclpy InvalidHandle, seen in CI); they go with the node
        self._late_subscriptions += [self.create_subscription(types[t], f'/{self.target}/{t}', keep(t),
                                                              LATCHED if cmd.get('latched', True) else 10)
                                     for t in cmd['topics']]
        end = time.monotonic() + cmd.get('wait', 20)
        while time.monotonic() < end and not all(got.values()):
            time.sleep(0.05)
        active[0] = False
        out = {}
        for t, msgs in got.items():
            out[t] = {'received': len(msgs)}
            if msgs and t == 'grasps':
                out[t].update(hand_name=msgs[-1].hand_name, n=len(msgs[-1].grasps),
                              ids=[g.id for g in msgs[-1].grasps])
        return out

    def op_set_params(self, cmd: dict) -> dict:
        if not self.set_srv.wait_for_service(timeout_sec=20):
            return {'error': 'parameter service not available'}
        req = SetParameters.Request(parameters=[Parameter(k, value=v).to_parameter_msg()
                                                for k, v in cmd['params'].items()])
        resp = self._await(self.set_srv.call_async(req), 20)
        return {'results': [{'successful': r.successful, 'reason': r.reason} for r in resp.results]}

    def op_describe_params(self, cmd: dict) -> dict:
        if not self.describe_srv.wait_for_service(timeout_sec=20):
            return {'error': 'parameter service not available'}
        resp = self._await(self.describe_srv.call_async(DescribeParameters.Request(names=cmd['names'])), 20)
        return {'descriptors': [{'name': d.name, 'type': d.type, 'description': d.description,
                                 'read_only': d.read_only,
                                 'integer_range': [(r.from_value, r.to_value) for r in d.integer_range],
                                 'floating_point_range': [(r.from_value, r.to_value)
                                                          for r in d.floating_point_range]}
                                for d in resp.descriptors]}


def serve_commands(handler) -> None:
    """Say ready, then answer JSON commands from stdin (one per line) with `handler.op_<op>(cmd)` as JSON on stdout
    until 'quit', end of input or Ctrl-C; an exception becomes {'error': ...} for the test to report."""
    print(json.dumps({'ready': True}), flush=True)
    try:
        for line in sys.stdin:
            if not line.strip():
                continue
            cmd = json.loads(line)
            if cmd['op'] == 'quit':
                break
            try:
                out = getattr(handler, 'op_' + cmd['op'])(cmd)
            except Exception as exc:  # noqa: BLE001  reported to the test, which fails with the reason
                out = {'error': f'{type(exc).__name__}: {exc}'}
            print(json.dumps(out), flush=True)
    except KeyboardInterrupt:
        pass


def run_client(target: str, cloud_topic: str) -> None:
    rclpy.init()
    node = Client(target, cloud_topic)
    executor = MultiThreadedExecutor(num_threads=3)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        serve_commands(node)
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()


def main() -> None:
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest='cmd', required=True)
    p = sub.add_parser('publish-description')
    p.add_argument('urdf')
    p.add_argument('--topic', default='robot_description')
    p.add_argument('--stdin', action='store_true', help='publish each further file path read from stdin')
    c = sub.add_parser('client')
    c.add_argument('--node', default='unimorph_grasp')
    c.add_argument('--cloud-topic', default='object_cloud')
    args = ap.parse_args()
    if args.cmd == 'publish-description':
        publish_description(args.urdf, args.topic, args.stdin)
    else:
        run_client(args.node, args.cloud_topic)


if __name__ == '__main__':
    main()
