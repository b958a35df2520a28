"""`unimorph-grasp synthesize`: build (or resume) a verified grasp dataset by optimization + simulation."""

from __future__ import annotations

import argparse
import shlex
import sys
from pathlib import Path

from .hand_args import add_mesh_path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('synthesize', help='generate verified grasps: hands x objects x grasps per object (resumable)')
    p.add_argument('--hands', nargs='+', default=['embedded'],
                   help='"embedded", barrett_like / allegro_like / shadow_like, random:A-B (random_hand seeds), '
                        'coupled:A-B (coupled_hand seeds: coupled distal joints), or URDF files (meshes looked up '
                        'beside each file, as plan --urdf does, then in --mesh-path)')
    p.add_argument('--split', default='train', choices=('train', 'val', 'test'), help='object split to draw from')
    p.add_argument('--objects-per-hand', type=int, default=40, help='objects per hand (0: the whole split)')
    p.add_argument('--grasps-per-object', type=int, default=16, help='verified grasps kept per (hand, object)')
    p.add_argument('--candidates', type=int, default=48, help='optimized candidates per (hand, object)')
    p.add_argument('--steps', type=int, default=150, help='optimization steps')
    p.add_argument('--shard-size', type=int, default=8, help='objects per shard (the unit of resume)')
    p.add_argument('--workers', type=int, default=2, help='worker processes')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--profile', default='paper', choices=('paper', 'robust'), help='verifier profile that accepts')
    p.add_argument('--robust-metric', action='store_true', help='also record the robust verdict of accepted grasps')
    p.add_argument('--max-shards', type=int, default=None, help='stop after this many new shards')
    p.add_argument('--out', required=True, help='dataset folder (created; an existing one is resumed)')
    p.add_argument('--resume', action='store_true',
                   help='continue the dataset in --out with its recorded hands and settings (only --workers, '
                        '--max-shards and --no-progress are taken from this command line)')
    p.add_argument('--dry-run', action='store_true', help='print the plan and exit')
    add_mesh_path(p)
    p.add_argument('--no-progress', action='store_true')
    p.set_defaults(func=run)


def _config(args: argparse.Namespace):
    from ..synthesis.engine import EngineConfig
    from ..synthesis.generate import RunConfig
    from ..synthesis.optimizer import OptimizerConfig
    eng = EngineConfig(candidates=args.candidates, grasps_per_object=args.grasps_per_object, profile=args.profile,
                       robust_metric=args.robust_metric, optimizer=OptimizerConfig(steps=args.steps))
    return RunConfig(Path(args.out), args.split, args.objects_per_hand, args.shard_size, args.seed, args.workers, eng)


def summary_table(manifest: dict, run: dict, seconds: float) -> str:
    """Per hand: this run's objects, candidates, verified, yield; and the dataset's totals."""
    rows = [f'{"hand":32} {"shards":>6} {"objects":>7} {"candidates":>10} {"verified":>8} {"yield":>6} '
            f'{"per min":>7} {"in dataset":>10}']
    tot = {'shards': 0, 'objects': 0, 'candidates': 0, 'verified': 0, 'worker_seconds': 0.0}
    for hand_id in sorted(set(manifest['per_hand']) | set(run)):
        r = run.get(hand_id, {k: 0 for k in tot})
        for k in tot:
            tot[k] += r[k]
        y = r['verified'] / r['candidates'] if r['candidates'] else 0.0
        # per worker-minute: with W busy workers the wall-clock rate is about W times this
        rate = r['verified'] / (r['worker_seconds'] / 60) if r['worker_seconds'] else 0.0
        rows.append(f'{hand_id:32} {r["shards"]:>6} {r["objects"]:>7} {r["candidates"]:>10} {r["verified"]:>8} '
                    f'{y:>6.1%} {rate:>7.1f} {manifest["per_hand"].get(hand_id, 0):>10}')
    y = tot['verified'] / tot['candidates'] if tot['candidates'] else 0.0
    rate = tot['verified'] / (seconds / 60) if seconds > 0 else 0.0
    rows.append(f'{"total (this run)":32} {tot["shards"]:>6} {tot["objects"]:>7} {tot["candidates"]:>10} '
                f'{tot["verified"]:>8} {y:>6.1%} {rate:>7.1f} {manifest["num_grasps"]:>10}')
    rows.append('per min: verified grasps per worker-minute (per hand), per wall-clock minute (total)')
    rows.append(f'time {seconds:.0f} s; {seconds / max(tot["verified"], 1):.2f} s per verified grasp; dataset '
                f'{manifest["num_grasps"]} grasps, {manifest["num_hands"]} hands, '
                f'{manifest["num_objects_with_grasps"]} objects')
    return '\n'.join(rows)


def run(args: argparse.Namespace) -> int:
    from ..morphology import HandModelError
    from ..synthesis.generate import dataset_hands, generate, pending_shards, resolve_hands, run_config_from_manifest
    try:
        if args.resume:
            sources = dataset_hands(Path(args.out), args.mesh_path)
            cfg = run_config_from_manifest(Path(args.out), args.workers)
        else:
            sources, cfg = resolve_hands(args.hands, args.mesh_path), _config(args)
        hands = [s.load() for s in sources]  # a hand that cannot be used stops here, with the reason
    except (ValueError, HandModelError, OSError, KeyError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    if args.dry_run:
        plans, todo = pending_shards(cfg, hands)
        print(f'{len(plans)} shards planned, {len(todo)} to do, '
              f'{sum(len(p.object_ids) for p in todo)} (hand, object) jobs')
        for p in todo[:20]:
            print(f'  {p.relpath}: {", ".join(p.object_ids)}')
        return 0
    command = 'unimorph-grasp synthesize ' + ' '.join(shlex.quote(a) for a in sys.argv[2:]) \
        if len(sys.argv) > 1 and sys.argv[1] == 'synthesize' else ''
    try:
        out = generate(cfg, sources, command=command, progress=not args.no_progress, max_shards=args.max_shards)
    except ValueError as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    print(summary_table(out['manifest'], out['run'], out['seconds']))
    return 0
