"""The current figures: docs/figures.md from the regression benchmarks' latest results (benchmarks/results/*.json),
and the headline block of README.md between its figures markers.

    python benchmarks/figures.py            # rewrite docs/figures.md and the README block (`make figures`)
    python benchmarks/figures.py --check    # exit 1 when either differs from what the results give

Every section names the command that made its figures, the machine and the date; a figure compares only with
figures of the same machine. Reads JSON only (no benchmark code, no numpy): the page regenerates anywhere.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import textwrap
from collections.abc import Callable
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / 'benchmarks' / 'results'
PAGE = REPO / 'docs' / 'figures.md'
README = REPO / 'README.md'
BEGIN, END = '<!-- figures:begin -->', '<!-- figures:end -->'
NOT_RECORDED = 'not recorded'
#: benchmark name -> (section title, what it measures)
SECTIONS = {
    'node_latency': ('Node latency', 'service requests to the installed node over loopback DDS, client clock'),
    'node_action': ('Node action', 'PlanGrasps goals: first feedback, and cancel to result'),
    'node_startup': ('Node start-up', "seconds from starting the installed node to its 'ready:' line"),
    'soak': ('Soak', 'many mixed requests to one node, with streamed clouds, hand switches and streaming mode'),
    'faults': ('Faults', 'what each fault the node survives costs (test/test_node_faults.py, measured)'),
    'fuzz': ('Fuzz', 'hostile clouds, requests and URDFs at the library boundary and over the wire'),
    'eval_planners': ('Planner evaluation', 'proposals on held-out objects, verified on the true mesh'),
    'verifier': ('Verifier', 'the simulation check: calibration grasps, cloud collision shapes, settings, speed'),
    'synthesis': ('Synthesis', 'the optimization baseline / dataset engine'),
    'sampling': ('Diffusion sampling', 'grasps per second of the diffusion planner'),
    'morphology': ('Morphology', 'URDF to canonical mapping and graph, FK and surface-point throughput'),
    'scenes': ('Table scenes', 'single camera views against full clouds, and the grippers'),
    'single_view': ('Single view or full cloud', 'the cloud classifier on camera views and full clouds'),
    'scale': ('Scale', 'synthesis, evaluation and training on 1 and 2 workers, local pool and Ray'),
    'specialize': ('Specialization', "a hand's own weights (`unimorph-grasp specialize`) against the base weights"),
}


# -- formatting ---------------------------------------------------------------------------------------------
def num(value, spec: str = '.2f') -> str:
    """A table cell: `value` formatted, '-' for none, the value itself for text (e.g. 'not recorded')."""
    if value is None:
        return '-'
    if isinstance(value, str):
        return value
    return format(value, spec)


def pct(value, digits: int = 1) -> str:
    return '-' if value is None else f'{100 * value:.{digits}f} %'


def para(text: str) -> list[str]:
    """A paragraph wrapped at the repository's 120 columns, and the blank line after it."""
    return [*textwrap.wrap(text, 120, break_long_words=False, break_on_hyphens=False), '']


def table(head: list[str], rows: list[list]) -> list[str]:
    out = ['| ' + ' | '.join(head) + ' |', '|' + '---|' * len(head)]
    out += ['| ' + ' | '.join(str(c) for c in r) + ' |' for r in rows]
    return out + ['']


def machine_line(m) -> str:
    """The machine of a run, recorded fields first, then which were not recorded."""
    if not isinstance(m, dict):
        return NOT_RECORDED
    known, missing = [], []
    for key, fmt in (('cpu', '{}'), ('logical_cores', '{} logical cores'), ('os', '{}'), ('python', 'Python {}'),
                     ('torch', 'torch {}')):
        v = m.get(key, NOT_RECORDED)
        (missing.append(key) if v == NOT_RECORDED else known.append(fmt.format(v)))
    load = m.get('load_average', NOT_RECORDED)
    if load == NOT_RECORDED:
        missing.append('load at the start')
    else:
        known.append('load average ' + ' / '.join(f'{x:.2f}' for x in load) + ' at the start')
    missing = [k.replace('_', ' ') for k in missing]
    if not known:
        return f'not recorded ({", ".join(missing)})'
    return ', '.join(known) + (f' (not recorded: {", ".join(missing)})' if missing else '')


