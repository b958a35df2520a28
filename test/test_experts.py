"""A low-noise expert beside the base network: each timestep goes to the network whose range holds it, the pair
samples and probes like one network, it round-trips through one checkpoint file, and an expert run trains on
its range only."""

from __future__ import annotations

import pytest
import torch
from test_training import SMALL, tiny_set

from unimorph_grasp_ros.model.checkpoint import CheckpointError, load_model, with_low_noise_expert
from unimorph_grasp_ros.model.contact import HandGeometry, contact_inputs
from unimorph_grasp_ros.model.experts import NoiseExperts
from unimorph_grasp_ros.model.network import ModelConfig, MorphologyBatch, UniMorphGrasp
from unimorph_grasp_ros.training.probe import probe_set, run_probe
from unimorph_grasp_ros.training.train import TrainConfig, Trainer


def _nets() -> tuple[UniMorphGrasp, UniMorphGrasp]:
    torch.manual_seed(0)
    base = UniMorphGrasp(SMALL).eval()
    torch.manual_seed(1)
    low = UniMorphGrasp(SMALL).eval()
    for net in (base, low):  # the zero-initialised output layers of ResBlocks would make the nets too alike
        for p in net.parameters():
            p.data.add_(0.05 * torch.randn_like(p))
    return base, low


def _inputs(model, data, n: int = 6):
    hand = data.hands[0]
    morph = MorphologyBatch.from_graph(hand.graph)
    pts = torch.as_tensor(data.object_points[0][:SMALL.num_points])
    pts = pts - pts.mean(0)
    nrm = torch.as_tensor(data.object_normals[0][:SMALL.num_points])
    R = torch.linalg.qr(torch.randn(n, 3, 3, generator=torch.Generator().manual_seed(2)))[0]
    R = R * torch.linalg.det(R)[:, None, None].sign()
    zeros = torch.zeros(n, dtype=torch.long)
    obj_pts, obj_nrm = pts[None] @ R, nrm[None] @ R
    cond = model.condition(model.encode_hands(morph), morph.mask, model.encode_objects(pts[None], nrm[None]),
                           zeros, zeros, R, obj_pts)
    geom = HandGeometry(hand, SMALL.hand_points)
    x = torch.randn(n, 27, generator=torch.Generator().manual_seed(3)) * 0.5
    mask = morph.mask.expand(n, -1)
    feats, slots = contact_inputs([geom], zeros, x, mask, morph.lower.expand(n, -1), morph.upper.expand(n, -1),
                                  obj_pts, obj_nrm)
    return x, cond, feats, slots, (geom, morph, pts, nrm, R)


@torch.no_grad()
def test_each_timestep_runs_the_network_whose_range_holds_it():
    data = tiny_set()
    base, low = _nets()
    pair = NoiseExperts(base, low, max_t=20)
    x, cond, feats, slots, _ = _inputs(pair, data)
    t = torch.tensor([1, 20, 21, 50, 100, 5])
    out = pair(x, t, cond, feats, slots)
    from_base = base(x, t, cond[0], feats, slots)
    from_low = low(x, t, cond[1], feats, slots)
    use_low = t <= 20
    assert torch.allclose(out[use_low], from_low[use_low]) and torch.allclose(out[~use_low], from_base[~use_low])
    assert not torch.allclose(from_low, from_base, atol=1e-3)  # the routing is visible: the nets differ
    # all-low and all-high batches take the single-network path with the same result
    assert torch.allclose(pair(x, torch.full((6,), 7), cond, feats, slots), low(x, torch.full((6,), 7), cond[1],
                                                                                 feats, slots))


@torch.no_grad()
def test_the_pair_samples_differently_from_its_base_only_in_the_last_steps():
    """Sampling with the pair equals the base's sampling up to the first t <= max_t: one shared noise path."""
    data = tiny_set()
    base, low = _nets()
    _, _, _, _, (geom, morph, pts, nrm, R) = _inputs(base, data)

    def run(model, steps):
        return model.sample(geom, morph, pts, nrm, R, steps=steps, generator=torch.Generator().manual_seed(4))
    pair_hi = NoiseExperts(base, low, max_t=1)  # expert only for t = 1, the last of the DDIM steps
    assert not torch.allclose(run(pair_hi, 5), run(base, 5))
    # with 2 DDIM steps (t = 100, then 1) the pair's first step is the base's: same x after it; only the last
    # pass (the expert's) differs, so replacing the expert by the base itself reproduces the base exactly
    assert torch.allclose(run(NoiseExperts(base, base, max_t=1), 2), run(base, 2), atol=1e-6)


