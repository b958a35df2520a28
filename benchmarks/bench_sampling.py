#!/usr/bin/env python3
"""Sampling speed of the diffusion planner (issue 11 target: >= 300 grasps/s on 2 cores).

Settings of the shipped checkpoint: `pure` (20 DDIM steps, no refinement, no guidance: the network alone),
`guided` (the planner's pure-sampling default: 20 steps with physics guidance, what the paper-method rows run) and
`node` (the planner's defaults, as the node runs it: sampling + 50 refinement steps; the object's distance field is
cached after the warm-up call, as it is after a request's first part). Per embedded hand, batch size and torch
thread count, on a 2048-point cloud of a test-split object; the median of `--repeats` timed calls after a warm-up
call, with the wall seconds spent in the contact inputs (FK, KD-tree, features) beside it.

  source scripts/env.sh && python benchmarks/bench_sampling.py --out benchmarks/results/sampling.json
  # another checkout for an A/B on the same machine: startup.py puts the script's own repository first on sys.path,
  # so copy this script into that checkout and run it there (PYTHONPATH alone does not switch checkouts):
  git worktree add --detach /tmp/base <commit> && cp benchmarks/bench_sampling.py /tmp/base/benchmarks/
  cd /tmp/base && python benchmarks/bench_sampling.py --label base --out /tmp/sampling_base.json
"""

from __future__ import annotations

import argparse
import json
import platform
import statistics
import time
from pathlib import Path

import torch
from startup import EMBEDDED_HANDS, latency_requests

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.planning import make_planner

try:  # the module whose denoiser calls contact_inputs (the script also runs in older checkouts for an A/B)
    from unimorph_grasp_ros.model import sampling as sampling_module
except ImportError:  # before the sampler split (issue 30) the network sampled itself
    from unimorph_grasp_ros.model import network as sampling_module

SETTINGS = {'pure': {'refine_steps': 0, 'guidance': 0.0, 'steps': 20}, 'guided': {'refine_steps': 0}, 'node': {}}


class StageClock:
    """Wall seconds spent in the contact inputs (FK, KD-tree, features) during sampling: patched in and out."""

    def __init__(self):
        self.seconds = 0.0
        self._orig = sampling_module.contact_inputs

    def __enter__(self) -> StageClock:
        def timed(*args, **kwargs):
            t = time.perf_counter()
            out = self._orig(*args, **kwargs)
            self.seconds += time.perf_counter() - t
            return out
        sampling_module.contact_inputs = timed
        return self

    def __exit__(self, *exc) -> None:
        sampling_module.contact_inputs = self._orig


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    ap.add_argument('--batches', type=int, nargs='+', default=[16, 64, 256])
    ap.add_argument('--threads', type=int, nargs='+', default=[1, 2])
    ap.add_argument('--settings', nargs='+', default=['pure', 'node'], choices=list(SETTINGS))
    ap.add_argument('--repeats', type=int, default=3)
    ap.add_argument('--label', default='', help='what this run measures (kept in the results)')
    ap.add_argument('--out', type=Path)
    args = ap.parse_args()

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
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        doc = {'label': args.label, 'torch': torch.__version__, 'machine': platform.node(),
               'started': time.strftime('%Y-%m-%d %H:%M:%S'), 'rows': rows}
        args.out.write_text(json.dumps(doc, indent=1))
        print(f'wrote {args.out}')


if __name__ == '__main__':
    main()
