#!/usr/bin/env python3
"""How many hulls the cloud's collision shape should have, on the candidates the node verifies (docs/verifier.md).

The node verifies against a shape built from the request's cloud (`clusters`: k-means clusters of the cloud, one
convex hull each; `clusters:K` for K of them). Fewer hulls are fewer contact pairs per physics step (cheaper) and,
on the built grasps of `bench_verifier.py agreement`, fewer false passes. This study asks both questions on what the
node actually checks: the optimization planner at the node's settings (75 steps, 64 per round) on 2048-point clouds
of test-split objects (8 cm, as the latency benchmarks), the first `--per-object` candidates of each round, every
embedded hand. Each candidate is verified on the object's true mesh (the reference) and on each cloud shape; the
study reports agreement with the mesh, false passes / fails and the simulation CPU per shape.

  source scripts/env.sh && python benchmarks/study_cloud_shape.py [--shapes clusters clusters:16] [--objects 6]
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
from unimorph_grasp_ros.synthesis.catalog import objects_in_split, scaled_mesh

REFERENCE = 'mesh'


def verdicts(verifier: Verifier, obj, cands) -> list[dict]:
    verifier.set_object(obj)
    return [{'status': r.status, 'success': bool(r.success), 'displacement': r.displacement,
             'seconds': float(sum(x.seconds for x in r.runs))} for r in verifier.verify(cands)]


def summarize(rows: list[dict], profiles: list[str], hands: list[str], shapes: list[str]) -> list[dict]:
    out = []
    for profile, hand, sel in by_profile_and_hand(rows, profiles, hands):
        n = len(sel)
        row = {'profile': profile, 'hand': hand, 'candidates': n,
               'mesh_passes': sum(r[REFERENCE]['success'] for r in sel),
               'mesh_cpu_s': sum(r[REFERENCE]['seconds'] for r in sel)}
        for s in shapes:
            agree = float(np.mean([r[s]['success'] == r[REFERENCE]['success'] for r in sel]))
            row[s] = {'agree': agree, 'se': float((agree * (1 - agree) / n) ** 0.5),
                      'passes': sum(r[s]['success'] for r in sel),
                      'false_pass': sum(r[s]['success'] and not r[REFERENCE]['success'] for r in sel),
                      'false_fail': sum(not r[s]['success'] and r[REFERENCE]['success'] for r in sel),
                      'cpu_s': sum(r[s]['seconds'] for r in sel)}
        out.append(row)
    return out


def table(summary: list[dict], shapes: list[str]) -> str:
    lines = ['| profile | hand | candidates | mesh passes | ' + ' | '.join(
        f'{s}: agreement (false pass / fail), passes, CPU s' for s in shapes) + ' |',
        '|---|---|---|---|' + '---|' * len(shapes)]
    for r in summary:
        cells = [f"{100 * r[s]['agree']:.1f} % ± {100 * r[s]['se']:.1f} ({r[s]['false_pass']} / {r[s]['false_fail']}), "
                 f"{r[s]['passes']}, {r[s]['cpu_s']:.1f}" for s in shapes]
        lines.append(f"| {r['profile']} | {r['hand']} | {r['candidates']} | {r['mesh_passes']} | "
                     + ' | '.join(cells) + ' |')
    return '\n'.join(lines)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--profiles', nargs='+', default=['robust', 'paper'])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--shapes', nargs='+', default=['clusters', 'clusters:16'])
    ap.add_argument('--objects', type=int, default=6)
    ap.add_argument('--per-object', type=int, default=32)
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--out', default=str(RESULTS / 'verifier' / 'cloud_shape.json'))
    args = ap.parse_args()
    planner = make_planner('optimization', steps=75)
    objects = [o.object_id for o in objects_in_split('test')][:args.objects]
    rows: list[dict] = []
    t0 = time.monotonic()
    for hand_name in args.hands:
        hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
        verifiers = {p: Verifier(hand, None, VerifierConfig.from_profile(p), workers=args.workers)
                     for p in args.profiles}
        try:
            for i, oid in enumerate(objects):
                cloud = request_cloud(oid, i)
                grasps = planner.propose(hand, cloud, 64, 1 + i)[:args.per_object]
                cands = [GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps]
                objs = {REFERENCE: make_object(scaled_mesh(oid, 0.08), name=oid),
                        **{s: make_object(cloud, shape=s, name=oid) for s in args.shapes}}
                for profile, v in verifiers.items():
                    out = {k: verdicts(v, o, cands) for k, o in objs.items()}
                    for j in range(len(cands)):
                        rows.append({'hand': hand_name, 'object': oid, 'profile': profile, 'candidate': j,
                                     **{k: out[k][j] for k in objs}})
                    sel = rows[-len(cands):]
                    print(f'{time.monotonic() - t0:6.0f} s {profile} {hand_name} {oid}: passes '
                          + ', '.join(f'{k} {sum(r[k]["success"] for r in sel)}' for k in objs)
                          + ' | CPU ' + ', '.join(f'{k} {sum(r[k]["seconds"] for r in sel):.1f} s' for k in objs),
                          flush=True)
        finally:
            for v in verifiers.values():
                v.close()
    summary = summarize(rows, args.profiles, args.hands, args.shapes)
    print(table(summary, args.shapes))
    with open(args.out, 'w') as f:
        json.dump({'date': time.strftime('%Y-%m-%d %H:%M'), 'objects': objects, 'per_object': args.per_object,
                   'shapes': args.shapes, 'summary': summary, 'rows': rows}, f, indent=1)
    print('wrote', args.out)


if __name__ == '__main__':
    main()
