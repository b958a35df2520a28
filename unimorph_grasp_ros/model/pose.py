"""Canonical pose <-> the diffusion model's normalized vector x0 (B, 33).

x0 = [t / POS_SCALE (3), rot6d (6), theta normalized to [-1, 1] by each slot's own joint limits (24)].
t is the wrist (root link) position relative to the object cloud's centroid, so the model is translation invariant;
rotation stays in the cloud's frame (we do not canonicalize rotation by R^-1: the object encoder sees the object as
it is, and the 6D representation is continuous). Inactive slots are 0 and are ignored by every loss.
"""

from __future__ import annotations

import torch

from ..morphology.rotations import matrix_to_rot6d, rot6d_to_matrix

POS_SCALE = 0.1  # metres per unit: wrists sit within ~0.05-0.25 m of an object's centre


def joint_limits(features: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Per-slot (lower, upper) from the morphology features (B, 24, 11)."""
    return features[..., 3], features[..., 4]


def encode(position: torch.Tensor, rotation: torch.Tensor, q24: torch.Tensor, mask: torch.Tensor,
           lower: torch.Tensor, upper: torch.Tensor) -> torch.Tensor:
    span = (upper - lower).clamp(min=1e-6)
    theta = torch.where(mask, 2 * (q24 - lower) / span - 1, torch.zeros_like(q24))
    return torch.cat([position / POS_SCALE, matrix_to_rot6d(rotation), theta], dim=-1)


def decode(x0: torch.Tensor, mask: torch.Tensor, lower: torch.Tensor,
           upper: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """x0 -> (position (B,3), rotation (B,3,3), q24 (B,24)); angles clamped into the limits."""
    position = x0[..., :3] * POS_SCALE
    rotation = rot6d_to_matrix(x0[..., 3:9])
    theta = (x0[..., 9:].clamp(-1, 1) + 1) / 2 * (upper - lower) + lower
    return position, rotation, torch.where(mask, theta, torch.zeros_like(theta))


def pose_mask(mask: torch.Tensor) -> torch.Tensor:
    """Which of the 33 entries of x0 are real (translation and rotation always; angles where active)."""
    return torch.cat([torch.ones(*mask.shape[:-1], 9, dtype=torch.bool, device=mask.device), mask.bool()], dim=-1)
