#!/usr/bin/env python3
"""The settle window against full runs, on the candidates the node verifies (docs/verifier.md "Settle window").

Candidates: the optimization planner at the node's settings (75 steps, 64 per round) on 2048-point clouds of
test-split objects (8 cm), the first `--per-object` of each round (the ones the node checks first), every embedded
hand; objects are the clouds' collision shapes (`clusters`), as in the node. Each candidate is verified three ways:
full runs (no settled-phase skipping), speeds only (`settle_window=0`, the rule before) and the default (speeds or
window). Reports verdict agreement with the full runs, the displacement differences and the CPU per candidate.

  source scripts/env.sh && python benchmarks/study_settle.py [--profiles robust paper] [--objects 4]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
from startup import EMBEDDED_HANDS, RESULTS, by_profile_and_hand, request_cloud

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.synthesis.catalog import objects_in_split

VARIANTS = {'full runs': {'skip_settled': False}, 'speeds only': {'settle_window': 0}, 'default': {}}
EXTRA = {'window 10': {'settle_window': 10}, 'window 14': {'settle_window': 14}}  # --extra: shorter windows


def verdicts(hand, obj, cands, cfg: VerifierConfig, workers: int) -> list[dict]:
    with Verifier(hand, obj, cfg, workers=workers) as v:
        res = v.verify(cands)
    return [{'status': r.status, 'success': bool(r.success), 'displacement': r.displacement,
             'seconds': float(sum(x.seconds for x in r.runs)), 'steps': int(sum(x.steps for x in r.runs))}
            for r in res]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--profiles', nargs='+', default=['robust'])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--objects', type=int, default=4)
    ap.add_argument('--per-object', type=int, default=32)
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--extra', action='store_true', help='also the shorter windows of EXTRA')
    ap.add_argument('--out', default=str(RESULTS / 'verifier' / 'settle.json'))
    args = ap.parse_args()
    variants = {**VARIANTS, **(EXTRA if args.extra else {})}
    planner = make_planner('optimization', steps=75)
    objects = [o.object_id for o in objects_in_split('test')][:args.objects]
    rows = []
    t0 = time.monotonic()
    for hand_name in args.hands:
        hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
        for i, oid in enumerate(objects):
            cloud = request_cloud(oid, i)
            grasps = planner.propose(hand, cloud, 64, 1 + i)[:args.per_object]
            cands = [GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps]
            obj = make_object(cloud)
            for profile in args.profiles:
                base = VerifierConfig.from_profile(profile)
                out = {k: verdicts(hand, obj, cands, base.replace(**ch), args.workers) for k, ch in variants.items()}
                for j in range(len(cands)):
                    rows.append({'hand': hand_name, 'object': oid, 'profile': profile, 'candidate': j,
                                 **{k: out[k][j] for k in variants}})
                sel = [r for r in rows if (r['hand'], r['object'], r['profile']) == (hand_name, oid, profile)]
                print(f'{time.monotonic() - t0:6.0f} s {profile} {hand_name} {oid}: passes '
                      + ', '.join(f'{k} {sum(r[k]["success"] for r in sel)}' for k in variants)
                      + ' | CPU ' + ', '.join(f'{k} {sum(r[k]["seconds"] for r in sel):.1f} s' for k in variants),
                      flush=True)
    summary = summarize(rows, args.profiles, args.hands, [k for k in variants if k != 'full runs'])
    for s in summary:
        print(json.dumps(s))
    with open(args.out, 'w') as f:
        json.dump({'date': time.strftime('%Y-%m-%d %H:%M'), 'objects': objects, 'per_object': args.per_object,
                   'summary': summary, 'rows': rows}, f, indent=1)
    print('wrote', args.out)


def summarize(rows: list[dict], profiles: list[str], hands: list[str], variants: list[str]) -> list[dict]:
    out = []
    for profile, hand, sel in by_profile_and_hand(rows, profiles, hands):
        row = {'profile': profile, 'hand': hand, 'candidates': len(sel),
               'full_passes': sum(r['full runs']['success'] for r in sel)}
        cpu_full = sum(r['full runs']['seconds'] for r in sel)
        for k in variants:
            agree = [r[k]['success'] == r['full runs']['success'] for r in sel]
            both = [r for r in sel if None not in (r[k]['displacement'], r['full runs']['displacement'])
                    and r[k]['status'] != 'penetrating']
            dd = [abs(r[k]['displacement'] - r['full runs']['displacement']) * 1000 for r in both]
            row[k] = {'agree': float(np.mean(agree)), 'passes': sum(r[k]['success'] for r in sel),
                      'false_pass': sum(r[k]['success'] and not r['full runs']['success'] for r in sel),
                      'false_fail': sum(not r[k]['success'] and r['full runs']['success'] for r in sel),
                      'displacement_diff_mm_p50': float(np.median(dd)) if dd else None,
                      'displacement_diff_mm_p95': float(np.percentile(dd, 95)) if dd else None,
                      'cpu_s': sum(r[k]['seconds'] for r in sel), 'cpu_vs_full': sum(r[k]['seconds'] for r in sel)
                      / max(cpu_full, 1e-9), 'steps': sum(r[k]['steps'] for r in sel)}
        row['cpu_full_s'] = cpu_full
        row['cpu_default_vs_speeds'] = row['default']['cpu_s'] / max(row['speeds only']['cpu_s'], 1e-9)
        out.append(row)
    return out

if __name__ == '__main__':
    main()
