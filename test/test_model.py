"""Model parts: noise schedule, samplers, pose encoding, encoders, denoiser caching, losses."""

from __future__ import annotations

import numpy as np
import torch
from conftest import shared_hand

from unimorph_grasp_ros.model.denoiser import Denoiser
from unimorph_grasp_ros.model.graphormer import MorphologyEncoder
from unimorph_grasp_ros.model.losses import HandSurface, LossWeights, kinematic_tree_loss, physics_losses
from unimorph_grasp_ros.model.network import ModelConfig, MorphologyBatch, UniMorphGrasp
from unimorph_grasp_ros.model.point_transformer import PointTransformerEncoder, farthest_point_sample
from unimorph_grasp_ros.model.pose import decode, encode
from unimorph_grasp_ros.model.scheduler import NoiseSchedule
from unimorph_grasp_ros.morphology import load_hand
from unimorph_grasp_ros.morphology.rotations import (
    matrix_to_quaternion,
    quaternion_to_matrix,
    rot6d_to_matrix,
)

torch.manual_seed(0)


def test_schedule_reaches_pure_noise():
    s = NoiseSchedule(100)
    assert s.alpha_bar[-1] < 1e-3  # the linear 1e-4..1e-2 schedule would leave 0.60 here
    assert torch.all(s.alpha_bar[1:] < s.alpha_bar[:-1])
    assert s.ddim_timesteps(20)[0] == 100 and s.ddim_timesteps(20)[-1] == 1


def test_ddim_with_oracle_noise_recovers_data():
    s = NoiseSchedule(100)
    x0 = torch.randn(16, 33)

    def oracle(x, t):  # the exact noise that maps x0 to x at step t
        ab = s.alpha_bar[t - 1][:, None]
        return (x - ab.sqrt() * x0) / (1 - ab).sqrt()
    for steps in (10, 100):
        out = s.sample(oracle, (16, 33), steps=steps, generator=torch.Generator().manual_seed(1))
        assert torch.allclose(out, x0, atol=1e-4)
    t = torch.randint(1, 101, (16,))
    eps = torch.randn(16, 33)
    assert torch.allclose(s.predict_x0(s.add_noise(x0, eps, t), eps, t), x0, atol=1e-3)


def test_rotations_round_trip():
    q = torch.nn.functional.normalize(torch.randn(64, 4), dim=-1)
    q = torch.where(q[:, 3:] < 0, -q, q)
    R = quaternion_to_matrix(q)
    assert torch.allclose(R @ R.transpose(1, 2), torch.eye(3).expand(64, 3, 3), atol=1e-5)
    assert torch.allclose(matrix_to_quaternion(R), q, atol=1e-5)
    assert torch.allclose(rot6d_to_matrix(torch.cat([R[..., 0], R[..., 1]], -1)), R, atol=1e-5)


def test_pose_encoding_round_trip():
    hand = load_hand(shared_hand('barrett_hand'))
    mb = MorphologyBatch.from_graph(hand.graph)
    lo, hi, mask = mb.features[..., 3], mb.features[..., 4], mb.mask
    q24 = torch.as_tensor(hand.joints_to_canonical(np.random.default_rng(0).uniform(hand.lower, hand.upper)),
                          dtype=torch.float32)[None]
    R = quaternion_to_matrix(torch.tensor([[0.1, 0.2, 0.3, 0.9]]))
    p = torch.tensor([[0.05, -0.1, 0.12]])
    x0 = encode(p, R, q24, mask, lo, hi)
    assert x0.shape == (1, 33) and torch.all(x0[0, 9:][~mask[0]] == 0) and x0[0, 9:].abs().max() <= 1
    p2, R2, q2 = decode(x0, mask, lo, hi)
    assert torch.allclose(p2, p, atol=1e-6) and torch.allclose(R2, R, atol=1e-5) and torch.allclose(q2, q24, atol=1e-5)


def test_morphology_encoder_uses_the_graph():
    hand = load_hand(shared_hand('allegro_hand'))
    mb = MorphologyBatch.from_graph(hand.graph)
    enc = MorphologyEncoder(dim=32, heads=4, layers=2).eval()
    out = enc(mb.features, mb.spatial, mb.parent, mb.child, mb.mask)
    assert out.shape == (1, 24, 32)
    assert torch.all(out[0, ~mb.mask[0]] == 0)
    torch.nn.init.normal_(enc.bias.parent.weight, std=1.0)
    rewired = enc(mb.features, mb.spatial, torch.zeros_like(mb.parent), mb.child, mb.mask)
    base = enc(mb.features, mb.spatial, mb.parent, mb.child, mb.mask)
    assert not torch.allclose(rewired, base)  # the parent matrix changes the representation


