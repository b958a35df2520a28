#!/usr/bin/env python3
"""Which order of a part's candidates reaches 5 verified grasps soonest (issue 12: latency is candidates checked).

The node verifies each part of 16 optimizer candidates best first, "best" = plausible first, then lowest energy. This
study verifies every candidate of node-like parts (optimization planner, 75 steps, 2048-point clouds of test
objects at 8 cm, robust profile, the clouds' collision shapes) and replays the search with other orders of each
part: for each order, the candidates checked and the verifier CPU spent until 5 passed (the node's cost), summed
over requests. Orders are the planner's metrics (energy terms, contact distance, penetration estimate).

  source scripts/env.sh && python benchmarks/study_ranking.py [--objects 6] [--parts 4]
"""

from __future__ import annotations

import argparse
import json
import time

from startup import EMBEDDED_HANDS, RESULTS, request_cloud

from unimorph_grasp_ros.grasp_service.request import round_seed
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.synthesis.catalog import objects_in_split

# key(metrics) -> sort value, smaller first; the planner's own order is kept as 'planner' (plausible, then energy)
ORDERS = {
    'planner': None,
    'contact distance': lambda m: (not m['plausible'], m['contact_distance']),
    'E_dis': lambda m: (not m['plausible'], m['E_dis']),
    'E_fc': lambda m: (not m['plausible'], m['E_fc']),
    'E_pen': lambda m: (not m['plausible'], m['E_pen']),
    'penetration estimate': lambda m: (not m['plausible'], m['penetration_estimate']),
    'energy without E_fc': lambda m: (not m['plausible'], m['energy'] - m['E_fc']),
}


def replay(parts: list[list[dict]], order, need: int) -> tuple[int, float, int]:
    """(candidates checked, CPU s, passes) until `need` passed, parts in order, each sorted by `order`."""
    checked, cpu, passed = 0, 0.0, 0
    for part in parts:
        seq = part if order is None else sorted(part, key=lambda c: order(c['metrics']))
        for c in seq:
            checked += 1
            cpu += c['cpu']
            passed += c['success']
            if passed >= need:
                return checked, cpu, passed
    return checked, cpu, passed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--objects', type=int, default=6)
    ap.add_argument('--parts', type=int, default=4, help='parts of 16 per request (one round of 64)')
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--out', default=str(RESULTS / 'ranking.json'))
    args = ap.parse_args()
    planner = make_planner('optimization', steps=75)
    objects = [o.object_id for o in objects_in_split('test')][:args.objects]
    requests = []
    t0 = time.monotonic()
    for hand_name in args.hands:
        hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
        with Verifier(hand, None, VerifierConfig.robust(), workers=args.workers) as verifier:
            for i, oid in enumerate(objects):
                cloud = request_cloud(oid, i)
                verifier.set_object(make_object(cloud))
                rs = round_seed(1 + i, 0)
                parts = []
                for j in range(args.parts):  # seeded as the node's parts of its first round
                    grasps = planner.propose(hand, cloud, 16, rs if j == 0 else round_seed(rs, 1000 + j))
                    res = verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps])
                    parts.append([{'metrics': g.metrics, 'success': bool(r.success),
                                   'cpu': float(sum(x.seconds for x in r.runs))} for g, r in zip(grasps, res)])
                requests.append({'hand': hand_name, 'object': oid, 'parts': parts})
                print(f'{time.monotonic() - t0:5.0f} s {hand_name} {oid}: '
                      f'{sum(c["success"] for p in parts for c in p)} of {16 * len(parts)} pass', flush=True)
    summary = []
    for hand_name in args.hands:
        sel = [r for r in requests if r['hand'] == hand_name]
        for name, order in ORDERS.items():
            out = [replay(r['parts'], order, 5) for r in sel]
            summary.append({'hand': hand_name, 'order': name, 'checked': int(sum(o[0] for o in out)),
                            'cpu': float(sum(o[1] for o in out)), 'complete': sum(o[2] >= 5 for o in out),
                            'first8_pass': int(sum(sum(c['success'] for c in
                                                        (r['parts'][0] if order is None else
                                                         sorted(r['parts'][0], key=lambda c: order(c['metrics'])))[:8])
                                                    for r in sel))})
    print('\n| hand | order | candidates checked to 5 passes (sum) | verifier CPU (s, sum) | passes among the first '
          '8 of part 1 | requests with 5 |')
    print('|---|---|---|---|---|---|')
    for s in summary:
        print(f"| {s['hand']} | {s['order']} | {s['checked']} | {s['cpu']:.1f} | {s['first8_pass']} | "
              f"{s['complete']}/{len(objects)} |")
    with open(args.out, 'w') as f:
        json.dump({'date': time.strftime('%Y-%m-%d %H:%M'), 'objects': objects, 'summary': summary,
                   'requests': requests}, f, indent=1)
    print('wrote', args.out)


if __name__ == '__main__':
    main()
