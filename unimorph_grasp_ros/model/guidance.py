"""Physics-guided sampling: each clean-pose estimate moved by minus `scale` times the gradient of the penetration
terms (ERF + SRF, model/losses.py) of its hand surface points against the object cloud.

SPF is left out: its pull (the gradient of sqrt(d) grows without bound near the surface) drove samples into the
object, and the verifier's squeeze closes the last millimetres anyway (docs/decisions.md).
The gradient is taken on the CPU, where FK and the KD-tree live, whatever device the network runs on.
"""

from __future__ import annotations

from collections.abc import Callable

import torch

from .contact import HandGeometry
from .losses import LossWeights, physics_losses
from .pose import decode
from .sdf import CloudIndex


def physics_guidance(scale: float, geometry: HandGeometry, mask: torch.Tensor, lower: torch.Tensor,
                     upper: torch.Tensor, obj_pts: torch.Tensor, obj_nrm: torch.Tensor, index: CloudIndex,
                     weights: LossWeights | None = None) -> Callable[[torch.Tensor, torch.Tensor], torch.Tensor]:
    """guidance(x0_hat (n, 27), t) -> the correction to add, for one hand (mask, limits (n, 24)) and each sample's
    canonical-frame cloud (n, N, 3) with normals; `index` finds each hand point's nearest cloud points."""
    w = weights or LossWeights()

    def guide(x0: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        x = x0.detach().cpu().requires_grad_(True)
        t_prime, q = decode(x, mask, lower, upper)
        pts, _ = geometry.points(t_prime, None, q)
        phys = physics_losses(pts, obj_pts, obj_nrm, geometry, w, idx=index.knn(pts, torch.arange(len(pts))))
        energy = (w.erf * phys['erf'] + w.srf * phys['srf']).sum()
        (g,) = torch.autograd.grad(energy, x)
        return (-scale * g).to(x0.device)
    return guide
