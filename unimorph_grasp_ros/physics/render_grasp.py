"""PNGs of grasps for people to look at: hand (its own visual meshes) and object, two framed views side by side.

Uses pybullet's TinyRenderer in a DIRECT client of its own, so it needs no display and no GPU. Each view is framed
on what it shows (physics.framing: the hand at the grasp pose and the object fill the picture, with a small
margin). The two views are the ones, around the approach and a little toward the object's side, whose probe
renders show most of both the hand and the object (choose_views), so neither hides the other. The hand is drawn
with the joints it held at the end of the squeeze when the result has them (what the simulation saw), else with
the candidate's joints; the object where the simulation left it.
"""

from __future__ import annotations

import os
import tempfile
from collections.abc import Sequence
from pathlib import Path

import numpy as np
import trimesh
from PIL import Image, ImageDraw, ImageFont
from scipy.spatial.transform import Rotation

from ..morphology.hand import Hand
from .framing import BACKGROUND, Shot, common_aspect, frame, shoot, sphere_shot, visible_pixels
from .shapes.sim_object import SimObject
from .sim.bullet import pb, quiet
from .sim.verdicts import GraspCandidate, VerificationResult

OBJECT_RGBA = (0.95, 0.55, 0.15, 1.0)
HAND_RGBA = (0.62, 0.68, 0.80, 1.0)  # one colour for every hand: vendor materials range from white to black
CAPTION_HEIGHT = 30  # px above each row of a sheet (render_grasps)
WORLD_UP = (0.0, 0.0, 1.0)

GraspItem = tuple[GraspCandidate, VerificationResult | None, str]


def display_mesh(obj: SimObject | trimesh.Trimesh | None) -> trimesh.Trimesh | None:
    """The surface a picture draws: a SimObject's display mesh, or the mesh itself."""
    return obj.display_mesh() if isinstance(obj, SimObject) else obj


class GraspScene:
    """A pybullet client holding one hand (fixed base) and optionally one object, to pose and photograph."""

    def __init__(self, hand: Hand, mesh: trimesh.Trimesh | None, link_rgba: dict[str, tuple] | None = None):
        self.hand = hand
        self.client = pb.connect(pb.DIRECT)
        c = self.client
        with tempfile.TemporaryDirectory(prefix='unimorph_render_') as tmp:
            urdf = os.path.join(tmp, 'hand.urdf')
            Path(urdf).write_text(hand.xml)
            with quiet():
                self.hand_id = pb.loadURDF(urdf, useFixedBase=True, physicsClientId=c)
        n = pb.getNumJoints(self.hand_id, physicsClientId=c)
        info = [pb.getJointInfo(self.hand_id, i, physicsClientId=c) for i in range(n)]
        self.joint_index = {j[1].decode(): i for i, j in enumerate(info)}
        self.link_index = {j[12].decode(): i for i, j in enumerate(info)}
        self.link_index[pb.getBodyInfo(self.hand_id, physicsClientId=c)[0].decode()] = -1
        for name, link in self.link_index.items():
            rgba = (link_rgba or {}).get(name, HAND_RGBA)
            pb.changeVisualShape(self.hand_id, link, rgbaColor=list(rgba), physicsClientId=c)
        self.vertices = np.zeros((0, 3))
        self.object_id = None
        if mesh is not None:
            self.vertices = np.asarray(mesh.vertices, float)
            flat = mesh.vertices[mesh.faces].reshape(-1, 3)  # unshared vertices: flat shading per face
            normals = np.repeat(mesh.face_normals, 3, axis=0)
            vis = pb.createVisualShape(pb.GEOM_MESH, vertices=flat.tolist(), indices=list(range(len(flat))),
                                       normals=normals.tolist(), rgbaColor=list(OBJECT_RGBA), physicsClientId=c)
            self.object_id = pb.createMultiBody(0, -1, vis, physicsClientId=c)
        self.object_pose = (np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0]))

    def __enter__(self) -> GraspScene:
        return self

    def __exit__(self, *exc) -> None:
        pb.disconnect(self.client)

    def place(self, candidate: GraspCandidate, result: VerificationResult | None = None) -> None:
        """Hand at the candidate's wrist pose and joints (the squeeze's final joints and object pose if given)."""
        c = self.client
        joints = candidate.joints
        if result is not None and len(result.grasp_joints):
            joints = result.grasp_joints
        pb.resetBasePositionAndOrientation(self.hand_id, np.asarray(candidate.position, float).tolist(),
                                           np.asarray(candidate.quaternion, float).tolist(), physicsClientId=c)
        for name, value in zip(self.hand.joint_names, np.asarray(joints, float)):
            pb.resetJointState(self.hand_id, self.joint_index[name], float(value), physicsClientId=c)
        pose = (np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0]))
        if result is not None and len(result.object_pose) == 7:
            pose = (np.asarray(result.object_pose[:3], float), np.asarray(result.object_pose[3:], float))
        self.object_pose = pose
        if self.object_id is not None:
            pb.resetBasePositionAndOrientation(self.object_id, pose[0].tolist(), pose[1].tolist(),
                                               physicsClientId=c)

    def link_position(self, name: str) -> np.ndarray:
        link = self.link_index[name]
        if link < 0:
            return np.asarray(pb.getBasePositionAndOrientation(self.hand_id, physicsClientId=self.client)[0])
        return np.asarray(pb.getLinkState(self.hand_id, link, physicsClientId=self.client)[4])

    def object_points(self) -> np.ndarray:
        return Rotation.from_quat(self.object_pose[1]).apply(self.vertices) + self.object_pose[0]

    def sphere(self) -> tuple[np.ndarray, float]:
        """Centre and radius of a sphere around the hand's collision boxes and the object."""
        boxes = [np.asarray(pb.getAABB(self.hand_id, link, physicsClientId=self.client))
                 for link in self.link_index.values()]
        pts = np.concatenate([np.concatenate(boxes).reshape(-1, 3), self.object_points()])
        lo, hi = pts.min(0), pts.max(0)
        return (lo + hi) / 2, float(np.linalg.norm(hi - lo)) / 2


