"""Outward normals for a raw object cloud (cameras give points only; the model, the physics losses and the
optimization planner all need normals)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree


def estimate_normals(points: np.ndarray, k: int = 16) -> np.ndarray:
    """PCA normal of each point's k-neighbourhood, flipped to point away from the cloud's centroid.

    The centroid rule is right for the convex-ish, single objects a grasp request holds; on deep concavities a few
    normals may point inward, which the consumers tolerate (they use normals for signs near the surface only).
    """
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) < 3:
        raise ValueError('need at least 3 points to estimate normals')
    k = min(k, len(pts))
    _, idx = cKDTree(pts).query(pts, k=k)
    nb = pts[idx] - pts[idx].mean(1, keepdims=True)
    cov = np.einsum('nki,nkj->nij', nb, nb)
    _, vecs = np.linalg.eigh(cov)
    n = vecs[:, :, 0]  # eigenvector of the smallest eigenvalue
    out = pts - pts.mean(0)
    n = np.where((np.einsum('ni,ni->n', n, out) < 0)[:, None], -n, n)
    return (n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)).astype(np.float32)
