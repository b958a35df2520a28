"""`unimorph-grasp train`: train the diffusion model on a synthesized dataset (resumable, seeded, probed).
`unimorph-grasp probe`: the no-pybullet probe of a checkpoint (training/probe.py)."""

from __future__ import annotations

import argparse
import json
import os
import sys


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('train', help='train the UniMorphGrasp diffusion model')
    p.add_argument('--data', default='data/grasps_v1', help='dataset root (unimorph-grasp synthesize output)')
    p.add_argument('--out', default='runs/unimorph_v2', help='run folder: last.pt (resume point), history.json')
    p.add_argument('--init', default=None, help='weights to start from when --out has no last.pt (e.g. the '
                                                'shipped checkpoint); its model config is used')
    p.add_argument('--steps', type=int, default=20000)
    p.add_argument('--objects-per-batch', type=int, default=8)
    p.add_argument('--grasps-per-object', type=int, default=16)
    p.add_argument('--lr', type=float, default=3e-4)
    p.add_argument('--warmup', type=int, default=500)
    p.add_argument('--physics-every', type=int, default=1, help='physics losses every k steps (they cost FK)')
    p.add_argument('--prediction', choices=('eps', 'x0', 'v'), default='v', help='what the denoiser outputs')
    p.add_argument('--min-snr-gamma', type=float, default=0.0, help='Min-SNR-gamma loss weighting (0 = off)')
    p.add_argument('--loss-weight', action='append', default=[], metavar='NAME=VALUE',
                   help='change a loss weight of model.losses.LossWeights, e.g. erf=100 (repeatable)')
    p.add_argument('--no-contact', action='store_true', help='ablation: no contact tokens')
    p.add_argument('--root-variants', type=int, default=0, help='re-rooted copies of each training hand in random '
                   'root frames (training/root_variants.py); 0 = the URDFs\' own frames only')
    p.add_argument('--root-max-angle', type=float, default=90.0, help='degrees: the copies\' frames turn by up to this')
    p.add_argument('--root-share', type=float, default=0.5, help='probability a batch\'s hand is drawn as a copy')
    p.add_argument('--dim', type=int, default=128)
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--min-quality', type=float, default=0.0, help='drop grasps with verifier quality below this')
    p.add_argument('--device', default='cpu', help='torch device, e.g. cuda (never required)')
    p.add_argument('--threads', type=int, default=os.cpu_count() or 1)
    p.add_argument('--probe-data', default=None, help='dataset of held-out grasps for the probe (e.g. '
                                                      'data/grasps_val_v1)')
    p.add_argument('--probe-split', default='val')
    p.add_argument('--probe-every', type=int, default=250)
    p.add_argument('--export', default=None, help='also write fp16 weights here at the end (planner checkpoint)')
    p.add_argument('--export-every', type=int, default=0, help='with --export: also export every k steps')
    p.add_argument('--time-limit', type=float, default=0.0, metavar='SECONDS',
                   help='stop (checkpoint, export) after this much training time (0 = no limit): budgeted runs')
    p.add_argument('--cloud-points', type=int, default=2048, help='surface points per object cloud (the model '
                   'draws its subsets from them; scripts/device_train.py packs 1024)')
    p.add_argument('--mesh-path', action='append', default=[], help='extra mesh search folder for the dataset\'s '
                   'hand URDFs (repeatable; the folder each URDF file came from is recorded and searched first)')
    p.add_argument('--no-progress', action='store_true')
    p.set_defaults(func=run)

    q = sub.add_parser('probe', help='no-pybullet probe of a diffusion checkpoint on held-out grasps')
    q.add_argument('--checkpoint', default=None, help='exported weights (default: the shipped checkpoint)')
    q.add_argument('--data', default='data/grasps_val_v1')
    q.add_argument('--split', default='val')
    q.add_argument('--objects', type=int, default=8)
    q.add_argument('--grasps-per-object', type=int, default=8)
    q.add_argument('--threads', type=int, default=os.cpu_count() or 1)
    q.add_argument('--cloud-points', type=int, default=2048, help='surface points per object cloud')
    q.add_argument('--turned', type=float, default=0.0, metavar='DEG', help='probe every hand in a root frame '
                   'turned by up to DEG degrees (a seeded copy per hand): does the model read the frame?')
    q.add_argument('--json', action='store_true', help='print the numbers as JSON')
    q.set_defaults(func=run_probe)