def view_directions(approach: np.ndarray, up: Sequence[float] = WORLD_UP, elevation_deg: float = 30.0,
                    toward_object_deg: float = 20.0) -> list[np.ndarray]:
    """Two camera directions (target toward eye) from either side of the approach (object -> hand): at right
    angles to it, raised `elevation_deg` toward `up` within that plane (a grasp from above is seen level, not over
    the back of the hand), then turned up to `toward_object_deg` to the object's side as far as the approach is
    level. The palm and the object stand side by side, fingers in profile, and the palm never hides the object."""
    a = np.asarray(approach, float) / np.linalg.norm(approach)
    up = np.asarray(up, float) / np.linalg.norm(up)
    lift = up - a * (a @ up)  # up within the plane at right angles to the approach; |lift| = how level a is
    side = np.cross(a, lift) if np.linalg.norm(lift) > 1e-3 else np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9
                                                                            else [0.0, 1.0, 0.0])
    side /= np.linalg.norm(side)
    el = np.deg2rad(elevation_deg)
    level_part = a - up * (a @ up)  # the approach's level part: the turn toward the object fades for top grasps
    out = []
    for s in (1.0, -1.0):
        d = np.cos(el) * s * side + np.sin(el) * lift
        d = d / np.linalg.norm(d) - np.tan(np.deg2rad(toward_object_deg)) * level_part
        out.append(d / np.linalg.norm(d))
    return out


def ring_directions(approach: np.ndarray, up: Sequence[float] = WORLD_UP, n: int = 12,
                    turns_deg: Sequence[float] = (20.0, 45.0)) -> list[np.ndarray]:
    """Candidate camera directions all around the approach (object -> hand), each turned toward the object's
    side by one of `turns_deg`; none from below the grasp."""
    a = np.asarray(approach, float) / np.linalg.norm(approach)
    up = np.asarray(up, float) / np.linalg.norm(up)
    lift = up - a * (a @ up)
    lift = lift / np.linalg.norm(lift) if np.linalg.norm(lift) > 1e-3 else np.cross(a, [1.0, 0.0, 0.0] if abs(
        a[0]) < 0.9 else [0.0, 1.0, 0.0])
    side = np.cross(a, lift)
    side /= np.linalg.norm(side)
    out = []
    for phi in np.linspace(0.0, 2 * np.pi, n, endpoint=False):
        level = np.cos(phi) * side + np.sin(phi) * lift
        for turn in np.deg2rad(np.asarray(turns_deg, float)):
            d = np.cos(turn) * level - np.sin(turn) * a
            if d @ up >= -0.05:
                out.append(d / np.linalg.norm(d))
    return out


