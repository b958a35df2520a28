"""A request's scene, resolved: support plane, approach cone, standoff, and what the planners and the verifier see
of a cloud (its normals, and for one sensor's view, the hidden back).

Rules (docs/scenes.md):
- Support plane: the request's (all zero = none), else the plane table removal estimated (when `remove_table` is
  on and `plane_from_table`), else the node parameter (all zero = none).
- Approach cone: the request's axis and half angle when the half angle is > 0, else the node parameters'.
- One view or a full cloud (`single_view.detect`, or the request's `single_view`): 'auto' takes the viewpoint (the
  request's, else the cloud frame's origin, where a camera driver puts the sensor) for a sensor only where one could
  be (clouds.viewpoint.classify_view): a camera's optical frame or a viewpoint the request gave is trusted; the
  origin of any other frame must lie farther than `single_view.min_range` from every point and outside the cloud's
  bounding box (a full cloud in an object's own frame has its origin at the base, the centre or a corner), and the
  cloud must look like one view from it. 'always' / 'never' say which it is. The message says what was decided, why.
- Normals: a cloud's own normal fields win (flipped toward the viewpoint when it is a single view); otherwise,
  when the cloud is one sensor's view, normals are estimated and turned toward the sensor, and the hidden back is
  filled in (clouds.viewpoint) by `single_view.completion`: 'mirror' (the seen surface mirrored behind itself,
  for planners and the verifier's collision shape alike), 'shadow' (the occluded volume behind the seen surface
  taken as occupied, for both), 'mirror_shadow' (planners get the mirror, the verifier the mirror and the
  shadow: plan on a guess, check collisions against everything nobody saw), 'none' (the front shell alone); any
  other cloud goes on as before (points only, the planners' own normal rule).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..clouds.normals import estimate_normals
from ..clouds.viewpoint import (
    DETECT_MODES,
    FRAMES,
    ViewVerdict,
    classify_view,
    mirror_completion,
    mirror_frame,
    orient_toward,
    shadow_completion,
    transfer_normals,
)
from ..planning.scene import Scene, SupportPlane, approach_cone
from .parameters import fields, setting_defaults
from .status import InvalidRequest

SHADOW_BOUNDS = ('ray', 'back')
COMPLETION_MODES = ('mirror', 'none', 'shadow', 'mirror_shadow')


_DEFAULTS = setting_defaults('scene')  # the node parameters' defaults (grasp_service.parameters), by field


@dataclass(frozen=True)
class SceneSettings:
    """Node parameters of the scene (support_plane.*, approach_cone.*, single_view.*); defaults: the parameters'."""

    support_plane: tuple[float, ...] = _DEFAULTS['support_plane']
    plane_from_table: bool = _DEFAULTS['plane_from_table']
    plane_tolerance: float = _DEFAULTS['plane_tolerance']
    approach_axis: tuple[float, ...] = _DEFAULTS['approach_axis']
    approach_half_angle: float = _DEFAULTS['approach_half_angle']
    approach_standoff: float = _DEFAULTS['approach_standoff']
    detect: str = _DEFAULTS['detect']  # one sensor's view? 'auto' | 'always' | 'never' (clouds.viewpoint)
    min_range: float = _DEFAULTS['min_range']  # m: an untrusted viewpoint closer to the cloud is not a sensor
    completion: str = _DEFAULTS['completion']  # 'mirror_shadow': measured best on table scenes (docs/scenes.md)
    shadow_depth: float = _DEFAULTS['shadow_depth']  # the shadow's depth (shadow_bound, clouds.viewpoint)
    shadow_bound: str = _DEFAULTS['shadow_bound']  # 'back': rays end at the mirror's guessed back; 'ray': a cap
    mirror_frame: str = _DEFAULTS['mirror_frame']  # 'auto' | 'view' | 'upright' (clouds.viewpoint.mirror_frame)
    lean_check: bool = _DEFAULTS['lean_check']  # mirror_shadow: a grasp must also hold the mirror alone


def scene_settings(values: dict) -> SceneSettings:
    """SceneSettings from the node's parameter values (grasp_service.parameters names each field's parameter)."""
    return SceneSettings(**fields(values, 'scene'))


