"""Benchmarks of the simulation check (docs/verifier.md quotes the numbers this writes).

    python benchmarks/bench_verifier.py grasps      # build the grasp sets (cached under out/bench_verifier/)
    python benchmarks/bench_verifier.py agreement   # point-cloud collision shapes vs the mesh, on pybullet_data objects
    python benchmarks/bench_verifier.py simplify    # fast settings vs unsimplified runs (verdict agreement)
    python benchmarks/bench_verifier.py speed       # grasps per second per core and with the pool
    python benchmarks/bench_verifier.py calibration # built box grasps per hand (embedded and vendor hands)
    python benchmarks/bench_verifier.py all
    python benchmarks/bench_verifier.py report      # markdown tables from the result file
    python benchmarks/bench_verifier.py calibration --hands barrett_like --profiles paper --no-vendor \
        --out /tmp/verifier.json                    # smoke

Grasp sets: for every hand and object, enveloping grasps built from the six axis directions (GraspBuilder on the
mesh, cached), each also with every free joint opened by 20 % of its range, so the set holds passes and failures.
Results: benchmarks/results/verifier.json, one part per measurement (calibration, agreement, simplify, speed), each
with the command, date and machine of the run that made it; a run replaces the parts it measures. The grasp sets,
an interrupted agreement run's cells and the agreement's per-grasp records stay under out/bench_verifier/.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import time
from pathlib import Path

import numpy as np
import trimesh

from unimorph_grasp_ros.evaluation import Verifiers
from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, load_hand
from unimorph_grasp_ros.morphology.closing import joint_span
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.physics.grasps_io import candidate_from_dict, candidate_to_dict
from unimorph_grasp_ros.physics.shapes.from_cloud import CLOUD_SHAPES
from unimorph_harness.bench import REPO, Run, hand_path, read_result, result_path, write_result
from unimorph_harness.calibration_grasps import GraspBuilder

WORK = REPO / 'out' / 'bench_verifier'  # grasp sets, interrupted agreement cells, per-grasp records (not committed)
PARTS = ('calibration', 'agreement', 'simplify', 'speed')
VENDOR = ('barrett_hand', 'allegro_hand', 'shadow_hand')
DIRECTIONS = np.concatenate([np.eye(3), -np.eye(3)])
CLOUD_POINTS = 2048


# -- inputs -------------------------------------------------------------------------------------------------
def pybullet_objects(count: int) -> list[tuple[str, trimesh.Trimesh]]:
    """The first `count` graspable random_urdfs objects (every 7th folder, URDF scale applied, 4-12 cm)."""
    import pybullet_data

    root = Path(pybullet_data.getDataPath()) / 'random_urdfs'
    out = []
    for i in range(0, 1000, 7):
        folder = root / f'{i:03d}'
        urdf = (folder / f'{i:03d}.urdf').read_text()
        scale = float(re.search(r'scale="([0-9.eE+-]+)', urdf).group(1))
        mesh = trimesh.load(folder / f'{i:03d}.obj', force='mesh')
        if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
            continue
        mesh.apply_scale(scale)
        ext = np.sort(mesh.extents)
        if ext[-1] < 0.04 or ext[-1] > 0.12 or ext[1] < 0.025:
            continue
        out.append((f'random_{i:03d}', mesh))
        if len(out) == count:
            break
    return out


def cloud_of(mesh: trimesh.Trimesh, noise: float = 0.0, seed: int = 0) -> np.ndarray:
    pts = trimesh.sample.sample_surface(mesh, CLOUD_POINTS, seed=seed)[0]
    if noise:
        pts = pts + np.random.default_rng(seed).normal(scale=noise, size=pts.shape)
    return pts


def built_grasps(hand, mesh_obj) -> list[GraspCandidate]:
    builder = GraspBuilder(hand, mesh_obj)
    try:
        return [g for g in (builder.build(d) for d in DIRECTIONS) if g is not None]
    finally:
        builder.close()


def with_opened(hand, grasps: list[GraspCandidate], fraction: float = 0.2) -> list[GraspCandidate]:
    """Each grasp followed by a copy whose joints are `fraction` of their range back toward the open pose."""
    q0 = hand.zero_joints()
    rng = joint_span(hand)
    out = []
    for g in grasps:
        step = np.clip(q0 - g.joints, -fraction * rng, fraction * rng)
        out += [g, GraspCandidate(g.position, g.quaternion, hand.expand_mimic(g.joints + step))]
    return out


def load_or_build_grasps(hands: list[str], objects, rebuild: bool = False) -> dict:
    """{hand: {object: [GraspCandidate]}}, cached as JSON per hand."""
    sets = {}
    for name in hands:
        path = hand_path(name)
        if path is None:
            continue
        hand = load_hand(path)
        cache = WORK / 'grasps' / f'{name}.json'
        data = json.loads(cache.read_text()) if cache.is_file() and not rebuild else {}
        changed = False
        for oname, mesh in objects:
            if oname not in data:
                t0 = time.perf_counter()
                data[oname] = [candidate_to_dict(hand, g) for g in built_grasps(hand, make_object(mesh, name=oname))]
                print(f'  {name} {oname}: {len(data[oname])} grasps in {time.perf_counter() - t0:.1f} s', flush=True)
                changed = True
        if changed:
            cache.parent.mkdir(parents=True, exist_ok=True)
            cache.write_text(json.dumps(data) + '\n')
        sets[name] = (hand, {o: with_opened(hand, [candidate_from_dict(hand, d) for d in data[o]])
                             for o, _ in objects if o in data})
    return sets


# -- measurements ---------------------------------------------------------------------------------------------
VERIFIERS = Verifiers()


def verdicts(hand, obj, grasps, config, workers: int) -> tuple[list[bool], float, float]:
    """Success per grasp, CPU seconds (this process + its workers) and wall seconds for the batch."""
    res, cpu, wall = results_of(hand, obj, grasps, config, workers)
    return [r.success for r in res], cpu, wall


def results_of(hand, obj, grasps, config, workers: int) -> tuple[list, float, float]:
    """VerificationResults, CPU seconds (this process + its workers) and wall seconds for the batch.

    One Verifier per (hand, config, workers) is kept and switched between objects, as the node does."""
    v = VERIFIERS.get(hand, config, obj, workers)
    c0, w0 = _cpu(v), time.perf_counter()
    res = v.verify(grasps)
    return res, _cpu(v) - c0, time.perf_counter() - w0


def _cpu(v: Verifier) -> float:
    """CPU time of this process plus the verifier's worker processes (read from /proc while they live)."""
    t = os.times()
    total = t.user + t.system
    if v._pool is not None:
        tick = os.sysconf('SC_CLK_TCK')
        for pid in v._pool.executor._processes:
            try:
                fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
                total += (int(fields[11]) + int(fields[12])) / tick
            except (OSError, IndexError, ValueError):
                pass
    return total


