"""Training loop: the loss falls when fitting a few grasps, checkpoints resume exactly, export loads in the planner."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh

from unimorph_grasp_ros.model.network import ModelConfig
from unimorph_grasp_ros.model.planner import load_model
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.rotations import matrix_to_rot6d, quaternion_to_matrix
from unimorph_grasp_ros.training.batches import TrainingSet
from unimorph_grasp_ros.training.train import TrainConfig, Trainer

SMALL = ModelConfig(dim=32, heads=4, morph_layers=1, denoiser_blocks=2, num_points=256)


def tiny_set() -> TrainingSet:
    rng = np.random.default_rng(0)
    hands = [load_hand(embedded_hands_dir() / f'{n}.urdf', num_surface_points=256)
             for n in ('barrett_like', 'allegro_like')]
    pts, nrm = [], []
    for k in range(2):
        box = trimesh.creation.box(extents=(0.05 + 0.02 * k, 0.05, 0.08))
        p, f = trimesh.sample.sample_surface(box, 512, seed=k)
        pts.append(p.astype(np.float32))
        nrm.append(box.face_normals[f].astype(np.float32))
    G = 8
    hand_idx, obj_idx = np.arange(G) % 2, (np.arange(G) // 2) % 2
    quat = torch.randn(G, 4, generator=torch.Generator().manual_seed(0))
    R = quaternion_to_matrix(torch.nn.functional.normalize(quat, dim=-1))
    q24 = np.stack([hands[h].joints_to_canonical(rng.uniform(hands[h].lower, hands[h].upper)) for h in hand_idx])
    return TrainingSet(hands, pts, nrm, hand_idx, obj_idx, rng.normal(size=(G, 3)) * 0.08,
                       matrix_to_rot6d(R).numpy(), q24)


def _eval_loss(trainer: Trainer) -> float:
    """Noise-prediction loss on a fixed batch, fixed timesteps and noise: comparable before and after training."""
    state = trainer.sampler.state()
    trainer.sampler.rotate = False
    batch = trainer.sampler(trainer.model.point_encoder)
    trainer.sampler.load_state(state)
    trainer.sampler.rotate = True
    torch.manual_seed(123)
    with torch.no_grad():
        return float(trainer.losses(batch, with_physics=False)['total'])


def test_loss_falls_and_resume_is_exact(tmp_path):
    data = tiny_set()
    cfg = TrainConfig(steps=40, lr=3e-3, warmup=2, objects_per_batch=2, grasps_per_object=8, checkpoint_every=20,
                      physics_every=10)
    trainer = Trainer(data, tmp_path / 'run', SMALL, cfg)
    before = _eval_loss(trainer)
    trainer.fit(progress=False)
    after = _eval_loss(trainer)
    assert after < 0.85 * before, (before, after)  # measured 6.15 -> 4.59
    # resume: a new trainer with more steps continues from step 40 with the same weights
    again = Trainer(data, tmp_path / 'run', SMALL, TrainConfig(**{**cfg.__dict__, 'steps': 42}))
    assert again.step == 40
    for a, b in zip(trainer.model.state_dict().values(), again.model.state_dict().values()):
        assert torch.equal(a, b)
    again.fit(progress=False)
    assert again.step == 42 and len(again.history) == 42
    path = again.export(tmp_path / 'w.pt')
    model = load_model(path)
    assert model.config.dim == 32 and not model.training


def test_cached_point_indices_match_fresh_ones_on_rotated_clouds():
    """The sampler caches FPS/kNN indices per object; a batch's random rotation must not change them."""
    from unimorph_grasp_ros.model.point_transformer import PointTransformerEncoder
    from unimorph_grasp_ros.training.batches import ObjectGroupedSampler

    sampler = ObjectGroupedSampler(tiny_set(), objects_per_batch=2, grasps_per_object=3, num_points=256, seed=1)
    encoder = PointTransformerEncoder(dim=32)
    for _ in range(3):  # second and third batches come from the cache
        batch = sampler(encoder)
        fresh = encoder.indices(batch.points)
        for field in ('nbr', 'centres', 'groups'):
            for cached, new in zip(getattr(batch.point_idx, field), getattr(fresh, field)):
                assert cached.shape == new.shape
                # kNN ties may order differently after rotation: compare neighbour sets
                assert (cached.sort(-1).values == new.sort(-1).values).float().mean() > 0.99


def test_diffusion_planner_ranks_touching_grasps_first_and_refines(tmp_path):
    """Ranking: SPF is 0 for a hand far from the object, so the contact gap must order proposals; refinement runs
    the grasp energy from the samples and returns the optimization planner's fields."""
    from unimorph_grasp_ros.model.planner import DiffusionPlanner, contact_gap

    obj = torch.rand(1, 200, 3) * 0.05
    touching = obj[:, :16] + 0.002
    far = obj[:, :16] + 0.3
    gap = contact_gap(torch.cat([touching, far]), obj.expand(2, -1, -1))
    assert gap[0] < 0.004 < 0.25 < gap[1]

    trainer = Trainer(tiny_set(), tmp_path / 'run', SMALL, TrainConfig(steps=1, objects_per_batch=2,
                                                                       grasps_per_object=2))
    path = trainer.export(tmp_path / 'w.pt')
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf', num_surface_points=256)
    cloud = trimesh.sample.sample_surface(trimesh.creation.box(extents=(0.06, 0.05, 0.08)), 512, seed=0)[0]
    plain = DiffusionPlanner(checkpoint=path, steps=4, refine_steps=0).propose(hand, cloud, 6, seed=0)
    gaps = [g.metrics['gap'] for g in plain]
    assert len(plain) == 6 and all(np.isfinite(gaps))
    scores = [g.score for g in plain]
    assert scores == sorted(scores, reverse=True) and all(-s >= gp for s, gp in zip(scores, gaps))
    if not torch.cuda.is_available():  # the node's `device` parameter: a clear error, not a silent CPU fallback
        with pytest.raises(ValueError, match='no CUDA device'):
            DiffusionPlanner(checkpoint=path, device='cuda')
    refined = DiffusionPlanner(checkpoint=path, steps=4, refine_steps=5).propose(hand, cloud, 6, seed=0)
    assert len(refined) == 6 and {'energy', 'plausible'} <= set(refined[0].metrics)
    for g in refined:
        assert np.all(g.joints >= hand.lower - 1e-6) and np.all(g.joints <= hand.upper + 1e-6)
