"""Clouds seen from one sensor: is a cloud a single view, normals that face the sensor, and the hidden back.

A depth camera sees one side of an object. Its normals are right when they face the sensor (every observed
surface faced it), which the centroid rule of clouds.normals gets wrong wherever the surface faces the
centroid's side; but a cloud merged from several views, or sampled all round, has points facing away from any one
viewpoint. `single_view_fraction` tells them apart without metadata: from a single viewpoint, nearly every point
is the first thing its line of sight meets; all round, the far side is hidden behind the near one. That test only
means something where a sensor could be: `classify_view` first rules out viewpoints no camera could occupy (closer
to the points than a depth sensor's minimum range, or inside the cloud's bounding box), which is where a full cloud
published in an object's own frame has its origin (at its base, its centre, a corner).

The hidden back matters to the simulation check (a collision shape from the front shell alone is a thin slab
that fingers can pinch) and to planners (a shell has no inside): `mirror_completion` adds it under the assumption
most everyday objects satisfy, a symmetry plane across the line of sight (cans, bottles, boxes, balls): the seen
surface is mirrored about the plane perpendicular to the viewing direction at the depth where the object's middle
would be if it were as deep as it is narrow across the view. With a support plane the symmetry plane can be
upright instead (`mirror_frame`): the mirror perpendicular to the table and to the view's horizontal direction, at
half the object's width along the table, which is exact for anything turned on a lathe or extruded upward (cans,
bottles, cups). Which one applies is decided by what the camera saw: a mirrored point that would have been in
plain view (nothing seen in front of it along its line of sight) contradicts the view, and the upright mirror is
used only when almost none of its points do. docs/scenes.md measures what that buys.

Mirroring is optimistic: where the object is not symmetric, the verifier is shown empty space where the real back
is, and passes grasps whose fingers start inside it. `shadow_completion` is the conservative counterpart, the usual
rule for collision checks from a partial view: everything behind the seen surface along the camera rays (its
"shadow") counts as occupied, up to the support plane (an object standing on it ends there) and at most a bounded
depth (the object's larger extent across the view: nothing that wide is much deeper than that), so a grasp that
passes does not rely on empty space nobody saw.
"""

from __future__ import annotations

from typing import NamedTuple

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


DETECT_MODES = ('auto', 'always', 'never')
# Nearest range of common depth sensors, for the rule that a sensor cannot sit closer to what it saw (docs/scenes.md):
# RealSense D405 0.07 m, D435 0.1-0.3 m (by resolution), Orbbec Femto 0.25 m, ZED 2 0.3 m, Azure Kinect 0.25-0.5 m.
SENSOR_MIN_RANGE = 0.1  # m


class ViewVerdict(NamedTuple):
    """Whether a cloud is treated as one sensor's view, and why (for the request's message)."""

    single: bool
    reason: str
    fraction: float | None = None  # single_view_fraction, when it was computed


def classify_view(points: np.ndarray, viewpoint: np.ndarray, detect: str = 'auto', where: str = 'frame origin',
                  trusted: bool = False, min_range: float = SENSOR_MIN_RANGE) -> ViewVerdict:
    """One sensor's view or a full cloud. 'always' / 'never' say so; 'auto' asks first whether a sensor could be
    at `viewpoint` at all: farther than `min_range` from every point and outside the cloud's bounding box (a full
    cloud in an object's own frame has its origin at the base, the centre or a corner, where no camera fits), unless
    `trusted` (a camera's optical frame, a viewpoint the request gave); then whether the cloud looks like one view
    from there (`single_view_fraction` >= SINGLE_VIEW_FRACTION). `where` names the viewpoint in the reason."""
    if detect not in DETECT_MODES:
        raise ValueError(f'single-view detection must be one of {DETECT_MODES}, got {detect!r}')
    if detect != 'auto':
        single = detect == 'always'
        return ViewVerdict(single, f'{"single view" if single else "full cloud"} (single_view.detect {detect})')
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    vp = np.asarray(viewpoint, dtype=np.float64)
    if not trusted:
        nearest = float(np.linalg.norm(pts - vp, axis=1).min()) if len(pts) else 0.0
        if nearest < min_range:
            return ViewVerdict(False, f'full cloud: the {where} is {1000 * nearest:.0f} mm from the nearest point, '
                                      f'closer than a depth sensor sees (single_view.min_range {min_range:g} m)')
        if len(pts) and np.all(vp >= pts.min(0)) and np.all(vp <= pts.max(0)):
            return ViewVerdict(False, f"full cloud: the {where} lies inside the cloud's bounding box, not a sensor")
    fraction = single_view_fraction(pts, vp)
    if fraction >= SINGLE_VIEW_FRACTION:
        return ViewVerdict(True, f'single view from the {where} ({fraction:.0%} of the points visible)', fraction)
    return ViewVerdict(False, f'full cloud: {fraction:.0%} of the points visible from the {where} (one view: '
                              f'>= {SINGLE_VIEW_FRACTION:.0%})', fraction)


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


