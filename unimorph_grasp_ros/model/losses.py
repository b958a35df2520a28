"""Training objective (paper Eq. 10): L_recon + L_m + a_spf L_spf + a_erf L_erf + a_srf L_srf.

The physics terms (App. B) act on hand surface points reconstructed by differentiable FK from the predicted clean
pose x0_hat; they are weighted by alpha_bar_t because x0_hat is meaningless at the noisy end of the chain.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from ..morphology import Hand
from .pose import decode, pose_mask


@dataclass
class LossWeights:
    recon: float = 1.0
    kinematic: float = 1.0
    spf: float = 0.1
    erf: float = 1.0
    srf: float = 0.1
    spf_threshold: float = 0.02  # tau [m]: hand points this close to the object are pulled onto it
    srf_threshold: float = 0.005  # d_th [m]


def reconstruction_loss(eps_pred: torch.Tensor, eps: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
    """||eps - eps_phi||^2 over the real entries of the pose (inactive slots excluded)."""
    pm = pose_mask(mask).float()
    return ((eps_pred - eps).square() * pm).sum(-1).div(pm.sum(-1)).mean()


def kinematic_tree_loss(x0_pred: torch.Tensor, x0: torch.Tensor, mask: torch.Tensor, weights: torch.Tensor,
                        lower: torch.Tensor, upper: torch.Tensor,
                        sample_weight: torch.Tensor | None = None) -> torch.Tensor:
    """L_m (paper Eq. 10): translation and 6D rotation errors plus w_i-weighted joint-angle errors in radians."""
    _, _, q_pred = decode(x0_pred, mask, lower, upper)
    _, _, q_true = decode(x0, mask, lower, upper)
    l_t = (x0_pred[:, :3] - x0[:, :3]).square().sum(-1)
    l_r = (x0_pred[:, 3:9] - x0[:, 3:9]).square().sum(-1)
    l_q = (mask.float() * weights * (q_pred - q_true).square()).sum(-1)
    per = l_t + l_r + l_q
    return (per * sample_weight).mean() if sample_weight is not None else per.mean()


class HandSurface:
    """One hand's surface sample and the body pairs that self-penetration may test, as tensors."""

    def __init__(self, hand: Hand, max_points: int = 256):
        self.hand = hand
        surf = hand.surface
        keep = torch.linspace(0, len(surf.points) - 1, min(max_points, len(surf.points))).long()
        self.keep = keep
        body = torch.as_tensor(surf.body_index)[keep]
        adjacent = torch.zeros(int(body.max()) + 1, int(body.max()) + 1, dtype=torch.bool)
        for a, b in hand.self_collision_pairs:
            adjacent[a, b] = adjacent[b, a] = True
        adjacent.fill_diagonal_(True)
        self.pair_mask = ~adjacent[body[:, None], body[None, :]]  # (P, P) pairs to test
        self.num_links = len(hand.kinematics.link_names)

    def points(self, position: torch.Tensor, rotation: torch.Tensor, q24: torch.Tensor) -> torch.Tensor:
        q = self.hand.canonical_to_joints(q24)
        poses = self.hand.kinematics.forward(q, position, rotation)
        pts, _ = self.hand.surface.world(poses)
        return pts[:, self.keep]


def physics_losses(hand_pts: torch.Tensor, obj_pts: torch.Tensor, obj_normals: torch.Tensor,
                   surface: HandSurface, w: LossWeights) -> dict[str, torch.Tensor]:
    """Per-sample SPF, ERF, SRF (B,) for hand points (B, P, 3) against an object cloud (B, N, 3) with normals."""
    d = torch.cdist(hand_pts, obj_pts)  # (B, P, N)
    dmin, nn_idx = d.min(-1)
    near = (dmin < w.spf_threshold).float()
    spf = (near * dmin.clamp(min=1e-9).sqrt()).sum(-1) / (near.sum(-1) + 1e-6)
    o = torch.gather(obj_pts, 1, nn_idx[..., None].expand(-1, -1, 3))
    n = torch.gather(obj_normals, 1, nn_idx[..., None].expand(-1, -1, 3))
    sdf = ((hand_pts - o) * n).sum(-1)  # signed distance to the nearest surface point's tangent plane
    erf = (-sdf).clamp(min=0).mean(-1)
    dh = torch.cdist(hand_pts, hand_pts)
    srf = ((w.srf_threshold - dh).clamp(min=0) * surface.pair_mask).sum((-1, -2)) / surface.num_links
    return {'spf': spf, 'erf': erf, 'srf': srf}
