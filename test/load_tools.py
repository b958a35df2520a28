"""Load-generating ROS processes for the soak benchmark and the fault tests (each runs as its own process, over DDS).

  python test/load_tools.py stream-clouds CLOUD.npy [CLOUD2.npy ...] --rate HZ [--seconds S] [--switch-every S]
                                           [--topic T] [--frame F] [--reliable]
      Publishes PointCloud2 messages at HZ (a camera: sensor-data QoS unless --reliable), cycling through the given
      clouds every --switch-every seconds. Message k carries header.stamp.sec = k + 1 (nanosec 0), so whoever gets a
      result can tell which message the node used. Prints one JSON line per second ({"published": n, "rate": hz})
      and, at SIGINT/SIGTERM or after --seconds, {"done": true, "published": n, "last_stamp": k}.

The timing loop sleeps to absolute deadlines (no drift); when one message takes longer than the period it does not
try to catch up (a camera drops frames too), and the achieved rate is reported.
"""

from __future__ import annotations

import argparse
import json
import signal
import sys
import time
from pathlib import Path

import numpy as np
import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Header

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))
import msg_adapters as ma  # noqa: E402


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
    args = ap.parse_args()
    stream_clouds(args.clouds, args.rate, args.seconds, args.switch_every, args.topic, args.frame, args.reliable)


if __name__ == '__main__':
    main()