def _view_frame(pts: np.ndarray, vp: np.ndarray) -> tuple[np.ndarray, np.ndarray, float, float]:
    """Viewing direction v (viewpoint -> centroid), each point's depth along v, and the cloud's smaller and larger
    extent across v (along the principal axes of its projection)."""
    v = pts.mean(0) - vp
    v /= max(np.linalg.norm(v), 1e-12)
    depth = (pts - vp) @ v
    across = pts - np.outer(depth, v)
    across -= across.mean(0)
    ext = np.ptp(across @ np.linalg.svd(across, full_matrices=False)[2][:2].T, axis=0)
    return v, depth, float(np.min(ext)), float(np.max(ext))


class MirrorFrame(NamedTuple):
    """Where the hidden back is guessed to be: depth along `direction` from the viewpoint, the seen surface's
    nearest depth, and the object's width across (its guessed depth along `direction`)."""

    direction: np.ndarray  # (3,) unit
    near: float  # m, 2nd percentile of the seen points' depth along `direction`
    width: float  # m
    kind: str  # 'view' | 'upright'

    def depth(self, points: np.ndarray, viewpoint: np.ndarray) -> np.ndarray:
        return (np.asarray(points, dtype=np.float64) - viewpoint) @ self.direction


FRAMES = ('auto', 'view', 'upright')
UPRIGHT_MAX_CONTRADICTED = 0.05  # share of the upright mirror's points the view may rule out (docs/scenes.md)


def mirror_frame(points: np.ndarray, viewpoint: np.ndarray, plane: np.ndarray | None = None,
                 choice: str = 'auto') -> MirrorFrame:
    """The frame of the mirror (module docstring). 'view': perpendicular to the viewing direction, as deep as the
    cloud is narrow across the view; 'upright' (needs `plane`): perpendicular to the table and to the view's
    horizontal direction, as deep as the cloud is wide along the table; 'auto': upright where the view contradicts
    at most UPRIGHT_MAX_CONTRADICTED of its mirrored points, else view."""
    if choice not in FRAMES:
        raise ValueError(f'mirror frame must be one of {FRAMES}, got {choice!r}')
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    vp = np.asarray(viewpoint, dtype=np.float64)
    v, depth, narrow, _ = _view_frame(pts, vp)
    view = MirrorFrame(v, float(np.percentile(depth, 2.0)), narrow, 'view')
    if choice == 'view' or plane is None:
        return view
    n = np.asarray(plane[:3], dtype=np.float64)
    n = n / np.linalg.norm(n)
    h = v - (v @ n) * n
    if np.linalg.norm(h) < 0.1:  # looking nearly straight down: no horizontal direction to mirror along
        return view
    h /= np.linalg.norm(h)
    upright = MirrorFrame(h, float(np.percentile((pts - vp) @ h, 2.0)), float(np.ptp(pts @ np.cross(n, h))),
                          'upright')
    if choice == 'upright':
        return upright
    back, _ = _mirrored(pts, np.zeros_like(pts), vp, upright, plane)
    return upright if contradicted_fraction(pts, back, vp) <= UPRIGHT_MAX_CONTRADICTED else view