def date_line(rec: dict) -> str:
    date = rec.get('date', NOT_RECORDED)
    committed = rec.get('source', {}).get('committed')
    if date == NOT_RECORDED and committed:
        return f'not recorded (the result was committed on {committed[:10]})'
    return date


def provenance(run: dict, result: str, part: str = '') -> list[str]:
    """Command, machine and date of a run (a whole result, or one part of a merged one)."""
    command = run.get('command_now', run.get('command', NOT_RECORDED))  # command_now: an option renamed since
    cmd = f'`{command}`' if command != NOT_RECORDED else NOT_RECORDED
    if run.get('command_note'):
        cmd += f' ({run["command_note"]})'
    return [f'- Command: {cmd}', f'- Machine: {machine_line(run.get("machine"))}', f'- Date: {date_line(run)}',
            f'- Result: `{result}`' + (f', part `{part}`' if part else ''), '']


# -- one renderer per benchmark: result -> markdown lines ----------------------------------------------------
def node_latency(r: dict) -> list[str]:
    s = r['settings']
    lines = para(f'{s["num_grasps"]} verified grasps (`{s["verifier_profile"]}` profile) from a {s["points"]}-point '
                 f'cloud, {s["num_samples"]} samples per round, {s["workers"]} verifier workers, {s["repeats"]} '
                 f'requests per row (test-split objects), weights: {s.get("checkpoint", NOT_RECORDED)}.')
    return lines + table(['planner', 'hand', 'p50 (s)', 'p95 (s)', 'sampling (s, mean)', 'verification (s, mean)',
                          'rounds (mean)', 'complete'],
                         [[x['planner'], x['hand'], num(x['p50']), num(x['p95']), num(x['mean_sampling']),
                           num(x['mean_verification']), num(x['mean_rounds'], '.1f'), x['complete']]
                          for x in r['rows']])


def node_action(r: dict) -> list[str]:
    s, rows = r['settings'], r['rows']
    cancel = s.get('cancel_after_s', NOT_RECORDED)
    lines = para(f'{s["hand"]}, {s["goals"]} goals, {s["workers"]} verifier workers; each goal cancelled '
                 f'{" or ".join(f"{c:g}" for c in cancel) if isinstance(cancel, list) else cancel} s after '
                 'acceptance.')
    out = []
    ff = [x['first_feedback_after_accept_s'] for x in rows]
    out.append(['first feedback after acceptance', len(ff), num(statistics.median(ff), '.3f'), num(max(ff), '.3f')])
    for stage in ('proposing', 'verifying'):
        v = [x['cancel_to_result_s'] for x in rows if x['stage_at_cancel'] == stage]
        if v:
            out.append([f'cancel to result, while {stage}', len(v), num(statistics.median(v), '.3f'),
                        num(max(v), '.3f')])
    acc = [x['accept_s'] for x in rows]
    out.append(['goal accepted after sending', len(acc), num(statistics.median(acc), '.3f'), num(max(acc), '.3f')])
    return lines + table(['measure', 'goals', 'p50 (s)', 'max (s)'], out)


def node_startup(r: dict) -> list[str]:
    rows = [[p or '(none)', len(s), num(statistics.median(s)), f'{min(s):.2f} / {max(s):.2f}']
            for p, s in r['seconds'].items()]
    lines = table(['module imported first', 'starts', 'median (s)', 'min / max (s)'], rows)
    if r.get('slowest_imports'):
        lines += para('Slowest top-level imports (one start under `python -X importtime`): ' +
                      ', '.join(f'{name} {sec:.2f} s' for name, sec in r['slowest_imports'][:5]) + '.')
    return lines


