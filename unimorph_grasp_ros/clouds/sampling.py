"""Farthest-point sampling, the one implementation (numpy only: simulation workers use it and import no torch)."""

from __future__ import annotations

import numpy as np


def farthest_point_indices(points: np.ndarray, k: int, start: int = 0) -> np.ndarray:
    """Indices of k of the (N, D) `points` spread by farthest-point sampling from index `start`: each next point is
    the one farthest from those taken (first maximum on ties), so coverage beats a random subset and the same
    input gives the same output. k >= N returns every index in order."""
    n = len(points)
    if k >= n:
        return np.arange(n)
    idx = np.empty(k, dtype=np.int64)
    idx[0] = start
    dist = np.sum((points - points[start]) ** 2, axis=1)
    for i in range(1, k):
        idx[i] = int(np.argmax(dist))
        dist = np.minimum(dist, np.sum((points - points[idx[i]]) ** 2, axis=1))
    return idx
