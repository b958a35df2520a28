"""Does a low-noise expert pay? The probe (no pybullet) on a large held-out set for single networks and for
(base, expert) pairs at several switch points, one table.

    python benchmarks/study_experts.py --models shipped=unimorph_grasp_ros/checkpoints/unimorph_v2.pt \
        E500=unimorph_grasp_ros/checkpoints/unimorph_v2.pt+runs/expert_E/export.pt@20 --out /tmp/experts.json

A model is `name=PATH` (one network) or `name=BASE+LOW@MAX_T` (BASE for t > MAX_T, LOW for t <= MAX_T). The probe
set (validation grasps, `--objects` x `--grasps-per-object`, seeded) is the same for every model, so rows compare.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import torch

from unimorph_grasp_ros.model.checkpoint import load_model, with_low_noise_expert
from unimorph_grasp_ros.training.data import training_set
from unimorph_grasp_ros.training.probe import probe_set, run_probe

COLUMNS = [('t5_pos_mm', 'x0-hat t=5 (mm)', 1), ('t5_holding', 't=5 holding', 100),
           ('t5_penetrating', 't=5 penetrating', 100), ('t10_holding', 't=10 holding', 100),
           ('t10_penetrating', 't=10 penetrating', 100), ('sample_holding', 'samples holding', 100),
           ('sample_penetrating', 'samples penetrating', 100), ('sample_gap_mm', 'samples gap (mm)', 1)]


def load(spec: str, tmp: Path):
    if '+' not in spec:
        return load_model(spec)
    base, rest = spec.split('+', 1)
    low, max_t = rest.rsplit('@', 1)
    return load_model(with_low_noise_expert(base, low, int(max_t), tmp / f'pair_{abs(hash(spec))}.pt'))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--models', nargs='+', required=True, help='name=PATH or name=BASE+LOW@MAX_T')
    ap.add_argument('--data', default='data/grasps_val_v1')
    ap.add_argument('--objects', type=int, default=43)
    ap.add_argument('--grasps-per-object', type=int, default=12)
    ap.add_argument('--seeds', type=int, nargs='+', default=[0], help='noise seeds of the probe (averaged)')
    ap.add_argument('--threads', type=int, default=2)
    ap.add_argument('--swap', action='store_true', help='also sample with swapped objects (doubles the time)')
    ap.add_argument('--out', default=None)
    args = ap.parse_args()
    torch.set_num_threads(args.threads)
    data = training_set(args.data, 'val')
    rows = {}
    with tempfile.TemporaryDirectory() as tmp:
        ps = None
        for item in args.models:
            name, spec = item.split('=', 1)
            model = load(spec, Path(tmp))
            ps = ps or probe_set(data, model, args.objects, args.grasps_per_object)
            t0 = time.time()
            runs = [run_probe(model, ps, ts=(5, 10), seed=s, sample_swap=args.swap) for s in args.seeds]
            rows[name] = {k: sum(r[k] for r in runs) / len(runs) for k in runs[0]} | {'spec': spec}
            print(f'{name}: {time.time() - t0:.0f} s', file=sys.stderr, flush=True)
    print(f'{len(ps.batch.x0)} held-out grasps, seeds {args.seeds}\n')
    print('| model | ' + ' | '.join(c[1] for c in COLUMNS) + ' |')
    print('|---' * (len(COLUMNS) + 1) + '|')
    if args.swap:
        COLUMNS.append(('sample_swap_mm', 'samples swap (mm)', 1))
    first = next(iter(rows.values()))
    ref = {'not denoised (x_t / sqrt(ab))': lambda k: first.get(f'{k}_undenoised'),
           'the data': lambda k: first.get(f'data_{k.split("_", 1)[1]}') if k.startswith('t5_') else None}
    for name, get in ref.items():
        cells = [('-' if get(k) is None else f'{get(k) * s:.1f}' + (' %' if s == 100 else '')) for k, _, s in COLUMNS]
        print(f'| {name} | ' + ' | '.join(cells) + ' |')
    for name, r in rows.items():
        cells = [f'{r[k] * s:.1f}' + (' %' if s == 100 else '') for k, _, s in COLUMNS]
        print(f'| {name} | ' + ' | '.join(cells) + ' |')
    if args.out:
        Path(args.out).write_text(json.dumps({'grasps': len(ps.batch.x0), 'seeds': args.seeds, 'rows': rows},
                                             indent=1))
    return 0


if __name__ == '__main__':
    sys.exit(main())
