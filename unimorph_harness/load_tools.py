"""Load-generating ROS processes for the soak benchmark and the fault tests (each runs as its own process, over DDS).

  python -m unimorph_harness.load_tools stream-clouds CLOUD.npy [CLOUD2.npy ...] --rate HZ [--seconds S]
                                        [--switch-every S] [--topic T] [--frame F] [--reliable]
      Publishes PointCloud2 messages at HZ (a camera: sensor-data QoS unless --reliable), cycling through the given
      clouds every --switch-every seconds. Message k carries header.stamp.sec = k + 1 (nanosec 0), so whoever gets a
      result can tell which message the node used. Prints one JSON line per second ({"published": n, "rate": hz})
      and, at SIGINT/SIGTERM or after --seconds, {"done": true, "published": n, "last_stamp": k}.

  python -m unimorph_harness.load_tools fuzz-client [--node unimorph_grasp]
      Reads one JSON command per line, answers one JSON line (latency = client seconds from call to answer):
        {"op": "cloud", "spec": <hostile.cloud_specs spec> | "five_million", "request": {...}, "wait": s}
        {"op": "request", "request": {...}, "via": "service"|"action", "cancel_after": s|null, "wait": s}
        {"op": "urdf", "text": "...", "wait": s}     publish on robot_description, wait for its ~/hand_status
        {"op": "quit"}
      Messages are built from the specs by unimorph_harness/hostile.py, so the test process (hypothesis) and this
      process agree on what was sent.

The timing loop sleeps to absolute deadlines (no drift); when one message takes longer than the period it does not
try to catch up (a camera drops frames too), and the achieved rate is reported.
"""

from __future__ import annotations

import argparse
import json
import signal
import time

import numpy as np
import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

import msg_adapters as ma
from unimorph_harness.ros_tools import serve_commands


def stream_clouds(files: list[str], rate: float, seconds: float, switch_every: float, topic: str, frame: str,
                  reliable: bool) -> None:
    rclpy.init()
    node = Node('load_cloud_streamer')
    qos = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE) if reliable else qos_profile_sensor_data
    pub = node.create_publisher(PointCloud2, topic, qos)
    templates = [ma.xyz_to_pointcloud2(np.load(f), frame_id=frame) for f in files]
    stop = [False]

    def on_signal(*_):
        stop[0] = True
    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    period = 1.0 / rate
    t0 = time.monotonic()
    nxt, n, last_report = t0, 0, t0
    try:
        while not stop[0] and (seconds <= 0 or time.monotonic() - t0 < seconds):
            now = time.monotonic()
            if now < nxt:
                time.sleep(min(nxt - now, 0.05))
                continue
            which = int((now - t0) / switch_every) % len(templates) if switch_every > 0 else 0
            msg = PointCloud2()
            t = templates[which]
            msg.header = Header(frame_id=frame)
            msg.header.stamp.sec = n + 1
            msg.height, msg.width, msg.fields = t.height, t.width, t.fields
            msg.is_bigendian, msg.point_step, msg.row_step = t.is_bigendian, t.point_step, t.row_step
            msg.data, msg.is_dense = t.data, t.is_dense
            pub.publish(msg)
            n += 1
            nxt = max(nxt + period, now)  # never burst to catch up
            if now - last_report >= 1.0:
                print(json.dumps({'published': n, 'rate': n / (now - t0)}), flush=True)
                last_report = now
    finally:
        print(json.dumps({'done': True, 'published': n, 'last_stamp': n,
                          'rate': n / max(time.monotonic() - t0, 1e-9)}), flush=True)
        node.destroy_node()
        rclpy.try_shutdown()


