"""Clouds seen from one sensor: is a cloud a single view, normals that face the sensor, and the hidden back.

A depth camera sees one side of an object. Its normals are right when they face the sensor (every observed
surface faced it), which the centroid rule of clouds.normals gets wrong wherever the surface faces the
centroid's side; but a cloud merged from several views, or sampled all round, has points facing away from any one
viewpoint. `single_view_fraction` tells them apart without metadata: from a single viewpoint, nearly every point
is the first thing its line of sight meets; all round, the far side is hidden behind the near one.

The hidden back matters to the simulation check (a collision shape from the front shell alone is a thin slab
that fingers can pinch) and to planners (a shell has no inside): `mirror_completion` adds it under the assumption
most everyday objects satisfy, a symmetry plane across the line of sight (cans, bottles, boxes, balls): the seen
surface is mirrored about the plane perpendicular to the viewing direction at the depth where the object's middle
would be if it were as deep as it is narrow across the view. docs/scenes.md measures what that buys.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import cKDTree

SINGLE_VIEW_FRACTION = 0.85  # visible share above which a cloud counts as one sensor's view


def _spacing(points: np.ndarray) -> float:
    d = cKDTree(points).query(points, k=2)[0][:, 1]
    return float(np.median(d))


def single_view_fraction(points: np.ndarray, viewpoint: np.ndarray) -> float:
    """Share of points that are the nearest to `viewpoint` along their line of sight (an angular depth buffer with
    cells a couple of point spacings wide): ~1 for one sensor's view, ~0.5 for a cloud all round the object, 0 when
    the viewpoint lies inside the cloud's spread (points on every side of it)."""
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    vp = np.asarray(viewpoint, dtype=np.float64)
    if len(pts) < 8:
        return 0.0
    rel = pts - vp
    r = np.linalg.norm(rel, axis=1)
    if r.min() < 1e-6:
        return 0.0
    u = rel / r[:, None]
    m = u.mean(0)
    m /= max(np.linalg.norm(m), 1e-12)
    cos = u @ m
    if cos.min() < 0.2:  # wider than ~78 degrees around the mean line of sight: not one camera frustum
        return 0.0
    e1 = np.cross(m, [1.0, 0.0, 0.0] if abs(m[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(m, e1)
    xy = np.stack([u @ e1, u @ e2], 1) / cos[:, None]  # gnomonic projection: the image plane at unit depth
    s = _spacing(pts)
    cell = 2.0 * s / float(np.median(r))
    keys = np.floor(xy / cell).astype(np.int64)
    _, inverse = np.unique(keys, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    nearest = np.full(inverse.max() + 1, np.inf)
    np.minimum.at(nearest, inverse, r)
    visible = r <= nearest[inverse] + 3.0 * s + 0.003
    return float(visible.mean())


def is_single_view(points: np.ndarray, viewpoint: np.ndarray) -> bool:
    return single_view_fraction(points, viewpoint) >= SINGLE_VIEW_FRACTION


def orient_toward(points: np.ndarray, normals: np.ndarray, viewpoint: np.ndarray) -> np.ndarray:
    """Normals flipped where they face away from `viewpoint` (every surface a sensor saw faced it), unit length."""
    n = np.asarray(normals, dtype=np.float64)
    to_sensor = np.asarray(viewpoint, dtype=np.float64) - np.asarray(points, dtype=np.float64)[:, :3]
    n = np.where((np.einsum('ij,ij->i', n, to_sensor) < 0)[:, None], -n, n)
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)


def transfer_normals(source: np.ndarray, source_normals: np.ndarray, target: np.ndarray) -> np.ndarray:
    """Normals for `target` points from their nearest `source` point (after voxel averaging or sampling moved them)."""
    idx = cKDTree(np.asarray(source)[:, :3]).query(np.asarray(target)[:, :3])[1]
    n = np.asarray(source_normals, dtype=np.float64)[idx]
    return n / np.maximum(np.linalg.norm(n, axis=1, keepdims=True), 1e-12)


def mirror_completion(points: np.ndarray, normals: np.ndarray, viewpoint: np.ndarray,
                      plane: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(points, normals) of the seen surface plus its mirror image behind it (module docstring).

    The mirror is perpendicular to the viewing direction v (viewpoint -> centroid), at the depth of the nearest
    points plus half the object's smaller extent across v; points deeper than the mirror (a top face seen
    obliquely) are not mirrored. `plane` (a, b, c, d with the normal toward free space, the support) drops mirrored
    points below it."""
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    nrm = np.asarray(normals, dtype=np.float64)
    vp = np.asarray(viewpoint, dtype=np.float64)
    v = pts.mean(0) - vp
    v /= max(np.linalg.norm(v), 1e-12)
    depth = (pts - vp) @ v
    across = pts - np.outer(depth, v)
    across -= across.mean(0)
    width = float(np.min(np.ptp(across @ np.linalg.svd(across, full_matrices=False)[2][:2].T, axis=0)))
    mirror = float(np.percentile(depth, 2.0)) + 0.5 * width
    front = depth < mirror
    back = pts[front] + 2.0 * (mirror - depth[front])[:, None] * v
    back_n = nrm[front] - 2.0 * (nrm[front] @ v)[:, None] * v
    if plane is not None:
        pl = np.asarray(plane, dtype=np.float64)
        above = back @ pl[:3] + pl[3] >= 0.0
        back, back_n = back[above], back_n[above]
    return np.concatenate([pts, back]), np.concatenate([nrm, back_n])