def _agree(a: list[bool], b: list[bool]) -> dict:
    a, b = np.asarray(a, dtype=bool), np.asarray(b, dtype=bool)  # bool even when empty (a variant no hand ran)
    return {'n': int(len(a)), 'agree': float((a == b).mean()) if len(a) else None, 'ref_pass': int(a.sum()),
            'pass': int(b.sum()), 'false_pass': int((~a & b).sum()), 'false_fail': int((a & ~b).sum())}


def _record(r) -> list:
    """[success, status, penetration mm, final displacement mm, perturbed runs passed]: enough to see why two
    verdicts differ without re-running."""
    mm = None if r.displacement is None else round(1000 * r.displacement, 2)
    return [bool(r.success), r.status, round(1000 * r.penetration, 2), mm, int(sum(r.perturbation_success))]


def run_agreement(args, objects) -> dict:
    """Verdicts on each cloud collision shape vs the mesh, same grasps; cloud objects built once per object.

    Each (profile, hand, object) cell is saved to `<result>.partial.json` as it finishes, so an interrupted study
    resumes where it stopped (same objects, shapes and code)."""
    sets = load_or_build_grasps(list(args.hands), objects)
    shapes = args.shapes or list(CLOUD_SHAPES) + ['clusters@noise1mm']
    clouds, build_s = {}, {s: [] for s in shapes}
    for oname, mesh in objects:
        for s in shapes:
            base, _, noise = s.partition('@noise')
            pts = cloud_of(mesh, noise=float(noise.removesuffix('mm')) / 1000 if noise else 0.0)
            t0 = time.perf_counter()
            clouds[oname, s] = make_object(pts, shape=base, name=oname)
            build_s[s].append(time.perf_counter() - t0)
    partial_path = WORK / 'agreement.partial.json'
    partial = json.loads(partial_path.read_text()) if partial_path.is_file() else {}
    out = {'objects': [o for o, _ in objects], 'cloud_points': CLOUD_POINTS, 'profiles': {},
           'build_seconds': {s: float(np.median(v)) for s, v in build_s.items()}, 'grasps': {}}
    for profile in args.profiles:
        cfg = VerifierConfig.from_profile(profile)
        ref_all, got, cpu_all = [], {s: [] for s in shapes}, {s: 0.0 for s in shapes}
        per_hand, floor = {}, {'ref': [], 'got': []}
        for name, (hand, by_obj) in sets.items():
            h_ref, h_got, h_cpu = [], {s: [] for s in shapes}, {s: 0.0 for s in shapes}
            for oname, mesh in objects:
                grasps = by_obj.get(oname, [])
                if not grasps:
                    continue
                key = f'{profile}|{name}|{oname}|{",".join(shapes)}'
                if key not in partial:
                    mesh_obj = make_object(mesh, name=oname)
                    cell = {'mesh': [_record(r) for r in results_of(hand, mesh_obj, grasps, cfg, args.workers)[0]]}
                    # the protocol's own noise: the same mesh with 1/240 s steps instead of 2 x 5 ms
                    cell['dt_1_240'] = verdicts(hand, mesh_obj, grasps, cfg.replace(time_step=1 / 240, substeps=1),
                                                args.workers)[0]
                    for s in shapes:
                        res, cpu, _ = results_of(hand, clouds[oname, s], grasps, cfg, args.workers)
                        cell[s] = [_record(r) for r in res]
                        cell[f'cpu:{s}'] = cpu
                    partial[key] = cell
                    partial_path.write_text(json.dumps(partial) + '\n')
                cell = partial[key]
                ref = [c[0] for c in cell['mesh']]
                h_ref += ref
                floor['ref'] += ref
                floor['got'] += cell['dt_1_240']
                for s in shapes:
                    h_got[s] += [c[0] for c in cell[s]]
                for s in shapes:
                    h_cpu[s] += cell.get(f'cpu:{s}', float('nan'))
                out['grasps'][f'{profile}|{name}|{oname}'] = {k: v for k, v in cell.items()
                                                               if k != 'dt_1_240' and not k.startswith('cpu:')}
                print(f'  {profile} {name} {oname}: mesh {sum(ref)}/{len(ref)} pass; ' + ', '.join(
                    f'{s} {np.mean(np.array(h_got[s][-len(ref):]) == np.array(ref)):.2f}' for s in shapes), flush=True)
            per_hand[name] = {s: {**_agree(h_ref, h_got[s]), 'cpu_s': h_cpu[s]} for s in shapes}
            ref_all += h_ref
            for s in shapes:
                got[s] += h_got[s]
                cpu_all[s] += h_cpu[s]
        out['profiles'][profile] = {'all': {s: {**_agree(ref_all, got[s]), 'cpu_s': cpu_all[s]} for s in shapes},
                                    'per_hand': per_hand,
                                    'noise_floor_dt_1_240': _agree(floor['ref'], floor['got'])}
    return out