def scene_problem(values: dict) -> str:
    """Why the scene parameters cannot work ('' if they can): unknown modes, a plane without a normal, a cone
    without an axis."""
    if values['single_view.detect'] not in DETECT_MODES:
        return f'single_view.detect must be one of {DETECT_MODES}, got {values["single_view.detect"]!r}'
    if values['single_view.completion'] not in COMPLETION_MODES:
        return f'single_view.completion must be one of {COMPLETION_MODES}, got {values["single_view.completion"]!r}'
    if values['single_view.shadow_bound'] not in SHADOW_BOUNDS:
        return f'single_view.shadow_bound must be one of {SHADOW_BOUNDS}, got {values["single_view.shadow_bound"]!r}'
    if values['single_view.mirror_frame'] not in FRAMES:
        return f'single_view.mirror_frame must be one of {FRAMES}, got {values["single_view.mirror_frame"]!r}'
    if len(values['support_plane.coef']) != 4 or len(values['approach_cone.axis']) != 3:
        return 'support_plane.coef needs 4 values (a b c d) and approach_cone.axis 3 (x y z)'
    try:
        SupportPlane.from_coefficients(values['support_plane.coef'])
        approach_cone(values['approach_cone.axis'], float(values['approach_cone.half_angle']))
    except ValueError as exc:
        return str(exc)
    return ''


@dataclass
class SceneRequest:
    """The scene fields of a request (GenerateGrasps / PlanGrasps); zeros mean "the node's parameter"."""

    support_plane: Sequence[float] | None = None  # a, b, c, d
    approach_axis: Sequence[float] | None = None
    approach_half_angle: float = 0.0
    approach_standoff: float = 0.0
    viewpoint: Sequence[float] | None = None  # cloud frame; None = its origin


def resolve_scene(req: SceneRequest, settings: SceneSettings, table_plane: Sequence[float] | None = None) -> Scene:
    """The Scene of a request; InvalidRequest for a plane without a normal, a cone without an axis, a negative
    angle or standoff, or non-finite numbers."""
    try:
        plane, source = None, ''
        if req.support_plane is not None and np.any(np.asarray(req.support_plane, dtype=float)):
            plane, source = SupportPlane.from_coefficients(req.support_plane, settings.plane_tolerance), 'request'
        elif table_plane is not None and settings.plane_from_table:
            plane, source = SupportPlane.from_coefficients(table_plane, settings.plane_tolerance), 'table'
        elif np.any(np.asarray(settings.support_plane, dtype=float)):
            plane = SupportPlane.from_coefficients(settings.support_plane, settings.plane_tolerance)
            source = 'parameter'
        half = float(req.approach_half_angle)
        if not math.isfinite(half) or half < 0:
            raise ValueError(f'approach_half_angle must be >= 0 rad (0 = node parameter), got {half}')
        if half > 0:
            cone = approach_cone(req.approach_axis if req.approach_axis is not None else (0.0, 0.0, 0.0), half)
        else:
            cone = approach_cone(settings.approach_axis, settings.approach_half_angle)
        standoff = float(req.approach_standoff) or float(settings.approach_standoff)
        if not math.isfinite(standoff) or standoff < 0:
            raise ValueError(f'approach_standoff must be >= 0 m, got {standoff}')
    except ValueError as exc:
        raise InvalidRequest(str(exc)) from None
    return Scene(plane, cone, standoff, source)


@dataclass
class SceneCloud:
    """What planners and the verifier get from one request's cloud."""

    planner_cloud: np.ndarray  # (N, 3), or (N, 6) with outward normals
    object_points: np.ndarray  # (M, 3) the verifier's collision shape is built from
    single_view: bool = False
    normals: str = 'none'  # 'fields' (the cloud's own), 'viewpoint', 'none' (the planner's own rule)
    completed: int = 0  # points added behind the seen surface (the verifier's shape; see `completion`)
    completion: str = 'none'  # how: one of COMPLETION_MODES
    mirror_frame: str = ''  # the back's guess: 'view' or 'upright' (clouds.viewpoint.mirror_frame)
    lean_points: np.ndarray | None = None  # (L, 3) a second, leaner guess the verifier also checks (or None)
    view: str = ''  # why the cloud counts as one view or as a full cloud (clouds.viewpoint.ViewVerdict.reason)
    notes: list[str] = field(default_factory=list)


def is_optical_frame(frame_id: str) -> bool:
    """A camera's optical frame by REP 103 / 105 naming (`*_optical_frame`, `*_optical`): its origin is the sensor."""
    name = frame_id.strip().rstrip('/').split('/')[-1]
    return name.endswith('_optical_frame') or name.endswith('_optical')


