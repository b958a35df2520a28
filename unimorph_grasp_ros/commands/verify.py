"""`unimorph-grasp verify`: check grasps of a hand on an object in the pybullet simulation (docs/verifier.md)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .hand_args import add_mesh_path, hand_from_args


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('verify', help='simulate grasps (GRASPS.json) of a hand on a mesh or point-cloud object')
    p.add_argument('--urdf', required=True, help='hand URDF file')
    p.add_argument('--object', required=True, metavar='MESH_OR_CLOUD',
                   help='object mesh (.obj/.stl/.ply ...) or point cloud (.npy/.npz/.xyz/.txt/.csv/.pcd, .ply cloud)')
    p.add_argument('--grasps', required=True, metavar='GRASPS.json', help='grasps in the object frame (see docs)')
    p.add_argument('--profile', choices=('paper', 'robust'), default='robust',
                   help='paper: the reference protocol (tables); robust: friction 1, weight-size forces, '
                        'wrist perturbations (default)')
    p.add_argument('--shape', help='collision shape: convex_parts|hull for meshes, '
                                   'hull|clusters|reconstruct|spheres for clouds (default: per source)')
    p.add_argument('--scale', type=float, default=1.0, help='multiply object coordinates (e.g. 0.001 for mm)')
    p.add_argument('--mass', type=float, help='object mass in kg (default: density x volume)')
    p.add_argument('--workers', type=int, default=1, help='simulation processes')
    p.add_argument('--stop-after', type=int, help='stop once this many grasps passed')
    p.add_argument('--json', action='store_true', help='print one JSON result object per grasp, one per line')
    p.add_argument('--png', metavar='DIR', help='write a two-view PNG of each verified grasp into DIR')
    add_mesh_path(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..physics import Verifier, VerifierConfig, make_object
    from ..physics.grasps_io import load_grasps

    hand = hand_from_args(args)
    if hand is None:
        return 2
    try:
        obj = make_object(args.object, shape=args.shape, mass=args.mass, scale=args.scale)
        grasps = load_grasps(hand, args.grasps)
    except (OSError, ValueError, KeyError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    config = VerifierConfig.from_profile(args.profile)
    t0 = time.perf_counter()
    with Verifier(hand, obj, config, workers=args.workers) as verifier:
        results = verifier.verify(grasps, stop_after=args.stop_after)
    elapsed = time.perf_counter() - t0
    for r in results:
        if args.json:
            print(json.dumps(r.to_dict()))
        else:
            disp = '-' if r.displacement is None else f'{r.displacement * 100:.2f} cm'
            print(f'{r.index:>4} {r.status:11} displacement {disp:>9}  quality {r.quality:.2f}  '
                  f'contacts {r.contacts:>2} ({len(r.contact_links)} links)  {r.reason}')
    passed = sum(r.success for r in results)
    print(f'{passed}/{len(results)} passed ({config.profile} profile, object {obj.name}: {obj.source}, '
          f'{obj.shape} collision, {obj.mass(config.object_density, config.object_mass) * 1000:.0f} g) '
          f'in {elapsed:.1f} s', file=sys.stderr)
    if args.png:
        from ..physics.render_grasp import render_grasp

        out = Path(args.png)
        for g, r in zip(grasps, results):
            if r.success:
                path = render_grasp(hand, obj, g, out / f'grasp_{r.index:03d}.png', r)
                print(f'wrote {path}', file=sys.stderr)
    return 0