def soak(r: dict) -> list[str]:
    rss, th, fd = r['node_rss_mb'], r['node_threads'], r['node_fds']
    statuses = ', '.join(f'{k} {v}' for k, v in sorted(r['statuses'].items(), key=lambda kv: -kv[1]))
    rows = [['requests', f'{r["requests"]} in {r["seconds"] / 60:.1f} min (seed {r["seed"]})'],
            ['answers', statuses],
            ['lost / answered twice', f'{r["lost"]} / {r["answered_twice"]}'],
            ['node exit code, tracebacks', f'{r["exit_code"]}, {r["node_tracebacks"]}'],
            ['processes left after shutdown', f'{len(r["leaked_processes"])} ({r["shutdown_seconds"]:.1f} s to stop)'],
            ['node memory (MB)', f'{rss["after_warmup"]:.0f} after warm-up, {rss["last"]:.0f} at the end, '
                                 f'{num(rss["slope_per_100_requests"], "+.1f")} per 100 requests'],
            ['verifier worker memory slope (MB per 100 requests)',
             f'max {num(r["worker_rss_slope_per_100_requests"]["max"], "+.2f")} over '
             f'{r["worker_rss_slope_per_100_requests"]["workers_seen"]} workers'],
            ['node threads', f'{th["after_warmup"]} after warm-up, max {th["max"]}, {th["last"]} at the end'],
            ['node open files', f'{fd["after_warmup"]} after warm-up, max {fd["max"]}, {fd["last"]} at the end'],
            ['streaming plans', str(r.get('streaming_plans', '-'))]]
    return table(['measure', 'value'], rows)


def faults(r: dict) -> list[str]:
    rows = []
    for name, f in r['faults'].items():
        for key, v in f.items():
            if isinstance(v, dict) and 'mean' in v and (key.endswith('seconds') or key.startswith('rss')):
                unit = 'MB' if key.startswith('rss') else 's'
                rows.append([name, f'{key} ({unit})', f['runs'], num(v['min']), num(v['mean']), num(v['max'])])
    lines = para(f'{r["runs"]} runs of the fault tests ({r.get("selected", "all")}), {r["failed_runs"]} failed.')
    return lines + table(['fault', 'measure', 'runs', 'min', 'mean', 'max'], rows)


def fuzz(r: dict) -> list[str]:
    rows = []
    for boundary, seeds in r['boundaries'].items():
        for name in ('cloud', 'urdf', 'request'):
            parts = [s[name] for s in seeds.values() if isinstance(s.get(name), dict)]
            if not parts:
                continue
            outcomes: dict[str, int] = {}
            for p in parts:
                for k, v in p['outcomes'].items():
                    outcomes[k] = outcomes.get(k, 0) + v
            over = [p['seconds_over_deadline']['max'] for p in parts if 'seconds_over_deadline' in p]
            rows.append([boundary, name, ', '.join(sorted(seeds)), sum(p['cases'] for p in parts),
                         sum(p['failures'] for p in parts),
                         ', '.join(f'{k} {v}' for k, v in sorted(outcomes.items(), key=lambda kv: -kv[1])),
                         num(max(p['seconds_per_case']['p99'] for p in parts), '.3f'),
                         num(max(over), '+.2f') if over else '-'])
    total = sum(x[3] for x in rows)
    failures = sum(x[4] for x in rows)
    lines = para(f'{total} cases, {failures} failures. Outcomes over the wire are status codes of the answers.')
    return lines + table(['boundary', 'input', 'seeds', 'cases', 'failures', 'outcomes', 'p99 s / case',
                          'max s over deadline'], rows)


def eval_planners(r: dict) -> list[str]:
    c, rows = r['config'], r['summary']
    lines = []
    if len(run_list(r)) > 1:
        lines += [f'Cells of {len(r["runs"])} runs, result `benchmarks/results/eval_planners.json`:', '']
        for run in r['runs']:
            kept = ', '.join(f'`{p}`' for p in run.get('planners_kept', run.get('planners', [])))
            lines += [f'- Command: `{run["command"]}`', f'  - Machine: {machine_line(run.get("machine"))}',
                      f'  - Date: {date_line(run)}', f'  - Planners: {kept}'
                      + (f' ({run["note"]})' if run.get('note') else '')]
        lines += ['']
    lines += para(f'{c["samples"]} proposals per (planner, hand, object), {c["objects"]} held-out objects, '
                  f'{c["cloud_points"]}-point clouds; success = verified / proposed in the `paper` and `robust` '
                  'profiles; diversity = std of each joint over the passing grasps (rad, mean over joints); seconds '
                  '= planner time.')
    groups = []
    for group in ('seen', 'unseen', 'real', 'turned'):
        for planner in sorted({x['planner'] for x in rows}):
            sel = [x for x in rows if x['group'] == group and x['planner'] == planner]
            if sel:
                n = sum(x['proposed'] for x in sel)
                div = [x['diversity_rad'] for x in sel if x['diversity_rad'] is not None]
                groups.append([group, f'`{planner}`', len(sel), n, pct(sum(x['paper'] for x in sel) / n),
                               pct(sum(x['robust'] for x in sel) / n),
                               num(statistics.mean(div), '.3f') if div else '-',
                               num(sum(x['plan_seconds'] for x in sel) / n, '.3f')])
    lines += table(['hand group', 'planner', 'hands', 'proposals', 'success paper', 'success robust', 'diversity (rad)',
                    's / proposal'], groups)
    lines += ['Per hand:', '']
    return lines + table(['hand', 'group', 'planner', 'objects', 'success paper', 'success robust', 'diversity (rad)',
                          's / proposal'],
                         [[x['hand'], x['group'], f'`{x["planner"]}`', x['objects'],
                           f'{pct(x["paper_rate"])} ({x["paper"]}/{x["proposed"]})', pct(x['robust_rate']),
                           num(x['diversity_rad'], '.3f'), num(x['s_per_proposal'], '.3f')] for x in rows])


