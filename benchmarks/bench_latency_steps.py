"""Latency of 5 robust-verified grasps against the optimization planner's steps, round size and pipelining (issue 12).

The node's requests (docs/node.md "Latency"): a 2048-point cloud of a test-split object scaled to 8 cm, 5 grasps,
robust profile, 2 verifier workers, through the node's core (grasp_service.GraspService, the code the node runs,
without DDS; DDS adds ~10 ms; the verifier is started when the hand arrives, as the node does). A configuration is
`steps:samples[:part_size[:prefetch]]` (anytime.search: a round verified in parts of `part_size`, the next part
proposed while the verifier checks one when prefetch is 1). For each
embedded hand and each of `--repeats` requests (one object each, seeded as bench_node_latency), every configuration
runs the same request back to back, in an order that rotates per request: this machine's speed drifts between runs,
so configurations are compared on the same requests at the same time.

  source scripts/env.sh && python benchmarks/bench_latency_steps.py [--configs 75:64 75:64:32:1] [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np
from startup import EMBEDDED_HANDS, RESULTS, latency_requests

from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings, anytime, core
from unimorph_grasp_ros.grasp_service.verifiers import default_factory
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.physics import Verifier, VerifierConfig
from unimorph_grasp_ros.physics.shapes import sim_object
from unimorph_grasp_ros.planning import make_planner, optimization

DEFAULT_NICENESS = anytime.PREFETCH_NICENESS
DEFAULT_SHAPE = sim_object.DEFAULT_CLOUD_SHAPE


def parse(cfg: str) -> tuple[int, int, int, bool, int | None, int | None, bool, int | None, int | None]:
    """steps:samples[:part_size[:prefetch[:settle_window[:niceness[:refill[:clusters[:first_part]]]]]]].
    settle_window, niceness, clusters and first_part absent or -1 = the library's defaults: niceness of the thread
    proposing ahead (anytime.PREFETCH_NICENESS); clusters = the hull count of the cloud's collision shape
    (`clusters:K`, sim_object.DEFAULT_CLOUD_SHAPE); first_part = the size of each round's first part, the rest in
    parts of part_size: -1 = sized to the hand's pass rate (the node's default), 0 = off, N = N every
    round. refill 0 = the verifier's look-ahead counts finished tasks
    too (Verifier.refill_behind_head, the rule before)."""
    f = [int(x) for x in cfg.split(':')]
    window = f[4] if len(f) > 4 and f[4] >= 0 else None
    nice = f[5] if len(f) > 5 and f[5] >= 0 else None
    refill = not (len(f) > 6 and f[6] == 0)
    clusters = f[7] if len(f) > 7 and f[7] >= 0 else None
    first = f[8] if len(f) > 8 and f[8] >= 0 else None  # None = adaptive
    f += [0, 0][:max(0, 4 - len(f))]
    return f[0], f[1], f[2], bool(f[3]), window, nice, refill, clusters, first


ADAPTIVE = core.first_part_size
FIRST_PART: list[int | None] = [None]


def first_part_rule(num_grasps: int, checked: int, passed: int, part_size: int, num_samples: int) -> int:
    """The service's sizing rule (anytime.first_part_size), or a fixed first part FIRST_PART[0] > 0."""
    if FIRST_PART[0]:
        return min(FIRST_PART[0], num_samples)
    return ADAPTIVE(num_grasps, checked, passed, part_size, num_samples)


core.first_part_size = first_part_rule


def shape_name(clusters: int | None) -> str:
    return DEFAULT_SHAPE if clusters is None else f'clusters:{clusters}'


def verifier_factory(window: int | None, refill: bool = True):
    if window is None and refill:
        return default_factory

    def make(hand, profile, workers):
        changes = {} if window is None else {'settle_window': window}
        v = Verifier(hand, None, VerifierConfig.from_profile(profile, **changes), workers=workers)
        v.refill_behind_head = refill
        if workers > 1:
            v.start()
        return v
    return make


