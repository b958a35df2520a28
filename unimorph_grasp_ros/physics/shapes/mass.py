"""Volume, centre of mass and inertia of the union of an object's collision pieces, by grid sampling.

Computed from what the simulation collides with (convex hulls or spheres), so overlapping pieces are not counted
twice and a point-cloud object gets a mass from the same shape that the hand touches.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import trimesh
from scipy.spatial import ConvexHull


@dataclass(frozen=True)
class MassProperties:
    volume: float  # m^3
    com: np.ndarray  # (3,)
    inertia_per_mass: np.ndarray  # (3, 3) about the COM, divided by mass


def _inside(points: np.ndarray, hulls: list[np.ndarray], spheres: np.ndarray | None) -> np.ndarray:
    inside = np.zeros(len(points), dtype=bool)
    for verts in hulls:
        try:
            eq = ConvexHull(verts).equations  # (F, 4): n.x + d <= 0 inside
        except Exception:  # a flat piece holds no volume
            continue
        lo, hi = verts.min(0), verts.max(0)
        box = np.all((points >= lo) & (points <= hi), axis=1) & ~inside
        idx = np.flatnonzero(box)
        if len(idx):
            inside[idx[np.all(points[idx] @ eq[:, :3].T + eq[:, 3] <= 1e-12, axis=1)]] = True
    if spheres is not None and len(spheres):
        for c, r in zip(spheres[:, :3], spheres[:, 3]):
            inside |= np.sum((points - c) ** 2, axis=1) <= r * r
    return inside


def cell_mass_properties(centres: np.ndarray, weights: np.ndarray, pitch: float) -> MassProperties:
    """Mass properties of weighted grid cells (a point cloud's filled occupancy grid)."""
    w = weights / weights.sum()
    com = w @ centres
    d = centres - com
    second = (d * w[:, None]).T @ d + np.eye(3) * pitch ** 2 / 12
    return MassProperties(float(weights.sum() * pitch ** 3), com, np.trace(second) * np.eye(3) - second)


def mass_properties(hulls: list[np.ndarray], spheres: np.ndarray | None = None, cells: int = 40) -> MassProperties:
    """Exact for a single convex piece; otherwise integrate over the cells of a `cells`-per-longest-side grid
    that fall inside any piece (overlaps counted once)."""
    if len(hulls) == 1 and (spheres is None or len(spheres) == 0):
        hull = trimesh.Trimesh(hulls[0]).convex_hull
        if hull.volume > 0:
            return MassProperties(float(hull.volume), np.asarray(hull.center_mass),
                                  np.asarray(hull.moment_inertia) / hull.mass)
    pts = [h for h in hulls] + ([spheres[:, :3] - spheres[:, 3:], spheres[:, :3] + spheres[:, 3:]]
                                 if spheres is not None and len(spheres) else [])
    allp = np.concatenate(pts)
    lo, hi = allp.min(0), allp.max(0)
    pitch = float(np.max(hi - lo)) / cells
    axes = [np.arange(lo[i] + pitch / 2, hi[i], pitch) for i in range(3)]
    grid = np.stack(np.meshgrid(*axes, indexing='ij'), -1).reshape(-1, 3)
    inside = grid[_inside(grid, hulls, spheres)]
    if len(inside) < 8:  # thinner than the grid: fall back to the pieces' hull volumes at their centroid
        vol = sum(ConvexHull(h).volume for h in hulls) if hulls else float(np.sum(4 / 3 * np.pi * spheres[:, 3] ** 3))
        com = allp.mean(0)
        ext = hi - lo
        inertia = np.diag([ext[1] ** 2 + ext[2] ** 2, ext[0] ** 2 + ext[2] ** 2, ext[0] ** 2 + ext[1] ** 2]) / 12
        return MassProperties(float(vol), com, inertia)
    com = inside.mean(0)
    d = inside - com
    second = d.T @ d / len(d)
    inertia = np.trace(second) * np.eye(3) - second
    return MassProperties(float(len(inside) * pitch ** 3), com, inertia)