def _probe_callback(args: argparse.Namespace):
    """Probe held-out grasps (--probe-data) and, for the gap between them, as many training grasps."""
    from ..training.data import training_set
    from ..training.probe import format_probe, probe_set, run_probe, summary
    held_out = training_set(args.probe_data, args.probe_split, num_points=args.cloud_points)
    state: dict = {}

    def callback(trainer) -> dict:
        model = trainer.model.cpu()
        if 'sets' not in state:
            state['sets'] = {'': probe_set(held_out, model), 'train_': probe_set(trainer.data, model, seed=4321)}
            if args.root_variants:  # held-out hands in turned frames: is the frame read from the morphology?
                state['sets']['turned_'] = _turned_set(held_out, model, args.root_max_angle)
        out = {}
        for prefix, ps in state['sets'].items():
            res = run_probe(model, ps, samples=prefix != 'train_')
            what = {'': '', 'train_': ' training objects', 'turned_': ' turned root frames'}[prefix]
            print(f'\n[probe step {trainer.step}{what}]\n{format_probe(res)}',
                  file=sys.stderr, flush=True)
            out |= {k.replace('probe/', f'probe/{prefix}'): v for k, v in summary(res).items()}
        trainer.model.to(trainer.device)
        if args.export and args.export_every and trainer.step % args.export_every == 0:
            _export(args, trainer)
        return out
    return callback


def _turned_set(data, model, max_angle: float, objects: int = 8, grasps_per_object: int = 8):
    """The probe's grasps with every hand as a re-rooted copy turned by up to `max_angle` degrees (seeded)."""
    import math

    from ..training.probe import probe_set
    from ..training.root_variants import with_root_variants
    return probe_set(with_root_variants(data, 1, math.radians(max_angle), seed=99), model, objects,
                     grasps_per_object, variant_share=1.0)


def _export(args: argparse.Namespace, trainer):
    """The run's weights as a planner checkpoint."""
    return trainer.export(args.export, _meta(args, trainer))


def _meta(args: argparse.Namespace, trainer) -> dict:
    variants = trainer.data.root_variants
    hands = trainer.data.hands[:len(variants)] if variants else trainer.data.hands
    return {'data': str(args.data), 'grasps': len(trainer.data), 'hands': [h.hand_id for h in hands],
            'steps': trainer.step, 'init': trainer.init, 'command': ' '.join(sys.argv)}


def _loss_weights(items: list[str]):
    """LossWeights with NAME=VALUE changes (a name it does not have, or a value that is no number, is an error)."""
    from dataclasses import fields, replace

    from ..model.losses import LossWeights
    names = {f.name for f in fields(LossWeights)}
    changes = {}
    for item in items:
        name, _, value = item.partition('=')
        if name not in names:
            raise ValueError(f'--loss-weight {item!r}: no loss weight {name!r} (one of {", ".join(sorted(names))})')
        try:
            changes[name] = float(value)
        except ValueError:
            raise ValueError(f'--loss-weight {item!r}: {value!r} is not a number') from None
    return replace(LossWeights(), **changes)


def run(args: argparse.Namespace) -> int:
    import torch

    from ..model.network import ModelConfig
    from ..training.data import training_set
    from ..training.train import TrainConfig, Trainer
    torch.set_num_threads(args.threads)
    data = training_set(args.data, 'train', num_points=args.cloud_points, min_quality=args.min_quality,
                        mesh_paths=args.mesh_path)
    if len(data) == 0:
        print(f'error: no training grasps in {args.data}', file=sys.stderr)
        return 2
    print(f'{len(data)} grasps, {len(data.hands)} hands, {len(data.object_points)} object clouds', file=sys.stderr)
    try:
        weights = _loss_weights(args.loss_weight)
    except ValueError as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    cfg = TrainConfig(steps=args.steps, lr=args.lr, warmup=args.warmup, objects_per_batch=args.objects_per_batch,
                      grasps_per_object=args.grasps_per_object, seed=args.seed, physics_every=args.physics_every,
                      min_snr_gamma=args.min_snr_gamma, device=args.device, losses=weights,
                      root_variants=args.root_variants, root_max_angle=args.root_max_angle,
                      root_share=args.root_share)
    model_cfg = ModelConfig(dim=args.dim, prediction=args.prediction, contact=not args.no_contact)
    trainer = Trainer(data, args.out, model_cfg, cfg, init=args.init)
    callback = _probe_callback(args) if args.probe_data else None
    trainer.fit(progress=not args.no_progress, callback=callback, callback_every=args.probe_every,
                time_limit=args.time_limit)
    if args.export:
        path = _export(args, trainer)
        print(f'wrote {path}', file=sys.stderr)
    last = trainer.history[-1] if trainer.history else {}
    print(json.dumps({'step': trainer.step, **{k: v for k, v in last.items() if k != 'step'}}))
    return 0


def run_probe(args: argparse.Namespace) -> int:
    import torch

    from ..model.checkpoint import load_model
    from ..training.data import training_set
    from ..training.probe import format_probe, probe_set
    from ..training.probe import run_probe as probe
    torch.set_num_threads(args.threads)
    try:
        model = load_model(args.checkpoint)
    except (OSError, ValueError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    data = training_set(args.data, args.split, num_points=args.cloud_points)
    if len(data) == 0:
        print(f'error: no {args.split} grasps in {args.data}', file=sys.stderr)
        return 2
    ps = (_turned_set(data, model, args.turned, args.objects, args.grasps_per_object) if args.turned > 0
          else probe_set(data, model, args.objects, args.grasps_per_object))
    res = probe(model, ps)
    print(json.dumps(res, indent=1) if args.json else format_probe(res))
    return 0