def verifier(r: dict) -> list[str]:
    parts, lines = r['parts'], []
    if 'calibration' in parts:
        p = parts['calibration']
        lines += ['### Calibration: built box grasps (four approach directions) that pass', '']
        lines += provenance(p['run'], 'benchmarks/results/verifier.json', 'calibration')
        lines += table(['hand', 'box', 'fingers touching when built', 'paper', 'robust'],
                       [[x['hand'], f'{x["box_cm"]:.0f} cm', ', '.join(f'{f:g}' for f in x['fingers_touching']),
                         f'{x.get("paper", "-")}/{x["built"]}', f'{x.get("robust", "-")}/{x["built"]}']
                        for x in p['rows']])
    if 'agreement' in parts:
        p = parts['agreement']
        lines += [f'### Cloud collision shapes against the mesh ({len(p["objects"])} pybullet_data objects, '
                  f'{p["cloud_points"]}-point surface clouds, the same grasps)', '']
        lines += provenance(p['run'], 'benchmarks/results/verifier.json', 'agreement')
        for profile, res in p['profiles'].items():
            rows = []
            for shape, a in res['all'].items():
                se = 100 * (a['agree'] * (1 - a['agree']) / a['n']) ** 0.5 if a['n'] else 0.0
                rows.append([f'`{profile}`', shape, f'{pct(a["agree"])} ± {se:.1f} ({a["n"]})', a['ref_pass'],
                             a['pass'], a['false_pass'], a['false_fail'], num(p['build_seconds'].get(shape))])
            fl = res['noise_floor_dt_1_240']
            lines += table(['profile', 'shape', 'agreement ± 1 s.e. (grasps)', 'mesh passes', 'cloud passes',
                            'false pass', 'false fail', 'build (s)'], rows)
            lines += para(f'`{profile}`: the same mesh with 1/240 s physics steps instead of 2 x 5 ms (the '
                          f'protocol\'s own noise floor) agrees on {pct(fl["agree"])} of {fl["n"]} verdicts.')
    if 'simplify' in parts:
        p = parts['simplify']
        lines += [f'### Default settings against variants ({len(p["objects"])} objects, all hands)', '']
        lines += provenance(p['run'], 'benchmarks/results/verifier.json', 'simplify')
        rows = [[f'`{profile}`', k, f'{pct(a["agree"])} ({a["n"]})', a['pass'], a['ref_pass'],
                 num(a.get('cpu_ratio'))] for profile, res in p['profiles'].items() for k, a in res.items()]
        lines += table(['profile', 'variant', 'agreement with the default', 'default passes', 'variant passes',
                        'CPU time variant / default'], rows)
    if 'speed' in parts:
        p = parts['speed']
        w = p['workers']
        lines += [f'### Speed ({len(p["objects"])} objects)', '']
        lines += provenance(p['run'], 'benchmarks/results/verifier.json', 'speed')
        lines += table(['profile', 'hand', 'object', 'grasps (passed)', 'CPU s / grasp', 'grasps/s per core',
                        'wall grasps/s, 1 worker', f'wall grasps/s, {w} workers'],
                       [[f'`{x["profile"]}`', x['hand'], x['object'], f'{x["grasps"]} ({x["passed"]})',
                         num(x['cpu_s_per_grasp'], '.3f'), num(x['grasps_per_s_per_core'], '.1f'),
                         num(x['wall_grasps_per_s_1_worker'], '.1f'), num(x[f'wall_grasps_per_s_{w}_workers'], '.1f')]
                        for x in p['rows']])
    return lines


