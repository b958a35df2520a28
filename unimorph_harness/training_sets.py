"""A tiny model and a tiny training set (two embedded hands, two boxes, random poses) for the tests of training,
sampling and distributed training: small enough to train in seconds, real enough to run every loss."""

from __future__ import annotations

import numpy as np
import torch
import trimesh

from unimorph_grasp_ros.clouds.normals import estimate_normals
from unimorph_grasp_ros.model.network import ModelConfig
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.rotations import matrix_to_rot6d, quaternion_to_matrix
from unimorph_grasp_ros.training.batches import TrainingSet

SMALL = ModelConfig(dim=32, heads=4, morph_layers=1, denoiser_blocks=2, num_points=256, hand_points=64)


def tiny_set(grasps: int = 8) -> TrainingSet:
    rng = np.random.default_rng(0)
    hands = [load_hand(embedded_hands_dir() / f'{n}.urdf', num_surface_points=256)
             for n in ('barrett_like', 'allegro_like')]
    pts, nrm = [], []
    for k in range(2):
        box = trimesh.creation.box(extents=(0.05 + 0.02 * k, 0.05, 0.08))
        p, _ = trimesh.sample.sample_surface(box, 512, seed=k)
        pts.append(p.astype(np.float32))
        nrm.append(estimate_normals(p))
    hand_idx, obj_idx = np.arange(grasps) % 2, (np.arange(grasps) // 2) % 2
    quat = torch.randn(grasps, 4, generator=torch.Generator().manual_seed(0))
    R = quaternion_to_matrix(torch.nn.functional.normalize(quat, dim=-1))
    q24 = np.stack([hands[h].joints_to_canonical(rng.uniform(hands[h].lower, hands[h].upper)) for h in hand_idx])
    return TrainingSet(hands, pts, nrm, hand_idx, obj_idx, rng.normal(size=(grasps, 3)) * 0.08,
                       matrix_to_rot6d(R).numpy(), q24)
