"""Specialization against its targets: `unimorph-grasp specialize` per hand, the optimizer on the same held-out
objects, and the node's latency on the base weights and on the hand's own.

    python benchmarks/bench_specialize.py run --hands unseen:1000 unseen:1001 unseen:1002 unseen:1003 \
        unseen:1004 allegro_hand barrett_hand shadow_hand --minutes 30       # resumable: hand by hand, stage by stage
    python benchmarks/bench_specialize.py latency [--hands ...]             # the node, base vs own weights
    python benchmarks/bench_specialize.py report                            # the targets table
    python benchmarks/bench_specialize.py --work /tmp/spec --out /tmp/specialize.json run --hands barrett_like \
        --minutes 5 --workers 1 --max-objects 2 --candidates 8 --grasps-per-object 4 --max-steps 2 \
        --eval-objects 1 --eval-samples 2                                     # smoke: one small run, then
    python benchmarks/bench_specialize.py --work /tmp/spec --out /tmp/specialize.json latency --pairs 1 --repeats 1

Hands: `unseen:SEED` (morphology.random_hand SEED, the unseen hands of docs/evaluation.md: 1000-1004), embedded
hands (seen in training), real hands of ../shared/hands by folder name, or URDF files. Groups: seen, unseen, real
(the rest); the targets are set for unseen and real hands.
For each hand, `run` starts `unimorph-grasp specialize --urdf HAND --minutes M` in WORK/runs/NAME (a rerun resumes
it; a finished one is read), installs winners into WORK/installed, and proposes with the optimization planner on
the same held-out objects and seeded clouds (cells cached in WORK/optimizer/NAME.json). `latency` runs
bench_node_latency.py for each hand with a fresh node, `--pairs` times alternating `checkpoint_dir:=none` (base
weights) and WORK/installed (the hand's own), planner auto, 5 robust-verified grasps. Reported per hand and per
group (the mean over its hands): pure-sample success in the paper profile, verified grasps per planner-second in
the node's setting (robust profile) for base, specialized and optimizer, and the node's p50 latency.
Results: benchmarks/results/specialize.json (summaries only; the run folders stay in WORK).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
from pathlib import Path

from unimorph_harness.bench import HEADER_KEYS, REPO, Run, hand_path, read_result, result_path, write_result

OUT = result_path('specialize')
WORK = REPO / 'out' / 'bench_specialize'  # run folders, checkpoints, optimizer cells (not committed)
TARGETS = {'unseen': {'pure_paper_rate': 0.25}, 'real': {'pure_paper_rate': 0.15},
           'node_rate_vs_base': 1.5, 'latency_vs_base': 0.75}


def resolve(name: str, work: Path) -> tuple[str, str, Path]:
    """(label, group, URDF path) of a hand argument; random hands are written to WORK/hands.

    A random hand is `unseen:SEED` or the label the results give it (`random_hand_SEED`), so a name from `report`
    works as an argument.
    """
    digits = name.split(':', 1)[1] if name.startswith('unseen:') else name.removeprefix('random_hand_')
    if digits != name and digits.isdigit():
        from unimorph_grasp_ros.morphology.random_hand import random_hand

        seed = int(digits)
        label = f'random_hand_{seed}'
        path = work / 'hands' / f'{label}.urdf'
        path.parent.mkdir(parents=True, exist_ok=True)
        text = random_hand(seed)
        if not path.is_file() or path.read_text() != text:
            path.write_text(text)
        return label, 'unseen', path
    from unimorph_grasp_ros.morphology import EMBEDDED_HANDS

    path = hand_path(name)
    if path is None:
        raise SystemExit(f'unknown hand {name!r}: unseen:SEED (or random_hand_SEED), an embedded hand, a folder of '
                         '../shared/hands, or a URDF file')
    return path.stem, 'seen' if name in EMBEDDED_HANDS else 'real', path


def specialize(label: str, urdf: Path, args: argparse.Namespace) -> dict:
    """The hand's specialize run (started, resumed or read), as its state.json records it."""
    folder = args.work / 'runs' / label
    state = folder / 'state.json'
    if not (state.is_file() and 'report' in json.loads(state.read_text()).get('stages', {})):
        cmd = [sys.executable, '-m', 'unimorph_grasp_ros.cli', 'specialize', '--urdf', str(urdf),
               '--minutes', str(args.minutes), '--out', str(folder), '--checkpoint-dir', str(args.work / 'installed'),
               '--seed', str(args.seed), '--workers', str(args.workers)]
        for flag in ('max_objects', 'max_steps', 'eval_objects', 'eval_samples', 'candidates', 'grasps_per_object'):
            if getattr(args, flag):
                cmd += [f'--{flag.replace("_", "-")}', str(getattr(args, flag))]
        print(f'[bench_specialize] {label}: {" ".join(cmd[2:])}', flush=True)
        subprocess.run(cmd, cwd=REPO, check=True)
    return json.loads(state.read_text())


