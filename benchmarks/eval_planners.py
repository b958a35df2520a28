"""Evaluation of the planners (the paper's tables, on this project's hands and objects).

    python benchmarks/eval_planners.py run --planners optimization diffusion   # resumable: cells are cached
    python benchmarks/eval_planners.py report [--png FILE]                      # markdown (+ PNG) from the results
    python benchmarks/eval_planners.py run ... --ray [ADDRESS]   # the cells as Ray tasks (docs/scale.md)
    python benchmarks/eval_planners.py run --planners optimization --seen barrett_like --unseen --real \
        --objects 1 --samples 2 --out /tmp/eval_planners.json                  # smoke: one cell

For every (planner, hand, test-split object) cell: the planner proposes `--samples` grasps from a seeded
2048-point surface cloud of the object (no verification inside the planner), and every proposal is then checked
in pybullet against the object's true mesh with the `paper` and the `robust` profile. Reported per planner and
hand: success rate (passed / proposed), diversity (std of each joint over the passing grasps, averaged over the
hand's joints, rad) and seconds of planner time per proposal and per verified grasp.

Hands: the three embedded hands (seen in training), random morphologies drawn with seeds the dataset never
used (`--unseen`, default random_hand 1000-1004), and the real vendor-derived hand models of ../shared/hands
(`--real`, zero-shot: never trained on; skipped where that folder is absent): cross-embodiment generalisation,
the paper's headline claim.
Objects come from the test split of synthesis.catalog, which neither training nor synthesis touched.
Results: benchmarks/results/eval_planners.json, every cell with its proposals' joints and verdicts, the summary
rows, and each run that added cells (command, date, machine): a resumed or extended run keeps the cells it finds.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

import numpy as np

from unimorph_harness.bench import Run, hand_path, option_value, read_result, result_path, table_cell, write_result

OUT = result_path('eval_planners')
_VERIFIERS: list = []  # one Verifiers for the whole run (or, under Ray, for the worker process's life)


def verifiers():
    """The run's verifiers, made on first use (so that --help and `report` import no physics)."""
    if not _VERIFIERS:
        from unimorph_grasp_ros.evaluation import Verifiers

        _VERIFIERS.append(Verifiers())
    return _VERIFIERS[0]


def hands(unseen: list[int], seen: tuple[str, ...] | None = None, real: tuple[str, ...] = (),
          turned: tuple[str, ...] = (), turn_angle: float = 75.0) -> list[tuple[str, str, str | Path]]:
    """(label, group, URDF text or path) of the evaluated hands; real hands load from their folder (meshes);
    `turned`: embedded hands under a new root link turned by `turn_angle` degrees about an axis seeded by the
    hand's name (the same hand, another author's root frame: morphology/rerooting.py)."""
    from unimorph_grasp_ros.morphology import EMBEDDED_HANDS
    from unimorph_grasp_ros.morphology.random_hand import random_hand

    out = [(h, 'seen', hand_path(h).read_text()) for h in (EMBEDDED_HANDS if seen is None else seen)]
    out += [(f'random_hand_{s}', 'unseen', random_hand(s)) for s in unseen]
    out += [(h, 'real', hand_path(h)) for h in real if hand_path(h) is not None]
    return out + [(f'{h}_turned{turn_angle:g}', 'turned', turned_hand(h, turn_angle)) for h in turned]


def turned_hand(name: str, angle: float) -> str:
    """URDF text of embedded hand `name` re-rooted by `angle` degrees about a seeded random axis."""
    import zlib

    from scipy.spatial.transform import Rotation

    from unimorph_grasp_ros.morphology import load_hand
    from unimorph_grasp_ros.morphology.rerooting import rerooted

    axis = np.random.default_rng(zlib.crc32(name.encode())).normal(size=3)
    R = Rotation.from_rotvec(axis / np.linalg.norm(axis) * np.radians(angle)).as_matrix()
    return rerooted(load_hand(hand_path(name)), R).xml


