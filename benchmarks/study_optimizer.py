#!/usr/bin/env python3
"""Optimizer settings for the node's requests: robust passes per candidate and per second (issue 12).

The node's latency is set by how many candidates pass (benchmarks/study_ranking.py: the order within a part does not
matter), so this asks which `OptimizerConfig` gives more robust passes per candidate and per optimizer-second at
the node's settings (75 steps, parts of 16, 2048-point clouds at 8 cm, robust profile, the clouds' collision shapes).
Each variant proposes the same node-seeded parts on the same clouds and every candidate is verified. Objects come
from the validation split by default, so that the latency benchmarks' test objects stay out of the choice.

A variant is `name` or `name:field=value,field=value` with OptimizerConfig fields, `weights.X` for EnergyWeights.

  source scripts/env.sh && python benchmarks/study_optimizer.py --variants base palm:palm_contact=0.6 \
      fc5:weights.fc=5 [--objects 6] [--skip 0] [--parts 2] [--split val]
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import time

from startup import EMBEDDED_HANDS, RESULTS, request_cloud

from unimorph_grasp_ros.grasp_service.request import round_seed
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.planning.optimization import cloud_points_normals, object_field
from unimorph_grasp_ros.synthesis.catalog import objects_in_split
from unimorph_grasp_ros.synthesis.optimizer import OptimizerConfig


def variant_config(spec: str, steps: int) -> tuple[str, OptimizerConfig]:
    """'name[:field=value,...]' -> (name, config)."""
    name, _, body = spec.partition(':')
    cfg = OptimizerConfig(steps=steps)
    for item in filter(None, body.split(',')):
        key, value = item.split('=')
        if key.startswith('weights.'):
            field = key.split('.', 1)[1]
            cfg = dataclasses.replace(cfg, weights=dataclasses.replace(cfg.weights, **{field: float(value)}))
        else:
            current = getattr(cfg, key)
            cfg = dataclasses.replace(cfg, **{key: type(current)(float(value)) if not isinstance(current, bool)
                                              else value.lower() in ('1', 'true', 'yes')})
    return name, cfg


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--variants', nargs='+', default=['base'])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--objects', type=int, default=6)
    ap.add_argument('--parts', type=int, default=2, help='node-seeded parts of 16 per (hand, object)')
    ap.add_argument('--split', default='val')
    ap.add_argument('--skip', type=int, default=0, help='objects of the split to skip (a fresh set for a rerun)')
    ap.add_argument('--steps', type=int, default=75)
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--out', default=str(RESULTS / 'optimizer_variants.json'))
    args = ap.parse_args()
    variants = dict(variant_config(v, args.steps) for v in args.variants)
    planners = {k: make_planner('optimization', config=c) for k, c in variants.items()}
    objects = [o.object_id for o in objects_in_split(args.split)][args.skip:args.skip + args.objects]
    clouds = [request_cloud(o, args.skip + i) for i, o in enumerate(objects)]
    rows = []
    t0 = time.monotonic()
    for hand_name in args.hands:
        hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
        with Verifier(hand, None, VerifierConfig.robust(), workers=args.workers) as verifier:
            for i, (oid, cloud) in enumerate(zip(objects, clouds)):
                verifier.set_object(make_object(cloud))
                object_field(*cloud_points_normals(cloud, 2048, 0))  # built once per cloud, outside the timing
                rs = round_seed(1 + args.skip + i, 0)
                for name, planner in planners.items():  # variants back to back on the same cloud
                    for j in range(args.parts):
                        t1 = time.process_time()
                        grasps = planner.propose(hand, cloud, 16, rs if j == 0 else round_seed(rs, 1000 + j))
                        seconds = time.process_time() - t1
                        res = verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps])
                        rows.append({'hand': hand_name, 'object': oid, 'variant': name, 'part': j,
                                     'optimizer_cpu': seconds, 'candidates': len(grasps),
                                     'passed': int(sum(r.success for r in res)),
                                     'plausible': int(sum(g.metrics['plausible'] for g in grasps)),
                                     'verifier_cpu': float(sum(x.seconds for r in res for x in r.runs)),
                                     'squeeze_losses': int(sum(r.runs[0].reason == 'object lost during the squeeze'
                                                               for r in res if r.runs))})
                here = [r for r in rows if (r['hand'], r['object']) == (hand_name, oid)]
                print(f'{time.monotonic() - t0:5.0f} s {hand_name} {oid}: ' + ', '.join(
                    f"{n} {sum(r['passed'] for r in here if r['variant'] == n)}" for n in planners), flush=True)
    summary = []
    for hand_name in args.hands:
        for name in planners:
            sel = [r for r in rows if (r['hand'], r['variant']) == (hand_name, name)]
            n, p = sum(r['candidates'] for r in sel), sum(r['passed'] for r in sel)
            opt, ver = sum(r['optimizer_cpu'] for r in sel), sum(r['verifier_cpu'] for r in sel)
            summary.append({'hand': hand_name, 'variant': name, 'candidates': n, 'passed': p,
                            'pass_rate': p / max(n, 1), 'optimizer_cpu': opt, 'verifier_cpu': ver,
                            'passes_per_cpu_s': p / max(opt + ver, 1e-9),
                            'squeeze_losses': sum(r['squeeze_losses'] for r in sel),
                            'plausible': sum(r['plausible'] for r in sel)})
    print('\n| hand | variant | passed / candidates | pass rate | optimizer CPU (s) | verifier CPU (s) '
          '| passes per CPU s | lost in the squeeze | plausible |')
    print('|---|---|---|---|---|---|---|---|---|')
    for s in summary:
        print(f"| {s['hand']} | {s['variant']} | {s['passed']} / {s['candidates']} | {100 * s['pass_rate']:.1f} % | "
              f"{s['optimizer_cpu']:.1f} | {s['verifier_cpu']:.1f} | {s['passes_per_cpu_s']:.2f} | "
              f"{s['squeeze_losses']} | {s['plausible']} |")
    with open(args.out, 'w') as f:
        json.dump({'date': time.strftime('%Y-%m-%d %H:%M'), 'split': args.split, 'objects': objects,
                   'variants': {k: dataclasses.asdict(v) for k, v in variants.items()}, 'summary': summary,
                   'rows': rows}, f, indent=1)
    print('wrote', args.out)


if __name__ == '__main__':
    main()
