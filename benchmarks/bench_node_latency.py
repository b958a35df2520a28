"""Request latency of the running node: 5 verified grasps from a 2048-point cloud, per planner and hand.

Starts the installed `server` (as `ros2 run` finds it) on a private loopback DDS domain, publishes each embedded
hand on robot_description, and calls /unimorph_grasp/generate_grasps `--repeats` times per (planner, hand) with the
cloud in the request (objects of the test split, one per repeat, seeded). Latency is measured at the client, from
call to answer, so it includes DDS transport and the node's preprocessing; the node's own split (sampling,
verification) is reported too. Results: benchmarks/results/node_latency.json and a markdown table on stdout.

  source scripts/env.sh && python benchmarks/bench_node_latency.py [--planners optimization] [--repeats 10]
  python benchmarks/bench_node_latency.py --hands barrett_like --planners optimization --repeats 1 \
      --out /tmp/node_latency.json                                                  # smoke: one request
"""

from __future__ import annotations

import argparse
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from unimorph_harness.bench import (
    REPO,
    SHARED_HANDS,
    Run,
    embedded_hands,
    hand_path,
    latency_requests,
    result_path,
    write_result,
)


def percentile(xs: list[float], q: float) -> float:
    import numpy as np

    return float(np.percentile(np.asarray(xs), q)) if xs else float('nan')


