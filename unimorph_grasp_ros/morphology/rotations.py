"""Rotation helpers shared by FK, the model and the message adapters (torch, batched)."""

from __future__ import annotations

import torch


def rot6d_to_matrix(r6: torch.Tensor) -> torch.Tensor:
    """6D rotation (first two columns of R, Zhou et al.) -> (..., 3, 3) via Gram-Schmidt."""
    a1, a2 = r6[..., 0:3], r6[..., 3:6]
    b1 = torch.nn.functional.normalize(a1, dim=-1)
    b2 = torch.nn.functional.normalize(a2 - (b1 * a2).sum(-1, keepdim=True) * b1, dim=-1)
    b3 = torch.cross(b1, b2, dim=-1)
    return torch.stack((b1, b2, b3), dim=-1)


def matrix_to_rot6d(R: torch.Tensor) -> torch.Tensor:
    """(..., 3, 3) -> (..., 6): the first two columns, stacked column after column."""
    return torch.cat((R[..., :, 0], R[..., :, 1]), dim=-1)


def quaternion_to_matrix(q: torch.Tensor) -> torch.Tensor:
    """Quaternions (..., 4) in ROS order (x, y, z, w) -> rotation matrices."""
    q = torch.nn.functional.normalize(q, dim=-1)
    x, y, z, w = q.unbind(-1)
    return torch.stack((
        1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w),
        2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w),
        2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y),
    ), dim=-1).reshape(q.shape[:-1] + (3, 3))


def matrix_to_quaternion(R: torch.Tensor) -> torch.Tensor:
    """Rotation matrices -> quaternions (x, y, z, w), w >= 0 (numerically stable branch choice)."""
    m = R.reshape(-1, 3, 3)
    tr = m[:, 0, 0] + m[:, 1, 1] + m[:, 2, 2]
    cands = torch.stack((
        torch.stack((m[:, 2, 1] - m[:, 1, 2], m[:, 0, 2] - m[:, 2, 0], m[:, 1, 0] - m[:, 0, 1], 1 + tr), -1),
        torch.stack((1 + m[:, 0, 0] - m[:, 1, 1] - m[:, 2, 2], m[:, 0, 1] + m[:, 1, 0], m[:, 0, 2] + m[:, 2, 0],
                     m[:, 2, 1] - m[:, 1, 2]), -1),
        torch.stack((m[:, 0, 1] + m[:, 1, 0], 1 - m[:, 0, 0] + m[:, 1, 1] - m[:, 2, 2], m[:, 1, 2] + m[:, 2, 1],
                     m[:, 0, 2] - m[:, 2, 0]), -1),
        torch.stack((m[:, 0, 2] + m[:, 2, 0], m[:, 1, 2] + m[:, 2, 1], 1 - m[:, 0, 0] - m[:, 1, 1] + m[:, 2, 2],
                     m[:, 1, 0] - m[:, 0, 1]), -1),
    ), 1)  # (N, 4 candidates, 4)
    diag = torch.stack((tr, m[:, 0, 0], m[:, 1, 1], m[:, 2, 2]), -1)
    best = cands[torch.arange(m.shape[0]), diag.argmax(-1)]
    q = torch.nn.functional.normalize(best, dim=-1)
    q = torch.where(q[:, 3:4] < 0, -q, q)
    return q.reshape(R.shape[:-2] + (4,))
