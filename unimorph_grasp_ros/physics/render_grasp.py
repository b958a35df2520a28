"""PNG of a grasp for people to look at: hand (its own visual meshes) and object, two views side by side.

Uses pybullet's TinyRenderer in a separate DIRECT client, so it needs no display and no GPU. The hand is drawn
with the joints it held at the end of the squeeze when the result has them (what the simulation saw), else
with the predicted joints.
"""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
from PIL import Image
from scipy.spatial.transform import Rotation

from ..morphology.hand import Hand
from .shapes.sim_object import SimObject
from .sim.bullet import pb, quiet
from .sim.verdicts import GraspCandidate, VerificationResult

OBJECT_RGBA = (0.95, 0.55, 0.15, 1.0)
HAND_RGBA = (0.62, 0.68, 0.80, 1.0)  # one colour for every hand: vendor materials range from white to black


def _camera(target: np.ndarray, direction: np.ndarray, distance: float, size: tuple[int, int]):
    direction = direction / np.linalg.norm(direction)
    up = np.array([0.0, 0.0, 1.0]) if abs(direction[2]) < 0.95 else np.array([0.0, 1.0, 0.0])
    view = pb.computeViewMatrix((target + distance * direction).tolist(), target.tolist(), up.tolist())
    proj = pb.computeProjectionMatrixFOV(45.0, size[0] / size[1], distance * 0.05, distance * 10.0)
    return view, proj


def view_directions(approach: np.ndarray, tilt_deg: float = 25.0) -> list[np.ndarray]:
    """Two camera directions at right angles to the approach (object -> hand), raised by `tilt_deg`: the palm
    and the object side by side, fingers in profile, instead of the palm hiding the object."""
    a = approach / np.linalg.norm(approach)
    ref = np.array([0.0, 0.0, 1.0]) if abs(a[2]) < 0.9 else np.array([1.0, 0.0, 0.0])
    p1 = np.cross(a, ref)
    p1 /= np.linalg.norm(p1)
    p2 = np.cross(a, p1)
    t = np.deg2rad(tilt_deg)
    lift = ref - a * (ref @ a)
    lift /= np.linalg.norm(lift)
    return [np.cos(t) * p + np.sin(t) * lift for p in (p1, p2 if p2 @ lift >= 0 else -p2)]


def render_grasp(hand: Hand, obj: SimObject, candidate: GraspCandidate, path: str | os.PathLike,
                 result: VerificationResult | None = None, size: tuple[int, int] = (480, 400)) -> Path:
    """Write a PNG with two views side by side (see view_directions); returns its path."""
    path = Path(path)
    joints = np.asarray(result.grasp_joints if result is not None and len(result.grasp_joints) else candidate.joints)
    obj_pos, obj_quat = np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0])
    if result is not None and len(result.object_pose) == 7:
        obj_pos, obj_quat = np.asarray(result.object_pose[:3]), np.asarray(result.object_pose[3:])
    c = pb.connect(pb.DIRECT)
    try:
        with tempfile.TemporaryDirectory(prefix='unimorph_render_') as tmp:
            urdf = os.path.join(tmp, 'hand.urdf')
            Path(urdf).write_text(hand.xml)
            with quiet():
                uid = pb.loadURDF(urdf, candidate.position.tolist(), candidate.quaternion.tolist(),
                                  useFixedBase=True, physicsClientId=c)
            index = {pb.getJointInfo(uid, i, physicsClientId=c)[1].decode(): i
                     for i in range(pb.getNumJoints(uid, physicsClientId=c))}
            for name, value in zip(hand.joint_names, joints):
                pb.resetJointState(uid, index[name], float(value), physicsClientId=c)
            for link in range(-1, pb.getNumJoints(uid, physicsClientId=c)):
                pb.changeVisualShape(uid, link, rgbaColor=HAND_RGBA, physicsClientId=c)
            mesh = obj.display_mesh()
            flat = mesh.vertices[mesh.faces].reshape(-1, 3)  # unshared vertices: flat shading per face
            normals = np.repeat(mesh.face_normals, 3, axis=0)
            vis = pb.createVisualShape(pb.GEOM_MESH, vertices=flat.tolist(), indices=list(range(len(flat))),
                                       normals=normals.tolist(), rgbaColor=OBJECT_RGBA, physicsClientId=c)
            pb.createMultiBody(0, -1, vis, basePosition=obj_pos.tolist(), baseOrientation=obj_quat.tolist(),
                               physicsClientId=c)
            centre = Rotation.from_quat(obj_quat).apply(obj.com) + obj_pos
            links = {pb.getJointInfo(uid, i, physicsClientId=c)[12].decode(): i
                     for i in range(pb.getNumJoints(uid, physicsClientId=c))}
            palm_link = hand.mapping.palm_link
            palm = np.asarray(pb.getLinkState(uid, links[palm_link], physicsClientId=c)[4]) if palm_link in links \
                else candidate.position
            target = 0.7 * centre + 0.3 * palm  # mostly the object, with the hand around it
            distance = 3.0 * max(obj.extent, 0.1)
            panels = []
            for direction in view_directions(palm - centre):
                view, proj = _camera(target, direction, distance, size)
                _, _, rgba, _, _ = pb.getCameraImage(size[0], size[1], view, proj, renderer=pb.ER_TINY_RENDERER,
                                                     lightDirection=[1, 1, 2], lightAmbientCoeff=0.55,
                                                     lightDiffuseCoeff=0.6, shadow=0, physicsClientId=c)
                panels.append(np.asarray(rgba, dtype=np.uint8).reshape(size[1], size[0], 4)[:, :, :3])
    finally:
        pb.disconnect(c)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.concatenate(panels, axis=1)).save(path)
    return path