def checkpoint_dir(value: str) -> str:
    return value if value == 'none' else str(Path(value).resolve())


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--planners', nargs='+', default=None, help='default: every registered planner, and auto')
    ap.add_argument('--hands', nargs='+', default=None,
                    help='embedded hands (the default: all), real (test-only) ones of ../shared/hands, e.g. '
                         'allegro_hand, or URDF files')
    ap.add_argument('--repeats', type=int, default=10,
                    help='requests per (planner, hand), one test object each (5 flattered allegro_like: docs/node.md)')
    ap.add_argument('--num-grasps', type=int, default=5)
    ap.add_argument('--num-samples', type=int, default=64)
    ap.add_argument('--points', type=int, default=2048)
    ap.add_argument('--workers', type=int, default=0, help='verifier.workers of the node (0 = one per core)')
    ap.add_argument('--timeout', type=float, default=300.0)
    ap.add_argument('--checkpoint', default='',
                    help="the node's checkpoint parameter (empty: the shipped weights); to compare weights through the"
                         ' node, alternate short runs (one node serves one checkpoint)')
    ap.add_argument('--checkpoint-dir', default='none',
                    help="the node's checkpoint_dir parameter: a folder of hands' own weights (unimorph-grasp "
                         "specialize), or 'none' (the default: every hand on --checkpoint)")
    ap.add_argument('--out', default=str(result_path('node_latency')))
    args = ap.parse_args()
    run = Run('node_latency')
    import numpy as np

    from unimorph_grasp_ros.grasp_service.core import planner_names
    from unimorph_grasp_ros.local_dds import isolate_dds

    planners = args.planners or planner_names()
    args.hands = args.hands or list(embedded_hands())
    isolate_dds()

    import rclpy
    from ament_index_python.packages import get_package_prefix
    from rclpy.node import Node
    from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
    from std_msgs.msg import String

    import msg_adapters as ma
    from unimorph_grasp_interfaces.msg import HandStatus
    from unimorph_grasp_interfaces.srv import GenerateGrasps
    objects, clouds = latency_requests(args.repeats, args.points)
    exe = Path(get_package_prefix('unimorph_grasp_ros')) / 'lib' / 'unimorph_grasp_ros' / 'server'
    paths = {h: hand_path(h) for h in args.hands}
    if None in paths.values():
        raise SystemExit(f'unknown hands: {[h for h, p in paths.items() if p is None]} (embedded: '
                         f'{embedded_hands()}; real: the folders of {SHARED_HANDS})')
    meshes = sorted({str(p.parent) for p in paths.values()})
    log_path = REPO / 'out' / 'bench_node_latency.server.log'  # out/ is not committed
    log_path.parent.mkdir(parents=True, exist_ok=True)
    log = open(log_path, 'w')
    # voxel_size 0: the planner sees exactly the 2048 points sent (the default 2 mm grid would thin them)
    server = subprocess.Popen([str(exe), '--ros-args', '-p', f'verifier.workers:={args.workers}',
                               '-p', 'voxel_size:=0.0', '-p', f'max_points:={args.points}',
                               '-p', f'mesh_search_paths:={json.dumps(meshes)}',
                               '-p', f'checkpoint_dir:={checkpoint_dir(args.checkpoint_dir)}',
                               *(['-p', f'checkpoint:={Path(args.checkpoint).resolve()}'] if args.checkpoint else [])],
                              stdout=log, stderr=log)
    rclpy.init()
    node = Node('bench_node_latency')
    rows = []
    try:
        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        desc = node.create_publisher(String, 'robot_description', latched)
        status: list[HandStatus] = []
        node.create_subscription(HandStatus, '/unimorph_grasp/hand_status', status.append, latched)
        client = node.create_client(GenerateGrasps, '/unimorph_grasp/generate_grasps')
        while not client.wait_for_service(timeout_sec=1.0):
            if server.poll() is not None:
                raise SystemExit(log_path.read_text()[-3000:])
        for hand in args.hands:
            seen = len(status)
            desc.publish(String(data=paths[hand].read_text()))
            while not any(s.state == HandStatus.LOADED for s in status[seen:]):
                if any(s.state != HandStatus.LOADED and s.error for s in status[seen:]):
                    raise SystemExit(f'{hand} rejected: {status[-1].error}')
                rclpy.spin_once(node, timeout_sec=0.1)
            runs: dict[str, list[dict]] = {planner: [] for planner in planners}
            for i, pts in enumerate(clouds):
                # planners take turns on each cloud, in an order that rotates per cloud: a node's speed drifts over
                # a run (with each planner's requests in one block, the first block per hand came out up to 1.5 s
                # slower per request whatever the planner)
                for c in range(len(planners)):
                    k = (c + i) % len(planners)
                    planner = planners[k]
                    # each planner's copy of the cloud is moved by k mm: the same object, but none of the node's
                    # per-cloud caches (object field, collision shape) built for another planner applies, as for
                    # a user's fresh cloud
                    shifted = pts + np.array([1e-3 * k, 0.0, 0.0])
                    req = GenerateGrasps.Request(cloud=ma.xyz_to_pointcloud2(shifted, frame_id='object'),
                                                 num_grasps=args.num_grasps, num_samples=args.num_samples,
                                                 verify=True, timeout=args.timeout, seed=1 + i, planner=planner)
                    t0 = time.monotonic()
                    fut = client.call_async(req)
                    rclpy.spin_until_future_complete(node, fut, timeout_sec=args.timeout + 60)
                    dt = time.monotonic() - t0
                    r = fut.result()
                    runs[planner].append({'object': objects[i], 'seconds': dt,
                                          'status': ma.status_name(r.status), 'grasps': len(r.grasps),
                                          'sampling': r.time_sampling, 'verification': r.time_verification,
                                          'preprocess': r.time_preprocess, 'node_total': r.time_total,
                                          'candidates': r.num_candidates, 'rounds': r.rounds, 'message': r.message})
                    print(f'{planner:>12} {hand:>13} #{i} {objects[i]:>8}: {dt:6.2f} s '
                          f'{ma.status_name(r.status)} {len(r.grasps)} grasps in {r.rounds} rounds '
                          f'({r.time_sampling:.2f} s sampling, {r.time_verification:.2f} s verification; node '
                          f'{r.time_total:.2f} s, preprocess {r.time_preprocess:.2f} s)', flush=True)
            for planner, parts in runs.items():
                lat = [p['seconds'] for p in parts]
                ok = [p for p in parts if p['status'] == 'SUCCESS' and p['grasps'] == args.num_grasps]
                rows.append({'planner': planner, 'hand': hand, 'p50': percentile(lat, 50), 'p95': percentile(lat, 95),
                             'mean_sampling': float(np.mean([p['sampling'] for p in parts])),
                             'mean_verification': float(np.mean([p['verification'] for p in parts])),
                             'mean_rounds': float(np.mean([p['rounds'] for p in parts])),
                             'complete': f'{len(ok)}/{len(parts)}', 'requests': parts})
    finally:
        node.destroy_node()
        rclpy.try_shutdown()
        server.send_signal(signal.SIGINT)
        try:
            server.wait(30)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()
    meta = {'num_grasps': args.num_grasps, 'num_samples': args.num_samples, 'points': args.points,
            'repeats': args.repeats, 'workers': args.workers or os.cpu_count(), 'verifier_profile': 'robust',
            'checkpoint': args.checkpoint or 'shipped', 'checkpoint_dir': args.checkpoint_dir,
            'load_average_1min_at_end': os.getloadavg()[0]}
    write_result(args.out, run.record({'settings': meta, 'rows': rows}))
    print(f'\n{args.num_grasps} verified grasps from a {args.points}-point cloud, {args.num_samples} samples, '
          f'{meta["workers"]} verifier workers on {os.cpu_count()} cores (client round trip)\n')
    print('| planner | hand | p50 (s) | p95 (s) | sampling (s, mean) | verification (s, mean) | rounds (mean) | '
          'complete |')
    print('|---|---|---|---|---|---|---|---|')
    for r in rows:
        print(f'| {r["planner"]} | {r["hand"]} | {r["p50"]:.2f} | {r["p95"]:.2f} | {r["mean_sampling"]:.2f} | '
              f'{r["mean_verification"]:.2f} | {r["mean_rounds"]:.1f} | {r["complete"]} |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
