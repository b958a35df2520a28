"""`unimorph-grasp plan`: the node's request without ROS. The hand URDF and an object file go through the same
request path as a service call (grasp_service.GraspService: preprocessing, scene, planner or `auto`, the anytime
search verified in parts, ranking), with the node's parameter defaults; the node's result fields are printed and
the grasps written as GRASPS.json (the file `unimorph-grasp verify` reads)."""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

from .hand_args import add_mesh_path


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('plan', help='plan verified grasps of a hand on a mesh or point-cloud object, as the node '
                                    'does (no ROS)')
    p.add_argument('--urdf', required=True, help='hand URDF file')
    p.add_argument('--object', required=True, metavar='MESH_OR_CLOUD',
                   help='object mesh (.obj/.stl/.ply ...; a seeded surface sample is planned on) or point cloud '
                        '(.npy/.npz/.xyz/.txt/.csv/.pcd, .ply cloud), in the frame the grasps come back in')
    p.add_argument('--planner', default='auto', help='optimization, diffusion or auto (the node default)')
    p.add_argument('--checkpoint', default='', help='diffusion weights (default: the hand\'s specialized checkpoint '
                                                    'in --checkpoint-dir where one is sound, else the shipped one)')
    p.add_argument('--checkpoint-dir', default=None, help='specialized checkpoints by hand hash (default '
                   '$UNIMORPH_SPECIALIZED_DIR or ~/.local/share/unimorph_grasp_ros/specialized; `specialize`)')
    p.add_argument('--num-grasps', type=int, default=0, help='verified grasps wanted (0: the node default, 5)')
    p.add_argument('--num-samples', type=int, default=0, help='candidates per round (0: the node default, 64)')
    p.add_argument('--timeout', type=float, default=0.0, help='seconds for the whole request (0: the node default)')
    p.add_argument('--max-rounds', type=int, default=0, help='rounds at most (0: until enough passed or timeout)')
    p.add_argument('--refine-steps', type=int, default=None,
                   help='diffusion: grasp-energy refinement steps after sampling (default: the planner default)')
    p.add_argument('--guidance', type=float, default=None,
                   help='diffusion: physics guidance during sampling (default: 1000 without refinement, else 0)')
    p.add_argument('--no-verify', action='store_true', help='skip the pybullet check (ranked proposals only)')
    p.add_argument('--profile', choices=('robust', 'paper'), default='', help='verifier profile (default robust)')
    p.add_argument('--support-plane', type=float, nargs=4, metavar=('A', 'B', 'C', 'D'),
                   help='the table: a x + b y + c z + d = 0, (a, b, c) toward free space')
    p.add_argument('--approach-axis', type=float, nargs=3, metavar=('X', 'Y', 'Z'),
                   help='approach cone axis (hand toward object); with --approach-half-angle')
    p.add_argument('--approach-half-angle', type=float, default=0.0, help='approach cone half angle [rad]')
    p.add_argument('--single-view', choices=('auto', 'always', 'never'), default='',
                   help='is the cloud one sensor\'s view (default: auto, decided as the node does)')
    p.add_argument('--viewpoint', type=float, nargs=3, metavar=('X', 'Y', 'Z'), help='the sensor, if one view')
    p.add_argument('--points', type=int, default=2048, help='surface points sampled from a mesh object')
    p.add_argument('--scale', type=float, default=1.0, help='multiply object coordinates (e.g. 0.001 for mm)')
    p.add_argument('--workers', type=int, default=1, help='verifier processes')
    p.add_argument('--seed', type=int, default=0, help='random seed (0: the node default)')
    p.add_argument('--out', required=True, metavar='GRASPS.json')
    p.add_argument('--png', metavar='DIR', help='write a two-view PNG of each returned grasp into DIR')
    add_mesh_path(p)
    p.set_defaults(func=run)


def _log(msg: str) -> None:
    print(f'[plan] {msg}', file=sys.stderr, flush=True)


def object_cloud(path: str, obj, points: int, seed: int, scale: float):
    """(N, 3) points the request carries: a cloud file's points as they are (what a PointCloud2 of them holds),
    else a seeded surface sample of the mesh (what a depth camera all around the object would give)."""
    import numpy as np
    import trimesh

    from ..physics import is_cloud_file, load_points
    if is_cloud_file(path):
        return np.asarray(load_points(path), dtype=float) * scale
    pts, _ = trimesh.sample.sample_surface(obj.display_mesh(), points, seed=seed)
    return np.asarray(pts, dtype=float)


def request_of(args: argparse.Namespace, cloud):
    """The GraspRequest a service call with these options would carry."""
    from ..grasp_service import GraspRequest

    return GraspRequest(cloud=cloud, num_grasps=args.num_grasps, num_samples=args.num_samples, timeout=args.timeout,
                        seed=args.seed, verify=not args.no_verify, planner=args.planner,
                        verifier_profile=args.profile, support_plane=args.support_plane,
                        approach_axis=args.approach_axis, approach_half_angle=args.approach_half_angle,
                        viewpoint=args.viewpoint, single_view=args.single_view)


