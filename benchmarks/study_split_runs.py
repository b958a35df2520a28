#!/usr/bin/env python3
"""A candidate's re-runs spread over the verifier's workers, or all in one worker (issue 12, Verifier.split_runs).

The diffusion planner's candidates of a node request (2048-point clouds of test-split objects at 8 cm, the
request's seed, parts of 16 as the node proposes them), verified with `stop_after` = 5 on a 2-worker pool in the
robust profile, once with each rule, the rules alternating per request so that a slower machine hits both alike.
Prints, per hand, the wall time to the fifth pass (p50 / mean), the candidates checked and the verdicts' agreement
(they must be identical), and writes every request to --out.

  source scripts/env.sh && python benchmarks/study_split_runs.py [--hands shadow_like] [--requests 10]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time

from startup import EMBEDDED_HANDS, RESULTS, VerifierCache, latency_requests

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, VerifierConfig, make_object
from unimorph_grasp_ros.planning import make_planner


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--requests', type=int, default=10)
    ap.add_argument('--candidates', type=int, default=48, help='candidates per request (parts of 16)')
    ap.add_argument('--num-grasps', type=int, default=5)
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--out', default=str(RESULTS / 'verifier' / 'split_runs.json'))
    args = ap.parse_args()
    planner = make_planner('diffusion')
    objects, clouds = latency_requests(args.requests)
    cache = VerifierCache()
    rows = []
    for hand_name in args.hands:
        hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
        for i, (oid, cloud) in enumerate(zip(objects, clouds)):
            grasps = []
            for part in range(0, args.candidates, 16):
                grasps += planner.propose(hand, cloud, min(16, args.candidates - part), 1000 * i + part)
            cands = [GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps]
            obj = make_object(cloud)
            verifier = cache.get(hand, obj, VerifierConfig.robust(), args.workers)
            verifier.set_object(obj)
            verifier.verify(cands[:1])  # this object's collision shape in every worker, outside the timing
            row = {'hand': hand_name, 'object': oid}
            for split in ((True, False) if i % 2 == 0 else (False, True)):
                verifier.split_runs = split
                t0 = time.perf_counter()
                res = verifier.verify(cands, stop_after=args.num_grasps)
                key = 'split' if split else 'one_worker'
                row[key] = time.perf_counter() - t0
                row[f'{key}_verdicts'] = [r.status for r in res]
            row['checked'] = sum(s != 'unchecked' for s in row['split_verdicts'])
            row['passed'] = row['split_verdicts'].count('success')
            row['same'] = row['split_verdicts'] == row['one_worker_verdicts']
            rows.append(row)
            print(f"{hand_name:>13} {oid}: split {row['split']:.2f} s, one worker {row['one_worker']:.2f} s, "
                  f"{row['passed']} passed of {row['checked']} checked, same verdicts: {row['same']}", flush=True)
    cache.close()
    summary = []
    for hand_name in args.hands:
        sel = [r for r in rows if r['hand'] == hand_name]
        s = {'hand': hand_name, 'requests': len(sel), 'same': all(r['same'] for r in sel)}
        for key in ('split', 'one_worker'):
            v = [r[key] for r in sel]
            s[f'{key}_p50'], s[f'{key}_mean'] = statistics.median(v), statistics.mean(v)
        summary.append(s)
        print(f"{hand_name:>13}: split p50 {s['split_p50']:.2f} / mean {s['split_mean']:.2f} s, one worker "
              f"{s['one_worker_p50']:.2f} / {s['one_worker_mean']:.2f} s, verdicts identical: {s['same']}")
    with open(args.out, 'w') as f:
        json.dump({'date': time.strftime('%Y-%m-%d %H:%M'), 'command': ' '.join(['python', *__import__('sys').argv]),
                   'summary': summary, 'rows': rows}, f, indent=1)
    print('wrote', args.out)


if __name__ == '__main__':
    main()
