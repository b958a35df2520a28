"""Convex hulls with a bounded vertex count: pybullet's GJK cost grows with hull vertices (Shadow's thumb meshes
have ~2000 hull vertices, 5-8x slower steps than 32)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

MAX_HULL_VERTICES = 64  # V-HACD's default cap per piece


def farthest_points(points: np.ndarray, k: int) -> np.ndarray:
    """k points spread by farthest-point sampling from a deterministic start (same input, same output)."""
    idx = [int(np.argmin(points @ np.array([1.0, 1e-3, 1e-6])))]
    dist = np.linalg.norm(points - points[idx[0]], axis=1)
    for _ in range(1, min(k, len(points))):
        idx.append(int(np.argmax(dist)))
        dist = np.minimum(dist, np.linalg.norm(points - points[idx[-1]], axis=1))
    return points[idx]


def limit_vertices(verts: np.ndarray, cap: int = MAX_HULL_VERTICES) -> np.ndarray:
    """Hull vertices thinned to `cap` by farthest-point sampling (the thinned hull lies inside the original)."""
    verts = verts[ConvexHull(verts).vertices]
    if len(verts) <= cap:
        return verts
    return farthest_points(verts, cap)
