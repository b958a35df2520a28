"""Training loop and its data: the loss falls on a few grasps and every weight gets a gradient from it, checkpoints
resume exactly, exports load in the planner and seed a new run, batches draw grasps without replacement, the probe
measures what it says (closed forms and hands placed where the answer is known)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
import torch

from unimorph_grasp_ros.model.checkpoint import CheckpointError, load_model
from unimorph_grasp_ros.model.network import ModelConfig
from unimorph_grasp_ros.model.pose import POS_SCALE, decode, world_position
from unimorph_grasp_ros.morphology.rotations import rot6d_to_matrix
from unimorph_grasp_ros.training.batches import Batch, ObjectGroupedSampler, TrainingSet
from unimorph_grasp_ros.training.probe import contact_stats, probe_set, run_probe
from unimorph_grasp_ros.training.train import TrainConfig, Trainer, sample_timesteps
from unimorph_harness.training_sets import SMALL, tiny_set

pytestmark = pytest.mark.integration

def _eval_loss(trainer: Trainer, batch) -> float:
    """The training loss on a fixed batch, fixed timesteps and noise: comparable before and after training."""
    g = torch.Generator().manual_seed(123)
    t = torch.randint(1, 101, (batch.x0.shape[0],), generator=g)
    noise = torch.randn(batch.x0.shape, generator=g)
    with torch.no_grad():
        return float(trainer.losses(batch, with_physics=False, t=t, noise=noise)['total'])


@dataclass
class Trained:
    """A SMALL model trained 40 steps on the tiny set, and its training loss on a fixed batch before and after."""

    data: TrainingSet
    cfg: TrainConfig
    trainer: Trainer
    fixed: Batch
    before: float
    after: float


@pytest.fixture(scope='module')
def trained(tmp_path_factory: pytest.TempPathFactory) -> Trained:
    data = tiny_set()
    cfg = TrainConfig(steps=40, lr=3e-3, warmup=2, objects_per_batch=2, grasps_per_object=8, checkpoint_every=20,
                      physics_every=10)
    trainer = Trainer(data, tmp_path_factory.mktemp('training') / 'run', SMALL, cfg)
    fixed = ObjectGroupedSampler(data, 2, 8, SMALL.num_points, seed=99)(trainer.model.point_encoder)
    before = _eval_loss(trainer, fixed)
    trainer.fit(progress=False)
    return Trained(data, cfg, trainer, fixed, before, _eval_loss(trainer, fixed))


def test_the_loss_falls_on_a_fixed_batch(trained):
    assert trained.after < 0.85 * trained.before, (trained.before, trained.after)


def test_every_weight_gets_a_gradient_from_the_training_loss(trained):
    """Every parameter (the morphology encoder, the point encoder and its pose embedding, the contact encoder, the
    support embedding, the denoiser) gets a finite, non-zero gradient from the full training loss (physics terms
    included): a path cut by a stray detach() or no_grad, or an encoder whose output goes unused, leaves its
    parameters without one while the loss still falls through the rest. (Right after initialization the
    zero-initialized output layers of the residual blocks hold some gradients at zero: hence a trained model.)"""
    trainer = trained.trainer
    g = torch.Generator().manual_seed(5)
    t = torch.randint(1, trainer.cfg.physics_max_t + 1, (trained.fixed.x0.shape[0],), generator=g)
    trainer.model.zero_grad(set_to_none=True)
    loss = trainer.losses(trained.fixed, with_physics=True, t=t, noise=torch.randn(trained.fixed.x0.shape, generator=g))
    assert {'spf', 'erf', 'srf'} <= set(loss)
    loss['total'].backward()
    params = dict(trainer.model.named_parameters())
    assert {name.split('.')[0] for name in params} == {'morph_encoder', 'point_encoder', 'point_pose',
                                                      'contact_encoder', 'support_embed', 'denoiser'}
    missing = [n for n, p in params.items() if p.grad is None or not bool((p.grad != 0).any())]
    broken = [n for n, p in params.items() if p.grad is not None and not bool(torch.isfinite(p.grad).all())]
    trainer.model.zero_grad(set_to_none=True)
    assert not missing, f'no gradient reaches {missing}'
    assert not broken, f'non-finite gradients in {broken}'


def test_resume_is_exact_and_exports_seed_new_runs(trained, tmp_path):
    data, cfg, trainer = trained.data, trained.cfg, trained.trainer
    # resume: a new trainer with more steps continues from step 40 with the same weights
    again = Trainer(data, trainer.out, SMALL, TrainConfig(**{**cfg.__dict__, 'steps': 42}))
    assert again.step == 40
    for a, b in zip(trainer.model.state_dict().values(), again.model.state_dict().values()):
        assert torch.equal(a, b)
    again.fit(progress=False)
    assert again.step == 42 and len(again.history) == 42
    path = again.export(tmp_path / 'w.pt')
    model = load_model(path)
    assert model.config.dim == 32 and not model.training
    # a fresh run folder initialised from the export starts from its weights (fp16-rounded) and its config
    seeded = Trainer(data, tmp_path / 'run2', ModelConfig(), TrainConfig(steps=1), init=path)
    assert seeded.model.config.dim == 32 and seeded.step == 0 and seeded.init == str(path)
    for k, v in model.state_dict().items():
        assert torch.allclose(seeded.model.state_dict()[k].float(), v.float())


def test_checkpoint_errors_are_clear(tmp_path):
    with pytest.raises(FileNotFoundError, match='no diffusion checkpoint'):
        load_model(tmp_path / 'missing.pt')
    (tmp_path / 'bad.pt').write_bytes(b'not a checkpoint')
    with pytest.raises(CheckpointError, match='cannot read'):
        load_model(tmp_path / 'bad.pt')
    torch.save({'model': {}, 'model_config': {'dim': 32}}, tmp_path / 'v1.pt')  # a version-1 export
    with pytest.raises(CheckpointError, match='model version 1'):
        load_model(tmp_path / 'v1.pt')


def test_the_loader_resolves_older_formats(tmp_path):
    """Formats training wrote over time load as one kind of model: a config without 'support' (exports before the
    support embedding), fp16 weights, and a training frame of the hands' own frames, of all hands (root-variant copies
    included), or none (the step-6000 constants)."""
    from unimorph_grasp_ros.model.checkpoint import (
        SPREAD_TOLERANCE,
        TRAINING_APPROACH,
        TRAINING_SPREAD,
        read_weights,
        training_frame,
    )
    from unimorph_grasp_ros.model.network import UniMorphGrasp

    old = UniMorphGrasp(ModelConfig(**{**SMALL.__dict__, 'support': False}))
    cfg = {k: v for k, v in old.config_dict().items() if k != 'support'}
    state = {k: v.half() if v.is_floating_point() else v for k, v in old.state_dict().items()}
    torch.save({'model': state, 'model_config': cfg, 'meta': {'training_frame': {'approach': [0.0, 0.0, 1.0],
                                                                                 'spread': 0.5}}}, tmp_path / 'o.pt')
    model = load_model(tmp_path / 'o.pt')
    assert model.config.support is False and not hasattr(model, 'support_embed')
    assert np.array_equal(model.training_frame.approach, [0.0, 0.0, 1.0])
    assert model.training_frame.spread == pytest.approx(0.5 + SPREAD_TOLERANCE)
    weights, config = read_weights(tmp_path / 'o.pt')  # what `train --init` starts from
    assert config['support'] is False and all(v.dtype != torch.float16 for v in weights.values())
    own = training_frame({'training_frame': {'approach': [0.0, 0.0, 1.0], 'spread': 2.0,
                                             'own_approach': [1.0, 0.0, 0.0], 'own_spread': 0.3}})
    assert np.array_equal(own.approach, [1.0, 0.0, 0.0]) and own.spread == pytest.approx(0.3 + SPREAD_TOLERANCE)
    none = training_frame({})
    assert np.array_equal(none.approach, TRAINING_APPROACH) and none.spread == TRAINING_SPREAD


def test_batches_draw_without_replacement_in_the_canonical_frame():
    data = tiny_set(grasps=12)
    from unimorph_grasp_ros.model.point_transformer import PointTransformerEncoder
    sampler = ObjectGroupedSampler(data, objects_per_batch=2, grasps_per_object=4, num_points=256, seed=1)
    enc = PointTransformerEncoder(dim=32)
    seen = []
    for _ in range(3):  # 2 objects x 6 grasps: three batches of 8 cover each grasp twice, never twice in one batch
        b = sampler(enc)
        R = b.rotation
        assert torch.allclose(R, rot6d_to_matrix(torch.as_tensor(data.rot6d, dtype=torch.float32))[
            _rows(data, b)], atol=1e-6)
        t_prime, _ = decode(b.x0, b.mask, b.lower, b.upper)
        centre = torch.stack([torch.as_tensor(data.object_points[o]).float().mean(0) for o in range(2)])
        # the subset centroid is within a few mm of the full cloud's: positions map back to the data
        world = world_position(t_prime, centre[b.group], R)
        assert (world - torch.as_tensor(data.position[_rows(data, b)]).float()).norm(dim=-1).max() < 0.01
        rows = _rows(data, b)
        assert len(set(rows.tolist())) == len(rows)
        seen += rows.tolist()
    assert sorted(set(seen)) == list(range(12))


def _rows(data: TrainingSet, b) -> np.ndarray:
    """Which data rows a batch holds, recovered from its exact canonical poses (positions are unique)."""
    t_prime, _ = decode(b.x0, b.mask, b.lower, b.upper)
    R = b.rotation
    out = []
    for i in range(len(t_prime)):
        rot = rot6d_to_matrix(torch.as_tensor(data.rot6d, dtype=torch.float32))
        out.append(int(((rot - R[i]).abs().sum((1, 2))).argmin()))
    return np.array(out)


def test_antithetic_timesteps_pair_both_ends():
    t = sample_timesteps(64, 100, True, torch.Generator().manual_seed(0))
    assert t.min() >= 1 and t.max() <= 100
    assert torch.equal(t[:32] + t[32:], torch.full((32,), 101))


def test_probe_measures_denoising_and_object_swaps(tmp_path):
    data = tiny_set(grasps=8)
    trainer = Trainer(data, tmp_path / 'run', SMALL, TrainConfig(steps=1, objects_per_batch=2, grasps_per_object=4))
    ps = probe_set(data, trainer.model, objects=2, grasps_per_object=4)
    res = run_probe(trainer.model, ps, ts=(5, 70), steps=3)
    # not denoising at all misses x0 by the noise over sqrt(alpha_bar): |N(0, I_3)| sqrt((1 - ab) / ab) on average
    for t in (5, 70):
        ab = float(trainer.model.schedule.alpha_bar[t - 1])
        expected_mm = 2 * math.sqrt(2 / math.pi) * math.sqrt((1 - ab) / ab) * POS_SCALE * 1000
        assert 0.6 < res[f't{t}_pos_mm_undenoised'] / expected_mm < 1.4, (t, res[f't{t}_pos_mm_undenoised'])
    for k in ('t5_penetrating', 't5_holding', 'data_penetrating', 'sample_penetrating', 'sample_holding'):
        assert 0.0 <= res[k] <= 1.0, (k, res[k])
    assert res['t70_swap_mm'] > 0  # two different boxes: the untrained model still reads its inputs
    # the contact numbers: hands a metre off neither touch nor penetrate, hands at the box's centre all penetrate
    far, centre = ps.batch.x0.clone(), ps.batch.x0.clone()
    far[:, :3] += 1.0 / POS_SCALE
    centre[:, :3] = 0.0
    away, inside = contact_stats(ps, far), contact_stats(ps, centre)
    assert away['penetrating'] == away['holding'] == 0.0 and away['gap_mm'] > 500, away
    assert inside['penetrating'] == 1.0 and inside['holding'] == 0.0, inside
    # one object only: a "swap" gives each grasp its own cloud, so nothing may move
    one = tiny_set(grasps=8)
    one.object_idx[:] = 0
    ps1 = probe_set(one, trainer.model, objects=1, grasps_per_object=4)
    assert run_probe(trainer.model, ps1, ts=(40,), samples=False)['t40_swap_mm'] == 0.0


def test_a_time_limit_ends_the_run_with_its_weights_saved(tmp_path):
    data = tiny_set()
    trainer = Trainer(data, tmp_path / 'run', SMALL, TrainConfig(steps=1000, objects_per_batch=2, grasps_per_object=4,
                                                                  checkpoint_every=1000))
    trainer.fit(progress=False, time_limit=1e-9)  # over before the first step: nothing trained, state saved
    assert trainer.step == 0 and (tmp_path / 'run' / 'last.pt').is_file()
    trainer.fit(progress=False, time_limit=1.0)
    assert 0 < trainer.step < 1000
    assert Trainer(data, tmp_path / 'run', SMALL, TrainConfig(steps=1000)).step == trainer.step  # resumable there
