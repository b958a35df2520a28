"""Collision shapes from an object point cloud (what the node receives): four candidates, measured against the mesh.

- `hull`: one convex hull of all points. Cheapest; fills every concavity.
- `clusters`: k-means clusters of the points, one convex hull each. Keeps coarse concavities, builds in milliseconds.
- `reconstruct`: occupancy grid -> closed, filled volume -> marching cubes surface -> convex parts (V-HACD where
  a piece is not convex). Closest to a mesh when the cloud covers the object; slowest to build.
- `spheres`: a compound of spheres on a voxel-downsampled shell, pulled inward by their radius. Follows any shape,
  costs contact queries.
Which one is the default is decided by verdict agreement with the true mesh (benchmarks/bench_verifier.py,
docs/verifier.md).
"""

from __future__ import annotations

import numpy as np
import trimesh
from scipy import ndimage
from scipy.cluster.vq import kmeans2
from scipy.spatial import ConvexHull

from .decompose import convex_parts
from .hulls import farthest_points, limit_vertices

CLOUD_SHAPES = ('hull', 'clusters', 'reconstruct', 'spheres')


def clean_points(points: np.ndarray) -> np.ndarray:
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    pts = pts[np.all(np.isfinite(pts), axis=1)]
    if len(pts) < 4:
        raise ValueError(f'point cloud has {len(pts)} finite points; at least 4 are needed for a collision shape')
    return pts


def _solid(verts: np.ndarray, min_volume: float) -> bool:
    try:
        return ConvexHull(verts).volume > min_volume
    except Exception:  # qhull rejects flat or degenerate sets
        return False


def hull_shape(points: np.ndarray) -> list[np.ndarray]:
    return [limit_vertices(points)]


def cluster_shape(points: np.ndarray, k: int = 8) -> list[np.ndarray]:
    k = max(1, min(k, len(points) // 8))
    _, label = kmeans2(points, farthest_points(points, k), iter=20, minit='matrix')
    parts = []
    min_volume = 1e-4 * float(np.prod(np.ptp(points, axis=0)))
    for c in range(k):
        p = points[label == c]
        if len(p) >= 4 and _solid(p, min_volume):  # a flat cluster: its neighbours cover it
            parts.append(limit_vertices(p))
    return parts or hull_shape(points)


def _occupancy(points: np.ndarray, pitch: float) -> tuple[np.ndarray, np.ndarray]:
    lo = points.min(0) - 2 * pitch
    idx = np.floor((points - lo) / pitch).astype(int)
    grid = np.zeros(idx.max(0) + 3, dtype=bool)
    grid[tuple(idx.T)] = True
    return grid, lo


def reconstruct_mesh(points: np.ndarray, cells: int = 32) -> trimesh.Trimesh:
    """Watertight surface around the cloud: voxels with points, closed by one dilation, filled, eroded back."""
    from skimage import measure

    pitch = float(np.max(np.ptp(points, axis=0))) / cells
    grid, lo = _occupancy(points, pitch)
    ball = ndimage.generate_binary_structure(3, 1)
    solid = ndimage.binary_fill_holes(ndimage.binary_dilation(grid, ball, iterations=1))
    solid = ndimage.binary_erosion(solid, ball, iterations=1) | grid
    padded = np.pad(solid, 1).astype(np.float32)
    verts, faces, _, _ = measure.marching_cubes(padded, 0.5)
    verts = (verts - 1 + 0.5) * pitch + lo
    mesh = trimesh.Trimesh(verts, faces, process=True)
    trimesh.repair.fix_normals(mesh)
    # the iso-surface runs half a cell outside the cells that hold points; pull it back onto them
    mesh.vertices = mesh.vertices - 0.5 * pitch * mesh.vertex_normals
    return mesh


def reconstruct_shape(points: np.ndarray, cells: int = 32, max_hulls: int = 16) -> list[np.ndarray]:
    return convex_parts(reconstruct_mesh(points, cells), max_hulls=max_hulls, resolution=50_000)


def sphere_shape(points: np.ndarray, cells: int = 16) -> np.ndarray:
    """(S, 4) centres and radii: one sphere per occupied voxel at the points' mean, moved inward by its radius
    toward the cloud's centroid so the compound does not grow the object."""
    pitch = float(np.max(np.ptp(points, axis=0))) / cells
    key = np.floor((points - points.min(0)) / pitch).astype(np.int64)
    _, inv = np.unique(key, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    counts = np.bincount(inv)
    centres = np.stack([np.bincount(inv, weights=points[:, i]) for i in range(3)], 1) / counts[:, None]
    radius = 0.75 * pitch
    centroid = points.mean(0)
    toward = centroid - centres
    dist = np.linalg.norm(toward, axis=1, keepdims=True)
    centres = centres + toward / np.maximum(dist, 1e-9) * np.minimum(radius, dist)
    return np.concatenate([centres, np.full((len(centres), 1), radius)], axis=1)
