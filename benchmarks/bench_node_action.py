"""Action latency of the running node: first feedback after a goal is accepted, and cancel to result.

Starts the installed `server` on a private loopback DDS domain, publishes an embedded hand, and sends `--goals`
PlanGrasps goals (verified, a count no cloud satisfies quickly, so the search is still running when cancelled).
Per goal it measures, at the client: acceptance after sending; the first feedback after acceptance; and, for a
cancel sent `--cancel-after` seconds after acceptance (during proposal or verification, alternating), the time
from the cancel request to the result. Results: benchmarks/results/node_action.json and a table on stdout.

  source scripts/env.sh && python benchmarks/bench_node_action.py [--goals 10] [--hand barrett_like]
  python benchmarks/bench_node_action.py --goals 2 --cancel-after 0.5 3 --out /tmp/node_action.json   # smoke
"""

from __future__ import annotations

import argparse
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from unimorph_harness.bench import REPO, Run, result_path, write_result


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--hand', default='barrett_like')
    ap.add_argument('--goals', type=int, default=10)
    ap.add_argument('--cancel-after', type=float, nargs=2, default=(1.0, 6.0),
                    help='seconds after acceptance; goals alternate between the two (proposing, verifying)')
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--out', default=str(result_path('node_action')))
    args = ap.parse_args()
    run = Run('node_action')
    import numpy as np

    from unimorph_grasp_ros.local_dds import isolate_dds

    isolate_dds()

    import rclpy
    from ament_index_python.packages import get_package_prefix
    from rclpy.action import ActionClient
    from rclpy.executors import MultiThreadedExecutor
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    import msg_adapters as ma
    from unimorph_grasp_interfaces.action import PlanGrasps
    from unimorph_grasp_interfaces.msg import HandStatus
    from unimorph_grasp_ros.morphology import embedded_hands_dir
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    exe = Path(get_package_prefix('unimorph_grasp_ros')) / 'lib' / 'unimorph_grasp_ros' / 'server'
    log_path = REPO / 'out' / 'bench_node_action.server.log'
    log_path.parent.mkdir(parents=True, exist_ok=True)
    log = open(log_path, 'w')
    server = subprocess.Popen([str(exe), '--ros-args', '-p', f'verifier.workers:={args.workers}',
                               '-p', 'voxel_size:=0.0'], stdout=log, stderr=log)
    rclpy.init()
    node = Node('bench_node_action')
    executor = MultiThreadedExecutor(num_threads=2)
    executor.add_node(node)
    threading.Thread(target=executor.spin, daemon=True).start()
    rows = []

    def wait(future, seconds: float):
        end = time.monotonic() + seconds
        while not future.done() and time.monotonic() < end:
            time.sleep(0.002)
        if not future.done():
            raise TimeoutError('no answer')
        return future.result()
    try:
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        desc = node.create_publisher(String, 'robot_description', latched)
        status: list[HandStatus] = []
        node.create_subscription(HandStatus, '/unimorph_grasp/hand_status', status.append, latched)
        client = ActionClient(node, PlanGrasps, '/unimorph_grasp/plan_grasps')
        while not client.wait_for_server(timeout_sec=1.0):
            if server.poll() is not None:
                raise SystemExit(log_path.read_text()[-3000:])
        desc.publish(String(data=(embedded_hands_dir() / f'{args.hand}.urdf').read_text()))
        while not any(s.hand_name == args.hand and s.state == HandStatus.LOADED for s in status):
            time.sleep(0.05)
        time.sleep(3.0)  # the verifier's workers start when the hand arrives: not part of what is measured
        cloud = ma.xyz_to_pointcloud2(sample_cloud(scaled_mesh('ru_008', 0.08), 2048, seed=0)[0], frame_id='object')
        for i in range(args.goals):
            cancel_after = args.cancel_after[i % 2]
            feedback_times: list[float] = []
            stages: list[int] = []

            def on_feedback(msg, times=feedback_times, st=stages):
                times.append(time.monotonic())
                st.append(int(msg.feedback.stage))
            goal = PlanGrasps.Goal(cloud=cloud, num_grasps=200, num_samples=32, verify=True, timeout=120.0,
                                   seed=1 + i)
            t0 = time.monotonic()
            handle = wait(client.send_goal_async(goal, feedback_callback=on_feedback), 30)
            t_accept = time.monotonic()
            result = handle.get_result_async()
            time.sleep(cancel_after)
            stage_at_cancel = stages[-1] if stages else -1
            t_cancel = time.monotonic()
            wait(handle.cancel_goal_async(), 30)
            res = wait(result, 60)
            t_result = time.monotonic()
            first = feedback_times[0] - t_accept if feedback_times else float('nan')
            rows.append({'goal': i, 'accept_s': t_accept - t0, 'first_feedback_after_accept_s': first,
                         'stage_at_cancel': ['preprocessing', 'proposing', 'verifying'][stage_at_cancel]
                         if stage_at_cancel >= 0 else '', 'cancel_to_result_s': t_result - t_cancel,
                         'status': ma.status_name(res.result.status), 'grasps': len(res.result.grasps)})
            print(f'goal {i}: accepted {rows[-1]["accept_s"]:.3f} s, first feedback {first:.3f} s after, cancel '
                  f'while {rows[-1]["stage_at_cancel"]} -> result {rows[-1]["cancel_to_result_s"]:.3f} s, '
                  f'{rows[-1]["status"]} with {rows[-1]["grasps"]} grasps', flush=True)
    finally:
        executor.shutdown(timeout_sec=1.0)
        node.destroy_node()
        rclpy.try_shutdown()
        server.send_signal(signal.SIGINT)
        try:
            server.wait(30)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()
    ff = np.array([r['first_feedback_after_accept_s'] for r in rows])
    cr = {s: np.array([r['cancel_to_result_s'] for r in rows if r['stage_at_cancel'] == s])
          for s in ('proposing', 'verifying')}
    meta = {'hand': args.hand, 'goals': args.goals, 'workers': args.workers,
            'cancel_after_s': list(args.cancel_after), 'load_average_1min_at_end': os.getloadavg()[0]}
    write_result(args.out, run.record({'settings': meta, 'rows': rows}))
    print(f'\n{args.hand}, {args.goals} goals, {args.workers} verifier workers on {os.cpu_count()} cores '
          '(client clock)\n')
    print('| measure | p50 (s) | max (s) |')
    print('|---|---|---|')
    print(f'| first feedback after acceptance | {np.median(ff):.3f} | {ff.max():.3f} |')
    for s, v in cr.items():
        if len(v):
            print(f'| cancel to result, while {s} | {np.median(v):.3f} | {v.max():.3f} |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
