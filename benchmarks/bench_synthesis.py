"""Benchmark of the optimization baseline / dataset engine (docs/synthesis.md quotes the numbers this writes).

    python benchmarks/bench_synthesis.py run [--objects 8 --workers 2]   # fresh timed runs, one hand at a time
    python benchmarks/bench_synthesis.py dataset data/grasps_v1          # the same statistics from a dataset
    python benchmarks/bench_synthesis.py --out /tmp/synthesis.json run --hands barrett_like --objects 1 \
        --candidates 8 --steps 20 --workers 1                            # smoke

Per hand: verified grasps per minute (wall clock, `--workers` processes), yield (verified / optimized candidates),
pass rate (verified / candidates checked in simulation), seconds per verified grasp, and diversity of the kept
grasps: the std of each DoF over the hand's verified grasps averaged over DoFs (rad), and the same with the wrist's
6 DoF (translation in m, rotation as a rotation vector in rad) appended, as the paper's tables report it.
In `dataset` mode the rate is verified grasps per worker-minute (busy time of the worker that made them) x workers.
Results: benchmarks/results/synthesis.json, one part per mode, each with the command, date and machine of its run.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from unimorph_harness.bench import Run, read_result, result_path, table_cell, write_result


def diversity(root: Path, hand_id: str) -> dict:
    """Std over a hand's verified grasps: DoF angles only, and DoFs + wrist 6-DoF."""
    from scipy.spatial.transform import Rotation

    from unimorph_grasp_ros.morphology import load_hand

    hand = load_hand((root / 'hands' / f'{hand_id}.urdf').read_text())
    dof = [hand.joint_names.index(n) for n in hand.dof_names]
    q, wrist = [], []
    for path in sorted((root / 'shards' / hand_id).glob('[0-9]*.npz')):
        with np.load(path) as z:
            if len(z['t']):
                q.append(z['joints'][:, dof])
                wrist.append(np.concatenate([z['t'], Rotation.from_quat(z['quaternion']).as_rotvec()], 1))
    if not q:
        return {'joints_std_rad': None, 'joints_wrist_std': None}
    q, wrist = np.concatenate(q), np.concatenate(wrist)
    return {'joints_std_rad': float(q.std(0).mean()),
            'joints_wrist_std': float(np.concatenate([q, wrist], 1).std(0).mean())}


def shard_stats(root: Path, hand_id: str) -> dict:
    from unimorph_grasp_ros.synthesis.dataset import shard_meta

    s = {'objects': 0, 'candidates': 0, 'checked': 0, 'verified': 0, 'seconds_optimize': 0.0, 'seconds_verify': 0.0}
    for path in sorted((root / 'shards' / hand_id).glob('[0-9]*.npz')):
        for o in shard_meta(path)['objects']:
            s['objects'] += 1
            for k in ('candidates', 'checked', 'verified', 'seconds_optimize', 'seconds_verify'):
                s[k] += o[k]
    return s


def summarize(root: Path, hand_id: str, wall: float | None, workers: int) -> dict:
    s = shard_stats(root, hand_id)
    busy = s['seconds_optimize'] + s['seconds_verify']
    minutes = wall / 60 if wall else busy / 60 / workers
    return {'hand_id': hand_id, **s, 'workers': workers,
            'verified_per_min': s['verified'] / minutes if minutes else 0.0,
            'yield': s['verified'] / s['candidates'] if s['candidates'] else 0.0,
            'pass_rate': s['verified'] / s['checked'] if s['checked'] else 0.0,
            'seconds_per_verified': (wall if wall else busy / workers) / max(s['verified'], 1),
            'optimize_share': s['seconds_optimize'] / busy if busy else 0.0,
            **diversity(root, hand_id)}


def table(rows: list[dict]) -> str:
    head = ('| hand | objects | candidates | verified | yield | pass rate | verified/min | s/verified | '
            'std joints (rad) | std joints+wrist |')
    out = [head, '|' + '---|' * 10]
    for r in rows:
        out.append(f'| {r["hand_id"]} | {r["objects"]} | {r["candidates"]} | {r["verified"]} | {r["yield"]:.1%} | '
                   f'{r["pass_rate"]:.1%} | {r["verified_per_min"]:.1f} | {r["seconds_per_verified"]:.2f} | '
                   f'{table_cell(r["joints_std_rad"], ".3f")} | {table_cell(r["joints_wrist_std"], ".3f")} |')
    return '\n'.join(out)


def cmd_run(args: argparse.Namespace) -> list[dict]:
    from unimorph_grasp_ros.morphology import load_hand
    from unimorph_grasp_ros.synthesis import generate as gen
    from unimorph_grasp_ros.synthesis.engine import EngineConfig
    from unimorph_grasp_ros.synthesis.optimizer import OptimizerConfig

    eng = EngineConfig(candidates=args.candidates, grasps_per_object=args.grasps_per_object,
                       optimizer=OptimizerConfig(steps=args.steps))
    rows = []
    with tempfile.TemporaryDirectory(prefix='bench_synthesis_') as tmp:
        for spec in args.hands:
            src = gen.resolve_hands([spec])
            root = Path(tmp) / spec.replace(':', '_')
            cfg = gen.RunConfig(root, 'train', args.objects, max(1, args.objects // args.workers), 0, args.workers,
                                eng)
            t = time.monotonic()
            gen.generate(cfg, src, progress=False)
            wall = time.monotonic() - t
            hand_id = load_hand(src[0].urdf).hand_id
            rows.append(summarize(root, hand_id, wall, args.workers))
            print(table(rows[-1:]).split('\n')[-1], flush=True)
    return rows


def cmd_dataset(args: argparse.Namespace) -> list[dict]:
    root = Path(args.root)
    manifest = json.loads((root / 'manifest.json').read_text())
    workers = args.workers
    return [summarize(root, h, None, workers) for h in sorted(manifest['per_hand'])]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest='mode', required=True)
    r = sub.add_parser('run')
    r.add_argument('--hands', nargs='+', default=None, help="hand specs (default: the embedded hands and 'random:0')")
    r.add_argument('--objects', type=int, default=8)
    r.add_argument('--candidates', type=int, default=48)
    r.add_argument('--grasps-per-object', type=int, default=16)
    r.add_argument('--steps', type=int, default=150)
    r.add_argument('--workers', type=int, default=2)
    d = sub.add_parser('dataset')
    d.add_argument('root')
    d.add_argument('--workers', type=int, default=2, help='workers the dataset was made with')
    p.add_argument('--out', default=str(result_path('synthesis')),
                   help='JSON file (default benchmarks/results/synthesis.json; the mode\'s part is replaced)')
    args = p.parse_args()
    run = Run('synthesis')
    t0 = time.time()
    if args.mode == 'run' and args.hands is None:
        from unimorph_grasp_ros.morphology import EMBEDDED_HANDS

        args.hands = [*EMBEDDED_HANDS, 'random:0']
    rows = cmd_run(args) if args.mode == 'run' else cmd_dataset(args)
    print(table(rows))
    parts = (read_result(args.out, 'synthesis') or {}).get('parts', {})
    parts[args.mode] = {'run': run.header(), 'args': {k: v for k, v in vars(args).items() if k != 'out'},
                        'seconds': time.time() - t0, 'rows': rows}
    write_result(args.out, run.record({'parts': {k: parts[k] for k in ('run', 'dataset') if k in parts}}))
    return 0


if __name__ == '__main__':
    sys.exit(main())