def planner_spec(spec: str) -> tuple[str, dict]:
    """'name' or 'name:key=value,key=value' (e.g. 'diffusion:refine_steps=50') -> (name, constructor kwargs)."""
    name, _, opts = spec.partition(':')
    kwargs = {}
    for item in filter(None, opts.split(',')):
        key, _, value = item.partition('=')
        kwargs[key] = option_value(value)
    return name, kwargs


def run(args) -> int:
    import torch

    from unimorph_grasp_ros.evaluation import CLOUD_POINTS, evaluate_cell, held_out_objects
    from unimorph_grasp_ros.morphology import load_hand
    from unimorph_grasp_ros.planning import make_planner

    run_info = Run('eval_planners')
    torch.set_num_threads(args.threads)
    path = Path(args.out)
    data = read_result(path, 'eval_planners') or {'cells': {}, 'runs': []}
    for key in ('benchmark', 'schema', 'command', 'date', 'machine', 'summary'):
        data.pop(key, None)
    data['config'] = {'samples': args.samples, 'objects': args.objects, 'seed': args.seed, 'cloud_points': CLOUD_POINTS,
                      'unseen': args.unseen}
    test_objects = held_out_objects(args.objects)
    todo = [(p, h, o) for p in args.planners
            for h in hands(args.unseen, None if args.seen is None else tuple(args.seen), tuple(args.real),
                           tuple(args.turned), args.turn_angle)
            for o in test_objects]
    done = sum(f'{p}|{h[0]}|{o}' in data['cells'] for p, h, o in todo)
    print(f'{len(todo)} cells, {done} cached', flush=True)
    pairs = len(todo) // max(len(args.planners), 1)  # (hand, object) cells per planner
    # the seed (and so the cloud) depends on the (hand, object) pair only: every planner sees the same clouds
    jobs = [(f'{pname}|{label}|{object_id}', (pname, label, group, urdf, object_id, args.samples,
                                               args.seed + i % pairs))
            for i, (pname, (label, group, urdf), object_id) in enumerate(todo)]
    order = [key for key, _ in jobs]
    jobs = [j for j in jobs if j[0] not in data['cells']]
    t_start = time.monotonic()

    def keep(key: str, cell: dict) -> None:
        nonlocal done
        data['cells'][key] = cell
        # cells in plan order, whoever finished first: the same file from 1 or N workers
        data['cells'] = {k: data['cells'][k] for k in [*(k for k in data['cells'] if k not in order), *order]
                         if k in data['cells']}
        write_result(path, run_info.record(data), indent=None)  # after every cell: a killed run resumes here
        done += 1
        el = time.monotonic() - t_start
        print(f'[{done}/{len(todo)}] {cell["planner"]:>12} {cell["hand"]:>16} {cell["object"]:>14}: paper '
              f'{sum(cell["paper"])}/{cell["proposed"]}, robust {sum(cell["robust"])}/{cell["proposed"]}, plan '
              f'{cell["plan_seconds"]:.1f} s ({el / 60:.1f} min)', flush=True)

    if args.ray is not None and jobs:
        import eval_planners  # the cell task by module name, so each Ray worker keeps its planners and verifiers

        from unimorph_grasp_ros.ray_tasks import cluster, map_unordered
        with cluster(args.ray, args.workers) as cpus:
            for key, cell in map_unordered(eval_planners.cell_task, jobs, args.ray_retries, 2 * cpus):
                keep(key, cell)
    elif args.ray is None:
        specs = {p: planner_spec(p) for p in args.planners}
        planners = {p: make_planner(name, **kwargs) for p, (name, kwargs) in specs.items()}
        for key, (pname, label, group, urdf, object_id, samples, seed) in jobs:
            cell = evaluate_cell(planners[pname], load_hand(urdf), object_id, samples, seed, verifiers(), args.workers)
            keep(key, cell | {'planner': pname, 'hand': label, 'group': group})
    verifiers().close()
    data['runs'] = [*data.get('runs', []), {**run_info.header(), 'load_average_end': os.getloadavg(),
                                            'seconds': round(time.monotonic() - t_start, 1), 'cells_run': len(jobs),
                                            'planners': args.planners, 'ray': args.ray}]
    data['summary'] = summarize(data)
    write_result(path, run_info.record(data), indent=None)
    print(report(path))
    return 0


