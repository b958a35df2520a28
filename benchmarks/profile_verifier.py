#!/usr/bin/env python3
"""Where the verifier's CPU goes on the node's candidates: physics steps, the settle tests, the rest (issue 12).

The optimization planner's first part of a node request (16 candidates, 75 steps, 2048-point cloud of a test
object at 8 cm) per embedded hand and object, verified in-process (one World, robust profile by default) under
cProfile. Prints, per hand, the CPU of the whole batch without and with the profiler (which inflates Python-heavy
code such as the settle tests more than pybullet's C calls), of `pybullet.stepSimulation`, of the settle tests
(`SettleDetector.update`) and of everything else, with the runs' control periods (which must not change when only
bookkeeping is made cheaper), and writes them to --out.

  source scripts/env.sh && python benchmarks/profile_verifier.py [--hands barrett_like] [--objects 3]
"""

from __future__ import annotations

import argparse
import cProfile
import json
import pstats
import time

from startup import EMBEDDED_HANDS, RESULTS, request_cloud

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.synthesis.catalog import objects_in_split


def cumulative(stats: pstats.Stats, name: str) -> float:
    """Cumulative seconds of every profiled function whose name is `name`."""
    return sum(v[3] for (_, _, fn), v in stats.stats.items() if fn == name)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--objects', type=int, default=3)
    ap.add_argument('--candidates', type=int, default=16)
    ap.add_argument('--profile', default='robust')
    ap.add_argument('--out', default=str(RESULTS / 'verifier' / 'profile.json'))
    args = ap.parse_args()
    planner = make_planner('optimization', steps=75)
    objects = [o.object_id for o in objects_in_split('test')][:args.objects]
    rows = []
    for hand_name in args.hands:
        hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
        verifier = Verifier(hand, None, VerifierConfig.from_profile(args.profile), workers=1)
        row = {'hand': hand_name, 'cpu_unprofiled': 0.0, 'cpu': 0.0, 'step_simulation': 0.0, 'settle': 0.0,
               'periods': 0, 'passed': 0, 'candidates': 0}
        for i, oid in enumerate(objects):
            cloud = request_cloud(oid, i)
            grasps = planner.propose(hand, cloud, args.candidates, 1 + i)
            cands = [GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps]
            verifier.set_object(make_object(cloud))
            verifier.verify(cands[:1])  # the world and this object's collision shape, outside the measurement
            t0 = time.process_time()
            verifier.verify(cands)
            row['cpu_unprofiled'] += time.process_time() - t0
            prof = cProfile.Profile()
            t0 = time.process_time()
            prof.enable()
            res = verifier.verify(cands)
            prof.disable()
            row['cpu'] += time.process_time() - t0
            stats = pstats.Stats(prof)
            row['step_simulation'] += cumulative(stats, '<built-in method pybullet.stepSimulation>')
            row['settle'] += cumulative(stats, 'update')
            row['periods'] += sum(r.steps for v in res for r in v.runs)
            row['passed'] += sum(v.success for v in res)
            row['candidates'] += len(cands)
        verifier.close()
        row['other'] = row['cpu'] - row['step_simulation'] - row['settle']
        rows.append(row)
        print(f"{hand_name:>13}: {row['cpu_unprofiled']:.2f} s CPU ({row['cpu']:.2f} s profiled) for "
              f"{row['candidates']} candidates ({row['passed']} pass, "
              f"{row['periods']} control periods): stepSimulation {row['step_simulation']:.2f} s, settle tests "
              f"{row['settle']:.2f} s, other {row['other']:.2f} s", flush=True)
    with open(args.out, 'w') as f:
        json.dump({'date': time.strftime('%Y-%m-%d %H:%M'), 'profile': args.profile, 'objects': objects,
                   'rows': rows}, f, indent=1)
    print('wrote', args.out)


if __name__ == '__main__':
    main()
