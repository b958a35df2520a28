"""Contact tokens: where the noisy hand is relative to the object, per canonical slot.

The denoiser has to place fingers on a surface to the millimetre, and a single hand token attending to global
object tokens did not learn that on the compute this project has (docs/model.md: object swaps moved its samples by
~2 mm). So every denoising step runs FK of the noisy pose x_t, samples the hand surface, and measures each surface
point against the object cloud (signed distance, direction and normal of the nearest object point, all in the
grasp's canonical frame). A small PointNet pools those points into one token per canonical slot (the links that
slot's joint moves; token 24 is the palm), which joins that slot's morphology token in the denoiser's morphology
cross-attention. The features are inputs computed from x_t, so they need no gradient.
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from ..morphology import Hand
from ..morphology.canonical import NUM_SLOTS
from ..morphology.surface import SurfacePoints
from .pose import decode
from .sdf import CloudIndex, cloud_sdf

PALM_TOKEN = NUM_SLOTS  # token index of surface points no slot joint moves
NUM_TOKENS = NUM_SLOTS + 1
POINT_FEATURES = 14
CONTACT_SCALE = 0.02  # m: distances to the object, in these units (contact is decided within ~1-2 cm)
HAND_SCALE = 0.1  # m: hand points relative to the wrist


class HandGeometry:
    """One hand's surface sample (fixed, deterministic), the canonical slot of each point, and the body pairs that
    self-penetration tests; shared by the contact tokens and the physics losses."""

    def __init__(self, hand: Hand, max_points: int = 128):
        self.hand = hand
        surf = hand.surface
        keep = np.linspace(0, len(surf.points) - 1, min(max_points, len(surf.points))).round().astype(int)
        self.keep = torch.as_tensor(keep)
        # only the kept points are moved by FK (the full sample is 8x larger: most of the hand's transform time)
        self.surface = SurfacePoints(surf.points[keep], surf.normals[keep], surf.link_index[keep],
                                     surf.body_index[keep])
        link_slot = _link_slots(hand)
        self.slot = torch.as_tensor([link_slot[hand.kinematics.link_names[i]] for i in self.surface.link_index])
        body = torch.as_tensor(self.surface.body_index)
        adjacent = torch.zeros(int(body.max()) + 1, int(body.max()) + 1, dtype=torch.bool)
        for a, b in hand.self_collision_pairs:
            adjacent[a, b] = adjacent[b, a] = True
        adjacent.fill_diagonal_(True)
        self.pair_mask = ~adjacent[body[:, None], body[None, :]]  # (P, P) pairs to test
        self.num_links = len(hand.kinematics.link_names)

    @property
    def num_points(self) -> int:
        return len(self.keep)

    def points(self, position: torch.Tensor, rotation: torch.Tensor | None,
               q24: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Surface points and outward normals (B, P, 3) of the hand at wrist pose (position, rotation or identity)
        with canonical angles q24."""
        q = self.hand.canonical_to_joints(q24)
        poses = self.hand.kinematics.forward(q, position, rotation)
        return self.surface.world(poses)


def _link_slots(hand: Hand) -> dict[str, int]:
    """Each link's token: the slot of the nearest actuated ancestor joint that fills a slot (mimic joints and
    unmapped joints pass to their ancestors), or the palm token."""
    slot_of = {j: i for i, j in enumerate(hand.mapping.slot_joint) if j}
    tree = hand.tree
    out = {}
    for link in hand.kinematics.link_names:
        joint = tree._actuated_ancestor(link)
        while joint is not None and joint not in slot_of:
            joint = tree.joints[joint].parent_joint
        out[link] = slot_of[joint] if joint is not None else PALM_TOKEN
    return out