def run(configs: list[str], hands: list[str], clouds: list[np.ndarray], timeout: float) -> list[dict]:
    services = {}
    rows = []
    try:
        for cfg in configs:
            steps, window, refill = parse(cfg)[0], parse(cfg)[4], parse(cfg)[6]
            services[cfg] = GraspService(lambda name, steps=steps: make_planner(name, steps=steps),
                                         verifier_factory(window, refill))
        for hand in hands:
            for svc in services.values():  # the verifier starts with the hand, as the node's does (`warm`)
                st = svc.set_description((embedded_hands_dir() / f'{hand}.urdf').read_text(), HandOptions(),
                                         warm=('robust', 2))
                assert st.loaded, st.error
            for i, cloud in enumerate(clouds):
                for c in range(len(configs)):
                    cfg = configs[(c + i) % len(configs)]
                    steps, samples, part, prefetch, window, nice, _, clusters, first = parse(cfg)
                    FIRST_PART[0] = first
                    anytime.PREFETCH_NICENESS = DEFAULT_NICENESS if nice is None else nice
                    # read by make_object when the request's verifier object is built (this process)
                    sim_object.DEFAULT_CLOUD_SHAPE = shape_name(clusters)
                    svc = services[cfg]
                    settings = Settings(verifier_workers=2, timeout=timeout, num_samples=samples, part_size=part,
                                        prefetch=prefetch, adaptive_first_part=first != 0)
                    optimization.CLOUDS.clear()  # every request pays for its cloud's field, as a new cloud
                    job = svc.begin()
                    t0 = time.monotonic()
                    with job:
                        out = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=5, num_samples=samples, seed=1 + i),
                                       settings)
                    rows.append({'config': cfg, 'steps': steps, 'samples': samples, 'part_size': part,
                                 'prefetch': prefetch, 'settle_window': window, 'niceness': nice,
                                 'clusters': clusters, 'first_part': first, 'hand': hand, 'request': i,
                                 'seconds': time.monotonic() - t0, 'status': out.status.name,
                                 'grasps': len(out.grasps), 'rounds': out.rounds, 'sampling': out.time_sampling,
                                 'verification': out.time_verification, 'candidates': out.num_candidates})
                    r = rows[-1]
                    print(f"{cfg:>12} {hand:>13} #{i}: {r['seconds']:5.2f} s {r['status']} {r['grasps']} grasps, "
                          f"{r['rounds']} rounds, {r['candidates']} proposed ({r['sampling']:.2f} s sampling, "
                          f"{r['verification']:.2f} s verification)", flush=True)
    finally:
        for svc in services.values():
            svc.close()
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--configs', nargs='+', default=['75:64:0:0:0', '75:64', '75:64:0:1', '75:64:32:1', '75:64:16:1'],
                    help='steps:num_samples[:part_size[:prefetch 0|1[:settle_window]]] per configuration')
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--repeats', type=int, default=5)
    ap.add_argument('--timeout', type=float, default=60.0)
    ap.add_argument('--out', default=str(RESULTS / 'latency_pipeline.json'))
    args = ap.parse_args()
    objects, clouds = latency_requests(args.repeats)
    rows = run(args.configs, args.hands, clouds, args.timeout)
    summary = []
    for cfg in args.configs:
        steps, samples, part, prefetch, window, nice, refill, clusters, first = parse(cfg)
        for hand in args.hands:
            sel = [r for r in rows if (r['config'], r['hand']) == (cfg, hand)]
            t = [r['seconds'] for r in sel]
            summary.append({'config': cfg, 'steps': steps, 'samples': samples, 'part_size': part,
                            'prefetch': prefetch, 'settle_window': window, 'niceness': nice, 'refill': refill,
                            'clusters': clusters, 'first_part': first,
                            'hand': hand, 'p50': float(np.median(t)),
                            'mean': float(np.mean(t)),
                            'p95': float(np.percentile(t, 95)), 'complete': sum(r['grasps'] == 5 for r in sel),
                            'requests': len(sel), 'rounds': float(np.mean([r['rounds'] for r in sel]))})
    meta = {'objects': objects, 'cpu_count': os.cpu_count(), 'load_average_1min_at_end': os.getloadavg()[0],
            'profile': 'robust', 'workers': 2}
    with open(args.out, 'w') as f:
        json.dump({'meta': meta, 'summary': summary, 'rows': rows}, f, indent=1)
    print('\n| steps | samples per round | part size | prefetch | settle window | niceness | refill | cloud shape '
          '| hand | p50 (s) | p95 (s) | mean (s) | rounds (mean) | 5 of 5 |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for s in summary:
        window = 'default' if s['settle_window'] is None else s['settle_window']
        first = {None: 'adaptive, then ', 0: ''}.get(s.get('first_part'), f"{s.get('first_part')} then ")
        print(f"| {s['steps']} | {s['samples']} | {first}{s['part_size'] or 'round'} | "
              f"{'yes' if s['prefetch'] else 'no'} | "
              f"{window} | {'default' if s['niceness'] is None else s['niceness']} | "
              f"{'yes' if s.get('refill', True) else 'no'} | "
              f"{shape_name(s.get('clusters'))} | "
              f"{s['hand']} | {s['p50']:.2f} | "
              f"{s['p95']:.2f} | {s['mean']:.2f} | {s['rounds']:.1f} | "
              f"{s['complete']}/{s['requests']} |")


if __name__ == '__main__':
    main()