def merge_agreement(old: dict | None, new: dict) -> dict:
    """Profiles measured now replace their earlier entries; other profiles of an earlier run on the same objects
    and shapes stay, so a long study can run one profile at a time (`runs` says which run measured what)."""
    if not old or old.get('objects') != new['objects'] or old.get('cloud_points') != new['cloud_points']:
        return {**new, 'runs': [new['run']]}
    side = WORK / 'agreement.grasps.json'
    grasps = {**(json.loads(side.read_text()) if side.is_file() else {}), **new['grasps']}
    return {**old, 'profiles': {**old['profiles'], **new['profiles']}, 'grasps': grasps,
            'build_seconds': {**old['build_seconds'], **new['build_seconds']},
            'runs': [*old.get('runs', []), new['run']], 'run': new['run']}


SIMPLIFY_VARIANTS = {
    'one 10 ms physics step per control period (substeps=1)': dict(substeps=1),
    'dt 1/240 s, no sub-steps': dict(time_step=1 / 240, substeps=1),
    'hand collision meshes as in the URDF': dict(hand_hull_vertices=None),
    'no early exit': dict(early_exit=False),
    'no skipping of settled phases': dict(skip_settled=False),
    'neither shortcut (full 7 s every run)': dict(early_exit=False, skip_settled=False),
}


