#!/usr/bin/env python3
"""Single view or full cloud: the classifier (clouds.viewpoint.classify_view) on both kinds (docs/scenes.md).

- Camera views: the scenes benchmark's (bench_scenes.py) table scenes, every (hand, object): the camera's cloud after
  the node's preprocessing (table removal, 3 mm voxels), classified as the library sees it (no frame name: the
  origin must pass the sensor test) and in the camera's optical frame. All must be single views.
- Full clouds: 2048 points all round each test object, scaled to each hand, with the frame origin at the centre,
  on the base, 5 and 10 mm below it, at the bounding box's lower corner and 2 cm below the base; and the scenes
  benchmark's full clouds (the true mesh sampled, in the camera frame). All must be full.
Each row also says what the share-of-visible-points test alone (the rule before the sensor test) would have said.

  source scripts/env.sh && python benchmarks/bench_single_view.py [--hands ...] [--objects N] [--out FILE]
  python benchmarks/bench_single_view.py --hands barrett_like --objects 1 --out /tmp/single_view.json   # smoke
Results: benchmarks/results/single_view.json.
"""

from __future__ import annotations

import argparse
import json
import time
from collections import Counter

import numpy as np
from bench_scenes import OBJECTS

from unimorph_grasp_ros.clouds.preprocess import CloudConfig, preprocess
from unimorph_grasp_ros.clouds.viewpoint import SINGLE_VIEW_FRACTION, single_view_fraction
from unimorph_grasp_ros.grasp_service.scene_input import SceneSettings, view_of
from unimorph_grasp_ros.morphology import EMBEDDED_GRIPPERS, EMBEDDED_HANDS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics.camera import render_table_scene
from unimorph_grasp_ros.synthesis.catalog import object_scale, scaled_mesh
from unimorph_grasp_ros.synthesis.handinfo import hand_info
from unimorph_harness.bench import Run, result_path, write_result

CAMERA_FRAME = 'camera_depth_optical_frame'


def origins(points: np.ndarray) -> dict[str, np.ndarray]:
    lo, hi = points.min(0), points.max(0)
    mid = 0.5 * (lo[:2] + hi[:2])
    return {'centre': points.mean(0), 'base': np.array([*mid, lo[2]]), 'base -5 mm': np.array([*mid, lo[2] - 0.005]),
            'base -10 mm': np.array([*mid, lo[2] - 0.01]), 'corner': lo.copy(),
            '2 cm outside': np.array([*mid, lo[2] - 0.02])}


def row(kind: str, hand: str, oid: str, where: str, points: np.ndarray, frame_id: str = '') -> dict:
    v = view_of(points, SceneSettings(), frame_id=frame_id)
    fraction = single_view_fraction(points, np.zeros(3))
    return {'kind': kind, 'hand': hand, 'object': oid, 'origin': where, 'frame_id': frame_id, 'single': v.single,
            'reason': v.reason, 'fraction': round(fraction, 3),
            'fraction_rule_single': bool(fraction >= SINGLE_VIEW_FRACTION)}


def run(hands: list[str], objects: list[str]) -> list[dict]:
    rows = []
    prep = CloudConfig(remove_table=True, voxel_size=0.003)
    for hand in hands:
        size = hand_info(load_hand(embedded_hands_dir() / f'{hand}.urdf')).object_size()
        for oid in objects:
            k = OBJECTS.index(oid)  # the scenes benchmark's view of this object
            mesh = scaled_mesh(oid, object_scale(oid, size))
            view = render_table_scene(mesh, distance=0.5, elevation=np.radians(45), azimuth=0.7 * k, seed=k)
            seen = preprocess(view.points, prep, seed=k + 1).points
            rows += [row('camera view', hand, oid, 'camera', seen), row('camera view', hand, oid, 'camera', seen,
                                                                        CAMERA_FRAME)]
            rows.append(row('full cloud', hand, oid, 'camera 50 cm away', view.mesh.sample(2048, seed=k)))
            pts = mesh.sample(2048, seed=k)
            rows += [row('full cloud', hand, oid, where, pts - o) for where, o in origins(pts).items()]
    return rows


def summarize(rows: list[dict]) -> dict:
    out = {}
    for kind, want in (('camera view', True), ('full cloud', False)):
        sel = [r for r in rows if r['kind'] == kind]
        out[kind] = {'cases': len(sel), 'right': sum(r['single'] == want for r in sel),
                     'right_by_fraction_rule_alone': sum(r['fraction_rule_single'] == want for r in sel),
                     'fraction_min': min(r['fraction'] for r in sel), 'fraction_max': max(r['fraction'] for r in sel),
                     'wrong_by_fraction_rule_alone': dict(Counter(r['origin'] for r in sel
                                                                  if r['fraction_rule_single'] != want))}
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--hands', nargs='+', default=[*EMBEDDED_HANDS, *EMBEDDED_GRIPPERS])
    ap.add_argument('--objects', type=int, default=len(OBJECTS))
    ap.add_argument('--out', default=str(result_path('single_view')))
    args = ap.parse_args()
    started = Run('single_view')
    t0 = time.monotonic()
    rows = run(args.hands, list(OBJECTS[:args.objects]))
    summary = summarize(rows)
    for kind, s in summary.items():
        print(f'{kind:12} {s["right"]}/{s["cases"]} right (fraction rule alone: {s["right_by_fraction_rule_alone"]}); '
              f'visible share {s["fraction_min"]:.2f} .. {s["fraction_max"]:.2f}; the fraction rule alone was wrong '
              f'for: {s["wrong_by_fraction_rule_alone"] or "none"}')
    wrong = [r for r in rows if r['single'] != (r['kind'] == 'camera view')]
    for r in wrong:
        print('WRONG', json.dumps(r))
    result = {'args': vars(args), 'seconds': round(time.monotonic() - t0, 1), 'summary': summary, 'rows': rows}
    write_result(args.out, started.record(result), indent=None)
    print(f'wrote {args.out} ({result["seconds"]} s)')


if __name__ == '__main__':
    main()
