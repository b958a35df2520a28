"""Collision shapes from an object point cloud (what the node receives): four candidates, measured against the mesh.

- `hull`: one convex hull of all points. Cheapest; fills every concavity.
- `clusters`: k-means clusters (CLUSTERS, or `clusters:K`) of the cloud's points plus the grid cells behind its
  surface, one convex hull each: a coarse convex decomposition that keeps concavities, built in tens of milliseconds.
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
CLUSTERS = 16  # hulls of `clusters` (`clusters:K` for K): as faithful to the mesh as 24 or 32, cheaper to simulate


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


def cluster_shape(points: np.ndarray, k: int = CLUSTERS, cells: int = 24) -> list[np.ndarray]:
    """Hulls of k clusters of the solid: clustering surface points alone would give flat patches with nothing
    behind them, so interior cells join the points (a cluster then spans from the surface inward).

    Interior cells are the filled cells that lie behind the surface: the grid's closing also fills concavities
    up to a few cells wide, and hulls reaching into those cells stood 2-6 mm proud of the true surface (98th
    percentile), so a cell joins only if it is on the inner side of its nearest points' tangent planes. With
    that filter 16 clusters agree with the mesh's verdicts as often as 24 or 32 (more often in the robust
    profile: fewer false passes) and cost ~0.8x their simulation CPU (docs/decisions.md)."""
    centres, weights, pitch = solid_cells(points, cells)
    solid = np.concatenate([points, behind_surface(points, centres[weights == 1.0], pitch)])
    k = max(1, min(k, len(solid) // 8))
    _, label = kmeans2(solid, farthest_points(solid, k), iter=20, minit='matrix')
    parts = []
    min_volume = 1e-4 * float(np.prod(np.ptp(points, axis=0)))
    for c in range(k):
        p = solid[label == c]
        if len(p) >= 4 and _solid(p, min_volume):  # a flat cluster: its neighbours cover it
            parts.append(limit_vertices(p))
    return parts or hull_shape(points)


def behind_surface(points: np.ndarray, cells: np.ndarray, pitch: float, k: int = 8) -> np.ndarray:
    """The cells whose mean signed distance to their k nearest points' tangent planes (outward normals) is
    below -pitch / 4: inside the object, not in a concavity the occupancy closing filled."""
    from scipy.spatial import cKDTree

    from ...clouds.normals import estimate_normals

    if len(cells) == 0:
        return cells
    normals = estimate_normals(points).astype(np.float64)
    _, idx = cKDTree(points).query(cells, k=min(k, len(points)))
    idx = idx.reshape(len(cells), -1)
    plane = np.einsum('mki,mki->mk', cells[:, None] - points[idx], normals[idx]).mean(1)
    return cells[plane < -0.25 * pitch]


def _occupancy(points: np.ndarray, pitch: float) -> tuple[np.ndarray, np.ndarray]:
    lo = points.min(0) - 3 * pitch
    idx = np.floor((points - lo) / pitch).astype(int)
    grid = np.zeros(idx.max(0) + 4, dtype=bool)
    grid[tuple(idx.T)] = True
    return grid, lo


def _solid_grid(points: np.ndarray, cells: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """(solid, surface, lower corner, pitch): cells holding points, closed by two dilations, filled, eroded back.
    Cells are at least 3 nearest-neighbour spacings wide, or a sparse cloud's shell leaks and nothing is filled."""
    from scipy.spatial import cKDTree

    sample = points[:: max(1, len(points) // 2000)]
    spacing = float(np.median(cKDTree(points).query(sample, k=2)[0][:, 1]))
    pitch = max(float(np.max(np.ptp(points, axis=0))) / cells, 3.0 * spacing)
    grid, lo = _occupancy(points, pitch)
    ball = ndimage.generate_binary_structure(3, 1)
    solid = ndimage.binary_fill_holes(ndimage.binary_dilation(grid, ball, iterations=2))
    solid = ndimage.binary_erosion(solid, ball, iterations=2) | grid
    return solid, grid, lo, pitch


def solid_cells(points: np.ndarray, cells: int = 32) -> tuple[np.ndarray, np.ndarray, float]:
    """Centres of the filled cells, their weights (1 inside, 0.5 on the surface, which the surface halves) and the
    cell size: the object's volume as the cloud encloses it, for mass and inertia whatever the collision shape."""
    solid, surface, lo, pitch = _solid_grid(points, cells)
    idx = np.argwhere(solid)
    weights = np.where(surface[tuple(idx.T)], 0.5, 1.0)
    return (idx + 0.5) * pitch + lo, weights, pitch


def reconstruct_mesh(points: np.ndarray, cells: int = 32) -> trimesh.Trimesh:
    """Watertight surface around the cloud (marching cubes on the filled occupancy grid)."""
    from skimage import measure

    solid, _, lo, pitch = _solid_grid(points, cells)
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