def run_simplify(args, objects) -> dict:
    """Default settings vs each variant (unsimplified, or faster), same grasps, mesh objects; `cpu_ratio` is the
    variant's CPU time over the default's."""
    hands = list(args.hands) + vendor_hands(args)
    sets = load_or_build_grasps(hands, objects)
    out = {'objects': [o for o, _ in objects], 'profiles': {}}
    for profile in args.profiles:
        base = VerifierConfig.from_profile(profile)
        res: dict = {k: {'ref': [], 'fast': [], 'cpu_ref': 0.0, 'cpu_fast': 0.0} for k in SIMPLIFY_VARIANTS}
        res['object as one convex hull'] = {'ref': [], 'fast': [], 'cpu_ref': 0.0, 'cpu_fast': 0.0}
        for name, (hand, by_obj) in sets.items():
            for oname, mesh in objects:
                grasps = by_obj.get(oname, [])
                if not grasps:
                    continue
                obj = make_object(mesh, name=oname)
                fast, cf, _ = verdicts(hand, obj, grasps, base, args.workers)
                for label, change in SIMPLIFY_VARIANTS.items():
                    if 'hull_vertices' in str(change) and name in EMBEDDED_HANDS:
                        continue  # embedded hands collide with primitives: nothing to simplify
                    ref, cr, _ = verdicts(hand, obj, grasps, base.replace(**change), args.workers)
                    r = res[label]
                    r['ref'] += ref
                    r['fast'] += fast
                    r['cpu_ref'] += cr
                    r['cpu_fast'] += cf
                hull, ch, _ = verdicts(hand, make_object(mesh, shape='hull', name=oname), grasps, base, args.workers)
                r = res['object as one convex hull']
                r['ref'] += hull
                r['fast'] += fast
                r['cpu_ref'] += ch
                r['cpu_fast'] += cf
            print(f'  {profile} {name}: ' + ', '.join(f'{k}: {_agree(v["ref"], v["fast"])["agree"]}'
                                                      for k, v in res.items() if v['ref']), flush=True)
        out['profiles'][profile] = {k: {**_agree(v['ref'], v['fast']),
                                        'cpu_ratio': v['cpu_ref'] / v['cpu_fast'] if v['cpu_fast'] else None}
                                    for k, v in res.items()}
    return out


def run_speed(args, objects) -> dict:
    """CPU seconds per grasp on one core, and wall-clock grasps/s with the pool, per hand, mesh and cloud."""
    hands = list(args.hands) + vendor_hands(args)
    sets = load_or_build_grasps(hands, objects[:args.speed_objects])
    out = {'objects': [o for o, _ in objects[:args.speed_objects]], 'workers': args.workers, 'rows': []}
    for profile in args.profiles:
        cfg = VerifierConfig.from_profile(profile)
        for name, (hand, by_obj) in sets.items():
            for source in ('mesh', 'cloud'):
                n = passed = 0
                cpu1 = wall1 = wallp = 0.0
                for oname, mesh in objects[:args.speed_objects]:
                    grasps = by_obj.get(oname, [])
                    if not grasps:
                        continue
                    obj = make_object(mesh, name=oname) if source == 'mesh' else make_object(cloud_of(mesh))
                    ok, c1, w1 = verdicts(hand, obj, grasps, cfg, 1)
                    _, _, wp = verdicts(hand, obj, grasps, cfg, args.workers)
                    n += len(grasps)
                    passed += sum(ok)
                    cpu1 += c1
                    wall1 += w1
                    wallp += wp
                row = {'profile': profile, 'hand': name, 'object': source, 'grasps': n, 'passed': passed,
                       'cpu_s_per_grasp': cpu1 / n, 'grasps_per_s_per_core': n / cpu1,
                       'wall_grasps_per_s_1_worker': n / wall1,
                       f'wall_grasps_per_s_{args.workers}_workers': n / wallp}
                out['rows'].append(row)
                print('  ' + json.dumps(row), flush=True)
    return out


