#!/usr/bin/env python3
"""Table scenes seen by one camera, and the grippers' verification rate (docs/scenes.md).

For each (hand, test object): the object, scaled to the hand, stands on a table; the simulated camera
(physics.camera, 320 x 240, depth noise) sees it from 50 cm, 45 degrees up, a seeded azimuth. Two requests go
through the node's core (grasp_service.GraspService, the code the node runs, without DDS):
- single view: the camera's whole cloud (table pixels included) with `remove_table`: the table becomes the support
  plane, normals face the camera, the hidden side is mirrored in (or not: --completion none);
- full cloud: 2048 points all round the true mesh, the table given as the request's support plane.
Every returned grasp is then checked for hand collision points below the table and verified again on the true
mesh standing on the table (same profile): how often a grasp verified on what the planner saw holds the real object.
Gripper rate: for parallel_jaw_like, the share of the optimization planner's proposals (full clouds) that pass the
paper profile.

  source scripts/env.sh && nice -n 10 python benchmarks/bench_scenes.py [--hands ...] [--objects 10]
      [--completion mirror none ...] [--skip-gripper | --skip-scenes] [--out FILE]
  python benchmarks/bench_scenes.py --hands parallel_jaw_like --objects 1 --grasps 1 --samples 4 --rounds 1 \
      --skip-gripper --out /tmp/scenes.json                                    # smoke
Results: benchmarks/results/scenes.json; with --skip-gripper (--skip-scenes) the file's gripper (scenes) entries
stay, with the command, date and machine of the run that measured them (`gripper_run`, `scenes_run`).
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings
from unimorph_grasp_ros.grasp_service.scene_input import COMPLETION_MODES, SceneSettings
from unimorph_grasp_ros.morphology import EMBEDDED_GRIPPERS, EMBEDDED_HANDS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.physics.camera import render_table_scene
from unimorph_grasp_ros.physics.shapes import sim_object
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.planning.scene import SupportPlane, hand_points
from unimorph_grasp_ros.synthesis.catalog import object_scale, scaled_mesh
from unimorph_grasp_ros.synthesis.handinfo import hand_info
from unimorph_harness.bench import Run, read_result, result_path, write_result

OBJECTS = ('ru_008', 'ru_045', 'ru_101', 'ru_163', 'ru_226', 'box_04', 'box_16', 'cyl_10', 'cyl_22', 'cap_07')


def _plan(svc: GraspService, settings: Settings, **request):
    job = svc.begin()
    with job:
        return svc.plan(job, GraspRequest(**request), settings)


def _check(hand, out, view, profile: str) -> dict:
    """Returned grasps: how many cross the table, how many hold the true mesh on the table."""
    grasps = [e.grasp for e in out.grasps]
    row = {'status': out.status.name, 'returned': len(grasps), 'seconds': out.time_total, 'crossing': 0,
           'deepest_mm': 0.0, 'true_success': 0, 'rounds': out.rounds, 'message': out.message}
    if not grasps:
        return row
    plane = SupportPlane.from_coefficients(view.table_plane)
    pts = hand_points(hand, np.stack([g.position for g in grasps]), np.stack([g.quaternion for g in grasps]),
                      np.stack([g.joints for g in grasps]))
    low = plane.signed_distance(pts).min(1)
    row['crossing'] = int((low < -plane.tolerance).sum())
    row['deepest_mm'] = float(max(0.0, -low.min()) * 1000)
    true = make_object(view.mesh).on_plane(view.table_plane)
    with Verifier(hand, true, VerifierConfig.from_profile(profile)) as v:
        res = v.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps])
    row['true_success'] = int(sum(r.success for r in res))
    # why each grasp that passed on what the planner saw fails on the real object: a start inside the real (unseen)
    # back ('penetrating', with the depth) or the object slipping out ('failed', with the phase)
    row['true_failures'] = [f'{r.status}: {r.reason}' for r in res if not r.success]
    return row


def table_scenes(hands: list[str], objects: list[str], args) -> list[dict]:
    rows = []
    svc = GraspService(make_planner)
    base = dict(verifier_workers=args.workers, timeout=args.timeout, max_rounds=args.rounds,
                verifier_profile=args.profile, num_grasps=args.grasps, num_samples=args.samples)
    singles = {mode: Settings(**base, cloud=CloudConfig(remove_table=True, voxel_size=0.003),
                              scene=SceneSettings(completion=mode, shadow_depth=args.shadow_depth,
                                                  shadow_bound=args.shadow_bound, mirror_frame=args.mirror_frame,
                                                  lean_check=not args.no_lean_check))
               for mode in args.completion}
    full = Settings(**base, cloud=CloudConfig(voxel_size=0.003))
    try:
        for hand_name in hands:
            st = svc.set_description((embedded_hands_dir() / f'{hand_name}.urdf').read_text(), HandOptions())
            assert st.loaded, st.error
            hand = load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
            size = hand_info(hand).object_size()
            for oid in objects:
                k = OBJECTS.index(oid)  # the view and seeds of an object do not depend on which others run
                mesh = scaled_mesh(oid, object_scale(oid, size))
                view = render_table_scene(mesh, distance=0.5, elevation=np.radians(45), azimuth=0.7 * k, seed=k)
                by_mode = {mode: _check(hand, _plan(svc, single, cloud=view.points, seed=k + 1), view, args.profile)
                           for mode, single in singles.items()}
                fc = _plan(svc, full, cloud=view.mesh.sample(2048, seed=k), seed=k + 1,
                           support_plane=tuple(view.table_plane))
                row = {'hand': hand_name, 'object': oid, 'single': by_mode[args.completion[0]],
                       'full': _check(hand, fc, view, args.profile), 'object_points': int(view.object_mask.sum())}
                if len(by_mode) > 1:
                    row['single_by_completion'] = by_mode
                rows.append(row)
                print(json.dumps({k2: v for k2, v in row.items()}, default=str)[:400], flush=True)
    finally:
        svc.close()
    return rows


def gripper_rate(objects: list[str], samples: int, name: str = 'parallel_jaw_like', antipodal: bool = True) -> dict:
    """Share of the optimization planner's proposals (full clouds) that pass the paper profile, for one gripper;
    `antipodal=False` measures the random starts the two-finger hands had before (synthesis.antipodal)."""
    from unimorph_grasp_ros.synthesis.optimizer import OptimizerConfig

    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    planner = make_planner('optimization')
    planner.config = OptimizerConfig(antipodal=antipodal)
    size = hand_info(hand).object_size()
    out = {'proposed': 0, 'verified': 0, 'plausible_proposed': 0, 'plausible_verified': 0, 'per_object': {}}
    for k, oid in enumerate(objects):
        mesh = scaled_mesh(oid, object_scale(oid, size))
        pts = np.asarray(mesh.sample(2048, seed=k))
        cands = planner.propose(hand, pts, samples, k + 1)
        with Verifier(hand, make_object(mesh), VerifierConfig.paper()) as v:
            res = v.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in cands])
        ok = [r.success for r in res]
        plaus = [bool(g.metrics.get('plausible')) for g in cands]
        out['proposed'] += len(ok)
        out['verified'] += sum(ok)
        out['plausible_proposed'] += sum(plaus)
        out['plausible_verified'] += sum(o for o, p in zip(ok, plaus) if p)
        out['per_object'][oid] = [int(sum(ok)), len(ok)]
        print(name, 'antipodal' if antipodal else 'random starts', oid, sum(ok), '/', len(ok), flush=True)
    return out


def summarize(rows: list[dict], mode: str | None = None) -> dict:
    """Per hand and 'all': single view (the first --completion, or `mode`) against full clouds."""
    def pick(r, key):
        return r['single_by_completion'][mode] if key == 'single' and mode is not None else r[key]

    def agg(sel, key):
        checks = [pick(r, key) for r in sel]
        ret = sum(c['returned'] for c in checks)
        return {'cases': len(sel), 'returned': ret, 'crossing': sum(c['crossing'] for c in checks),
                'true_success': sum(c['true_success'] for c in checks),
                'true_rate': (sum(c['true_success'] for c in checks) / ret) if ret else None,
                'seconds_median': float(np.median([c['seconds'] for c in checks])) if sel else None,
                'seconds_mean': float(np.mean([c['seconds'] for c in checks])) if sel else None}
    out = {}
    for hand in sorted({r['hand'] for r in rows}) + ['all']:
        sel = [r for r in rows if hand in ('all', r['hand'])]
        s, f = agg(sel, 'single'), agg(sel, 'full')
        ratio = (s['true_rate'] / f['true_rate']) if s['true_rate'] is not None and f['true_rate'] else None
        out[hand] = {'single': s, 'full': f, 'success_ratio': ratio,
                     'latency_ratio': s['seconds_mean'] / f['seconds_mean'] if f['seconds_mean'] else None}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--hands', nargs='+', default=[*EMBEDDED_HANDS, *EMBEDDED_GRIPPERS])
    ap.add_argument('--objects', type=int, default=len(OBJECTS))
    ap.add_argument('--object-ids', nargs='+', choices=OBJECTS,
                    help='these test objects instead of the first --objects (same views as in the full run)')
    ap.add_argument('--shadow-bound', default=SceneSettings().shadow_bound, choices=('ray', 'back'))
    ap.add_argument('--shadow-depth', type=float, default=SceneSettings().shadow_depth,
                    help="shadow completions' depth cap, times the cloud's larger extent across the view")
    ap.add_argument('--mirror-frame', default=SceneSettings().mirror_frame, choices=('auto', 'view', 'upright'))
    ap.add_argument('--no-lean-check', action='store_true', help='verify single views on mirror + shadow only')
    ap.add_argument('--profile', default='paper')
    ap.add_argument('--grasps', type=int, default=4)
    ap.add_argument('--samples', type=int, default=16)
    ap.add_argument('--rounds', type=int, default=3)
    ap.add_argument('--timeout', type=float, default=60.0)
    ap.add_argument('--workers', type=int, default=2)
    ap.add_argument('--completion', nargs='+', default=[SceneSettings().completion], choices=COMPLETION_MODES,
                    help='single-view completion modes; several are compared on the same scenes (the first one '
                         'fills `single`, each one `by_completion`)')
    ap.add_argument('--gripper-samples', type=int, default=32)
    ap.add_argument('--skip-scenes', action='store_true')
    ap.add_argument('--skip-gripper', action='store_true', help='keep the gripper entry of --out as it is')
    ap.add_argument('--cloud-shape', default=sim_object.DEFAULT_CLOUD_SHAPE,
                    help="the verifier's collision shape of the clouds planned on (make_object, e.g. clusters:32)")
    ap.add_argument('--out', default=str(result_path('scenes')))
    args = ap.parse_args()
    run = Run('scenes')
    sim_object.DEFAULT_CLOUD_SHAPE = args.cloud_shape  # read by make_object when a request's object is built
    objects = list(args.object_ids or OBJECTS[:args.objects])
    t0 = time.monotonic()
    report: dict = {'args': vars(args), 'objects': objects}
    out = Path(args.out)
    previous = read_result(out, 'scenes') or {}
    if args.skip_gripper:
        if 'gripper' in previous:  # the gripper entry of the file stays, with the arguments it was measured with
            for key in ('gripper', 'grippers', 'gripper_args', 'gripper_run'):
                if key in previous:
                    report[key] = previous[key]
    else:
        report['grippers'] = {f'{name}/{"antipodal" if anti else "random"}': gripper_rate(objects, args.gripper_samples,
                                                                                          name, anti)
                              for name in EMBEDDED_GRIPPERS for anti in (True, False)}
        report['gripper'] = report['grippers']['parallel_jaw_like/antipodal']  # the target
        report['gripper_args'] = vars(args)
        report['gripper_run'] = run.header()
        for key, g in report['grippers'].items():
            print(f"{key}: {g['verified']}/{g['proposed']} proposals verified (paper)", flush=True)
    if args.skip_scenes:
        for key in ('rows', 'summary', 'by_completion', 'scenes_run'):  # the scenes of the file stay
            if key in previous:
                report[key] = previous[key]
    else:
        rows = table_scenes(args.hands, objects, args)
        report['rows'] = rows
        report['summary'] = summarize(rows)
        report['scenes_run'] = run.header()
        if len(args.completion) > 1:
            report['by_completion'] = {mode: summarize(rows, mode) for mode in args.completion}
        print(json.dumps(report.get('by_completion', report['summary']), indent=1))
    report['seconds'] = time.monotonic() - t0
    write_result(out, run.record(report))
    print(f'wrote {args.out} in {report["seconds"]:.0f} s')


if __name__ == '__main__':
    main()
