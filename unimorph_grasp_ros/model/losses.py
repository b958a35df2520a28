"""Training objective (paper Eq. 10): L_recon + L_m + a_spf L_spf + a_erf L_erf + a_srf L_srf.

The physics terms (App. B) act on hand surface points reconstructed by differentiable FK from the predicted clean
pose x0_hat; they are weighted by alpha_bar_t because x0_hat is meaningless at the noisy end of the chain.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch

from .contact import HandGeometry
from .pose import decode, pose_mask
from .sdf import cloud_sdf


@dataclass
class LossWeights:
    recon: float = 1.0
    kinematic: float = 1.0
    spf: float = 0.1
    erf: float = 1.0
    srf: float = 0.1
    spf_threshold: float = 0.02  # tau [m]: hand points this close to the object are pulled onto it
    srf_threshold: float = 0.005  # d_th [m]


def reconstruction_loss(pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor,
                        sample_weight: torch.Tensor | None = None) -> torch.Tensor:
    """||target - f_phi||^2 over the real entries of the pose (inactive slots excluded); the target is the noise,
    the clean pose or v (model/scheduler.py). The paper's L_recon is the noise case."""
    pm = pose_mask(mask).float()
    per = ((pred - target).square() * pm).sum(-1).div(pm.sum(-1))
    return (per * sample_weight).mean() if sample_weight is not None else per.mean()


def kinematic_tree_loss(x0_pred: torch.Tensor, x0: torch.Tensor, mask: torch.Tensor, weights: torch.Tensor,
                        lower: torch.Tensor, upper: torch.Tensor,
                        sample_weight: torch.Tensor | None = None) -> torch.Tensor:
    """L_m (paper Eq. 10) in the canonical frame: translation error (normalized units) plus w_i-weighted joint-angle
    errors in radians. The rotation term of the paper is 0 here: the rotation is given, not generated."""
    _, q_pred = decode(x0_pred, mask, lower, upper)
    _, q_true = decode(x0, mask, lower, upper)
    l_t = (x0_pred[:, :3] - x0[:, :3]).square().sum(-1)
    l_q = (mask.float() * weights * (q_pred - q_true).square()).sum(-1)
    per = l_t + l_q
    return (per * sample_weight).mean() if sample_weight is not None else per.mean()


def physics_losses(hand_pts: torch.Tensor, obj_pts: torch.Tensor, obj_normals: torch.Tensor,
                   surface: HandGeometry, w: LossWeights, idx: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
    """Per-sample SPF, ERF, SRF (B,) for hand points (B, P, 3) against an object cloud (B, N, 3) with normals.
    SDF_O is the k-nearest tangent-plane vote of model/sdf.py (`idx`: the nearest cloud points, if known)."""
    sdf, dmin, _ = cloud_sdf(hand_pts, obj_pts, obj_normals, idx=idx)
    near = (dmin < w.spf_threshold).float()
    spf = (near * dmin.clamp(min=1e-9).sqrt()).sum(-1) / (near.sum(-1) + 1e-6)
    erf = (-sdf).clamp(min=0).mean(-1)
    dh = torch.cdist(hand_pts, hand_pts)
    srf = ((w.srf_threshold - dh).clamp(min=0) * surface.pair_mask).sum((-1, -2)) / surface.num_links
    return {'spf': spf, 'erf': erf, 'srf': srf}
