"""Canonical pose <-> the diffusion model's vector x0 (B, 27), in the paper's canonical frame (Sec. 4.1).

Following SceneDiffuser, each grasp is expressed in its own wrist-rotation frame: the object cloud is rotated by
R^-1 (p' = R^T (p - c), c the cloud's centroid), so the model generates only the wrist position t' = R^T (t - c)
and the joint angles, with the wrist orientation fixed to the identity. R is drawn at inference (uniformly, or
inside an approach cone) and the world pose is R, R t' + c.
x0 = [t' / POS_SCALE (3), theta normalized to [-1, 1] by each slot's own joint limits (24)]; inactive slots are 0.
"""

from __future__ import annotations

import torch

from ..morphology.canonical import NUM_SLOTS

POS_SCALE = 0.1  # metres per unit: wrists sit within ~0.05-0.25 m of an object's centre
X_DIM = 3 + NUM_SLOTS


def to_canonical(points: torch.Tensor, centre: torch.Tensor, rotation: torch.Tensor) -> torch.Tensor:
    """Object-frame points (..., N, 3) -> the grasp's canonical frame R^T (p - c); `centre` (..., 3)."""
    return (points - centre[..., None, :]) @ rotation


def canonical_position(position: torch.Tensor, centre: torch.Tensor, rotation: torch.Tensor) -> torch.Tensor:
    """Wrist position (..., 3) in the object frame -> t' = R^T (t - c)."""
    return ((position - centre)[..., None, :] @ rotation)[..., 0, :]


def world_position(t_prime: torch.Tensor, centre: torch.Tensor, rotation: torch.Tensor) -> torch.Tensor:
    """t' (..., 3) -> R t' + c, the wrist position in the object (cloud) frame."""
    return (rotation @ t_prime[..., None])[..., 0] + centre


def encode(t_prime: torch.Tensor, q24: torch.Tensor, mask: torch.Tensor, lower: torch.Tensor,
           upper: torch.Tensor) -> torch.Tensor:
    span = (upper - lower).clamp(min=1e-6)
    theta = torch.where(mask, 2 * (q24 - lower) / span - 1, torch.zeros_like(q24))
    return torch.cat([t_prime / POS_SCALE, theta], dim=-1)


def decode(x0: torch.Tensor, mask: torch.Tensor, lower: torch.Tensor,
           upper: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """x0 -> (t' (B, 3) in metres, q24 (B, 24)); angles clamped into the limits."""
    t_prime = x0[..., :3] * POS_SCALE
    theta = (x0[..., 3:].clamp(-1, 1) + 1) / 2 * (upper - lower) + lower
    return t_prime, torch.where(mask, theta, torch.zeros_like(theta))


def pose_mask(mask: torch.Tensor) -> torch.Tensor:
    """Which of the 27 entries of x0 are real (the translation always; angles where the slot is active)."""
    return torch.cat([torch.ones(*mask.shape[:-1], 3, dtype=torch.bool, device=mask.device), mask.bool()], dim=-1)
