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
import pybullet as pb
from PIL import Image
from scipy.spatial.transform import Rotation

from ..morphology.hand import Hand
from .objects import SimObject
from .results import GraspCandidate, VerificationResult

OBJECT_RGBA = (0.95, 0.55, 0.15, 1.0)
HAND_RGBA = (0.62, 0.68, 0.80, 1.0)  # one colour for every hand: vendor materials range from white to black


def _camera(target: np.ndarray, distance: float, yaw: float, pitch: float, size: tuple[int, int]):
    view = pb.computeViewMatrixFromYawPitchRoll(target.tolist(), distance, yaw, pitch, 0.0, 2)
    proj = pb.computeProjectionMatrixFOV(45.0, size[0] / size[1], distance * 0.05, distance * 10.0)
    return view, proj


def render_grasp(hand: Hand, obj: SimObject, candidate: GraspCandidate, path: str | os.PathLike,
                 result: VerificationResult | None = None, size: tuple[int, int] = (480, 400),
                 views: tuple[tuple[float, float], ...] = ((30.0, -25.0), (120.0, -25.0))) -> Path:
    """Write a PNG with one panel per (yaw, pitch) view; returns its path."""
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
            uid = pb.loadURDF(urdf, candidate.position.tolist(), candidate.quaternion.tolist(), useFixedBase=True,
                              flags=pb.URDF_USE_MATERIAL_COLORS_FROM_MTL, physicsClientId=c)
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
            target = Rotation.from_quat(obj_quat).apply(obj.com) + obj_pos
            distance = 3.0 * max(obj.extent, 0.1)
            panels = []
            for yaw, pitch in views:
                view, proj = _camera(target, distance, yaw, pitch, size)
                _, _, rgba, _, _ = pb.getCameraImage(size[0], size[1], view, proj, renderer=pb.ER_TINY_RENDERER,
                                                     lightDirection=[1, 1, 2], lightAmbientCoeff=0.55,
                                                     lightDiffuseCoeff=0.6, shadow=0, physicsClientId=c)
                panels.append(np.asarray(rgba, dtype=np.uint8).reshape(size[1], size[0], 4)[:, :, :3])
    finally:
        pb.disconnect(c)
    path.parent.mkdir(parents=True, exist_ok=True)
    Image.fromarray(np.concatenate(panels, axis=1)).save(path)
    return path