def _synthesis_rows(rows: list[dict]) -> list[list]:
    return [[x['hand_id'], x['objects'], x['candidates'], x['verified'], pct(x['yield']), pct(x['pass_rate']),
             num(x['verified_per_min'], '.1f'), num(x['seconds_per_verified']), num(x['joints_std_rad'], '.3f')]
            for x in rows]


def synthesis(r: dict) -> list[str]:
    head = ['hand', 'objects', 'candidates', 'verified', 'yield', 'pass rate', 'verified / min', 's / verified',
            'std joints (rad)']
    lines = []
    if 'run' in r['parts']:
        p = r['parts']['run']
        a = p['args']
        lines += [f'### Timed runs ({a["objects"]} training objects per hand, {a["candidates"]} candidates, '
                  f'{a["steps"]} optimizer steps, {a["workers"]} workers)', '']
        lines += provenance(p['run'], 'benchmarks/results/synthesis.json', 'run') + table(head,
                                                                                              _synthesis_rows(p['rows']))
    if 'dataset' in r['parts']:
        p = r['parts']['dataset']
        rows = p['rows']
        tot = {k: sum(x[k] for x in rows) for k in ('objects', 'candidates', 'checked', 'verified')}
        busy = sum(x['seconds_optimize'] + x['seconds_verify'] for x in rows)
        lines += [f'### The dataset `{p["args"]["root"]}` ({len(rows)} hands)', '']
        lines += provenance(p['run'], 'benchmarks/results/synthesis.json', 'dataset')
        lines += para(f'{tot["verified"]} verified grasps on {tot["objects"]} (hand, object) jobs from '
                      f'{tot["candidates"]} candidates: yield {pct(tot["verified"] / tot["candidates"])}, pass rate '
                      f'{pct(tot["verified"] / tot["checked"])}, {60 * tot["verified"] / busy:.1f} verified grasps per '
                      'worker-minute. The embedded hands:')
        lines += table(head, _synthesis_rows([x for x in rows if x['hand_id'].split('-')[0].endswith('_like')]))
    return lines


def sampling(r: dict) -> list[str]:
    lines = para(f'Run: {r["label"]}.') if r.get('label') else []
    return lines + table(['setting', 'DDIM steps', 'hand', 'threads', 'batch', 'seconds (median)', 'grasps / s',
                          'contact inputs (s)'],
                         [[x['setting'], x['ddim_steps'], x['hand'], x['threads'], x['batch'], num(x['seconds'], '.3f'),
                           num(x['grasps_per_s'], '.1f'), num(x['contact_inputs_s'], '.3f')] for x in r['rows']])


def morphology(r: dict) -> list[str]:
    lines = para(f'Batch {r.get("batch", NOT_RECORDED)} for the throughputs.')
    return lines + table(['hand', 'file', 'DoF', 'links', 'load (ms)', 'map (ms)', 'graph (ms)', 'FK / s',
                          'FK + points / s', '+ gradient / s'],
                         [[x['hand'], x['file'], x['dof'], x['links'], num(x['load_ms'], '.1f'),
                           num(x['map_ms'], '.1f'), num(x['graph_ms'], '.1f'), num(x['fk_per_s'], '.0f'),
                           num(x['fk_surface_per_s'], '.0f'), num(x['fk_surface_grad_per_s'], '.0f')]
                          for x in r['rows']])


