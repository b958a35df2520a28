"""Model parts: canonical frame, encoders, contact tokens, denoiser, sampling with the network, losses
(the schedule and the sampling loop: test_sampling.py)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh

from unimorph_grasp_ros.clouds.normals import estimate_normals
from unimorph_grasp_ros.model.contact import PALM_TOKEN, ContactEncoder, HandGeometry, contact_inputs
from unimorph_grasp_ros.model.denoiser import CrossAttention, Denoiser
from unimorph_grasp_ros.model.graphormer import MorphologyEncoder
from unimorph_grasp_ros.model.losses import LossWeights, kinematic_tree_loss, physics_losses
from unimorph_grasp_ros.model.network import ModelConfig, MorphologyBatch, UniMorphGrasp
from unimorph_grasp_ros.model.point_transformer import PointTransformerEncoder, farthest_point_sample
from unimorph_grasp_ros.model.pose import (
    X_DIM,
    canonical_position,
    decode,
    encode,
    to_canonical,
    world_position,
)
from unimorph_grasp_ros.model.sampling import PoseDenoiser, sample
from unimorph_grasp_ros.model.scheduler import DDIMScheduler
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.canonical import SLOT_NAMES
from unimorph_grasp_ros.morphology.rotations import (
    matrix_to_quaternion,
    quaternion_to_matrix,
    rot6d_to_matrix,
)

pytestmark = pytest.mark.unit

torch.manual_seed(0)


def random_rotations(n: int, seed: int = 0) -> torch.Tensor:
    q = torch.nn.functional.normalize(torch.randn(n, 4, generator=torch.Generator().manual_seed(seed)), dim=-1)
    return quaternion_to_matrix(q)


def box_cloud(extents=(0.05, 0.06, 0.08), n: int = 512, seed: int = 0) -> tuple[torch.Tensor, torch.Tensor]:
    p, _ = trimesh.sample.sample_surface(trimesh.creation.box(extents=extents), n, seed=seed)
    p = p - p.mean(0)
    return torch.as_tensor(p, dtype=torch.float32), torch.as_tensor(estimate_normals(p))


def test_rotations_round_trip():
    R = random_rotations(64)
    q = matrix_to_quaternion(R)
    assert torch.allclose(R @ R.transpose(1, 2), torch.eye(3).expand(64, 3, 3), atol=1e-5)
    assert torch.allclose(quaternion_to_matrix(q), R, atol=1e-5)
    assert torch.allclose(rot6d_to_matrix(torch.cat([R[..., 0], R[..., 1]], -1)), R, atol=1e-5)


def test_canonical_frame_round_trip():
    """A grasp encoded for its rotation R and decoded gives back the same world pose; the cloud seen in that
    frame is the object rotated by R^-1."""
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    mb = MorphologyBatch.from_graph(hand.graph)
    rng = np.random.default_rng(0)
    q24 = torch.as_tensor(np.stack([hand.joints_to_canonical(rng.uniform(hand.lower, hand.upper))
                                    for _ in range(8)]), dtype=torch.float32)
    R = random_rotations(8, seed=3)
    position = torch.as_tensor(rng.normal(size=(8, 3)) * 0.1, dtype=torch.float32)
    centre = torch.tensor([0.3, -0.2, 0.05])
    mask, lo, hi = mb.mask.expand(8, -1), mb.lower.expand(8, -1), mb.upper.expand(8, -1)
    x0 = encode(canonical_position(position, centre, R), q24, mask, lo, hi)
    assert x0.shape == (8, X_DIM) and torch.all(x0[:, 3:][~mask] == 0) and x0[:, 3:].abs().max() <= 1
    t_prime, q2 = decode(x0, mask, lo, hi)
    assert torch.allclose(world_position(t_prime, centre, R), position, atol=1e-5)
    assert torch.allclose(q2, q24, atol=1e-5)
    pts = torch.randn(8, 50, 3)
    canon = to_canonical(pts, centre.expand(8, 3), R)
    assert torch.allclose((R @ canon.transpose(1, 2)).transpose(1, 2) + centre, pts, atol=1e-5)
    # the wrist sees the object where the canonical frame says: same offsets, in the wrist's axes
    assert torch.allclose(canon[:, 0] - t_prime, ((pts[:, 0] - position)[:, None] @ R)[:, 0], atol=1e-5)


def test_morphology_encoder_uses_the_graph():
    hand = load_hand(embedded_hands_dir() / 'allegro_like.urdf')
    mb = MorphologyBatch.from_graph(hand.graph)
    enc = MorphologyEncoder(dim=32, heads=4, layers=2).eval()
    out = enc(mb.features, mb.spatial, mb.parent, mb.child, mb.mask)
    assert out.shape == (1, 24, 32)
    assert torch.all(out[0, ~mb.mask[0]] == 0)
    torch.nn.init.normal_(enc.bias.parent.weight, std=1.0)
    rewired = enc(mb.features, mb.spatial, torch.zeros_like(mb.parent), mb.child, mb.mask)
    base = enc(mb.features, mb.spatial, mb.parent, mb.child, mb.mask)
    assert not torch.allclose(rewired, base)  # the parent matrix changes the representation


def test_point_encoder_is_rotation_invariant_and_sees_scale():
    """Tokens of a rotated cloud are the same (so one encoding serves every grasp frame), centres and normals
    rotate with it, and a scaled cloud gives other tokens (sizes are seen, not normalized away)."""
    pts, nrm = box_cloud()
    idx = farthest_point_sample(pts[None], 32)
    assert idx.shape == (1, 32) and len(set(idx[0].tolist())) == 32
    enc = PointTransformerEncoder(dim=32).eval()
    tok, centres, normals = enc(pts[None], nrm[None])
    assert tok.shape == (1, 32, 32) and centres.shape == normals.shape == (1, 32, 3)
    R = random_rotations(1, seed=5)[0]
    tok_r, centres_r, normals_r = enc((pts @ R.T)[None], (nrm @ R.T)[None])
    assert torch.allclose(tok_r, tok, atol=1e-4)
    assert torch.allclose(centres_r, centres @ R.T, atol=1e-5) and torch.allclose(normals_r, normals @ R.T,
                                                                                  atol=1e-5)
    tok_s, _, _ = enc(1.2 * pts[None], nrm[None])
    assert (tok_s - tok).abs().mean() > 0.05 * tok.abs().mean()


def test_hand_geometry_assigns_points_to_slots():
    hand = load_hand(embedded_hands_dir() / 'shadow_like.urdf')
    g = HandGeometry(hand, max_points=128)
    assert g.num_points == 128
    slots = set(g.slot.tolist())
    active = {i for i, j in enumerate(hand.mapping.slot_joint) if j}
    assert slots <= active | {PALM_TOKEN}
    distal = [i for i, name in enumerate(SLOT_NAMES) if name.endswith('J1') and hand.mapping.slot_joint[i]]
    assert len(distal) == 6 and all(s in slots for s in distal)  # every fingertip (and WRJ1) has its own token
    q, t = torch.rand(3, 24), 0.05 * torch.randn(3, 3)  # the kept points, moved alone, are the full sample's
    pts, nrm = g.points(t, None, q)
    full, full_n = hand.surface.world(hand.kinematics.forward(hand.canonical_to_joints(q), t, None))
    assert torch.equal(pts, full[:, g.keep]) and torch.equal(nrm, full_n[:, g.keep])


def test_contact_tokens_follow_the_object():
    """Moving the object next to the hand changes the contact tokens of the links near it; inactive slots stay
    0 and the palm token is always present."""
    hand = load_hand(embedded_hands_dir() / 'allegro_like.urdf')
    g = HandGeometry(hand, max_points=128)
    mb = MorphologyBatch.from_graph(hand.graph)
    pts, nrm = box_cloud(n=512)
    x = torch.zeros(2, X_DIM)
    x[0, :3] = torch.tensor([0.0, 0.0, 3.0])  # 30 cm away
    x[1, :3] = torch.tensor([0.0, 0.0, 0.5])  # 5 cm from the centre of a 5-8 cm box
    hidx = torch.zeros(2, dtype=torch.long)
    feats, slots = contact_inputs([g], hidx, x, mb.mask.expand(2, -1), mb.lower.expand(2, -1),
                                  mb.upper.expand(2, -1), pts.expand(2, -1, -1), nrm.expand(2, -1, -1))
    assert feats.shape == (2, 128, 14) and torch.all(torch.isfinite(feats))
    assert feats[0, :, 9].min() > feats[1, :, 9].min()  # distance feature: far hand vs near hand
    enc = ContactEncoder(32)
    tok = enc(feats, slots)
    assert tok.shape == (2, 25, 32)
    inactive = ~mb.mask[0]
    assert torch.all(tok[:, :24][:, inactive] == 0) and tok[:, PALM_TOKEN].abs().sum() > 0
    assert not torch.allclose(tok[0], tok[1])


def test_inactive_morph_tokens_are_not_attended():
    den = Denoiser(dim=32, heads=4, blocks=1).eval()
    morph = torch.randn(3, 24, 32)
    mask = torch.zeros(3, 24, dtype=torch.bool)
    mask[:, :8] = True
    pts = torch.randn(3, 16, 32)
    contact = torch.randn(3, 25, 32)
    x, t = torch.randn(3, X_DIM), torch.tensor([5, 50, 90])
    a = den(x, t, den.condition(morph, mask, pts), contact)
    morph2, contact2 = morph.clone(), contact.clone()
    morph2[:, 8:24] = 100.0  # garbage in masked slots must not matter
    contact2[:, 8:24] = -50.0
    b = den(x, t, den.condition(morph2, mask, pts), contact2)
    assert torch.allclose(a, b, atol=1e-5)


def test_attention_without_projected_keys_is_the_projected_attention():
    """CrossAttention.attend (the denoiser's morphology attention) is forward(keys_values(tokens)), values and
    gradients, with masked keys: the speed-up changes no function the shipped weights compute."""
    torch.manual_seed(3)
    att = CrossAttention(32, 4)
    with torch.no_grad():
        att.kv.bias.normal_()  # the key bias must cancel, the value bias must not
    h = torch.randn(5, 32, requires_grad=True)
    tokens = torch.randn(5, 25, 32, requires_grad=True)
    mask = torch.rand(5, 25) > 0.4
    mask[:, -1] = True
    ref = att(h, att.keys_values(tokens), mask)
    new = att.attend(h, tokens, mask)
    assert torch.allclose(ref, new, atol=1e-5)
    g_ref = torch.autograd.grad(ref.square().sum(), [h, tokens, att.kv.weight])
    g_new = torch.autograd.grad(new.square().sum(), [h, tokens, att.kv.weight])
    for a, b in zip(g_ref, g_new):
        assert torch.allclose(a, b, atol=1e-4)
    garbage = tokens.detach().clone()
    garbage[~mask] = 1e3  # masked keys are not attended
    assert torch.allclose(att.attend(h, garbage, mask), new, atol=1e-5)


def test_sampling_is_seeded_and_conditions_on_rotation():
    model = UniMorphGrasp(ModelConfig(dim=32, heads=4, morph_layers=1, denoiser_blocks=2, num_points=256)).eval()
    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    g = HandGeometry(hand, 64)
    mb = MorphologyBatch.from_graph(hand.graph)
    pts, nrm = box_cloud(n=256)
    R = random_rotations(4)

    def run(rot, seed):
        scheduler = DDIMScheduler(model.schedule, clip_sample=3.0)
        scheduler.set_timesteps(3)
        x = torch.randn(len(rot), X_DIM, generator=torch.Generator().manual_seed(seed))
        return sample(PoseDenoiser(model, g, mb, pts, nrm, rot), scheduler, x).x0
    a, b = run(R, 0), run(R, 0)
    assert a.shape == (4, X_DIM) and torch.equal(a, b)
    assert not torch.allclose(run(R.flip(0), 0), a)  # another rotation, another object view


def test_kinematic_tree_loss_weights_proximal_joints_more(shared_hand):
    hand = load_hand(shared_hand('shadow_hand'))
    mb = MorphologyBatch.from_graph(hand.graph)
    w = torch.as_tensor(hand.graph.loss_weights, dtype=torch.float32)[None]
    lo, hi, mask = mb.lower, mb.upper, mb.mask
    x0 = torch.zeros(1, X_DIM)
    prox, dist = x0.clone(), x0.clone()
    prox[0, 3 + 2] += 0.2  # FFJ4
    dist[0, 3 + 5] += 0.2 * float((hi - lo)[0, 2] / (hi - lo)[0, 5])  # FFJ1, same error in radians
    assert kinematic_tree_loss(prox, x0, mask, w, lo, hi) > kinematic_tree_loss(dist, x0, mask, w, lo, hi)


def test_physics_losses_see_penetration_contact_and_self_collision(shared_hand):
    hand = load_hand(shared_hand('allegro_hand'))
    surf = HandGeometry(hand, max_points=128)
    q24 = torch.zeros(1, 24)
    # a flat object: a square grid of points with +z normals
    grid = torch.linspace(-0.15, 0.15, 40)
    obj = torch.stack(torch.meshgrid(grid, grid, indexing='ij'), -1).reshape(-1, 2)
    obj = torch.cat([obj, torch.zeros(len(obj), 1)], -1)[None]
    nrm = torch.tensor([0.0, 0.0, 1.0]).expand_as(obj)
    w = LossWeights()
    above = physics_losses(surf.points(torch.tensor([[0.0, 0.0, 0.3]]), None, q24)[0], obj, nrm, surf, w)
    inside = physics_losses(surf.points(torch.tensor([[0.0, 0.0, -0.05]]), None, q24)[0], obj, nrm, surf, w)
    assert above['erf'].item() == 0 and inside['erf'].item() > 0.01
    assert above['spf'].item() == 0  # nothing within tau: no pull
    # self-collision: moving one point of a body onto a point of a non-adjacent body raises SRF by d_th / N_link
    pts = surf.points(torch.tensor([[0.0, 0.0, 0.3]]), None, q24)[0]
    base = physics_losses(pts, obj, nrm, surf, w)['srf'].item()
    i, j = [int(v) for v in torch.nonzero(surf.pair_mask)[0]]
    hit = pts.clone()
    hit[0, j] = hit[0, i]
    assert physics_losses(hit, obj, nrm, surf, w)['srf'].item() >= base + 2 * w.srf_threshold / surf.num_links - 1e-6


def test_cloud_index_finds_the_brute_force_neighbours_in_every_frame():
    """KD-tree look-ups in the object frame give the same k nearest points (and so the same signed distance) as a
    brute-force search in each sample's canonical frame."""
    from unimorph_grasp_ros.model.sdf import CloudIndex, cloud_sdf
    pts, nrm = box_cloud(n=400)
    objects = torch.stack([pts, pts * 1.3])
    group = torch.tensor([0, 1, 1, 0])
    R = random_rotations(4, seed=7)
    canon = objects[group] @ R
    canon_n = torch.stack([nrm, nrm])[group] @ R
    query = torch.randn(4, 50, 3) * 0.05
    index = CloudIndex(objects, group, R)
    idx = index.knn(query, torch.arange(4))
    brute = torch.cdist(query, canon).topk(8, dim=-1, largest=False).indices
    assert torch.equal(idx.sort(-1).values, brute.sort(-1).values)
    a = cloud_sdf(query, canon, canon_n, idx=idx)[0]
    b = cloud_sdf(query, canon, canon_n)[0]
    assert torch.allclose(a, b, atol=1e-6)