def optimizer_cells(label: str, urdf: Path, stages: dict, settings: dict, work: Path) -> dict:
    """The optimization planner on the objects and seeds of the hand's evaluation (cached per object)."""
    from unimorph_grasp_ros.evaluation import Verifiers, evaluate_cell
    from unimorph_grasp_ros.morphology import load_hand
    from unimorph_grasp_ros.planning import make_planner
    from unimorph_grasp_ros.specialization.check import hand_mesh_paths

    ev = stages['evaluate']
    path = work / 'optimizer' / f'{label}.json'
    cells = json.loads(path.read_text()) if path.is_file() else {}
    todo = [o for o in ev['objects'] if o not in cells]
    if todo:
        hand = load_hand(urdf, mesh_search_paths=list(hand_mesh_paths(urdf, ())))
        planner, verifiers = make_planner('optimization'), Verifiers()
        try:
            for i, obj in enumerate(ev['objects']):  # the seed of an object is its place in the evaluation's list
                if obj in cells:
                    continue
                cells[obj] = evaluate_cell(planner, hand, obj, ev['samples_per_object'], settings['seed'] + 1 + i,
                                           verifiers, settings['workers'])
                print(f'[bench_specialize] {label} optimizer {obj}: {sum(cells[obj]["robust"])} robust / '
                      f'{sum(cells[obj]["paper"])} paper of {cells[obj]["proposed"]}', flush=True)
                path.parent.mkdir(parents=True, exist_ok=True)
                path.write_text(json.dumps(cells))
        finally:
            verifiers.close()
    sel = [cells[o] for o in ev['objects']]
    n = sum(c['proposed'] for c in sel)
    return {'proposed': n, 'paper': sum(sum(c['paper']) for c in sel), 'robust': sum(sum(c['robust']) for c in sel),
            'plan_seconds': round(sum(c['plan_seconds'] for c in sel), 2)}


def hand_row(label: str, group: str, urdf: Path, state: dict, optimizer: dict) -> dict:
    st = state['stages']
    rows, syn, ft = st['evaluate']['rows'], st['synthesize'], st['finetune']

    def rate(row: dict, profile: str) -> float:
        return row[profile] / max(row['proposed'], 1)

    def per_second(row: dict) -> float:
        return row['robust'] / max(row['plan_seconds'], 1e-9)

    return {'hand': label, 'group': group, 'urdf': str(urdf.relative_to(REPO) if urdf.is_relative_to(REPO) else urdf),
            'sha1': state['hand_sha1'], 'dof': st['check']['dof'],
            'cost': {'synthesis_s': syn['seconds'], 'grasps': syn['grasps'], 'objects': syn['objects_with_grasps'],
                     'steps': ft['steps'], 'finetune_s': ft['train_seconds'],
                     'evaluate_s': st['evaluate'].get('seconds', 0.0)},
            'objects': st['evaluate']['objects'], 'samples_per_object': st['evaluate']['samples_per_object'],
            'pure_paper_rate': {w: round(rate(rows[f'{w}|pure'], 'paper'), 4) for w in ('base', 'specialized')},
            'pure_robust_rate': {w: round(rate(rows[f'{w}|pure'], 'robust'), 4) for w in ('base', 'specialized')},
            'node_robust_per_planner_s': {'base': round(per_second(rows['base|node']), 3),
                                          'specialized': round(per_second(rows['specialized|node']), 3),
                                          'optimizer': round(per_second(optimizer), 3)},
            'node_robust_rate': {'base': round(rate(rows['base|node'], 'robust'), 4),
                                 'specialized': round(rate(rows['specialized|node'], 'robust'), 4),
                                 'optimizer': round(rate(optimizer, 'robust'), 4)},
            'wins': st['evaluate']['wins'], 'use_for': st['report']['use_for'], 'installed': st['report']['installed']
            is not None}