def scenes(r: dict) -> list[str]:
    a = r['args']
    lines = para(f'{len(r["objects"])} test objects on a table, one camera view each; {a["grasps"]} grasps per '
                 f'request, `{a["profile"]}` profile; every returned grasp verified again on the true mesh on the '
                 'table.')
    rows = []
    for hand, s in r['summary'].items():
        rows.append([hand, f'{pct(s["single"]["true_rate"])} of {s["single"]["returned"]}',
                     f'{pct(s["full"]["true_rate"])} of {s["full"]["returned"]}', num(s['success_ratio']),
                     num(s['latency_ratio']), s['single']['crossing'] + s['full']['crossing']])
    lines += table(['hand', 'single view: hold the real object', 'full cloud: hold the real object',
                    'single / full success', 'single / full latency', 'grasps below the table'], rows)
    if r.get('grippers'):
        lines += para("Grippers: share of the optimization planner's proposals (full clouds) that pass the `paper` "
                      'profile' + (' (measured in an earlier run, kept)' if r.get('gripper_run') is None
                                   and a.get('skip_gripper') else '') + '.')
        lines += table(['gripper / starts', 'verified / proposed'],
                       [[k, f'{g["verified"]}/{g["proposed"]} ({pct(g["verified"] / g["proposed"])})']
                        for k, g in r['grippers'].items()])
    return lines


def single_view(r: dict) -> list[str]:
    return table(['cloud', 'classified right', 'right by the visible-share rule alone', 'visible share'],
                 [[kind, f'{s["right"]}/{s["cases"]}', f'{s["right_by_fraction_rule_alone"]}/{s["cases"]}',
                   f'{s["fraction_min"]:.2f} .. {s["fraction_max"]:.2f}'] for kind, s in r['summary'].items()])


def scale(r: dict) -> list[str]:
    parts, lines = r['parts'], []
    if 'synthesis' in parts:
        p = parts['synthesis']
        lines += ['### Synthesis', ''] + provenance(p['run'], 'benchmarks/results/scale.json', 'synthesis')
        lines += table(['runner', 'workers', 'wall (s)', 'verified grasps', 'grasps / s (wall)',
                        'grasps per job CPU-s', 'load before', 'same grasps'],
                       [[x['runner'], x['workers'], x['wall_s'], x['grasps'], num(x['grasps_per_s']),
                         num(x['grasps_per_cpu_s']), x['load_before'], 'yes' if x['same_grasps_as_first'] else 'NO']
                        for x in p['rows']])
    if 'eval' in parts:
        p = parts['eval']
        lines += ['### Evaluation', ''] + provenance(p['run'], 'benchmarks/results/scale.json', 'eval')
        lines += table(['runner', 'workers', 'wall (s)', 'cells', 'cells / s (wall)', 'load before',
                        'same cells as Ray, 1'],
                       [[x['runner'], x['workers'], x['wall_s'], x['cells'], num(x['cells_per_s'], '.3f'),
                         x['load_before'], '-' if x['same_cells_as_ray1'] is None else
                         'yes' if x['same_cells_as_ray1'] else 'NO'] for x in p['rows']])
    if 'train' in parts:
        p = parts['train']
        lines += ['### Training', ''] + provenance(p['run'], 'benchmarks/results/scale.json', 'train')
        lines += table(['ranks', 'threads per rank', 'global batch', 's / step', 'samples / s (wall)',
                        'samples per CPU-s', 'load before'],
                       [[x['ranks'], x['threads_per_rank'], x['global_batch'], num(1 / x['steps_per_s']),
                         num(x['samples_per_s'], '.1f'), num(x['samples_per_cpu_s'], '.1f'), x['load_before']]
                        for x in p['rows']])
    return lines


def specialize(r: dict) -> list[str]:
    lines = para(f'`specialize --minutes {r["settings"]["minutes"]:g}` per hand, its held-out objects x '
                 f'{r["hands"][0]["samples_per_object"] if r["hands"] else 0} proposals for each weights; the '
                 'optimizer on the same objects and clouds; the node with a fresh start per run, planner auto.')
    rows = []
    for h in r['hands']:
        c, v, lat = h['cost'], h['node_robust_per_planner_s'], h.get('latency')
        rows.append([h['hand'], h['group'], f'{c["synthesis_s"]:.0f} s, {c["grasps"]} grasps, {c["steps"]} steps',
                     f'{pct(h["pure_paper_rate"]["base"])} -> {pct(h["pure_paper_rate"]["specialized"])}',
                     f'{num(v["base"])} -> {num(v["specialized"])} ({num(v["optimizer"])})',
                     '-' if not lat else f'{num(statistics.median(lat["p50_s"]["base"]))} -> '
                     f'{num(statistics.median(lat["p50_s"]["specialized"]))}',
                     ', '.join(h['use_for']) or 'nothing'])
    lines += table(['hand', 'group', 'cost', 'pure samples, paper profile', 'node setting: robust grasps per '
                    'planner-s (optimizer)', 'node p50 (s)', 'own weights kept for'], rows)
    for group, g in r.get('summary', {}).items():
        v, targets = g['node_robust_per_planner_s'], g.get('targets', {})
        met = ', '.join(k for k, ok in targets.items() if ok) or 'none'
        missed = ', '.join(k for k, ok in targets.items() if ok is False) or 'none'
        lines += para(f'{group} hands ({len(g["hands"])}): pure samples {pct(g["pure_paper_rate"]["base"])} -> '
                      f'{pct(g["pure_paper_rate"]["specialized"])}; node setting {num(v["base"])} -> '
                      f'{num(v["specialized"])} robust grasps per planner-second (optimizer {num(v["optimizer"])});'
                      ' node latency own / base: '
                      f'{"not measured" if g["latency_vs_base"] is None else num(g["latency_vs_base"], ".3f")}. '
                      f'Targets met: {met}; not met: {missed}.')
    return lines


