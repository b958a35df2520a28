"""`unimorph-grasp train`: train the diffusion model on a synthesized dataset (resumable, seeded)."""

from __future__ import annotations

import argparse
import json
import os
import sys


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('train', help='train the UniMorphGrasp diffusion model')
    p.add_argument('--data', default='data/grasps_v1', help='dataset root (unimorph-grasp synthesize output)')
    p.add_argument('--out', default='runs/unimorph_v1', help='run folder: last.pt (resume point), history.json')
    p.add_argument('--steps', type=int, default=20000)
    p.add_argument('--objects-per-batch', type=int, default=16)
    p.add_argument('--grasps-per-object', type=int, default=8)
    p.add_argument('--lr', type=float, default=3e-4)
    p.add_argument('--physics-every', type=int, default=1, help='physics losses every k steps (they cost FK)')
    p.add_argument('--dim', type=int, default=128)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--min-quality', type=float, default=0.0, help='drop grasps with verifier quality below this')
    p.add_argument('--threads', type=int, default=os.cpu_count() or 1)
    p.add_argument('--export', default=None, help='also write fp16 weights here at the end (planner checkpoint)')
    p.add_argument('--no-progress', action='store_true')
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    import torch

    from ..model.network import ModelConfig
    from ..training.data import training_set
    from ..training.train import TrainConfig, Trainer
    torch.set_num_threads(args.threads)
    data = training_set(args.data, 'train', min_quality=args.min_quality)
    if len(data) == 0:
        print(f'error: no training grasps in {args.data}', file=sys.stderr)
        return 2
    print(f'{len(data)} grasps, {len(data.hands)} hands, {len(data.object_points)} object clouds', file=sys.stderr)
    cfg = TrainConfig(steps=args.steps, lr=args.lr, objects_per_batch=args.objects_per_batch,
                      grasps_per_object=args.grasps_per_object, seed=args.seed,
                      physics_every=args.physics_every)
    trainer = Trainer(data, args.out, ModelConfig(dim=args.dim), cfg)
    trainer.fit(progress=not args.no_progress)
    if args.export:
        meta = {'data': str(args.data), 'grasps': len(data), 'hands': [h.hand_id for h in data.hands],
                'steps': trainer.step, 'command': ' '.join(sys.argv)}
        path = trainer.export(args.export, meta)
        print(f'wrote {path}', file=sys.stderr)
    last = trainer.history[-1] if trainer.history else {}
    print(json.dumps({'step': trainer.step, **{k: v for k, v in last.items() if k != 'step'}}))
    return 0