def cmd_run(args: argparse.Namespace) -> int:
    run = Run('specialize')
    data = read_result(args.out, 'specialize') or {}
    hands = {h['hand']: h for h in data.get('hands', [])}
    for name in args.hands:
        label, group, urdf = resolve(name, args.work)
        state = specialize(label, urdf, args)
        optimizer = optimizer_cells(label, urdf, state['stages'], state['settings'], args.work)
        hands[label] = hand_row(label, group, urdf, state, optimizer) | {'latency': hands.get(label, {}).get('latency')}
        hands[label] = {k: v for k, v in hands[label].items() if v is not None}
        data = {**data, 'settings': {'minutes': args.minutes, 'seed': args.seed, 'workers': args.workers},
                'hands': list(hands.values())}
        write_result(args.out, run.record({k: v for k, v in data.items() if k not in HEADER_KEYS} |
                                          {'summary': summary(list(hands.values()))}))
    print(report_text(read_result(args.out, 'specialize')))
    return 0


def cmd_latency(args: argparse.Namespace) -> int:
    run = Run('specialize')
    data = read_result(args.out, 'specialize')
    if not data:
        raise SystemExit(f'{args.out}: no hands yet (run first)')
    wanted = {resolve(n, args.work)[0] for n in args.hands} if args.hands else None
    for h in data['hands']:
        if wanted is not None and h['hand'] not in wanted:
            continue
        urdf = Path(h['urdf']) if Path(h['urdf']).is_absolute() else REPO / h['urdf']
        p50 = {'base': [], 'specialized': []}
        for pair in range(args.pairs):
            for weights in ('base', 'specialized') if pair % 2 == 0 else ('specialized', 'base'):
                out = args.work / 'latency' / f'{h["hand"]}_{weights}_{pair}.json'
                folder = 'none' if weights == 'base' else str(args.work / 'installed')
                subprocess.run([sys.executable, str(REPO / 'benchmarks' / 'bench_node_latency.py'), '--hands',
                                str(urdf), '--planners', 'auto', '--repeats', str(args.repeats), '--checkpoint-dir',
                                folder, '--out', str(out)], cwd=REPO, check=True)
                (row,) = json.loads(out.read_text())['rows']
                p50[weights].append(round(row['p50'], 3))
                weights_said = {weights_of(r['message']) for r in row['requests']}
                print(f'[bench_specialize] {h["hand"]} {weights} #{pair}: p50 {row["p50"]:.2f} s, {row["complete"]}'
                      f' complete; weights: {sorted(weights_said)}', flush=True)
        h['latency'] = {'p50_s': p50, 'repeats': args.repeats, 'pairs': args.pairs}
    data['summary'] = summary(data['hands'])
    write_result(args.out, run.record({k: v for k, v in data.items() if k not in HEADER_KEYS}))
    print(report_text(data))
    return 0


def weights_of(message: str) -> str:
    """Which weights a result says it planned on (its message's closing '(weights: ...)'; none: the base)."""
    if '(weights: ' not in message:
        return 'base weights'
    return message.rsplit('(weights: ', 1)[1].removesuffix(')')


def _mean(xs: list[float]) -> float | None:
    return round(sum(xs) / len(xs), 4) if xs else None