def run_calibration(args, objects) -> dict:
    """Built grasps of boxes (4 and 5 cm, four approach directions) per hand: how many pass in each profile."""
    hands = list(args.hands) + vendor_hands(args)
    rows = []
    for name in hands:
        hand = load_hand(hand_path(name))
        for edge in (0.04, 0.05):
            box = make_object(trimesh.creation.box(extents=(edge,) * 3))
            builder = GraspBuilder(hand, box)
            grasps = [g for g in (builder.build(d) for d in DIRECTIONS[[0, 1, 2, 3]]) if g is not None]
            scores = [builder.contact_score(g) for g in grasps]
            builder.close()
            row = {'hand': name, 'box_cm': edge * 100, 'built': len(grasps), 'fingers_touching': scores}
            for profile in args.profiles:
                ok, _, _ = verdicts(hand, box, grasps, VerifierConfig.from_profile(profile), 1)
                row[profile] = int(sum(ok))
            rows.append(row)
            print('  ' + json.dumps(row), flush=True)
    return {'rows': rows}


def _pct(x) -> str:
    return '-' if x is None else f'{100 * x:.1f} %'


def report(path: Path) -> str:
    """Markdown tables from the result file."""
    parts = (read_result(path, 'verifier') or {}).get('parts', {})
    lines = []
    d = parts.get('speed')
    if d:
        w, m = d['workers'], d['run']['machine']
        load = m['load_average'][0] if isinstance(m['load_average'], list) else m['load_average']
        lines += [f'### Speed ({len(d["objects"])} objects, {d["run"]["date"]}, load average at start {load} on '
                  f'{m["logical_cores"]} cores)', '',
                  f'| profile | hand | object | grasps (passed) | CPU s / grasp | grasps/s per core | '
                  f'wall grasps/s, 1 worker | wall grasps/s, {w} workers |', '|---|---|---|---|---|---|---|---|']
        for r in d['rows']:
            lines.append(f'| {r["profile"]} | {r["hand"]} | {r["object"]} | {r["grasps"]} ({r["passed"]}) | '
                         f'{r["cpu_s_per_grasp"]:.3f} | {r["grasps_per_s_per_core"]:.1f} | '
                         f'{r["wall_grasps_per_s_1_worker"]:.1f} | {r[f"wall_grasps_per_s_{w}_workers"]:.1f} |')
        lines.append('')
    d = parts.get('agreement')
    if d:
        for profile, res in d['profiles'].items():
            shapes = list(res['all'])
            lines += [f'### Point cloud vs mesh verdicts, `{profile}` profile ({len(d["objects"])} pybullet_data '
                      f'objects, {d["cloud_points"]}-point surface clouds)', '',
                      '| collision shape | agreement ± 1 s.e. (grasps) | mesh passes | cloud passes | false pass | '
                      'false fail | build s | verification CPU s |', '|---|---|---|---|---|---|---|---|']
            for sname in shapes:
                a = res['all'][sname]
                b = d['build_seconds'][sname]
                se = 100 * (a['agree'] * (1 - a['agree']) / a['n']) ** 0.5 if a['n'] else 0.0
                cpu = '-' if a.get('cpu_s') is None else f'{a["cpu_s"]:.0f}'
                lines.append(f'| {sname} | {_pct(a["agree"])} ± {se:.1f} ({a["n"]}) | {a["ref_pass"]} | {a["pass"]} | '
                             f'{a["false_pass"]} | {a["false_fail"]} | {b:.2f} | {cpu} |')
            fl = res['noise_floor_dt_1_240']
            lines += ['', f'Same mesh, 1/240 s physics steps instead of 2 x 5 ms (the protocol\'s own noise floor): '
                          f'{_pct(fl["agree"])} of {fl["n"]} verdicts agree.', '',
                      '| hand | ' + ' | '.join(shapes) + ' |', '|---' * (len(shapes) + 1) + '|']
            for hand, per in res['per_hand'].items():
                lines.append(f'| {hand} | ' + ' | '.join(_pct(per[s_]['agree']) for s_ in shapes) + ' |')
            lines.append('')
    d = parts.get('simplify')
    if d:
        for profile, res in d['profiles'].items():
            lines += [f'### Default settings vs variants, `{profile}` profile ({len(d["objects"])} objects, all hands)',
                      '', '| variant | agreement with the default | default passes | variant passes | '
                      'CPU time variant / default |', '|---|---|---|---|---|']
            for k, a in res.items():
                ratio = '-' if a.get('cpu_ratio') is None else f'{a["cpu_ratio"]:.2f}'
                lines.append(f'| {k} | {_pct(a["agree"])} ({a["n"]}) | {a["pass"]} | {a["ref_pass"]} | {ratio} |')
            lines.append('')
    d = parts.get('calibration')
    if d:
        lines += ['### Built box grasps (four approach directions) that pass', '',
                  '| hand | box | fingers touching when built | paper | robust |', '|---|---|---|---|---|']
        for r in d['rows']:
            lines.append(f'| {r["hand"]} | {r["box_cm"]:.0f} cm | {r["fingers_touching"]} | '
                         f'{r.get("paper", "-")}/{r["built"]} | {r.get("robust", "-")}/{r["built"]} |')
        lines.append('')
    return '\n'.join(lines)