class FuzzClient:
    """Sends hostile clouds, requests and URDFs to the node (built from hostile.py specs) and times the answers."""

    def __init__(self, target: str):
        import threading

        from rclpy.action import ActionClient
        from rclpy.executors import MultiThreadedExecutor
        from rclpy.qos import DurabilityPolicy
        from std_msgs.msg import String

        from unimorph_grasp_interfaces.action import PlanGrasps
        from unimorph_grasp_interfaces.msg import HandStatus
        from unimorph_grasp_interfaces.srv import GenerateGrasps

        self.node = Node('fuzz_client')
        self.Request, self.Goal, self.String = GenerateGrasps.Request, PlanGrasps.Goal, String
        self.srv = self.node.create_client(GenerateGrasps, f'/{target}/generate_grasps')
        self.action = ActionClient(self.node, PlanGrasps, f'/{target}/plan_grasps')
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        self.desc = self.node.create_publisher(String, 'robot_description', latched)
        self.status: dict[str, dict] = {}
        self.node.create_subscription(HandStatus, f'/{target}/hand_status', self._on_status, latched)
        from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh
        duck = sample_cloud(scaled_mesh('pb_duck', 0.08), 1024, seed=0)[0].astype(np.float64)
        self.cloud = ma.xyz_to_pointcloud2(duck + np.array([0.4, -0.1, 0.6]), frame_id='fuzz')  # requests' cloud
        self.executor = MultiThreadedExecutor(num_threads=3)
        self.executor.add_node(self.node)
        threading.Thread(target=self.executor.spin, daemon=True).start()

    def _on_status(self, m) -> None:
        self.status[m.sha1] = {'state': int(m.state), 'error_type': m.error_type, 'error': m.error[:300],
                               'hand': m.hand_name, 't': time.monotonic()}

    @staticmethod
    def _wait(future, seconds: float):
        end = time.monotonic() + seconds
        while not future.done() and time.monotonic() < end:
            time.sleep(0.002)
        return future.result() if future.done() else None

    def _fill(self, req, fields: dict):
        from unimorph_harness import hostile
        for k, v in hostile.request_fields(fields).items():
            setattr(req, k, v)
        return req

    def _answer(self, resp, t0: float) -> dict:
        if resp is None:
            return {'lost': True, 'latency': time.monotonic() - t0}
        return {'status': int(resp.status), 'message': resp.message[:300], 'grasps': len(resp.grasps),
                'latency': time.monotonic() - t0}

    def op_cloud(self, cmd: dict) -> dict:
        from unimorph_harness import hostile
        msg = hostile.five_million_points() if cmd['spec'] == 'five_million' else hostile.build_cloud(cmd['spec'])
        req = self._fill(self.Request(), {'num_grasps': 1, 'num_samples': 4, 'timeout': 2.0, 'verify': False,
                                          **cmd.get('request', {})})
        req.cloud = msg
        if not self.srv.wait_for_service(timeout_sec=30):
            return {'error': 'service not available'}
        t0 = time.monotonic()
        return self._answer(self._wait(self.srv.call_async(req), cmd.get('wait', 60)), t0)

    def op_request(self, cmd: dict) -> dict:
        fields = cmd['request']
        if cmd.get('via') == 'action':
            goal = self._fill(self.Goal(), fields)
            goal.cloud = self.cloud
            if not self.action.wait_for_server(timeout_sec=30):
                return {'error': 'action server not available'}
            t0 = time.monotonic()
            handle = self._wait(self.action.send_goal_async(goal), 30)
            if handle is None or not handle.accepted:
                return {'status': 6 if handle is not None else -1, 'message': 'goal rejected',
                        'latency': time.monotonic() - t0, 'rejected': True}
            result = handle.get_result_async()
            t_cancel = None
            if cmd.get('cancel_after') is not None:
                end = time.monotonic() + cmd['cancel_after']
                while not result.done() and time.monotonic() < end:
                    time.sleep(0.005)
                if not result.done():
                    t_cancel = time.monotonic()
                    handle.cancel_goal_async()
            wrapped = self._wait(result, cmd.get('wait', 60))
            out = self._answer(wrapped.result if wrapped is not None else None, t0)
            out['after_cancel'] = time.monotonic() - t_cancel if t_cancel is not None else None
            return out
        req = self._fill(self.Request(), fields)
        req.cloud = self.cloud
        if not self.srv.wait_for_service(timeout_sec=30):
            return {'error': 'service not available'}
        t0 = time.monotonic()
        return self._answer(self._wait(self.srv.call_async(req), cmd.get('wait', 60)), t0)

    def op_urdf(self, cmd: dict) -> dict:
        import hashlib
        text = cmd['text']
        sha = hashlib.sha1(text.encode()).hexdigest()
        self.status.pop(sha, None)
        t0 = time.monotonic()
        self.desc.publish(self.String(data=text))
        end = t0 + cmd.get('wait', 30)
        while sha not in self.status and time.monotonic() < end:
            time.sleep(0.005)
        if sha not in self.status:
            return {'lost': True, 'latency': time.monotonic() - t0}
        return {**self.status[sha], 'latency': self.status[sha]['t'] - t0}


def fuzz_client(target: str) -> None:
    rclpy.init()
    client = FuzzClient(target)
    try:
        serve_commands(client)
    finally:
        client.executor.shutdown(timeout_sec=1.0)
        client.node.destroy_node()
        rclpy.try_shutdown()


def main() -> None:
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest='cmd', required=True)
    s = sub.add_parser('stream-clouds')
    s.add_argument('clouds', nargs='+')
    s.add_argument('--rate', type=float, default=30.0)
    s.add_argument('--seconds', type=float, default=0.0, help='0 = until SIGINT/SIGTERM')
    s.add_argument('--switch-every', type=float, default=0.0, help='seconds per cloud when several are given')
    s.add_argument('--topic', default='object_cloud')
    s.add_argument('--frame', default='camera_depth_optical_frame')
    s.add_argument('--reliable', action='store_true')
    f = sub.add_parser('fuzz-client')
    f.add_argument('--node', default='unimorph_grasp')
    args = ap.parse_args()
    if args.cmd == 'fuzz-client':
        fuzz_client(args.node)
        return
    stream_clouds(args.clouds, args.rate, args.seconds, args.switch_every, args.topic, args.frame, args.reliable)


if __name__ == '__main__':
    main()