def summary(hands: list[dict]) -> dict:
    """Per group: the mean over its hands of each figure, and whether each target is met."""
    import statistics

    out = {}
    for group in ('seen', 'unseen', 'real'):
        hs = [h for h in hands if h['group'] == group]
        if not hs:
            continue
        g = {'hands': [h['hand'] for h in hs],
             'pure_paper_rate': {w: _mean([h['pure_paper_rate'][w] for h in hs]) for w in ('base', 'specialized')},
             'node_robust_per_planner_s': {w: _mean([h['node_robust_per_planner_s'][w] for h in hs])
                                           for w in ('base', 'specialized', 'optimizer')}}
        lat = [statistics.median(h['latency']['p50_s']['specialized'])
               / statistics.median(h['latency']['p50_s']['base']) for h in hs if h.get('latency')]
        g['latency_vs_base'] = _mean(lat)
        rate = g['node_robust_per_planner_s']
        g['targets'] = {
            'pure_paper_rate': None if group not in TARGETS
            else g['pure_paper_rate']['specialized'] >= TARGETS[group]['pure_paper_rate'],
            'node_rate_vs_base': rate['specialized'] >= TARGETS['node_rate_vs_base'] * rate['base']
            and rate['specialized'] > rate['optimizer'],
            'latency_vs_base': None if g['latency_vs_base'] is None
            else g['latency_vs_base'] <= TARGETS['latency_vs_base'],
        }
        out[group] = g
    return out


def report_text(data: dict | None) -> str:
    if not data:
        return 'no results yet'
    lines = ['| hand | group | synthesis (s, grasps) | steps | pure paper base -> own | node robust/planner-s base / '
             'own / optimizer | node p50 base -> own (s) | kept for |', '|---|---|---|---|---|---|---|---|']
    for h in data['hands']:
        c, r, lat = h['cost'], h['node_robust_per_planner_s'], h.get('latency')
        p50 = '-' if not lat else (f'{min(lat["p50_s"]["base"]):.2f}-{max(lat["p50_s"]["base"]):.2f} -> '
                                   f'{min(lat["p50_s"]["specialized"]):.2f}-{max(lat["p50_s"]["specialized"]):.2f}')
        lines.append(f'| {h["hand"]} | {h["group"]} | {c["synthesis_s"]:.0f}, {c["grasps"]} | {c["steps"]} | '
                     f'{h["pure_paper_rate"]["base"]:.1%} -> {h["pure_paper_rate"]["specialized"]:.1%} | '
                     f'{r["base"]:.2f} / {r["specialized"]:.2f} / {r["optimizer"]:.2f} | {p50} | '
                     f'{", ".join(h["use_for"]) or "nothing"} |')
    for group, g in data.get('summary', {}).items():
        v = g['node_robust_per_planner_s']
        lines.append(f'\n{group} ({len(g["hands"])} hands): pure paper {g["pure_paper_rate"]["base"]:.1%} -> '
                     f'{g["pure_paper_rate"]["specialized"]:.1%}; node robust/planner-s '
                     f'{v["base"]:.2f} -> {v["specialized"]:.2f} (optimizer {v["optimizer"]:.2f}); latency own/base '
                     f'{g["latency_vs_base"] if g["latency_vs_base"] is not None else "not measured"}; targets met: '
                     f'{g["targets"]}')
    return '\n'.join(lines)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--out', type=Path, default=OUT)
    ap.add_argument('--work', type=Path, default=WORK)
    sub = ap.add_subparsers(dest='cmd', required=True)
    r = sub.add_parser('run', help='specialize each hand (resumable), then the optimizer on its held-out objects')
    r.add_argument('--hands', nargs='+', required=True)
    r.add_argument('--minutes', type=float, default=30.0)
    r.add_argument('--seed', type=int, default=0)
    r.add_argument('--workers', type=int, default=2)
    for flag in ('--max-objects', '--max-steps', '--eval-objects', '--eval-samples', '--candidates',
                 '--grasps-per-object'):
        r.add_argument(flag, type=int, default=0, help='passed to specialize (0: its default)')
    lat = sub.add_parser('latency', help="the node's p50 per hand, base weights vs the hand's own")
    lat.add_argument('--hands', nargs='*', default=None, help='default: every hand of the results')
    lat.add_argument('--pairs', type=int, default=2, help='fresh-node runs per weights, alternating')
    lat.add_argument('--repeats', type=int, default=5, help='requests per run (bench_node_latency --repeats)')
    sub.add_parser('report', help='the table and the targets, from the results')
    args = ap.parse_args()
    args.work = args.work.resolve()
    if args.cmd == 'report':
        print(report_text(read_result(args.out, 'specialize')))
        return 0
    return cmd_run(args) if args.cmd == 'run' else cmd_latency(args)


if __name__ == '__main__':
    sys.exit(main())
