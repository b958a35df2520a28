"""Convex hulls with a bounded vertex count: pybullet's GJK cost grows with hull vertices (Shadow's thumb meshes
have ~2000 hull vertices, 5-8x slower steps than 32)."""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull

from ...clouds.sampling import farthest_point_indices

MAX_HULL_VERTICES = 64  # V-HACD's default cap per piece


def farthest_points(points: np.ndarray, k: int) -> np.ndarray:
    """k points spread by farthest-point sampling from the lowest point in x (then y, z): no seed needed."""
    start = int(np.argmin(points @ np.array([1.0, 1e-3, 1e-6])))
    return points[farthest_point_indices(points, k, start)]


def limit_vertices(verts: np.ndarray, cap: int = MAX_HULL_VERTICES) -> np.ndarray:
    """Hull vertices thinned to `cap` by farthest-point sampling (the thinned hull lies inside the original)."""
    verts = verts[ConvexHull(verts).vertices]
    if len(verts) <= cap:
        return verts
    return farthest_points(verts, cap)
