"""`unimorph-grasp plan`: grasps for a hand URDF and an object file without ROS, written as GRASPS.json (the file
`unimorph-grasp verify` reads), progress on stderr."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .hand_args import add_mesh_path, hand_from_args


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('plan', help='plan verified grasps of a hand on a mesh or point-cloud object (no ROS)')
    p.add_argument('--urdf', required=True, help='hand URDF file')
    p.add_argument('--object', required=True, metavar='MESH_OR_CLOUD',
                   help='object mesh (.obj/.stl/.ply ...) or point cloud (.npy/.npz/.xyz/.txt/.csv/.pcd, .ply cloud)')
    p.add_argument('--planner', default='optimization',
                   help='planner name: optimization (the node default, measured best) or diffusion')
    p.add_argument('--checkpoint', default=None, help='diffusion weights (default: the hand\'s specialized checkpoint '
                                                      'in --checkpoint-dir where one is sound, else the shipped one)')
    p.add_argument('--checkpoint-dir', default=None, help='specialized checkpoints by hand hash (default '
                   '$UNIMORPH_SPECIALIZED_DIR or ~/.local/share/unimorph_grasp_ros/specialized; `specialize`)')
    p.add_argument('--num-samples', type=int, default=64, help='candidates proposed')
    p.add_argument('--num-grasps', type=int, default=5, help='verified grasps wanted')
    p.add_argument('--refine-steps', type=int, default=None,
                   help='diffusion: grasp-energy refinement steps after sampling (default: the planner default)')
    p.add_argument('--guidance', type=float, default=None,
                   help='diffusion: physics guidance during sampling (default: 1000 without refinement, else 0)')
    p.add_argument('--no-verify', action='store_true', help='skip the pybullet check (ranked proposals only)')
    p.add_argument('--profile', choices=('robust', 'paper'), default='robust', help='verifier profile')
    p.add_argument('--points', type=int, default=2048, help='surface points sampled from a mesh object')
    p.add_argument('--scale', type=float, default=1.0, help='multiply object coordinates (e.g. 0.001 for mm)')
    p.add_argument('--workers', type=int, default=1, help='verifier processes')
    p.add_argument('--seed', type=int, default=0)
    p.add_argument('--out', required=True, metavar='GRASPS.json')
    p.add_argument('--png', metavar='DIR', help='write a two-view PNG of each returned grasp into DIR')
    add_mesh_path(p)
    p.set_defaults(func=run)


def _log(msg: str) -> None:
    print(f'[plan] {msg}', file=sys.stderr, flush=True)


def object_cloud(obj, points: int, seed: int):
    """(N, 3) points the planner sees: the cloud itself for a cloud object, else a seeded surface sample of the
    mesh (what a depth camera all around the object would give)."""
    import numpy as np
    import trimesh
    if obj.points is not None:
        return np.asarray(obj.points, dtype=float)
    pts, _ = trimesh.sample.sample_surface(obj.display_mesh(), points, seed=seed)
    return np.asarray(pts, dtype=float)


def _hand_weights(args: argparse.Namespace):
    """The hand's specialized checkpoint where the folder has a sound one for this setting, else the base weights;
    says which on stderr."""
    from ..specialization.registry import default_folder, description_sha1, weights_for_hand

    folder = Path(args.checkpoint_dir) if args.checkpoint_dir else default_folder()
    setting = 'pure' if args.refine_steps == 0 else 'node'
    path, message = weights_for_hand(folder, description_sha1(Path(args.urdf).read_text()), setting=setting)
    _log(message)
    return path


def run(args: argparse.Namespace) -> int:
    from ..physics import GraspCandidate, Verifier, VerifierConfig, make_object
    from ..physics.grasps_io import candidate_to_dict
    from ..planning import make_planner, plan

    hand = hand_from_args(args)
    if hand is None:
        return 2
    kwargs = {}
    if args.planner == 'diffusion':
        kwargs['checkpoint'] = args.checkpoint or _hand_weights(args)
        if args.refine_steps is not None:
            kwargs['refine_steps'] = args.refine_steps
        if args.guidance is not None:
            kwargs['guidance'] = args.guidance
    try:
        obj = make_object(args.object, scale=args.scale)
        cloud = object_cloud(obj, args.points, args.seed)
        planner = make_planner(args.planner, **kwargs)
    except (OSError, ValueError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    _log(f'hand {hand.name} ({len(hand.dof_names)} DoF), object {args.object} ({len(cloud)} points), '
         f'planner {args.planner}')
    t0 = time.perf_counter()
    verifier = None
    if not args.no_verify:
        _log(f'verifier: {args.profile} profile, {obj.source} object, {obj.shape} collision shape')
        verifier = Verifier(hand, obj, VerifierConfig.from_profile(args.profile), workers=args.workers)
    try:
        result = plan(planner, hand, cloud, args.num_grasps, args.num_samples, verify=verifier is not None,
                      verifier=verifier, seed=args.seed)
    finally:
        if verifier is not None:
            verifier.close()
    _log(f'{result.num_candidates} candidates in {result.time_sampling:.2f} s; '
         + (f'{result.num_verified} verified in {result.time_verification:.2f} s' if verifier else 'not verified'))
    grasps = []
    for g in result.grasps:
        d = candidate_to_dict(hand, GraspCandidate(g.position, g.quaternion, g.joints))
        d.update({'score': g.score, 'verified': g.verified, 'verifier_profile': g.verifier_profile,
                  'displacement': g.displacement if g.verified else None,
                  'pre_grasp': {n: float(v) for n, v in zip(hand.joint_names, g.pre_grasp)}})
        grasps.append(d)
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({'hand': hand.name, 'object': str(args.object), 'planner': args.planner,
                               'seed': args.seed, 'num_candidates': result.num_candidates,
                               'grasps': grasps}, indent=1) + '\n')
    _log(f'wrote {len(grasps)} grasps to {out} ({time.perf_counter() - t0:.1f} s)')
    if args.png and grasps:
        from ..physics.render_grasp import render_grasp
        for i, g in enumerate(result.grasps):
            path = render_grasp(hand, obj, GraspCandidate(g.position, g.quaternion, g.joints),
                                Path(args.png) / f'grasp_{i:03d}.png')
            _log(f'wrote {path}')
    return 0 if grasps or args.no_verify else 1