def contradicted_fraction(seen: np.ndarray, guessed: np.ndarray, viewpoint: np.ndarray,
                          tolerance: float = 0.005) -> float:
    """Share of `guessed` points the view rules out: along its line of sight nothing was seen at or before it
    (within `tolerance`), so the sensor would have seen the point itself. Lines of sight are binned two point
    spacings wide (an angular depth buffer of the seen points, nearest depth per bin)."""
    if len(guessed) == 0:
        return 0.0
    vp = np.asarray(viewpoint, dtype=np.float64)
    rel_s = np.asarray(seen, dtype=np.float64)[:, :3] - vp
    rel_g = np.asarray(guessed, dtype=np.float64)[:, :3] - vp
    r_s, r_g = np.linalg.norm(rel_s, axis=1), np.linalg.norm(rel_g, axis=1)
    axis = rel_s.mean(0) / max(np.linalg.norm(rel_s.mean(0)), 1e-12)
    e1 = np.cross(axis, [1.0, 0.0, 0.0] if abs(axis[0]) < 0.9 else [0.0, 1.0, 0.0])
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(axis, e1)
    step = 2.0 * _spacing(rel_s) / max(float(np.median(r_s)), 1e-6)

    def bins(rel: np.ndarray, r: np.ndarray) -> np.ndarray:
        u = rel / np.maximum(r, 1e-12)[:, None]
        ang = np.stack([np.arctan2(u @ e1, u @ axis), np.arctan2(u @ e2, u @ axis)], 1)
        return np.floor(ang / step).astype(np.int64)

    keys, inverse = np.unique(np.concatenate([bins(rel_s, r_s), bins(rel_g, r_g)]), axis=0, return_inverse=True)
    inverse = inverse.ravel()
    nearest = np.full(len(keys), np.inf)
    np.minimum.at(nearest, inverse[:len(rel_s)], r_s)
    return float(np.mean(nearest[inverse[len(rel_s):]] > r_g + tolerance))


def _mirrored(pts: np.ndarray, nrm: np.ndarray, vp: np.ndarray, frame: MirrorFrame,
              plane: np.ndarray | None) -> tuple[np.ndarray, np.ndarray]:
    depth = frame.depth(pts, vp)
    mirror = frame.near + 0.5 * frame.width
    v = frame.direction
    front = depth < mirror
    back = pts[front] + 2.0 * (mirror - depth[front])[:, None] * v
    back_n = nrm[front] - 2.0 * (nrm[front] @ v)[:, None] * v
    if plane is not None:
        pl = np.asarray(plane, dtype=np.float64)
        above = back @ pl[:3] + pl[3] >= 0.0
        back, back_n = back[above], back_n[above]
    return back, back_n


def mirror_completion(points: np.ndarray, normals: np.ndarray, viewpoint: np.ndarray,
                      plane: np.ndarray | None = None,
                      frame: MirrorFrame | None = None) -> tuple[np.ndarray, np.ndarray]:
    """(points, normals) of the seen surface plus its mirror image behind it (module docstring).

    The mirror is perpendicular to `frame.direction` (default the view frame: the viewing direction, viewpoint ->
    centroid) at the depth of the nearest points plus half the object's width; points deeper than the mirror (a
    top face seen obliquely) are not mirrored. `plane` (a, b, c, d with the normal toward free space, the support)
    drops mirrored points below it."""
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    nrm = np.asarray(normals, dtype=np.float64)
    vp = np.asarray(viewpoint, dtype=np.float64)
    back, back_n = _mirrored(pts, nrm, vp, frame or mirror_frame(pts, vp, choice='view'), plane)
    return np.concatenate([pts, back]), np.concatenate([nrm, back_n])


