"""Outward normals for a raw object cloud (cameras give points only; the model, the physics losses and the
optimization planner all need normals)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

ORIENTATIONS = ('centroid', 'visibility')


def estimate_normals(points: np.ndarray, k: int = 16, orientation: str = 'centroid') -> np.ndarray:
    """PCA normal of each point's k-neighbourhood, oriented outward.

    'centroid' flips each normal away from the cloud's centroid: right on convex-ish objects, wrong wherever the
    surface faces the centroid's side (concavities, the ends of elongated objects). 'visibility' keeps the side
    along which a short ray from the point meets fewer other points of the cloud (outside is empty space, inside
    runs into the far wall), falling back to the centroid rule where both sides are equally empty or full.
    """
    if orientation not in ORIENTATIONS:
        raise ValueError(f'orientation must be one of {ORIENTATIONS}, got {orientation!r}')
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) < 3:
        raise ValueError('need at least 3 points to estimate normals')
    k = min(k, len(pts))
    tree = cKDTree(pts)
    _, idx = tree.query(pts, k=k)
    nb = pts[idx] - pts[idx].mean(1, keepdims=True)
    cov = np.einsum('nki,nkj->nij', nb, nb)
    _, vecs = np.linalg.eigh(cov)
    n = vecs[:, :, 0]  # eigenvector of the smallest eigenvalue
    out = pts - pts.mean(0)
    n = np.where((np.einsum('ni,ni->n', n, out) < 0)[:, None], -n, n)
    if orientation == 'visibility':
        n = _visibility(pts, n, tree)
    return (n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)).astype(np.float32)


def _visibility(pts: np.ndarray, n: np.ndarray, tree: cKDTree, samples: int = 8) -> np.ndarray:
    """Flip normals whose ray meets more cloud points than the opposite ray (rays of the object's size, probed
    with balls a few point spacings wide, starting clear of the point's own neighbourhood)."""
    spacing = float(np.median(tree.query(pts, k=2)[0][:, 1]))
    extent = float(np.max(np.ptp(pts, axis=0)))
    r = 2.5 * spacing
    s = np.linspace(2 * r, max(extent, 3 * r), samples)
    hits = []
    for sign in (1.0, -1.0):
        probes = pts[:, None] + sign * s[None, :, None] * n[:, None]  # (N, S, 3)
        counts = tree.query_ball_point(probes.reshape(-1, 3), r, return_length=True).reshape(len(pts), samples)
        hits.append((counts > 0).sum(1))
    flip = hits[0] > hits[1]
    return np.where(flip[:, None], -n, n)