RENDER: dict[str, Callable[[dict], list[str]]] = {
    'node_latency': node_latency, 'node_action': node_action, 'node_startup': node_startup, 'soak': soak,
    'faults': faults, 'fuzz': fuzz, 'eval_planners': eval_planners, 'verifier': verifier, 'synthesis': synthesis,
    'sampling': sampling, 'morphology': morphology, 'scenes': scenes, 'single_view': single_view, 'scale': scale,
    'specialize': specialize}
#: benchmarks whose parts carry their own command, machine and date (no whole-file provenance line)
BY_PART = ('verifier', 'synthesis', 'scale')


def load(results: Path = RESULTS) -> dict[str, dict | None]:
    out = {}
    for name in SECTIONS:
        path = results / f'{name}.json'
        out[name] = json.loads(path.read_text()) if path.is_file() else None
    return out


def page(results: dict[str, dict | None]) -> str:
    lines = ['# Current figures', '']
    lines += para('Generated by `python benchmarks/figures.py` (`make figures`) from the latest result of each '
                  'regression benchmark in `benchmarks/results/`; do not edit by hand. Each figure names the command '
                  'that made it, the machine and the date. **Figures compare only within one machine**: a timing of '
                  'another machine, or of the same machine under another load, is another figure. Rerun a benchmark '
                  '(its `--help` says how, with a smoke setting) and this command to update a section.')
    lines += [f'- [{SECTIONS[n][0]}](#{anchor(SECTIONS[n][0])}): {SECTIONS[n][1]}' for n in SECTIONS] + ['']
    for name, (title, what) in SECTIONS.items():
        lines += [f'## {title}', ''] + para(f'{what[0].upper()}{what[1:]}: `benchmarks/{script(name)}`.')
        rec = results.get(name)
        if rec is None:
            lines += [f'No result yet: `benchmarks/results/{name}.json` is missing.', '']
            continue
        if name not in BY_PART and len(run_list(rec)) < 2:
            lines += provenance(rec, f'benchmarks/results/{name}.json')
        lines += RENDER[name](rec)
    return '\n'.join(lines).rstrip('\n') + '\n'


def run_list(rec: dict) -> list:
    """The runs a resumable result accumulated (eval_planners), else none."""
    runs = rec.get('runs')
    return runs if isinstance(runs, list) else []


def anchor(title: str) -> str:
    return ''.join(c for c in title.lower().replace(' ', '-') if c.isalnum() or c == '-')


def script(name: str) -> str:
    return f'{name}.py' if name in ('soak', 'faults', 'fuzz', 'eval_planners') else f'bench_{name}.py'