_PLANNERS: dict = {}  # a Ray worker's planners, built on its first cell of each


def cell_task(pname: str, label: str, group: str, urdf: str | Path, object_id: str, samples: int,
              seed: int) -> dict:
    """One cell as a Ray task: one thread and an in-process verifier (the cluster's CPUs are the parallelism);
    planners and verifiers stay with the worker process for its next cells."""
    import torch

    from unimorph_grasp_ros.evaluation import evaluate_cell
    from unimorph_grasp_ros.morphology import load_hand
    from unimorph_grasp_ros.planning import make_planner
    from unimorph_grasp_ros.ray_tasks import fault_point

    torch.set_num_threads(1)
    if pname not in _PLANNERS:
        name, kwargs = planner_spec(pname)
        _PLANNERS[pname] = make_planner(name, **kwargs)
    fault_point(f'{pname}|{label}|{object_id}')
    cell = evaluate_cell(_PLANNERS[pname], load_hand(urdf), object_id, samples, seed, verifiers(), workers=1)
    return cell | {'planner': pname, 'hand': label, 'group': group}


def summarize(data: dict) -> list[dict]:
    """One row per (planner, hand): success rates, diversity, time."""
    rows: dict[tuple[str, str], dict] = {}
    for cell in data['cells'].values():
        r = rows.setdefault((cell['planner'], cell['hand']), {
            'planner': cell['planner'], 'hand': cell['hand'], 'group': cell['group'], 'objects': 0, 'proposed': 0,
            'paper': 0, 'robust': 0, 'plan_seconds': 0.0, 'passing_joints': []})
        r['objects'] += 1
        r['proposed'] += cell['proposed']
        r['paper'] += sum(cell['paper'])
        r['robust'] += sum(cell['robust'])
        r['plan_seconds'] += cell['plan_seconds']
        r['passing_joints'] += [q for q, ok in zip(cell['joints'], cell['paper']) if ok]
    out = []
    for r in rows.values():
        q = np.asarray(r.pop('passing_joints'))
        r['diversity_rad'] = float(q.std(0).mean()) if len(q) > 1 else None
        r['paper_rate'] = r['paper'] / max(r['proposed'], 1)
        r['robust_rate'] = r['robust'] / max(r['proposed'], 1)
        r['s_per_proposal'] = r['plan_seconds'] / max(r['proposed'], 1)
        r['s_per_verified'] = r['plan_seconds'] / r['paper'] if r['paper'] else None
        out.append(r)
    order = {'seen': 0, 'unseen': 1, 'real': 2, 'turned': 3}
    return sorted(out, key=lambda r: (order.get(r['group'], 3), r['hand'], r['planner']))


def report(path: Path = OUT, png: Path | None = None) -> str:
    if not path.is_file():
        return 'no results yet: python benchmarks/eval_planners.py run'
    data = read_result(path, 'eval_planners')
    rows = summarize(data)
    c = data['config']
    lines = [f'### Planners on test objects ({c["samples"]} proposals per object, {c["cloud_points"]}-point clouds, '
             f'verified on the true mesh)', '',
             '| hand | group | planner | objects | success paper | success robust | diversity (rad) | '
             's / proposal | planner s / verified grasp |', '|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        lines.append(f'| {r["hand"]} | {r["group"]} | {r["planner"]} | {r["objects"]} | '
                     f'{100 * r["paper_rate"]:.1f} % ({r["paper"]}/{r["proposed"]}) | '
                     f'{100 * r["robust_rate"]:.1f} % ({r["robust"]}) | {table_cell(r["diversity_rad"], ".3f")} | '
                     f'{r["s_per_proposal"]:.3f} | {table_cell(r["s_per_verified"], ".2f")} |')
    for group in ('seen', 'unseen', 'real', 'turned'):
        for planner in sorted({r['planner'] for r in rows}):
            sel = [r for r in rows if r['group'] == group and r['planner'] == planner]
            if sel:
                n = sum(r['proposed'] for r in sel)
                lines.append(f'| **all {group}** | | {planner} | | {100 * sum(r["paper"] for r in sel) / n:.1f} % | '
                             f'{100 * sum(r["robust"] for r in sel) / n:.1f} % | | | |')
    if png is not None:
        plot(rows, png)
        lines += ['', f'Plot: `{png}`.']
    return '\n'.join(lines)


