"""Signed distance of query points to an object given as a point cloud with outward normals.

The distance to the nearest point's tangent plane alone is fragile: one badly oriented or edge-blurred normal gives
a point centimetres outside the object a deep "inside" reading (measured on validation grasps: half of the verified
grasps had a point read > 5 mm inside with estimated normals). An inverse-distance-weighted vote of the k nearest
tangent planes, as the optimization planner's signed-distance grid does, brings that to a few percent.
"""

from __future__ import annotations

import numpy as np
import torch
from scipy.spatial import cKDTree

SOFTENING = 0.002  # m: weights 1 / (d^2 + s^2), so a point on the surface does not take all the weight


def cloud_sdf(query: torch.Tensor, points: torch.Tensor, normals: torch.Tensor, k: int = 8,
              idx: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """query (B, P, 3), cloud (B, N, 3) + unit normals -> signed distance (B, P), positive outside, differentiable
    in the query; the nearest cloud point's distance (B, P) and index (B, P). `idx` (B, P, k): the k nearest
    cloud points of each query, when already known (CloudIndex); else found by brute force."""
    if idx is None:
        idx = torch.cdist(query, points).topk(min(k, points.shape[1]), dim=-1, largest=False).indices
    B, P, K = idx.shape
    flat = idx.reshape(B, -1, 1).expand(-1, -1, 3)
    o = torch.gather(points, 1, flat).view(B, P, K, 3)
    n = torch.gather(normals, 1, flat).view(B, P, K, 3)
    offset = query[:, :, None] - o
    d = offset.norm(dim=-1)
    plane = (offset * n).sum(-1)
    w = 1.0 / (d.detach() ** 2 + SOFTENING ** 2)
    return (w * plane).sum(-1) / w.sum(-1), d[..., 0], idx[..., 0]


class CloudIndex:
    """k-nearest look-ups in each sample's object cloud through one KD-tree per object, built in the object frame
    and shared by every sample (and rotation) of that object: brute force over (samples x hand points x cloud
    points) was half of the sampling time. Indices are the same in the object frame and in each sample's
    canonical frame (the points are only rotated)."""

    def __init__(self, points: torch.Tensor, group: torch.Tensor, rotation: torch.Tensor):
        """points (O, N, 3) in the object frame; sample b sees object group[b] rotated by rotation[b]."""
        self.trees = [cKDTree(p.detach().cpu().double().numpy()) for p in points]
        self.group = group.cpu()
        self.rotation = rotation.detach().cpu().double()

    def knn(self, query: torch.Tensor, rows: torch.Tensor, k: int = 8) -> torch.Tensor:
        """(b, P, k) indices of the k nearest points for canonical-frame queries (b, P, 3) of samples `rows`."""
        q = (query.detach().cpu().double() @ self.rotation[rows].transpose(1, 2)).numpy()  # back to object frame
        out = np.zeros(q.shape[:2] + (k,), dtype=np.int64)
        groups = self.group[rows].numpy()
        for o in np.unique(groups):
            sel = groups == o
            _, idx = self.trees[o].query(q[sel].reshape(-1, 3), k=k, workers=torch.get_num_threads())
            out[sel] = np.asarray(idx).reshape(int(sel.sum()), q.shape[1], k)
        return torch.as_tensor(out, device=query.device)
