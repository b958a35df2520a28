"""Which planner per hand, and what `auto` costs: 5 robust-verified grasps per request through the node's core.

The node's requests (docs/node.md "Latency": a 2048-point cloud of a test-split object scaled to 8 cm, 5 grasps,
robust profile, 2 verifier workers) run through grasp_service.GraspService (the node's code without DDS) for each
configuration, one service per configuration for the whole run, so `auto` keeps its record across a hand's requests
as in the node. A configuration is `planner[:key=value,...]`: keys go to that planner's constructor, `arm.key=value`
to an arm of `auto` (e.g. `auto:diffusion.threads=2`), `settings.key=value` to the request's Settings (e.g.
`diffusion:settings.part_size=8`); the optimization planner gets the node's 75 steps. Every
configuration runs the same request back to back, in an order that rotates per request, with the planner's field
cache cleared (each request is a new cloud): this machine's speed drifts between runs, so compare rows of one run.

  source scripts/env.sh && python benchmarks/study_planner_choice.py --configs auto optimization diffusion \
      [--hands barrett_like allegro_hand] [--repeats 10]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np
from startup import EMBEDDED_HANDS, RESULTS, hand_path, latency_requests, option_value

from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings
from unimorph_grasp_ros.grasp_service.choice import AUTO, planners_of
from unimorph_grasp_ros.planning import make_planner, optimization

NODE_STEPS = 75  # the node's optimization.steps


def parse(spec: str) -> tuple[str, dict[str, dict[str, int | float | str]]]:
    """'auto:diffusion.threads=2' -> ('auto', {'diffusion': {'threads': 2}}); 'diffusion:threads=2' -> ('diffusion',
    {'diffusion': {'threads': 2}})."""
    name, _, rest = spec.partition(':')
    kwargs: dict[str, dict[str, int | float | str]] = {}
    for item in filter(None, rest.split(',')):
        key, _, value = item.partition('=')
        arm, _, key = key.rpartition('.')
        kwargs.setdefault(arm or name, {})[key] = option_value(value)
    return name, kwargs


def service(spec: str) -> GraspService:
    _, kwargs = parse(spec)

    def factory(name: str):
        extra = dict(kwargs.get(name, {}))
        if name == 'optimization':
            extra.setdefault('steps', NODE_STEPS)
        return make_planner(name, **extra)
    return GraspService(factory)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--configs', nargs='+', default=[AUTO, 'optimization', 'diffusion'])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS), help='embedded or ../shared/hands names')
    ap.add_argument('--repeats', type=int, default=10)
    ap.add_argument('--timeout', type=float, default=60.0)
    ap.add_argument('--out', default=str(RESULTS / 'planner_choice.json'))
    args = ap.parse_args()
    objects, clouds = latency_requests(args.repeats)
    services = {spec: service(spec) for spec in args.configs}
    rows = []
    try:
        for hand in args.hands:
            path = hand_path(hand)
            for svc in services.values():  # the verifier starts with the hand, as the node's does (`warm`)
                st = svc.set_description(path.read_text(), HandOptions(mesh_search_paths=(str(path.parent),)),
                                         warm=('robust', 2))
                assert st.loaded, st.error
            for i, cloud in enumerate(clouds):
                for c in range(len(args.configs)):
                    spec = args.configs[(c + i) % len(args.configs)]
                    svc = services[spec]
                    optimization.CLOUDS.clear()  # every request pays for its cloud's field, as a new cloud
                    job = svc.begin()
                    t0 = time.monotonic()
                    with job:
                        out = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=5, seed=1 + i,
                                                         planner=parse(spec)[0]),
                                       Settings(verifier_workers=2, timeout=args.timeout,
                                                **parse(spec)[1].get('settings', {})))
                    used = planners_of([e.grasp for e in out.grasps])
                    rows.append({'config': spec, 'hand': hand, 'request': i, 'object': objects[i],
                                 'seconds': time.monotonic() - t0, 'status': out.status.name,
                                 'grasps': len(out.grasps), 'rounds': out.rounds, 'candidates': out.num_candidates,
                                 'checked': out.num_checked, 'sampling': out.time_sampling,
                                 'verification': out.time_verification, 'grasps_by_planner': used})
                    r = rows[-1]
                    print(f"{spec:>24} {hand:>13} #{i}: {r['seconds']:5.2f} s {r['status']} {r['grasps']} grasps, "
                          f"{r['candidates']} proposed, {r['checked']} checked {used or ''}", flush=True)
            for spec, svc in services.items():
                if parse(spec)[0] == AUTO:
                    records = svc.planner(AUTO).records(svc.entry.hand)
                    rows.append({'config': spec, 'hand': hand, 'records': {n: vars(r) for n, r in records.items()}})
                    print(f'{spec} on {hand}: ' + ', '.join(
                        f'{n} {r.passed}/{r.passed + r.failed} passed, {r.seconds_per_candidate * 1e3:.0f} ms per '
                        f'candidate' for n, r in records.items()))
    finally:
        for svc in services.values():
            svc.close()
    summary = []
    for spec in args.configs:
        for hand in args.hands:
            sel = [r for r in rows if (r['config'], r['hand']) == (spec, hand) and 'seconds' in r]
            t = [r['seconds'] for r in sel]
            summary.append({'config': spec, 'hand': hand, 'p50': float(np.median(t)),
                            'p95': float(np.percentile(t, 95)), 'mean': float(np.mean(t)),
                            'complete': sum(r['grasps'] == 5 for r in sel),
                            'requests': len(sel), 'candidates': int(sum(r['candidates'] for r in sel))})
    meta = {'objects': objects, 'cpu_count': os.cpu_count(), 'load_average_1min_at_end': os.getloadavg()[0],
            'profile': 'robust', 'workers': 2}
    with open(args.out, 'w') as f:
        json.dump({'meta': meta, 'summary': summary, 'rows': rows}, f, indent=1)
    print('\n| configuration | hand | p50 (s) | p95 (s) | mean (s) | candidates | 5 of 5 |')
    print('|---|---|---|---|---|---|---|')
    for s in summary:
        print(f"| {s['config']} | {s['hand']} | {s['p50']:.2f} | {s['p95']:.2f} | {s['mean']:.2f} | "
              f"{s['candidates']} | {s['complete']}/{s['requests']} |")


if __name__ == '__main__':
    main()