class Shadow(NamedTuple):
    """The occluded volume behind a seen surface (`shadow_completion`)."""

    volume: np.ndarray  # (M, 3) ray samples filling it, one per cell of a `pitch` grid (seen points not included)
    back: np.ndarray  # (K, 3) where the rays end at the depth cap (its far surface; ends on the plane left out)
    back_normals: np.ndarray  # (K, 3) along the rays, away from the sensor (outward at the far surface)
    pitch: float


def shadow_completion(points: np.ndarray, viewpoint: np.ndarray, plane: np.ndarray | None = None,
                      depth_scale: float = 1.0, pitch: float | None = None, bound: str = 'ray',
                      frame: MirrorFrame | None = None) -> Shadow:
    """The volume a sensor at `viewpoint` cannot see behind `points`, taken as occupied (module docstring).

    Each point's ray (viewpoint -> point) is followed behind it for `depth_scale` times the cloud's larger extent
    across the viewing direction, or until it meets `plane` (a, b, c, d, normal toward free space, the support),
    whichever is first; the samples are thinned to one per cell of a `pitch` grid (default: the larger of twice
    the point spacing and 1/24 of the cloud's extent), so the volume has a bounded number of points; every sample
    lies on a ray behind its seen point, never in front of the seen surface nor below the plane. Deterministic: no
    random draws, the result depends only on the inputs. `bound='back'` ends every ray at one depth along the view
    instead, the mirror's guess of the back (nearest depth + `depth_scale` x the width, both along the mirror
    `frame`'s direction; default the view frame, where the width is the smaller extent across the view): the
    shadow a tall object's top casts then stops where its back is guessed to be, not a cap length behind it."""
    pts = np.asarray(points, dtype=np.float64)[:, :3]
    vp = np.asarray(viewpoint, dtype=np.float64)
    v, depth, narrow, wide = _view_frame(pts, vp)
    cap = float(depth_scale) * wide
    if pitch is None:
        pitch = max(2.0 * _spacing(pts), float(np.max(np.ptp(pts, axis=0))) / 24.0)
    rel = pts - vp
    u = rel / np.maximum(np.linalg.norm(rel, axis=1, keepdims=True), 1e-12)
    length = np.full(len(pts), cap)
    if bound == 'back':  # every ray ends at one depth along the frame: the mirror's guess of the back, scaled
        frame = frame or MirrorFrame(v, float(np.percentile(depth, 2.0)), narrow, 'view')
        back_depth = frame.near + float(depth_scale) * frame.width
        length = np.clip((back_depth - frame.depth(pts, vp)) / np.maximum(u @ frame.direction, 1e-3), 0.0, cap)
    elif bound != 'ray':
        raise ValueError(f"shadow bound must be 'ray' or 'back', got {bound!r}")
    on_plane = np.zeros(len(pts), dtype=bool)
    if plane is not None:
        pl = np.asarray(plane, dtype=np.float64)
        n = pl[:3] / np.linalg.norm(pl[:3])
        height = (pts @ pl[:3] + pl[3]) / np.linalg.norm(pl[:3])  # above the plane
        down = -(u @ n)  # how fast a ray sinks toward the plane per metre
        t_plane = np.where(down > 1e-9, np.maximum(height, 0.0) / np.maximum(down, 1e-9), np.inf)
        on_plane = t_plane < cap
        length = np.minimum(length, t_plane)
    steps = np.arange(1, int(np.ceil(cap / (0.5 * pitch))) + 1) * 0.5 * pitch  # half a cell: no cell skipped
    t = np.minimum(steps[None, :], length[:, None])  # (N, S): the last samples sit at the ray's end
    samples = (pts[:, None, :] + t[..., None] * u[:, None, :]).reshape(-1, 3)
    samples = samples[(t > 0).reshape(-1)]  # a point on (or below) the plane has no shadow
    # one sample per cell, not the cell's centre: centres would stand up to a cell proud of the seen surface
    _, first = np.unique(np.floor(samples / pitch).astype(np.int64), axis=0, return_index=True)
    volume = samples[np.sort(first)]
    far = ~on_plane & (length > 0)
    back = pts[far] + length[far, None] * u[far]
    return Shadow(volume, back, u[far], float(pitch))