def _pair_file(tmp_path, data, max_t: int):
    """Exports of two different tiny networks and the one-file pair of them: (base, low, base path, pair path)."""
    base, low = _nets()
    trainer = Trainer(data, tmp_path / 'b', SMALL, TrainConfig(steps=1))
    trainer.model.load_state_dict(base.state_dict())
    b_path = trainer.export(tmp_path / 'base.pt')
    trainer.model.load_state_dict(low.state_dict())
    pair = with_low_noise_expert(b_path, trainer.export(tmp_path / 'low.pt'), max_t, tmp_path / 'pair.pt')
    return base, low, b_path, pair


def test_one_file_round_trip_and_clear_errors(tmp_path):
    data = tiny_set()
    base, low, b_path, pair_path = _pair_file(tmp_path, data, 15)
    pair = load_model(pair_path)
    assert isinstance(pair, NoiseExperts) and pair.max_t == 15 and not pair.training
    for k, v in base.state_dict().items():  # fp16 on disk: equal to fp16 rounding
        assert torch.allclose(pair.base.state_dict()[k], v, atol=2e-3, rtol=1e-3)
    for k, v in low.state_dict().items():
        assert torch.allclose(pair.low.state_dict()[k], v, atol=2e-3, rtol=1e-3)
    # a pair is a planner checkpoint and a probe target like a single network
    ps = probe_set(data, pair, objects=2, grasps_per_object=4)
    res = run_probe(pair, ps, ts=(5, 40), steps=3)
    assert all(torch.isfinite(torch.tensor(v)) for v in res.values())
    with pytest.raises(ValueError, match='max_t'):
        NoiseExperts(base, low, max_t=0)
    other = Trainer(data, tmp_path / 'x', ModelConfig(**{**SMALL.__dict__, 'prediction': 'eps'}), TrainConfig(steps=1))
    with pytest.raises(CheckpointError, match='schedule and prediction'):
        with_low_noise_expert(b_path, other.export(tmp_path / 'eps.pt'), 15, tmp_path / 'bad.pt')


def test_an_expert_run_trains_on_its_range_only(tmp_path, monkeypatch):
    data = tiny_set()
    seen: list[torch.Tensor] = []
    trainer = Trainer(data, tmp_path / 'e', SMALL, TrainConfig(steps=3, objects_per_batch=2, grasps_per_object=4,
                                                                max_t=12, physics_every=1))
    import unimorph_grasp_ros.training.train as train_mod
    real = train_mod.sample_timesteps

    def spy(B, T, antithetic, generator=None):
        t = real(B, T, antithetic, generator)
        seen.append(t)
        return t
    monkeypatch.setattr(train_mod, 'sample_timesteps', spy)
    trainer.fit(progress=False)
    t = torch.cat(seen)
    assert len(seen) == 3 and t.min() >= 1 and t.max() <= 12
    assert torch.equal(t[:4] + t[4:8], torch.full((4,), 13))  # antithetic within the expert's range


def test_loss_weight_options_change_only_what_they_name():
    from unimorph_grasp_ros.commands.train import _loss_weights
    from unimorph_grasp_ros.model.losses import LossWeights
    w = _loss_weights(['erf=100', 'spf=0.5'])
    assert (w.erf, w.spf) == (100.0, 0.5) and w.recon == LossWeights().recon and w.srf == LossWeights().srf
    with pytest.raises(ValueError, match="no loss weight 'ref'"):
        _loss_weights(['ref=1'])
    with pytest.raises(ValueError, match='not a number'):
        _loss_weights(['erf=lots'])


def test_an_expert_run_continues_the_expert_of_a_pair_and_a_plain_run_its_base(tmp_path):
    data = tiny_set()
    base, low, _, pair = _pair_file(tmp_path, data, 20)
    expert_run = Trainer(data, tmp_path / 'e', SMALL, TrainConfig(steps=1, max_t=20), init=pair)
    plain_run = Trainer(data, tmp_path / 'p', SMALL, TrainConfig(steps=1), init=pair)
    for k, v in low.state_dict().items():
        assert torch.allclose(expert_run.model.state_dict()[k], v, atol=2e-3, rtol=1e-3)
    for k, v in base.state_dict().items():
        assert torch.allclose(plain_run.model.state_dict()[k], v, atol=2e-3, rtol=1e-3)
