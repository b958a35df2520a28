"""Helper ROS processes for the end-to-end tests (run as separate processes, talking to the node over DDS).

  python test/ros_tools.py publish-description URDF_FILE [--topic T] [--stdin]
      Publishes the file's text on robot_description with transient-local QoS (as robot_state_publisher does)
      and stays alive so late subscribers still receive it; with --stdin, each further line names a file to
      publish next through the same writer. Prints `published <sha1>` each time.

  python test/ros_tools.py client [--node unimorph_grasp]
      Reads one JSON command per line on stdin and answers one JSON line on stdout:
        {"op": "call", "request": {...}, "cloud": "x.npy"|null, "frame_id": "f", "wait": s}
        {"op": "calls", "requests": [{...}, ...]}             concurrent calls (BUSY behaviour)
        {"op": "publish_cloud", "cloud": "x.npy"|null, "frame_id": "f", "empty": bool, "nan": bool,
         "best_effort": bool}
        {"op": "status_count"}                                  hand_status messages seen so far
        {"op": "wait_hand", "state": "loaded"|"rejected", "sha1": "...", "after": n, "wait": s}
        {"op": "wait_grasps", "after": n, "wait": s}          a GraspArray on ~/grasps newer than count n
        {"op": "outputs"}                                     what arrived on the node's output topics
        {"op": "set_params", "params": {name: value}} / {"op": "describe_params", "names": [...]}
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
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

from unimorph_grasp_interfaces.msg import GraspArray
from unimorph_grasp_interfaces.srv import GenerateGrasps

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import msg_adapters as ma  # noqa: E402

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


def response_to_json(resp: GenerateGrasps.Response) -> dict:
    return {'status': int(resp.status), 'status_name': ma.status_name(resp.status), 'message': resp.message,
            'hand_name': resp.hand_name, 'grasps': [ma.from_grasp(g).to_json() for g in resp.grasps],
            'num_points': resp.num_points, 'num_candidates': resp.num_candidates, 'num_verified': resp.num_verified,
            'time_preprocess': resp.time_preprocess, 'time_sampling': resp.time_sampling,
            'time_verification': resp.time_verification, 'time_total': resp.time_total}


class Client(Node):
    """Calls the node's service, publishes clouds, and records what the node publishes."""

    def __init__(self, target: str):
        super().__init__('test_grasp_client')
        self.target = target
        self.srv = self.create_client(GenerateGrasps, f'/{target}/generate_grasps')
        self.set_srv = self.create_client(SetParameters, f'/{target}/set_parameters')
        self.describe_srv = self.create_client(DescribeParameters, f'/{target}/describe_parameters')
        self.cloud_pub = self.create_publisher(PointCloud2, 'object_cloud', 10)
        # camera drivers often publish best effort (sensor data QoS): the node must accept both
        self.cloud_pub_best_effort = self.create_publisher(PointCloud2, 'object_cloud', qos_profile_sensor_data)
        self.lock = threading.Lock()
        self.hand_status: list[dict] = []
        self.outputs: dict[str, list] = {'grasps': [], 'grasp_poses': [], 'joint_states': [], 'markers': []}
        self.create_subscription(String, f'/{target}/hand_status', self._on_status, LATCHED)
        self.create_subscription(GraspArray, f'/{target}/grasps', lambda m: self._rec('grasps', m), 10)
        self.create_subscription(PoseArray, f'/{target}/grasp_poses', lambda m: self._rec('grasp_poses', m), 10)
        self.create_subscription(JointState, f'/{target}/best_grasp/joint_states',
                                 lambda m: self._rec('joint_states', m), 10)
        self.create_subscription(MarkerArray, f'/{target}/markers', lambda m: self._rec('markers', m), 10)

    def _on_status(self, msg: String) -> None:
        with self.lock:
            self.hand_status.append(json.loads(msg.data))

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

    def _await(self, future, wait: float):
        end = time.monotonic() + wait
        while not future.done() and time.monotonic() < end:
            time.sleep(0.01)
        if not future.done():
            raise TimeoutError(f'no answer within {wait} s')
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
                    if st.get('state') == cmd['state'] and st.get('sha1') == cmd['sha1']:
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
                            'frame_id': m.header.frame_id, 'grasps': [ma.from_grasp(g).to_json() for g in m.grasps]}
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


def run_client(target: str) -> None:
    rclpy.init()
    node = Client(target)
    executor = MultiThreadedExecutor(num_threads=3)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    print(json.dumps({'ready': True}), flush=True)
    try:
        for line in sys.stdin:
            if not line.strip():
                continue
            cmd = json.loads(line)
            if cmd['op'] == 'quit':
                break
            try:
                out = getattr(node, 'op_' + cmd['op'])(cmd)
            except Exception as exc:  # noqa: BLE001  reported to the test, which fails with the reason
                out = {'error': f'{type(exc).__name__}: {exc}'}
            print(json.dumps(out), flush=True)
    except KeyboardInterrupt:
        pass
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
    args = ap.parse_args()
    if args.cmd == 'publish-description':
        publish_description(args.urdf, args.topic, args.stdin)
    else:
        run_client(args.node)


if __name__ == '__main__':
    main()
