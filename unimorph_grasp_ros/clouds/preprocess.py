"""Object point-cloud preprocessing before planning: drop invalid points, crop, remove the table, downsample.

Pure numpy (no ROS): the node converts PointCloud2 with msg_adapters and calls `preprocess`; the benchmark, the demo
and the tests call the same function, so what the planner sees does not depend on who asked. All geometry is in the
cloud's own frame (the node does no TF look-up): the crop box is expressed in that frame.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .sampling import farthest_point_indices


class InvalidCloudError(ValueError):
    """The cloud has too few usable points to plan on (empty, all NaN/inf, or everything cropped away)."""


@dataclass
class CloudConfig:
    """Preprocessing settings (node parameters of the same names)."""

    crop_min: tuple[float, float, float] = (-np.inf, -np.inf, -np.inf)
    crop_max: tuple[float, float, float] = (np.inf, np.inf, np.inf)
    remove_table: bool = False
    table_distance: float = 0.01  # m: points this close to the fitted plane belong to it
    table_min_fraction: float = 0.2  # the plane is removed only if it holds at least this share of the points
    voxel_size: float = 0.0  # m; 0 disables
    max_points: int = 2048  # budget after downsampling; farthest-point sampling keeps coverage
    min_points: int = 32  # fewer usable points than this is INVALID_CLOUD
    # plausibility of what is left after cropping (INVALID_CLOUD otherwise): planners run in float32, whose
    # resolution is 0.06 mm at 1 km and 6 cm at 1000 km; an object under 1 mm or over 10 m is a units mistake
    max_abs_coordinate: float = 1000.0  # m
    min_extent: float = 1e-3  # m, the largest side of the points' bounding box
    max_extent: float = 10.0  # m


@dataclass
class CloudResult:
    points: np.ndarray  # (N, 3) float64
    stats: dict = field(default_factory=dict)  # counts after each step, plane if one was removed


def finite_points(points: np.ndarray) -> np.ndarray:
    """Rows whose three coordinates are finite (organised clouds use NaN for missing depth)."""
    pts = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    return pts[np.isfinite(pts).all(axis=1)]


def crop_box(points: np.ndarray, lo, hi) -> np.ndarray:
    """Points inside the axis-aligned box [lo, hi] (bounds may be +-inf)."""
    lo, hi = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    keep = ((points >= lo) & (points <= hi)).all(axis=1)
    return points[keep]


def fit_plane_ransac(points: np.ndarray, distance: float, rng: np.random.Generator,
                     iterations: int = 200) -> tuple[np.ndarray, np.ndarray] | None:
    """Dominant plane (n, d) with n.p + d = 0 and its inlier mask, by RANSAC then a least-squares refit."""
    n_pts = points.shape[0]
    if n_pts < 3:
        return None
    sample = points if n_pts <= 4000 else points[rng.choice(n_pts, 4000, replace=False)]
    best, best_count = None, 0
    for _ in range(iterations):
        a, b, c = sample[rng.choice(sample.shape[0], 3, replace=False)]
        n = np.cross(b - a, c - a)
        norm = np.linalg.norm(n)
        if norm < 1e-12:
            continue
        n /= norm
        count = int((np.abs(sample @ n - n @ a) < distance).sum())
        if count > best_count:
            best, best_count = (n, -n @ a), count
    if best is None:
        return None
    n, d = best
    inliers = np.abs(points @ n + d) < distance
    if inliers.sum() >= 3:  # refit on all inliers: the normal of the least-variance direction
        q = points[inliers]
        centroid = q.mean(axis=0)
        n = np.linalg.svd(q - centroid, full_matrices=False)[2][-1]
        d = -n @ centroid
        inliers = np.abs(points @ n + d) < distance
    return np.append(n, d), inliers


def remove_table(points: np.ndarray, distance: float, min_fraction: float,
                 rng: np.random.Generator) -> tuple[np.ndarray, np.ndarray | None]:
    """Drop the dominant plane when it looks like a support surface, and everything behind it.

    A plane counts as a support only if (a) it holds `min_fraction` of the points, (b) at least 80 % of the
    off-plane points are on one side of it (the object rests on top), and (c) its footprint is at least twice the
    footprint of those points (a table is larger than what stands on it). (b) and (c) keep a segmented object's
    own flat faces and a sphere's equatorial band from being mistaken for a table. Returns (points, plane as
    [n, d] with n towards the object) or (points, None) when nothing was removed."""
    fit = fit_plane_ransac(points, distance, rng)
    if fit is None:
        return points, None
    plane, inliers = fit
    if inliers.mean() < min_fraction or inliers.all():
        return points, None
    side = points @ plane[:3] + plane[3]
    rest = side[~inliers]
    above = (rest > 0).mean()
    if max(above, 1.0 - above) < 0.8:
        return points, None
    sign = 1.0 if above >= 0.5 else -1.0
    keep = sign * side >= distance
    if not keep.any() or _footprint(points[inliers], plane) < 2.0 * _footprint(points[keep], plane):
        return points, None
    return points[keep], plane * sign


def _footprint(points: np.ndarray, plane: np.ndarray) -> float:
    """Area of the in-plane bounding box of `points` projected on the plane (axes from the plane normal)."""
    n = plane[:3]
    u = np.cross(n, [1.0, 0.0, 0.0] if abs(n[0]) < 0.9 else [0.0, 1.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    a, b = points @ u, points @ v
    return float(np.ptp(a) * np.ptp(b)) if len(points) else 0.0


def voxel_downsample(points: np.ndarray, voxel: float) -> np.ndarray:
    """One point per occupied voxel (the centroid of its points): even density whatever the sensor distance."""
    if voxel <= 0 or points.shape[0] == 0:
        return points
    keys = np.floor(points / voxel).astype(np.int64)
    keys -= keys.min(axis=0)
    dims = keys.max(axis=0) + 1
    if float(np.prod(dims.astype(np.float64))) < 2.0**62:
        # one int64 per cell in row-major order: the same cells in the same (lexicographic) order as the row-wise
        # unique below, ~10x faster on camera-sized clouds
        flat = (keys[:, 0] * dims[1] + keys[:, 1]) * dims[2] + keys[:, 2]
        _, inverse, counts = np.unique(flat, return_inverse=True, return_counts=True)
    else:
        _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    inverse = inverse.reshape(-1)
    out = np.zeros((counts.size, 3))
    for i in range(3):
        out[:, i] = np.bincount(inverse, weights=points[:, i], minlength=counts.size)
    return out / counts[:, None]


#: farthest-point sampling costs O(N x budget): budgets above this are met by a uniform random subset instead
FPS_MAX_POINTS = 8192


def limit_points(points: np.ndarray, max_points: int, rng: np.random.Generator) -> np.ndarray:
    """At most `max_points` points: a random pre-thinning to 4x the budget (speed), then farthest-point sampling
    (a random subset alone for budgets above FPS_MAX_POINTS, where FPS would take minutes)."""
    if max_points <= 0 or points.shape[0] <= max_points:
        return points
    if max_points > FPS_MAX_POINTS:
        return points[np.sort(rng.choice(points.shape[0], max_points, replace=False))]
    if points.shape[0] > 4 * max_points:
        points = points[np.sort(rng.choice(points.shape[0], 4 * max_points, replace=False))]
    return points[np.sort(farthest_point_indices(points, max_points, start=int(rng.integers(len(points)))))]


def check_geometry(points: np.ndarray, config: CloudConfig) -> None:
    """InvalidCloudError when the points cannot be an object a hand grasps: too far from the frame's origin for
    float32 planners, or a bounding box below min_extent (all points identical) or above max_extent."""
    if points.shape[0] < config.min_points:
        return  # the point count check reports it
    far = float(np.abs(points).max())
    if far > config.max_abs_coordinate:
        raise InvalidCloudError(f'cloud coordinates reach {far:.3g} m from the frame origin (at most '
                                f'{config.max_abs_coordinate:g} m): send the cloud in a frame near the sensor or robot')
    extent = float(np.ptp(points, axis=0).max())
    if extent < config.min_extent:
        raise InvalidCloudError(f'cloud spans {extent:.3g} m (at least {config.min_extent:g} m): all points (nearly) '
                                'identical, or not in metres')
    if extent > config.max_extent:
        raise InvalidCloudError(f'cloud spans {extent:.3g} m (at most {config.max_extent:g} m): crop it to the object '
                                '(crop_box) or check its units (metres)')


def preprocess(points: np.ndarray, config: CloudConfig, seed: int = 0) -> CloudResult:
    """finite -> crop -> table removal -> voxel grid -> point budget; InvalidCloudError if too few points remain."""
    rng = np.random.default_rng(seed)
    raw = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    stats: dict = {'input': int(raw.shape[0])}
    pts = finite_points(raw)
    stats['finite'] = int(pts.shape[0])
    if pts.shape[0] == 0:
        raise InvalidCloudError(f'cloud has no finite point ({stats["input"]} points, all NaN/inf or empty)')
    pts = crop_box(pts, config.crop_min, config.crop_max)
    stats['cropped'] = int(pts.shape[0])
    if config.remove_table and pts.shape[0] >= 3:
        pts, plane = remove_table(pts, config.table_distance, config.table_min_fraction, rng)
        stats['table_plane'] = None if plane is None else plane.tolist()
        stats['after_table'] = int(pts.shape[0])
    check_geometry(pts, config)
    pts = voxel_downsample(pts, config.voxel_size)
    stats['voxelized'] = int(pts.shape[0])
    pts = limit_points(pts, config.max_points, rng)
    stats['output'] = int(pts.shape[0])
    if pts.shape[0] < config.min_points:
        raise InvalidCloudError(f'only {pts.shape[0]} usable points after preprocessing (need {config.min_points}); '
                                f'counts: {stats}')
    return CloudResult(points=pts, stats=stats)