def headline(results: dict[str, dict | None]) -> str:
    """The README's handful of figures, each with its machine's core count and the date, linking the page."""
    lines = []
    r = results.get('node_latency')
    if r:
        s = r['settings']
        best = {}
        for x in r['rows']:
            best.setdefault(x['planner'], []).append(f'{x["hand"]} {x["p50"]:.1f} s')
        planner = 'auto' if 'auto' in best else next(iter(best))
        lines.append(f'- Node latency, {s["num_grasps"]} verified grasps from a {s["points"]}-point cloud (`{planner}` '
                     f'planner, median): {", ".join(best[planner])}{when(r)}.')
    r = results.get('eval_planners')
    if r:
        rows = r['summary']
        # the node's setting of the diffusion planner (10 DDIM steps, then refinement) when the results have it
        node = 'diffusion:steps=10'
        planner = node if any(x['planner'] == node for x in rows) else rows[0]['planner']
        cells = []
        for group in ('seen', 'unseen', 'real'):
            sel = [x for x in rows if x['group'] == group and x['planner'] == planner]
            if sel:
                n = sum(x['proposed'] for x in sel)
                cells.append(f'{group} hands {pct(sum(x["paper"] for x in sel) / n)} / '
                             f'{pct(sum(x["robust"] for x in sel) / n)}')
        lines.append(f'- Verified share of the node setting\'s proposals (`{planner}`, `paper` / `robust` '
                     f'profile, held-out objects): {", ".join(cells)}{when(r)}.')
    r = results.get('sampling')
    if r:
        pure = [x for x in r['rows'] if x['setting'] == 'pure']
        if pure:
            top = max(pure, key=lambda x: x['grasps_per_s'])
            lines.append(f'- Diffusion sampling, the network alone ({top["ddim_steps"]} DDIM steps): '
                         f'{top["grasps_per_s"]:.0f} grasps/s ({top["hand"]}, batch {top["batch"]}, '
                         f'{top["threads"]} thread{"s" if top["threads"] > 1 else ""}){when(r)}.')
    r = results.get('node_startup')
    if r and '' in r.get('median', {}):
        lines.append(f'- Node start-up to ready: {r["median"][""]:.1f} s (median of {len(r["seconds"][""])})'
                     f'{when(r)}.')
    r = results.get('soak')
    if r:
        lines.append(f'- Soak: {r["requests"]} mixed requests, {r["lost"]} lost, {r["answered_twice"]} answered twice, '
                     f'{len(r["leaked_processes"])} processes left behind{when(r)}.')
    r = results.get('fuzz')
    if r:
        cases = fails = 0
        for seeds in r['boundaries'].values():
            for s in seeds.values():
                for v in s.values():
                    if isinstance(v, dict) and 'cases' in v:
                        cases, fails = cases + v['cases'], fails + v['failures']
        lines.append(f'- Fuzz: {cases} hostile clouds, requests and URDFs, {fails} failures{when(r)}.')
    lines.append('')
    lines.append('All figures, with the commands that made them and their machines: [docs/figures.md]'
                 '(docs/figures.md).')
    return '\n'.join(lines)


def when(r: dict) -> str:
    m = r.get('machine', {})
    cores = m.get('logical_cores', NOT_RECORDED) if isinstance(m, dict) else NOT_RECORDED
    date = r.get('date', NOT_RECORDED)
    if date == NOT_RECORDED:
        date = r.get('source', {}).get('committed', NOT_RECORDED)
    where = f'{cores} cores' if cores != NOT_RECORDED else 'cores not recorded'
    return f' ({where}, {date[:10]})'


def readme_with(text: str, block: str) -> str | None:
    """README text with the block between the markers replaced; None when the markers are missing."""
    if BEGIN not in text or END not in text or text.index(BEGIN) > text.index(END):
        return None
    head, rest = text.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    return f'{head}{BEGIN}\n{block}\n{END}{tail}'


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--check', action='store_true', help='write nothing; exit 1 when a file is out of date')
    ap.add_argument('--results', type=Path, default=RESULTS)
    ap.add_argument('--page', type=Path, default=PAGE)
    ap.add_argument('--readme', type=Path, default=README)
    args = ap.parse_args(argv)
    results = load(args.results)
    want = {args.page: page(results)}
    readme = args.readme.read_text() if args.readme.is_file() else ''
    new_readme = readme_with(readme, headline(results))
    if new_readme is None:
        print(f'{args.readme}: no {BEGIN} ... {END} block; README left as it is', file=sys.stderr)
    else:
        want[args.readme] = new_readme
    stale = [p for p, text in want.items() if not p.is_file() or p.read_text() != text]
    if args.check:
        for p in stale:
            print(f'{p} is out of date: python benchmarks/figures.py', file=sys.stderr)
        return 1 if stale else 0
    for p in stale:
        p.write_text(want[p])
        print(f'wrote {p}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
