"""`unimorph-grasp specialize`: fine-tune the shipped weights to one hand in a time box, keep them where they win
a held-out evaluation (specialization/pipeline.py; docs/your_hand.md)."""

from __future__ import annotations

import argparse
import sys

from .hand_args import add_mesh_path


def register(sub: argparse._SubParsersAction) -> None:
    from ..specialization.config import TIME_SHARES
    from ..specialization.state import STAGES

    shares = ' / '.join(f'{k} {100 * v:.0f} %' for k, v in TIME_SHARES.items())
    p = sub.add_parser('specialize', help='fine-tune the model to one hand (synthesize, fine-tune, evaluate)',
                       description=f'Time split of --minutes: {shares}. Rerun with the same --out to resume.')
    p.add_argument('--urdf', required=True, help='hand URDF file (meshes looked up beside it, then in --mesh-path)')
    p.add_argument('--minutes', type=float, default=30.0, help='time box of the whole run')
    p.add_argument('--out', default=None, help='run folder (default specialize/<robot name>); an existing one '
                                               'is resumed at its first unfinished stage')
    p.add_argument('--checkpoint-dir', default=None,
                   help='where a winning checkpoint is installed as <sha1>.pt, the folder `plan` and the node look '
                        'hands up in (default $UNIMORPH_SPECIALIZED_DIR or ~/.local/share/unimorph_grasp_ros/'
                        'specialized)')
    p.add_argument('--base', default=None, help='base weights (default: the shipped checkpoint)')
    p.add_argument('--base-data', default=None,
                   help='dataset the replay share comes from (default: the repository\'s data/grasps_v1 if present)')
    p.add_argument('--replay', type=float, default=None, help='share of training objects from the base dataset '
                   '(default 0: measured level or worse than the hand\'s data alone)')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--workers', type=int, default=2, help='synthesis and verifier processes')
    p.add_argument('--threads', type=int, default=1, help='torch threads for fine-tuning (0: one per core; 1, the '
                   'default, steps steadily beside other work)')
    p.add_argument('--max-objects', type=int, default=0, help='cap on synthesized objects (0: as time allows)')
    p.add_argument('--max-steps', type=int, default=0, help='cap on fine-tuning steps (0: as time allows)')
    p.add_argument('--grasps-per-object', type=int, default=None, help='synthesis: verified grasps per object')
    p.add_argument('--candidates', type=int, default=None, help='synthesis: optimized candidates per object')
    p.add_argument('--eval-objects', type=int, default=None, help='held-out objects (at most; time-boxed)')
    p.add_argument('--eval-samples', type=int, default=None, help='proposals per held-out object and setting')
    p.add_argument('--stop-after', choices=STAGES, default=None, help='stop after this stage (resume later)')
    p.add_argument('--no-progress', action='store_true')
    add_mesh_path(p)
    p.set_defaults(func=run)


def config_from_args(args: argparse.Namespace):
    from dataclasses import replace

    from ..specialization.config import SpecializeConfig
    cfg = SpecializeConfig(minutes=args.minutes, seed=args.seed, workers=args.workers, threads=args.threads,
                           base=args.base, base_data=args.base_data)
    syn = {'max_objects': args.max_objects, 'grasps_per_object': args.grasps_per_object,
           'candidates': args.candidates}
    cfg.synthesis = replace(cfg.synthesis, **{k: v for k, v in syn.items() if v is not None})
    fin = {'max_steps': args.max_steps, 'replay': args.replay}
    cfg.finetune = replace(cfg.finetune, **{k: v for k, v in fin.items() if v is not None})
    ev = {'objects': args.eval_objects, 'samples': args.eval_samples}
    cfg.evaluation = replace(cfg.evaluation, **{k: v for k, v in ev.items() if v is not None})
    return cfg


def run(args: argparse.Namespace) -> int:
    from pathlib import Path

    from ..morphology import HandModelError
    from ..specialization.pipeline import Specialization, command_line
    from ..specialization.registry import default_folder

    urdf = Path(args.urdf)
    if not urdf.is_file():
        print(f'error: no URDF file {urdf}', file=sys.stderr)
        return 2
    out = Path(args.out) if args.out else Path('specialize') / urdf.stem
    folder = Path(args.checkpoint_dir) if args.checkpoint_dir else default_folder()
    try:
        run_ = Specialization(urdf, out, config_from_args(args), folder, args.mesh_path,
                              progress=not args.no_progress, command=command_line())
        stages = run_.run(stop_after=args.stop_after)
    except (HandModelError, ValueError, OSError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    if 'report' not in stages:
        print(f'stopped after {args.stop_after}: rerun the same command to continue ({out}/state.json)')
        return 0
    rep, ev = stages['report'], stages['evaluate']
    for _, row in sorted(ev['rows'].items()):
        print(f'{row["weights"]:>12} {row["setting"]:>5}: paper {row["paper"]}/{row["proposed"]} '
              f'({100 * row["paper_rate"]:.1f} %), robust {row["robust"]}/{row["proposed"]} '
              f'({100 * row["robust_rate"]:.1f} %)')
    if rep['use_for']:
        where = rep['installed'] or rep['checkpoint']
        print(f'specialized weights kept for: {", ".join(rep["use_for"])} -> {where}')
    else:
        print('specialized weights did not win on the held-out objects: not installed, base weights stay')
    print(f'report: {rep["png"]}')
    return 0
