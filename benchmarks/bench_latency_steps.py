#!/usr/bin/env python3
"""Latency of 5 robust-verified grasps against the optimization planner's steps and round size (issue 12).

The node's requests (docs/node.md "Latency"): a 2048-point cloud of a test-split object scaled to 8 cm, 5 grasps,
robust profile, 2 verifier workers, through the node's core (grasp_service.GraspService, the code the node runs,
without DDS; DDS adds ~10 ms). For each (steps, num_samples) configuration and embedded hand, `--repeats` requests
(one object each, seeded as bench_node_latency). One round of the optimizer costs about the same whatever the
candidate count at these sizes, and verification stops once 5 passed, so fewer steps or fewer samples per round
trade yield per round for time per round; this measures which way the sum goes.

  source scripts/env.sh && python benchmarks/bench_latency_steps.py [--configs 150:64 75:64 75:32] [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np
from startup import EMBEDDED_HANDS, RESULTS

from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.synthesis.catalog import objects_in_split, sample_cloud, scaled_mesh


def run(steps: int, samples: int, hands: list[str], clouds: list[np.ndarray], timeout: float) -> list[dict]:
    svc = GraspService(lambda name: make_planner(name, steps=steps))
    settings = Settings(verifier_workers=2, timeout=timeout, num_samples=samples)
    rows = []
    try:
        for hand in hands:
            st = svc.set_description((embedded_hands_dir() / f'{hand}.urdf').read_text(), HandOptions())
            assert st.loaded, st.error
            for i, cloud in enumerate(clouds):
                job = svc.begin()
                t0 = time.monotonic()
                with job:
                    out = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=5, num_samples=samples, seed=1 + i),
                                   settings)
                rows.append({'steps': steps, 'samples': samples, 'hand': hand, 'request': i,
                             'seconds': time.monotonic() - t0, 'status': out.status.name, 'grasps': len(out.grasps),
                             'rounds': out.rounds, 'sampling': out.time_sampling,
                             'verification': out.time_verification})
                r = rows[-1]
                print(f"{steps:>4} steps {samples:>3} samples {hand:>13} #{i}: {r['seconds']:5.2f} s {r['status']} "
                      f"{r['grasps']} grasps, {r['rounds']} rounds ({r['sampling']:.2f} s sampling, "
                      f"{r['verification']:.2f} s verification)", flush=True)
    finally:
        svc.close()
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--configs', nargs='+', default=['150:64', '75:64', '75:32', '40:32'],
                    help='steps:num_samples per round')
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--repeats', type=int, default=5)
    ap.add_argument('--timeout', type=float, default=60.0)
    ap.add_argument('--out', default=str(RESULTS / 'latency_steps.json'))
    args = ap.parse_args()
    test_objects = [o.object_id for o in objects_in_split('test')]
    objects = [test_objects[i % len(test_objects)] for i in range(args.repeats)]
    clouds = [sample_cloud(scaled_mesh(o, 0.08), 2048, seed=i)[0].astype(np.float64) for i, o in enumerate(objects)]
    rows = []
    for cfg in args.configs:
        steps, samples = (int(x) for x in cfg.split(':'))
        rows += run(steps, samples, args.hands, clouds, args.timeout)
    summary = []
    for cfg in args.configs:
        steps, samples = (int(x) for x in cfg.split(':'))
        for hand in args.hands:
            sel = [r for r in rows if (r['steps'], r['samples'], r['hand']) == (steps, samples, hand)]
            t = [r['seconds'] for r in sel]
            summary.append({'steps': steps, 'samples': samples, 'hand': hand, 'p50': float(np.median(t)),
                            'p95': float(np.percentile(t, 95)), 'complete': sum(r['grasps'] == 5 for r in sel),
                            'requests': len(sel), 'rounds': float(np.mean([r['rounds'] for r in sel]))})
    meta = {'objects': objects, 'cpu_count': os.cpu_count(), 'load_average_1min_at_end': os.getloadavg()[0],
            'profile': 'robust', 'workers': 2}
    with open(args.out, 'w') as f:
        json.dump({'meta': meta, 'summary': summary, 'rows': rows}, f, indent=1)
    print('\n| steps | samples per round | hand | p50 (s) | p95 (s) | rounds (mean) | 5 of 5 |')
    print('|---|---|---|---|---|---|---|')
    for s in summary:
        print(f"| {s['steps']} | {s['samples']} | {s['hand']} | {s['p50']:.2f} | {s['p95']:.2f} | {s['rounds']:.1f} | "
              f"{s['complete']}/{s['requests']} |")


if __name__ == '__main__':
    main()