@torch.no_grad()
def point_features(hand_pts: torch.Tensor, hand_nrm: torch.Tensor, wrist: torch.Tensor, obj_pts: torch.Tensor,
                   obj_nrm: torch.Tensor, idx: torch.Tensor | None = None) -> torch.Tensor:
    """(B, P, POINT_FEATURES) per hand point, all in the canonical frame: position relative to the wrist, surface
    normal, direction and distance to the nearest object point, signed distance (model/sdf.py), and the nearest
    point's normal. `obj_pts` / `obj_nrm` (B, N, 3); `idx` the hand points' nearest cloud points, if known."""
    sdf, d, nn_idx = cloud_sdf(hand_pts, obj_pts, obj_nrm, idx=idx)  # (B, P); sdf > 0 outside
    o = torch.gather(obj_pts, 1, nn_idx[..., None].expand(-1, -1, 3))
    n = torch.gather(obj_nrm, 1, nn_idx[..., None].expand(-1, -1, 3))
    v = o - hand_pts
    return torch.cat([(hand_pts - wrist[:, None]) / HAND_SCALE, hand_nrm, v / d[..., None].clamp(min=1e-6),
                      (d / CONTACT_SCALE).clamp(max=5.0)[..., None],
                      (sdf / CONTACT_SCALE).clamp(-3.0, 5.0)[..., None], n], -1)


@torch.no_grad()
def contact_inputs(geoms: list[HandGeometry], hand_idx: torch.Tensor, x_t: torch.Tensor, mask: torch.Tensor,
                   lower: torch.Tensor, upper: torch.Tensor, obj_pts: torch.Tensor, obj_nrm: torch.Tensor,
                   index: CloudIndex | None = None) -> tuple[torch.Tensor, torch.Tensor]:
    """Per-point features (B, P, F) and token index (B, P) of noisy poses x_t (B, 27), each sample's hand
    `geoms[hand_idx[b]]` and its object cloud in the canonical frame (B, N, 3). Every hand gives P points.
    `index` finds nearest points by KD-tree (same result as brute force, faster)."""
    t_prime, q24 = decode(x_t, mask, lower, upper)
    B, P = x_t.shape[0], geoms[int(hand_idx[0])].num_points
    feats = torch.zeros(B, P, POINT_FEATURES, dtype=x_t.dtype, device=x_t.device)
    slots = torch.zeros(B, P, dtype=torch.long, device=x_t.device)
    for h in hand_idx.unique().tolist():
        sel = torch.nonzero(hand_idx == h).squeeze(1)
        g = geoms[h]
        pts, nrm = g.points(t_prime[sel].cpu(), None, q24[sel].cpu())
        pts, nrm = pts.to(x_t.device), nrm.to(x_t.device)
        idx = index.knn(pts, sel) if index is not None else None
        feats[sel] = point_features(pts, nrm, t_prime[sel], obj_pts[sel], obj_nrm[sel], idx)
        slots[sel] = g.slot.to(x_t.device)
    return feats, slots


class ContactEncoder(nn.Module):
    """Per-point features -> PointNet (shared MLP, max + mean pool per token) -> NUM_TOKENS tokens (B, 25, D);
    tokens without points are 0."""

    def __init__(self, dim: int, hidden: int = 64):
        super().__init__()
        self.point_mlp = nn.Sequential(nn.Linear(POINT_FEATURES, hidden), nn.GELU(), nn.Linear(hidden, hidden),
                                       nn.GELU())
        self.out = nn.Sequential(nn.Linear(2 * hidden, dim), nn.GELU(), nn.Linear(dim, dim))

    def forward(self, feats: torch.Tensor, slots: torch.Tensor) -> torch.Tensor:
        B, P, _ = feats.shape
        h = self.point_mlp(feats)  # (B, P, H)
        H = h.shape[-1]
        index = slots[..., None].expand(-1, -1, H)
        mx = torch.zeros(B, NUM_TOKENS, H, dtype=h.dtype, device=h.device).scatter_reduce(
            1, index, h, reduce='amax', include_self=False)
        sm = torch.zeros(B, NUM_TOKENS, H, dtype=h.dtype, device=h.device).scatter_add(1, index, h)
        count = torch.zeros(B, NUM_TOKENS, dtype=h.dtype, device=h.device).scatter_add(
            1, slots, torch.ones_like(slots, dtype=h.dtype))
        present = (count > 0)[..., None]
        pooled = torch.cat([mx, sm / count.clamp(min=1)[..., None]], -1)
        return self.out(pooled) * present