def view_of(points: np.ndarray, settings: SceneSettings, viewpoint: Sequence[float] | None = None,
            frame_id: str = '', detect: str = '') -> ViewVerdict:
    """Is `points` one sensor's view (module docstring)? `detect` is the request's choice ('' = the parameter)."""
    vp = np.zeros(3) if viewpoint is None else np.asarray(viewpoint, dtype=float)
    if np.any(vp):
        where, trusted = "request's viewpoint", True
    elif is_optical_frame(frame_id):
        where, trusted = f'camera frame {frame_id!r}', True
    else:
        where, trusted = f'origin of frame {frame_id!r}' if frame_id else 'frame origin', False
    return classify_view(points, vp, detect or settings.detect, where, trusted, settings.min_range)


def scene_cloud(raw_points: np.ndarray, raw_normals: np.ndarray | None, prepared: np.ndarray, scene: Scene,
                settings: SceneSettings, viewpoint: Sequence[float] | None = None, frame_id: str = '',
                detect: str = '') -> SceneCloud:
    """Normals and completion for the preprocessed points `prepared` (the module docstring's rules)."""
    vp = np.zeros(3) if viewpoint is None else np.asarray(viewpoint, dtype=float)
    verdict = view_of(prepared, settings, viewpoint, frame_id, detect)
    single = verdict.single
    normals, source = None, 'none'
    if raw_normals is not None:
        normals = transfer_normals(raw_points, raw_normals, prepared)
        source = 'fields'
    elif single:
        normals, source = estimate_normals(prepared), 'viewpoint'
    if normals is None:
        return SceneCloud(prepared, prepared, view=verdict.reason)
    if single:
        normals = orient_toward(prepared, normals, vp)
    out = SceneCloud(np.hstack([prepared, normals]), prepared, single, source, view=verdict.reason)
    if not single or settings.completion == 'none':
        return out
    _complete(out, prepared, normals, vp, scene, settings)
    return out


def _complete(out: SceneCloud, prepared: np.ndarray, normals: np.ndarray, vp: np.ndarray, scene: Scene,
              settings: SceneSettings) -> None:
    """Fill in the hidden back of a single view (`single_view.completion`), in place."""
    plane = None if scene.support_plane is None else scene.support_plane.coefficients
    planner, solid = out.planner_cloud, prepared
    frame = mirror_frame(prepared, vp, plane, settings.mirror_frame)
    out.mirror_frame = frame.kind
    if settings.completion in ('mirror', 'mirror_shadow'):
        pts, nrm = mirror_completion(prepared, normals, vp, plane, frame)
        planner, solid = np.hstack([pts, nrm]), pts
    if settings.completion in ('shadow', 'mirror_shadow'):
        shadow = shadow_completion(prepared, vp, plane, depth_scale=settings.shadow_depth, bound=settings.shadow_bound,
                                   frame=frame)
        if settings.completion == 'shadow':  # planners get the shadow's far surface, facing away from the sensor
            planner = np.vstack([planner, np.hstack([shadow.back, shadow.back_normals])])
        solid = np.vstack([solid, shadow.volume])
        if settings.completion == 'mirror_shadow' and settings.lean_check:
            # the union is conservative for where fingers may start, and generous for what they can hold on to
            # (behind the mirror there is often nothing): the grasp must also hold the mirror alone
            out.lean_points = pts
    out.planner_cloud, out.object_points = planner, solid
    out.completed, out.completion = len(solid) - len(prepared), settings.completion


def split_normals(points: np.ndarray) -> tuple[np.ndarray, np.ndarray | None]:
    """(N, 3) xyz and (N, 3) unit normals or None from a decoded cloud (N, 3) or (N, 6); rows whose normal is not
    finite or zero take the nearest valid row's, and with fewer than half valid the normals are dropped."""
    arr = np.asarray(points, dtype=np.float64)
    if arr.ndim != 2 or arr.shape[1] != 6:
        return arr.reshape(-1, 3), None
    xyz, nrm = arr[:, :3], arr[:, 3:]
    finite = np.isfinite(xyz).all(1)
    xyz, nrm = xyz[finite], nrm[finite]
    norm = np.linalg.norm(nrm, axis=1)
    ok = np.isfinite(nrm).all(1) & (norm > 1e-6)
    if ok.sum() < max(3, 0.5 * len(xyz)):
        return xyz, None
    nrm = np.where(ok[:, None], nrm / np.where(ok, norm, 1.0)[:, None], 0.0)
    if not ok.all():
        nrm[~ok] = transfer_normals(xyz[ok], nrm[ok], xyz[~ok])
    return xyz, nrm