def vendor_hands(args) -> list[str]:
    """The vendor-derived hands of ../shared/hands that exist here, unless --no-vendor."""
    return [] if args.no_vendor else [h for h in VENDOR if hand_path(h) is not None]


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('what', choices=('grasps', *PARTS, 'all', 'report'))
    p.add_argument('--objects', type=int, default=20)
    p.add_argument('--speed-objects', type=int, default=5)
    p.add_argument('--hands', nargs='+', default=list(EMBEDDED_HANDS))
    p.add_argument('--no-vendor', action='store_true', help='leave out the vendor hands of ../shared/hands')
    p.add_argument('--profiles', nargs='+', default=['paper', 'robust'])
    p.add_argument('--workers', type=int, default=2)
    p.add_argument('--shapes', nargs='+', default=None,
                   help='agreement: cloud shapes to measure (default all + clusters@noise1mm); a run on the same '
                        'objects keeps the other profiles of the part')
    p.add_argument('--rebuild', action='store_true', help='rebuild cached grasp sets')
    p.add_argument('--out', default=str(result_path('verifier')))
    args = p.parse_args(argv)
    out = Path(args.out)
    if args.what == 'report':
        print(report(out))
        return 0
    run = Run('verifier')
    objects = pybullet_objects(args.objects)
    if args.what == 'grasps':
        load_or_build_grasps(list(args.hands) + vendor_hands(args), objects, args.rebuild)
        return 0
    todo = list(PARTS) if args.what == 'all' else [args.what]
    for what in todo:
        t0 = time.perf_counter()
        result = {'agreement': run_agreement, 'simplify': run_simplify, 'speed': run_speed,
                  'calibration': run_calibration}[what](args, objects)
        VERIFIERS.close()
        result['run'] = {**run.header(), 'seconds': time.perf_counter() - t0}
        previous = read_result(out, 'verifier') or {}
        parts = previous.get('parts', {})
        if what == 'agreement':
            result = merge_agreement(parts.get('agreement'), result)
            # per-grasp records (why verdicts differ) go to a side file of the work folder
            WORK.mkdir(parents=True, exist_ok=True)
            (WORK / 'agreement.grasps.json').write_text(json.dumps(result.pop('grasps')) + '\n')
            (WORK / 'agreement.partial.json').unlink(missing_ok=True)
        parts[what] = result
        write_result(out, run.record({'parts': {k: parts[k] for k in PARTS if k in parts}}))
        print(f'{what}: wrote {out} in {time.perf_counter() - t0:.0f} s', flush=True)
    return 0


if __name__ == '__main__':
    sys.exit(main())