def planner_options(args: argparse.Namespace):
    from ..grasp_service.planners import PlannerOptions

    extra = {k: v for k, v in (('refine_steps', args.refine_steps), ('guidance', args.guidance)) if v is not None}
    return PlannerOptions(checkpoint=args.checkpoint, diffusion=extra)


def hand_weights(args: argparse.Namespace, options):
    """Where the hand's own weights are looked up (none when --checkpoint names the weights to use)."""
    from ..grasp_service.weights import SpecializedWeights
    from ..specialization.registry import default_folder

    if args.checkpoint:
        return None
    return SpecializedWeights(Path(args.checkpoint_dir) if args.checkpoint_dir else default_folder(),
                              options.specialized)


def run(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from ..grasp_service import GraspService, HandOptions, Settings
    from ..physics import make_object

    try:
        obj = make_object(args.object, scale=args.scale)
        cloud = object_cloud(args.object, obj, args.points, args.seed, args.scale)
        urdf = Path(args.urdf).read_text()
    except (OSError, ValueError) as exc:
        print(f'error: {exc}', file=sys.stderr)
        return 2
    options = planner_options(args)
    svc = GraspService(options.factory(), weights=hand_weights(args, options))
    try:
        status = svc.set_description(urdf, HandOptions(mesh_search_paths=(str(Path(args.urdf).resolve().parent),
                                                                          *args.mesh_path)))
        if not status.loaded:
            print(f'error: {args.urdf}: {status.error}', file=sys.stderr)
            return 2
        if status.weights and args.planner in ('auto', 'diffusion'):
            _log(status.weights)
        _log(f'hand {status.entry.hand.name} ({len(status.entry.hand.dof_names)} DoF), object {args.object} '
             f'({len(cloud)} points), planner {args.planner}')
        t0 = time.perf_counter()
        settings = replace(Settings(), verifier_workers=args.workers, max_rounds=args.max_rounds, hand_wait=0.0)
        job = svc.begin()
        with job:
            outcome = svc.plan(job, request_of(args, cloud), settings, feedback=_feedback)
    finally:
        svc.close()
    print_result(outcome)
    grasps = write_grasps(outcome, args, Path(args.out))
    _log(f'wrote {len(grasps)} grasps to {args.out} ({time.perf_counter() - t0:.1f} s)')
    if args.png and outcome.grasps:
        from ..physics import GraspCandidate
        from ..physics.render_grasp import render_grasp

        for i, e in enumerate(outcome.grasps):
            g = e.grasp
            path = render_grasp(outcome.entry.hand, obj, GraspCandidate(g.position, g.quaternion, g.joints),
                                Path(args.png) / f'grasp_{i:03d}.png')
            _log(f'wrote {path}')
    return 0 if outcome.status.name == 'SUCCESS' else 1


def _feedback(f) -> None:
    if f.stage in ('verifying',) and f.num_verified:
        _log(f'round {f.round}: {f.num_verified} verified of {f.num_checked} checked, {f.elapsed:.1f} s')


def print_result(o) -> None:
    """The node's result fields (GenerateGrasps.Response), one per line."""
    print(f'status: {o.status.name}\nmessage: {o.message}\nhand_name: {o.entry.hand.name if o.entry else ""}\n'
          f'grasps: {len(o.grasps)}\nnum_points: {o.num_points}\nnum_candidates: {o.num_candidates}\n'
          f'num_verified: {o.num_verified}\nrounds: {o.rounds}\ntime_preprocess: {o.time_preprocess:.3f}\n'
          f'time_sampling: {o.time_sampling:.3f}\ntime_verification: {o.time_verification:.3f}\n'
          f'time_total: {o.time_total:.3f}', flush=True)


def write_grasps(o, args: argparse.Namespace, out: Path) -> list[dict]:
    """GRASPS.json: the wrist pose and joints of each grasp (what `verify` reads), its verdict and postures."""
    from ..physics import GraspCandidate
    from ..physics.grasps_io import candidate_to_dict

    grasps = []
    for e in o.grasps:
        g, hand = e.grasp, o.entry.hand
        d = candidate_to_dict(hand, GraspCandidate(g.position, g.quaternion, g.joints))
        d.update({'score': g.score, 'verified': g.verified, 'verifier_profile': g.verifier_profile,
                  'displacement': g.displacement if g.verified else None, 'planner': g.metrics.get('planner', ''),
                  'pre_grasp': {n: float(v) for n, v in zip(hand.joint_names, g.pre_grasp)}})
        grasps.append(d)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps({'hand': o.entry.hand.name if o.entry else '', 'object': str(args.object),
                               'planner': args.planner, 'seed': args.seed, 'status': o.status.name,
                               'message': o.message, 'num_candidates': o.num_candidates, 'grasps': grasps},
                              indent=1) + '\n')
    return grasps
