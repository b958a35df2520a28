"""A request's context, built once before any stage runs: the hand, the resolved request, the prepared cloud (its
normals and, for one sensor's view, the guessed back), the scene, the deadline, and the verifier's collision object.

Every stage (propose -> scene filter -> verify in parts -> rank -> executable grasps) reads it and none rebuilds
any of it; a failure while building it is a `RequestError` with the status that answers the request.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass

import numpy as np

from ..clouds.preprocess import InvalidCloudError, preprocess
from ..deadline import Deadline
from ..planning.scene import Scene
from .hands import HandEntry
from .request import GraspRequest, InvalidRequest, Plan, Settings, Status
from .scene_input import SceneCloud, SceneRequest, resolve_scene, scene_cloud, split_normals
from .verifiers import VerifierObject


class RequestError(Exception):
    """A request that cannot go on: the status and message that answer it."""

    def __init__(self, status: Status, message: str):
        super().__init__(message)
        self.status, self.message = status, message


@dataclass
class RequestContext:
    id: str
    entry: HandEntry
    plan: Plan
    settings: Settings
    scene: Scene
    seen: SceneCloud
    deadline: Deadline
    num_points: int

    @property
    def plane(self) -> np.ndarray | None:
        return None if self.scene.support_plane is None else self.scene.support_plane.coefficients

    @property
    def centre(self) -> np.ndarray:
        """The prepared cloud's centroid (approach directions fall back to it)."""
        return self.seen.object_points[:self.num_points].mean(0)

    @property
    def object_key(self) -> str:
        """Identity of the verifier's collision object: an unchanged one is not rebuilt."""
        lean = self.seen.lean_points
        return hashlib.sha1(np.ascontiguousarray(self.seen.object_points).tobytes()
                            + (b'' if lean is None else b'lean' + np.ascontiguousarray(lean).tobytes())
                            + repr(None if self.plane is None else self.plane.tolist()).encode()).hexdigest()

    def collision_object(self) -> VerifierObject:
        """The verifier's object from the prepared cloud (and its guessed back), on the support plane; with the lean
        check, the mirror completion alone is an alternative every grasp must also hold."""
        shape = make_object(self.seen.object_points).on_plane(self.plane)
        lean = self.seen.lean_points
        try:
            alt = None if lean is None else make_object(lean, 'mirror alone').on_plane(self.plane)
        except ValueError:  # a flat front shell: the union is all there is to check
            alt = None
        return VerifierObject(shape, () if alt is None else (alt,))


def build_context(request: GraspRequest, plan: Plan, settings: Settings, entry: HandEntry, request_id: str,
                  deadline: Deadline) -> RequestContext:
    """Decode and clean the cloud, resolve the scene, give the cloud normals and its hidden back."""
    try:
        points = request.cloud() if callable(request.cloud) else request.cloud
        xyz, given_normals = split_normals(points)
        cleaned = preprocess(xyz, settings.cloud, seed=plan.seed)
    except (ValueError, InvalidCloudError) as exc:
        raise RequestError(Status.INVALID_CLOUD, f'invalid cloud: {exc}') from None
    prepared = cleaned.points
    try:
        scene = resolve_scene(SceneRequest(request.support_plane, request.approach_axis, request.approach_half_angle,
                                           request.approach_standoff, request.viewpoint),
                              settings.scene, cleaned.stats.get('table_plane'))
    except InvalidRequest as exc:
        raise RequestError(Status.INVALID_REQUEST, f'invalid request: {exc}') from None
    seen = scene_cloud(xyz, given_normals, prepared, scene, settings.scene, request.viewpoint, request.frame_id,
                       request.single_view)
    return RequestContext(request_id, entry, plan, settings, scene, seen, deadline, int(len(prepared)))


def make_object(points: np.ndarray, name: str | None = None):
    """The verifier's collision object; a cloud no solid can be built from (flat, a line, degenerate) says so."""
    from ..physics import make_object as physics_object

    try:
        return physics_object(points, name=name)
    except Exception as exc:  # noqa: BLE001  qhull and friends raise assorted errors with pages of detail
        extent = np.ptp(points, axis=0)
        detail = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else type(exc).__name__
        raise ValueError(f'no collision shape for the verifier can be built from this cloud ({len(points)} points, '
                         f'bounding box {extent[0]:.3g} x {extent[1]:.3g} x {extent[2]:.3g} m; flat or degenerate?): '
                         f'{detail}') from None
