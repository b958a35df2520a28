"""`make demo`: the whole product once, visibly, on a fresh machine.

Starts the installed `server` the way `ros2 run unimorph_grasp_ros server` finds it (ament index prefix +
lib/unimorph_grasp_ros/server), publishes an embedded hand on robot_description (transient local, like
robot_state_publisher) and a cloud of a pybullet_data object on `object_cloud`, calls
/unimorph_grasp/generate_grasps, prints the verified grasps, switches to the next hand, and writes a PNG of the
best grasps per hand to out/. DDS stays on loopback on a random domain of its own.
"""

from __future__ import annotations

import argparse
import signal
import subprocess
import sys
import time
from pathlib import Path

from unimorph_grasp_ros.local_dds import isolate_dds

REPO = Path(__file__).resolve().parents[1]


def render(hand, mesh, grasps, out: Path, title: str) -> Path:
    """The object and the hand at each of the best grasps: a row per grasp, two framed views, its score above."""
    import numpy as np

    from unimorph_grasp_ros.physics import GraspCandidate
    from unimorph_grasp_ros.physics.render_grasp import render_grasps

    items = [(GraspCandidate(g.position, g.quaternion, hand.joints_from_dict(g.joints_dict())), None,
              f'{title} #{i + 1}: score {g.score:.3f}, {"verified" if g.verified else "unverified"}, '
              f'moved {1000 * g.displacement:.1f} mm') for i, g in enumerate(grasps)]
    # the cloud's frame is a camera's optical frame: y points down
    return render_grasps(hand, mesh, items, out, height=300, up=np.array([0.0, -1.0, 0.0]))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hands', nargs='+', default=['allegro_like', 'barrett_like', 'shadow_like'])
    ap.add_argument('--object', default='pb_duck', help='object id of synthesis.catalog (pybullet_data)')
    ap.add_argument('--size', type=float, default=0.08, help='largest extent of the object [m]')
    ap.add_argument('--num-grasps', type=int, default=3)
    ap.add_argument('--num-samples', type=int, default=32)
    ap.add_argument('--planner', default='')
    ap.add_argument('--out', default=str(REPO / 'out'))
    args = ap.parse_args()
    domain = isolate_dds()

    import numpy as np
    import rclpy
    from ament_index_python.packages import get_package_prefix
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from sensor_msgs.msg import PointCloud2
    from std_msgs.msg import Header, String

    import msg_adapters as ma
    from unimorph_grasp_interfaces.msg import HandStatus
    from unimorph_grasp_interfaces.srv import GenerateGrasps
    from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    exe = Path(get_package_prefix('unimorph_grasp_ros')) / 'lib' / 'unimorph_grasp_ros' / 'server'
    print(f'[demo] ROS_DOMAIN_ID={domain} (loopback only); starting {exe}')
    out_dir = Path(args.out)
    out_dir.mkdir(parents=True, exist_ok=True)
    log = open(out_dir / 'demo_server.log', 'w')
    server = subprocess.Popen([str(exe), '--ros-args', '-p', 'verifier.workers:=2'], stdout=log, stderr=log)
    rclpy.init()
    node = Node('unimorph_grasp_demo')
    try:
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        desc_pub = node.create_publisher(String, 'robot_description', latched)
        cloud_pub = node.create_publisher(PointCloud2, 'object_cloud', 10)
        status: list[HandStatus] = []
        node.create_subscription(HandStatus, '/unimorph_grasp/hand_status', status.append, latched)
        client = node.create_client(GenerateGrasps, '/unimorph_grasp/generate_grasps')
        t0 = time.monotonic()
        while not client.wait_for_service(timeout_sec=1.0):
            if server.poll() is not None or time.monotonic() - t0 > 120:
                print((out_dir / 'demo_server.log').read_text()[-3000:])
                raise SystemExit('[demo] server did not come up')
        print(f'[demo] service up after {time.monotonic() - t0:.1f} s')

        mesh = scaled_mesh(args.object, args.size)
        center = np.array([0.45, 0.0, 0.10])  # in the camera frame, as a depth camera would see it
        points = sample_cloud(mesh, 2048, seed=0)[0].astype(np.float64) + center
        frame = 'camera_depth_optical_frame'
        summary = []
        for hand_name in args.hands:
            urdf_path = embedded_hands_dir() / f'{hand_name}.urdf'
            hand = load_hand(urdf_path)
            seen = len(status)
            desc_pub.publish(String(data=urdf_path.read_text()))
            end = time.monotonic() + 60
            while not any(s.hand_name == hand_name and s.state == HandStatus.LOADED for s in status[seen:]):
                rclpy.spin_once(node, timeout_sec=0.1)
                if time.monotonic() > end:
                    raise SystemExit(f'[demo] node did not load {hand_name}: {status[-1:]}')
            # the cloud goes out on the topic (as from a segmentation node); the request leaves `cloud` empty
            cloud = ma.xyz_to_pointcloud2(points, header=Header(frame_id=frame, stamp=node.get_clock().now().to_msg()))
            for _ in range(3):
                cloud_pub.publish(cloud)
                rclpy.spin_once(node, timeout_sec=0.1)
            req = GenerateGrasps.Request(num_grasps=args.num_grasps, num_samples=args.num_samples, verify=True,
                                         timeout=120.0, planner=args.planner)
            t1 = time.monotonic()
            future = client.call_async(req)
            rclpy.spin_until_future_complete(node, future, timeout_sec=200)
            resp = future.result()
            if resp is None:
                raise SystemExit('[demo] no answer from the service')
            dt = time.monotonic() - t1
            print(f'\n[demo] {hand_name}: {ma.status_name(resp.status)} in {dt:.1f} s: {resp.message}')
            print(f'       sampling {resp.time_sampling:.2f} s, verification {resp.time_verification:.2f} s, '
                  f'{resp.num_points} points, {resp.num_candidates} candidates')
            records = [ma.from_grasp(g) for g in resp.grasps]
            for i, r in enumerate(records):
                p, q = r.position, r.quaternion
                print(f'  #{i + 1} score {r.score:7.3f} verified={r.verified} ({r.verifier_profile}) '
                      f'moved {1000 * r.displacement:4.1f} mm  wrist[{r.frame_id}] '
                      f'p=({p[0]:+.3f}, {p[1]:+.3f}, {p[2]:+.3f}) q=({q[0]:+.2f}, {q[1]:+.2f}, {q[2]:+.2f}, '
                      f'{q[3]:+.2f})')
                print('      joints: ' + ', '.join(f'{n}={v:+.2f}' for n, v in list(r.joints_dict().items())[:8])
                      + (' ...' if len(r.joint_names) > 8 else ''))
            if records:
                png = render(hand, mesh.copy().apply_translation(center), records,
                             out_dir / f'demo_{hand_name}.png', f'{hand_name} on {args.object}')
                print(f'  wrote {png}')
            summary.append((hand_name, ma.status_name(resp.status), len(records), dt))
        print('\n[demo] summary: ' + '; '.join(f'{h} {s} {n} grasps {t:.1f} s' for h, s, n, t in summary))
        return 0 if all(s == 'SUCCESS' for _, s, _, _ in summary) else 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        server.send_signal(signal.SIGINT)
        try:
            rc = server.wait(30)
        except subprocess.TimeoutExpired:
            server.kill()
            rc = server.wait()
        log.close()
        print(f'[demo] server stopped (exit {rc}); its log: {out_dir / "demo_server.log"}')


if __name__ == '__main__':
    sys.exit(main())