def plot(rows: list[dict], out: Path) -> None:
    """Grouped bars: success rate per hand, one bar per planner and profile."""
    import matplotlib

    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    hands_ = list(dict.fromkeys(r['hand'] for r in rows))
    planners = sorted({r['planner'] for r in rows})
    bars = [(p, prof) for p in planners for prof in ('paper', 'robust')]
    fig, ax = plt.subplots(figsize=(1.2 * len(hands_) + 3, 4))
    width = 0.8 / len(bars)
    for j, (p, prof) in enumerate(bars):
        vals = [next((100 * r[f'{prof}_rate'] for r in rows if r['hand'] == h and r['planner'] == p), 0)
                for h in hands_]
        ax.bar(np.arange(len(hands_)) + (j - (len(bars) - 1) / 2) * width, vals, width, label=f'{p} ({prof})',
               hatch='' if prof == 'paper' else '//', color=f'C{planners.index(p)}',
               alpha=1 if prof == 'paper' else 0.6)
    ax.set_xticks(np.arange(len(hands_)), hands_, rotation=30, ha='right')
    ax.set_ylabel('verified / proposed (%)')
    ax.set_title('Grasp success on test objects (pybullet, true mesh)')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('what', choices=('run', 'report'))
    p.add_argument('--planners', nargs='+', default=['optimization', 'diffusion'],
                   help="planner names, optionally with constructor arguments: 'diffusion:refine_steps=50'")
    p.add_argument('--objects', type=int, default=10, help='N objects spread over the test split')
    p.add_argument('--samples', type=int, default=16, help='proposals per object')
    p.add_argument('--unseen', type=int, nargs='*', default=list(range(1000, 1005)), help='random_hand seeds')
    p.add_argument('--seen', nargs='*', default=None, help='embedded hands (default: all)')
    p.add_argument('--real', nargs='*', default=['barrett_hand', 'allegro_hand', 'shadow_hand'],
                   help='vendor-derived hands in ../shared/hands (zero-shot rows; skipped when absent)')
    p.add_argument('--turned', nargs='*', default=[], help='embedded hands also evaluated in a turned root frame')
    p.add_argument('--turn-angle', type=float, default=75.0, help='degrees, for --turned')
    p.add_argument('--out', default=str(OUT), help='results file (default benchmarks/results/eval_planners.json)')
    p.add_argument('--png', default=None, help='report: also a bar plot of the success rates, to this file')
    p.add_argument('--workers', type=int, default=2, help='verifier processes (with --ray and no cluster: the '
                                                          'local Ray instance\'s CPUs)')
    p.add_argument('--ray', nargs='?', const='local', default=None, metavar='ADDRESS',
                   help='run the cells as Ray tasks: on the cluster at ADDRESS, or, without one, on RAY_ADDRESS or a '
                        'local instance (docs/scale.md)')
    p.add_argument('--ray-retries', type=int, default=3, help='with --ray: runs of a cell whose worker died')
    p.add_argument('--threads', type=int, default=os.cpu_count() or 1)
    p.add_argument('--seed', type=int, default=0)
    args = p.parse_args(argv)
    if args.what == 'report':
        print(report(Path(args.out), Path(args.png) if args.png else None))
        return 0
    return run(args)


if __name__ == '__main__':
    sys.exit(main())
