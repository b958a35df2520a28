#!/usr/bin/env python3
"""The diffusion planner's proposals (and, for the two main settings, the verifier's verdicts) for fixed seeds with the
shipped checkpoint: the reference that a refactor of the sampling code must reproduce bit for bit
(test_diffusion_reference.py).

Every embedded hand on two held-out objects, in the node setting (10 DDIM steps + 50 refinement steps) and the
paper's pure sampling (20 steps, physics guidance); on one hand and object, every other option the planner exposes
(fewer steps, no guidance, ancestral sampling, guidance before refinement, a start from noised optimizer hands,
re-rooting, an approach cone).

  source scripts/env.sh && python -m unimorph_harness.diffusion_reference   # writes test/data/diffusion_reference.npz
"""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path

import numpy as np
import torch

from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.planning.diffusion import DiffusionPlanner
from unimorph_grasp_ros.planning.wrist_rotations import ApproachCone
from unimorph_grasp_ros.synthesis.catalog import object_scale, sample_cloud, scaled_mesh
from unimorph_grasp_ros.synthesis.handinfo import hand_info
from unimorph_harness.paths import REPO

PATH = REPO / 'test' / 'data' / 'diffusion_reference.npz'
OBJECTS = ('box_04', 'ru_008')  # test split: a primitive and a random mesh
SAMPLES = 8
#: planner settings run on every hand and object (the node's and the paper's)
MAIN = {'node': {}, 'pure': {'refine_steps': 0}}
#: the planner's other options, on allegro_like and box_04 (constructor kwargs, propose kwargs)
OPTIONS = {
    'ddim5_unguided': ({'refine_steps': 0, 'guidance': 0.0, 'steps': 5}, {}),
    'ancestral': ({'refine_steps': 0, 'guidance': 0.0, 'eta': 1.0, 'steps': 10}, {}),
    'guided_refined': ({'refine_steps': 10, 'guidance': 200.0, 'steps': 6}, {}),
    'sdedit': ({'refine_steps': 0, 'init_t': 40, 'steps': 10}, {}),
    'rerooted': ({'refine_steps': 0, 'align_spread': 0.0, 'steps': 6}, {}),
    'cone': ({'refine_steps': 0, 'steps': 6}, {'approach': ApproachCone(np.array([0.0, 0.0, -1.0]), 0.5)}),
}


def environment() -> dict:
    """What bit-identical floats depend on: torch's version and the CPU kernels it dispatches to."""
    return {'torch': torch.__version__, 'cpu': torch.backends.cpu.get_cpu_capability()}


def case_names() -> list[str]:
    main = [f'{h}/{o}/{s}' for h in EMBEDDED_HANDS for o in OBJECTS for s in MAIN]
    return main + [f'allegro_like/box_04/{s}' for s in OPTIONS]


def cloud_for(hand, object_id: str) -> tuple[np.ndarray, object]:
    """The case's 2048-point cloud of the object scaled for the hand, and the mesh."""
    mesh = scaled_mesh(object_id, object_scale(object_id, hand_info(hand).object_size()))
    return sample_cloud(mesh, 2048, 0)[0].astype(float), mesh


def seed_of(name: str) -> int:
    return 7 + case_names().index(name)


def propose(name: str, hand=None):
    """(grasps, hand, mesh) of one case (name 'hand/object/setting')."""
    hand_name, object_id, setting = name.split('/')
    hand = hand or load_hand(embedded_hands_dir() / f'{hand_name}.urdf')
    kwargs, extra = (MAIN[setting], {}) if setting in MAIN else OPTIONS[setting]
    cloud, mesh = cloud_for(hand, object_id)
    grasps = DiffusionPlanner(**kwargs).propose(hand, cloud, SAMPLES, seed_of(name), **extra)
    return grasps, hand, mesh


def arrays(grasps) -> dict[str, np.ndarray]:
    """The proposals of one case as arrays (float64), in the planner's order."""
    return {'position': np.array([g.position for g in grasps], dtype=float),
            'quaternion': np.array([g.quaternion for g in grasps], dtype=float),
            'joints': np.array([g.joints for g in grasps], dtype=float),
            'pre_grasp': np.array([g.pre_grasp for g in grasps], dtype=float),
            'score': np.array([g.score for g in grasps], dtype=float),
            'metrics': np.array([[float(g.metrics[k]) for k in sorted(g.metrics)] for g in grasps], dtype=float)}


def verdicts(hand, mesh, grasps) -> np.ndarray:
    """Paper-profile verdicts (bool) of the grasps."""
    from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
    with Verifier(hand, make_object(mesh), VerifierConfig.from_profile('paper')) as verifier:
        res = verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in grasps])
    return np.array([r.success for r in res], dtype=bool)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--out', type=Path, default=PATH)
    args = ap.parse_args()
    torch.set_num_threads(1)
    out: dict[str, np.ndarray] = {'environment': np.array(json.dumps(environment()))}
    hands: dict[str, object] = {}
    for name in case_names():
        t = time.perf_counter()
        hand_name = name.split('/')[0]
        grasps, hands[hand_name], mesh = propose(name, hands.get(hand_name))
        for k, v in arrays(grasps).items():
            out[f'{name}/{k}'] = v
        if name.split('/')[-1] in MAIN:
            out[f'{name}/verdict'] = verdicts(hands[hand_name], mesh, grasps)
        print(f'{name}: {time.perf_counter() - t:.1f} s', flush=True)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    np.savez_compressed(args.out, **out)
    print(f'wrote {args.out} ({args.out.stat().st_size / 1e3:.0f} kB)')


if __name__ == '__main__':
    main()