def test_point_encoder_and_fps():
    xyz = torch.rand(2, 256, 3)
    idx = farthest_point_sample(xyz, 32)
    assert idx.shape == (2, 32) and all(len(set(i.tolist())) == 32 for i in idx)
    enc = PointTransformerEncoder(dim=32)
    tok, centres = enc(xyz)
    assert tok.shape == (2, 16, 32) and centres.shape == (2, 16, 3)
    tok2, _ = enc(xyz, idx=enc.indices(xyz))
    assert torch.allclose(tok, tok2)


def test_shared_condition_equals_per_sample_condition():
    model = UniMorphGrasp(ModelConfig(dim=32, heads=4, morph_layers=1, denoiser_blocks=2)).eval()
    hand = load_hand(shared_hand('barrett_hand'))
    mb = MorphologyBatch.from_graph(hand.graph)
    pts = torch.rand(1, 256, 3) * 0.05
    x, t = torch.randn(5, 33), torch.randint(1, 101, (5,))
    shared = model(x, t, model.condition(mb, pts))
    rep = MorphologyBatch(*(getattr(mb, f).expand(5, *getattr(mb, f).shape[1:])
                            for f in ('features', 'spatial', 'parent', 'child', 'mask')))
    per_sample = model(x, t, model.condition(rep, pts.expand(5, -1, -1)))
    assert torch.allclose(shared, per_sample, atol=1e-5)


def test_inactive_morph_tokens_are_not_attended():
    den = Denoiser(dim=32, heads=4, blocks=1).eval()
    morph = torch.randn(1, 24, 32)
    mask = torch.zeros(1, 24, dtype=torch.bool)
    mask[0, :8] = True
    pts = torch.randn(1, 16, 32)
    x, t = torch.randn(3, 33), torch.tensor([5, 50, 90])
    a = den(x, t, den.condition(morph, mask, pts))
    morph2 = morph.clone()
    morph2[0, 8:] = 100.0  # garbage in masked slots must not matter
    b = den(x, t, den.condition(morph2, mask, pts))
    assert torch.allclose(a, b, atol=1e-6)


def test_kinematic_tree_loss_weights_proximal_joints_more():
    hand = load_hand(shared_hand('shadow_hand'))
    mb = MorphologyBatch.from_graph(hand.graph)
    w = torch.as_tensor(hand.graph.loss_weights)[None]
    lo, hi, mask = mb.features[..., 3], mb.features[..., 4], mb.mask
    x0 = torch.zeros(1, 33)
    x0[0, 3], x0[0, 7] = 1.0, 1.0  # identity rotation
    prox, dist = x0.clone(), x0.clone()
    prox[0, 9 + 2] += 0.2  # FFJ4
    dist[0, 9 + 5] += 0.2 * float((hi - lo)[0, 2] / (hi - lo)[0, 5])  # FFJ1, same error in radians
    assert kinematic_tree_loss(prox, x0, mask, w, lo, hi) > kinematic_tree_loss(dist, x0, mask, w, lo, hi)


def test_physics_losses_see_penetration_contact_and_self_collision():
    hand = load_hand(shared_hand('allegro_hand'))
    surf = HandSurface(hand, max_points=128)
    q24 = torch.zeros(1, 24)
    R = torch.eye(3)[None]
    # a flat object: a square grid of points with +z normals
    g = torch.linspace(-0.15, 0.15, 40)
    obj = torch.stack(torch.meshgrid(g, g, indexing='ij'), -1).reshape(-1, 2)
    obj = torch.cat([obj, torch.zeros(len(obj), 1)], -1)[None]
    nrm = torch.tensor([0.0, 0.0, 1.0]).expand_as(obj)
    w = LossWeights()
    above = physics_losses(surf.points(torch.tensor([[0.0, 0.0, 0.3]]), R, q24), obj, nrm, surf, w)
    inside = physics_losses(surf.points(torch.tensor([[0.0, 0.0, -0.05]]), R, q24), obj, nrm, surf, w)
    assert above['erf'].item() == 0 and inside['erf'].item() > 0.01
    assert above['spf'].item() == 0  # nothing within tau: no pull
    # self-collision: moving one point of a body onto a point of a non-adjacent body raises SRF by d_th / N_link
    pts = surf.points(torch.tensor([[0.0, 0.0, 0.3]]), R, q24)
    base = physics_losses(pts, obj, nrm, surf, w)['srf'].item()
    i, j = [int(v) for v in torch.nonzero(surf.pair_mask)[0]]
    hit = pts.clone()
    hit[0, j] = hit[0, i]
    assert physics_losses(hit, obj, nrm, surf, w)['srf'].item() >= base + 2 * w.srf_threshold / surf.num_links - 1e-6
