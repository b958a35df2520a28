#!/usr/bin/env python3
"""Sampling speed of the diffusion planner (grasps per second on 2 cores; the target is 300).

Settings of the shipped checkpoint: `pure` (20 DDIM steps, no refinement, no guidance: the network alone),
`guided` (the planner's pure-sampling default: 20 steps with physics guidance, what the paper-method rows run) and
`node` (the planner's defaults, as the node runs it: sampling + 50 refinement steps; the object's distance field is
cached after the warm-up call, as it is after a request's first part). Per embedded hand, batch size and torch
thread count, on a 2048-point cloud of a test-split object; the median of `--repeats` timed calls after a warm-up
call, with the wall seconds spent in the contact inputs (FK, KD-tree, features) beside it.
Results: benchmarks/results/sampling.json.

  source scripts/env.sh && python benchmarks/bench_sampling.py
  python benchmarks/bench_sampling.py --hands barrett_like --batches 4 --threads 1 --settings pure --repeats 1 \
      --out /tmp/sampling.json                                                 # smoke
  # an A/B against another checkout on the same machine: run this script with that checkout's environment. Each
  # checkout's own venv (made by its `make setup`) puts its own root on the path, so sourcing its scripts/env.sh
  # is enough for this file to import that checkout's unimorph_grasp_ros and unimorph_harness:
  (cd OTHER_CHECKOUT && source scripts/env.sh && python "$OLDPWD/benchmarks/bench_sampling.py" --label base \
      --out /tmp/sampling_base.json)
"""

from __future__ import annotations

import argparse
import statistics
import time
from pathlib import Path

from unimorph_harness.bench import Run, latency_requests, result_path, write_result

SETTINGS = {'pure': {'refine_steps': 0, 'guidance': 0.0, 'steps': 20}, 'guided': {'refine_steps': 0}, 'node': {}}


def sampling_module():
    """The module whose denoiser calls contact_inputs (an older checkout's network sampled itself)."""
    try:
        from unimorph_grasp_ros.model import sampling
        return sampling
    except ImportError:
        from unimorph_grasp_ros.model import network
        return network


class StageClock:
    """Wall seconds spent in the contact inputs (FK, KD-tree, features) during sampling: patched in and out."""

    def __init__(self):
        self.seconds = 0.0
        self.module = sampling_module()
        self._orig = self.module.contact_inputs

    def __enter__(self) -> StageClock:
        def timed(*args, **kwargs):
            t = time.perf_counter()
            out = self._orig(*args, **kwargs)
            self.seconds += time.perf_counter() - t
            return out
        self.module.contact_inputs = timed
        return self

    def __exit__(self, *exc) -> None:
        self.module.contact_inputs = self._orig


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--hands', nargs='+', default=None, help='embedded hands (default: all)')
    ap.add_argument('--batches', type=int, nargs='+', default=[16, 64, 256])
    ap.add_argument('--threads', type=int, nargs='+', default=[1, 2])
    ap.add_argument('--settings', nargs='+', default=['pure', 'node'], choices=list(SETTINGS))
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--label', default='', help='what this run measures (kept in the results)')
    ap.add_argument('--out', type=Path, default=result_path('sampling'))
    args = ap.parse_args()
    run = Run('sampling')
    from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir, load_hand
    from unimorph_grasp_ros.planning import make_planner

    args.hands = args.hands or list(EMBEDDED_HANDS)

    _, clouds = latency_requests(3)
    cloud = clouds[2]
    rows = []
    for setting, name in ((s, h) for s in args.settings for h in args.hands):
        planner = make_planner('diffusion', **SETTINGS[setting])
        hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
        planner.propose(hand, cloud, 8, 0)  # hand caches, first-call costs
        for threads in args.threads:
            planner.threads = threads
            for n in args.batches:
                planner.propose(hand, cloud, n, 1)
                times, contact = [], []
                for r in range(args.repeats):
                    with StageClock() as clock:
                        t = time.perf_counter()
                        planner.propose(hand, cloud, n, 2 + r)
                        times.append(time.perf_counter() - t)
                    contact.append(clock.seconds)
                s = statistics.median(times)
                row = {'setting': setting, 'ddim_steps': planner.steps, 'hand': name, 'threads': threads,
                       'batch': n, 'seconds': s, 'grasps_per_s': n / s,
                       'contact_inputs_s': statistics.median(contact), 'all_seconds': times}
                rows.append(row)
                print(f'{setting:4s} {planner.steps:2d} steps {name:13s} threads {threads} batch {n:4d}: '
                      f'{s:6.3f} s  {n / s:6.1f} grasps/s  '
                      f'(contact inputs {row["contact_inputs_s"]:.3f} s)', flush=True)
    write_result(args.out, run.record({'label': args.label, 'rows': rows}))
    print(f'wrote {args.out}')


if __name__ == '__main__':
    main()