def choose_views(scene: GraspScene, centre: np.ndarray, radius: float, approach: np.ndarray,
                 up: Sequence[float] = WORLD_UP, min_angle_deg: float = 75.0) -> list[np.ndarray]:
    """Two directions that show the most of both the hand and the object (a probe render of each of
    ring_directions counts their unhidden pixels; the geometric mean scores), preferring an elevation near 30
    degrees, at least `min_angle_deg` apart; view_directions when there is no object."""
    if scene.object_id is None:
        return view_directions(approach, up)
    up = np.asarray(up, float) / np.linalg.norm(up)
    cands = ring_directions(approach, up)
    seen = np.array([np.sqrt(np.prod(visible_pixels(scene.client, sphere_shot(centre, radius, d, up),
                                                    [scene.hand_id, scene.object_id]))) for d in cands])
    elevation = np.arcsin(np.clip([d @ up for d in cands], -1.0, 1.0))
    score = seen * (0.7 + 0.3 * np.cos(elevation - np.deg2rad(30.0)))
    order = np.argsort(-score, kind='stable')
    first = cands[order[0]]
    second = next((cands[i] for i in order[1:] if cands[i] @ first <= np.cos(np.deg2rad(min_angle_deg))),
                  cands[order[1]])
    return [first, second]


def grasp_shots(scene: GraspScene, up: Sequence[float] = WORLD_UP) -> list[Shot]:
    """The two framed views of the scene as placed (see choose_views)."""
    centre, radius = scene.sphere()
    palm_link = scene.hand.mapping.palm_link
    palm = scene.link_position(palm_link if palm_link in scene.link_index else next(iter(scene.link_index)))
    pts = scene.object_points()
    approach = palm - (pts.min(0) + pts.max(0)) / 2 if len(pts) else np.array([1.0, 0.0, 0.0])
    if np.linalg.norm(approach) < 1e-6:
        approach = np.array([1.0, 0.0, 0.0])
    return [frame(scene.client, centre, radius, d, np.asarray(up, float))
            for d in choose_views(scene, centre, radius, approach, up)]


def panel_size(shots: list[Shot], height: int, size: tuple[int, int] | None) -> tuple[int, int]:
    """(width, height) of each panel: `size` when the caller fixes it, else `height` and the shots' aspect."""
    if size is not None:
        return int(size[0]), int(size[1])
    return max(16, round(height * common_aspect(shots))), int(height)


def caption_strip(text: str, width: int, height: int = CAPTION_HEIGHT) -> np.ndarray:
    """A white strip with `text` in dark grey, left-aligned and centred vertically."""
    img = Image.new('RGB', (width, height), BACKGROUND)
    draw = ImageDraw.Draw(img)
    font = ImageFont.load_default(size=max(10, int(height * 0.5)))
    draw.text((8, height / 2), text, fill=(40, 40, 40), font=font, anchor='lm')
    return np.asarray(img)


def save_png(image: np.ndarray, path: str | os.PathLike) -> Path:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(image).save(path, optimize=True)
    return path


def render_grasps(hand: Hand, obj: SimObject | trimesh.Trimesh, items: Sequence[GraspItem],
                  path: str | os.PathLike, height: int = 400, size: tuple[int, int] | None = None,
                  up: Sequence[float] = WORLD_UP, supersample: int = 2) -> Path:
    """One PNG of several grasps of `hand` on `obj`: a row per (candidate, result or None, caption), two views
    each, all panels one size; a caption strip of CAPTION_HEIGHT px above each row whose caption is not empty.
    `size` fixes each panel's (width, height); without it the panels take `height` and the views' aspect."""
    rows = []
    with GraspScene(hand, display_mesh(obj)) as scene:
        shots = []
        for candidate, result, _ in items:
            scene.place(candidate, result)
            shots.append(grasp_shots(scene, up))
        width, height = panel_size([s for row in shots for s in row], height, size)
        for (candidate, result, caption), row in zip(items, shots):
            scene.place(candidate, result)
            panels = np.concatenate([shoot(scene.client, s, width, height, supersample) for s in row], axis=1)
            rows += ([caption_strip(caption, panels.shape[1])] if caption else []) + [panels]
    return save_png(np.concatenate(rows, axis=0), path)


def render_grasp(hand: Hand, obj: SimObject | trimesh.Trimesh, candidate: GraspCandidate,
                 path: str | os.PathLike, result: VerificationResult | None = None,
                 size: tuple[int, int] | None = None, height: int = 400, up: Sequence[float] = WORLD_UP) -> Path:
    """Write a PNG of one grasp, two views side by side (see view_directions); returns its path."""
    return render_grasps(hand, obj, [(candidate, result, '')], path, height=height, size=size, up=up)
