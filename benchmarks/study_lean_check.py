#!/usr/bin/env python3
"""Does holding the mirror completion alone predict holding the real object? (docs/scenes.md, lean check)

For each (hand, test object) table scene of bench_scenes: one single-view request with the lean check off (the
verifier's shape is the mirror completion + the occluded volume), then every returned grasp is verified again on
the mirror completion alone and on the true mesh. Prints P(true mesh | holds the mirror) against P(true mesh | does
not): the evidence for making a grasp hold both guesses of the hidden side.

  source scripts/env.sh && python benchmarks/study_lean_check.py [--hands barrett_like shadow_like two_finger_like]
"""

from __future__ import annotations

import argparse

import numpy as np
from bench_scenes import OBJECTS, _plan

from unimorph_grasp_ros.clouds.preprocess import CloudConfig, preprocess
from unimorph_grasp_ros.grasp_service import GraspService, HandOptions, Settings
from unimorph_grasp_ros.grasp_service.scene_input import SceneRequest, SceneSettings, resolve_scene, scene_cloud
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.physics.camera import render_table_scene
from unimorph_grasp_ros.planning import make_planner
from unimorph_grasp_ros.synthesis.catalog import object_scale, scaled_mesh
from unimorph_grasp_ros.synthesis.handinfo import hand_info


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hands', nargs='+', default=['barrett_like', 'shadow_like', 'two_finger_like'])
    ap.add_argument('--grasps', type=int, default=4)
    args = ap.parse_args()
    scene_settings = SceneSettings(lean_check=False)
    settings = Settings(verifier_workers=2, timeout=60, max_rounds=3, verifier_profile='paper',
                        num_grasps=args.grasps, num_samples=16, cloud=CloudConfig(remove_table=True, voxel_size=0.003),
                        scene=scene_settings)
    svc = GraspService(make_planner)
    pairs = []
    try:
        for name in args.hands:
            urdf = embedded_hands_dir() / f'{name}.urdf'
            svc.set_description(urdf.read_text(), HandOptions())
            hand = load_hand(urdf)
            size = hand_info(hand).object_size()
            for k, oid in enumerate(OBJECTS):
                view = render_table_scene(scaled_mesh(oid, object_scale(oid, size)), distance=0.5,
                                          elevation=np.radians(45), azimuth=0.7 * k, seed=k)
                grasps = [e.grasp for e in _plan(svc, settings, cloud=view.points, seed=k + 1).grasps]
                if not grasps:
                    continue
                cleaned = preprocess(view.points, settings.cloud, seed=k + 1)
                scene = resolve_scene(SceneRequest(), scene_settings, cleaned.stats.get('table_plane'))
                plane = scene.support_plane.coefficients
                mirror = scene_cloud(view.points, None, cleaned.points, scene, SceneSettings(completion='mirror'))
                cands = [GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps]
                verdicts = {}
                for shape, obj in (('mirror', make_object(mirror.object_points).on_plane(plane)),
                                   ('true', make_object(view.mesh).on_plane(view.table_plane))):
                    with Verifier(hand, obj, VerifierConfig.paper()) as v:
                        verdicts[shape] = [r.success for r in v.verify(cands)]
                pairs += list(zip(verdicts['mirror'], verdicts['true']))
                print(name, oid, verdicts, flush=True)
    finally:
        svc.close()
    r = np.array(pairs, dtype=bool).reshape(-1, 2)
    held = r[:, 0]
    print(f'{len(r)} grasps verified on mirror + shadow; {r[:, 1].mean():.0%} hold the true mesh; '
          f'{held.sum()} also hold the mirror alone: {r[held, 1].mean():.0%} of those hold the true mesh, '
          f'{r[~held, 1].mean():.0%} of the others')


if __name__ == '__main__':
    main()
