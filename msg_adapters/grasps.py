"""Planned grasps -> ROS messages (Grasp, JointState, Pose, PoseArray, MarkerArray) and back.

A grasp here is anything with the fields of `unimorph_grasp_ros.planning.PlannedGrasp` (position, quaternion xyzw,
joints, pre_grasp, score, verified, displacement, verifier_profile); the functions never hold state, so the node,
the demo and the tests all build identical messages.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from geometry_msgs.msg import Point, Pose, PoseArray, Quaternion, Vector3
from scipy.spatial.transform import Rotation
from sensor_msgs.msg import JointState
from std_msgs.msg import ColorRGBA, Header
from visualization_msgs.msg import Marker, MarkerArray

from unimorph_grasp_interfaces.msg import Grasp


def unit_quaternion(q: Sequence[float]) -> np.ndarray:
    """x, y, z, w normalised; a zero or non-finite quaternion is rejected rather than sent as garbage."""
    q = np.asarray(q, dtype=np.float64).reshape(4)
    n = float(np.linalg.norm(q))
    if not np.isfinite(q).all() or n < 1e-9:
        raise ValueError(f'invalid quaternion {q.tolist()}')
    return q / n


def to_pose(position: Sequence[float], quaternion_xyzw: Sequence[float]) -> Pose:
    """geometry_msgs/Pose from a position and an x, y, z, w quaternion (normalised)."""
    p = np.asarray(position, dtype=np.float64).reshape(3)
    q = unit_quaternion(quaternion_xyzw)
    return Pose(position=Point(x=float(p[0]), y=float(p[1]), z=float(p[2])),
                orientation=Quaternion(x=float(q[0]), y=float(q[1]), z=float(q[2]), w=float(q[3])))


def from_pose(pose: Pose) -> tuple[np.ndarray, np.ndarray]:
    """(position (3,), quaternion xyzw (4,)) from a Pose."""
    p, o = pose.position, pose.orientation
    return np.array([p.x, p.y, p.z]), np.array([o.x, o.y, o.z, o.w])


def to_joint_state(names: Sequence[str], positions: Sequence[float], header: Header | None = None) -> JointState:
    """JointState with one position per name (velocities and efforts left empty: this is a posture)."""
    pos = np.asarray(positions, dtype=np.float64).reshape(-1)
    if len(names) != pos.size:
        raise ValueError(f'{len(names)} joint names but {pos.size} positions')
    return JointState(header=header or Header(), name=list(names), position=[float(v) for v in pos])


def to_grasp(g: Any, joint_names: Sequence[str], header: Header, wrist_link: str = '') -> Grasp:
    """One planned grasp as unimorph_grasp_interfaces/Grasp, in header.frame_id."""
    pre = getattr(g, 'pre_grasp', None)
    pre = g.joints if pre is None else pre
    disp = float(getattr(g, 'displacement', math.nan))
    msg = Grasp(header=header, joint_state=to_joint_state(joint_names, g.joints, header),
                wrist_pose=to_pose(g.position, g.quaternion), pre_grasp=to_joint_state(joint_names, pre, header),
                score=float(g.score), verified=bool(g.verified), displacement=disp,
                verifier_profile=str(getattr(g, 'verifier_profile', '') or ''))
    msg.wrist_link = wrist_link
    return msg


def to_pose_array(grasps: Sequence[Any], header: Header) -> PoseArray:
    """Wrist poses for RViz's PoseArray display."""
    return PoseArray(header=header, poses=[to_pose(g.position, g.quaternion) for g in grasps])


@dataclass
class GraspRecord:
    """A Grasp message decoded back to numbers (what a client or re-verification needs)."""

    frame_id: str
    position: np.ndarray
    quaternion: np.ndarray
    joint_names: list[str]
    joints: np.ndarray
    pre_grasp: np.ndarray
    score: float
    verified: bool
    displacement: float
    verifier_profile: str
    wrist_link: str

    def joints_dict(self) -> dict[str, float]:
        return {n: float(v) for n, v in zip(self.joint_names, self.joints)}

    def to_json(self) -> dict:
        """The grasp-file shape of `unimorph-grasp verify --grasps` (wrist pose + {joint: angle})."""
        return {'frame_id': self.frame_id, 'wrist': {'position': self.position.tolist(),
                                                     'quaternion': self.quaternion.tolist()},
                'joints': self.joints_dict(), 'pre_grasp': dict(zip(self.joint_names, self.pre_grasp.tolist())),
                'score': self.score, 'verified': self.verified, 'displacement': self.displacement,
                'verifier_profile': self.verifier_profile, 'wrist_link': self.wrist_link}


def from_grasp(msg: Grasp) -> GraspRecord:
    p, q = from_pose(msg.wrist_pose)
    names = list(msg.joint_state.name)
    pre = dict(zip(msg.pre_grasp.name, msg.pre_grasp.position))
    return GraspRecord(frame_id=msg.header.frame_id, position=p, quaternion=q, joint_names=names,
                       joints=np.asarray(msg.joint_state.position, dtype=np.float64),
                       pre_grasp=np.array([pre.get(n, v) for n, v in zip(names, msg.joint_state.position)]),
                       score=float(msg.score), verified=bool(msg.verified), displacement=float(msg.displacement),
                       verifier_profile=msg.verifier_profile, wrist_link=msg.wrist_link)


# -- markers ---------------------------------------------------------------------------------------------------

def score_colour(t: float, alpha: float = 0.7) -> ColorRGBA:
    """Red (worst) -> yellow -> green (best) for t in [0, 1]."""
    t = float(np.clip(t, 0.0, 1.0))
    r, g = (1.0, 2.0 * t) if t < 0.5 else (2.0 * (1.0 - t), 1.0)
    return ColorRGBA(r=float(r), g=float(g), b=0.1, a=float(alpha))


def normalised_scores(scores: Sequence[float]) -> np.ndarray:
    """Scores mapped to [0, 1] within one result (best = 1); all equal or non-finite -> 1."""
    s = np.asarray(scores, dtype=np.float64)
    if s.size == 0:
        return s
    s = np.where(np.isfinite(s), s, np.nan)
    lo, hi = np.nanmin(s) if np.isfinite(s).any() else 0.0, np.nanmax(s) if np.isfinite(s).any() else 0.0
    if not hi > lo:
        return np.ones_like(s)
    return np.nan_to_num((s - lo) / (hi - lo), nan=0.0)


def _matrix_to_pose(T: np.ndarray) -> Pose:
    return to_pose(T[:3, 3], Rotation.from_matrix(T[:3, :3]).as_quat())


def _geometry_marker(geometry: Any) -> Marker | None:
    """A Marker shape (type + scale, or mesh) for a yourdfpy Geometry; None for an empty element."""
    m = Marker()
    if geometry.box is not None:
        m.type = Marker.CUBE
        sx, sy, sz = (float(v) for v in geometry.box.size)
        m.scale = Vector3(x=sx, y=sy, z=sz)
    elif geometry.cylinder is not None:
        m.type = Marker.CYLINDER
        d = 2.0 * float(geometry.cylinder.radius)
        m.scale = Vector3(x=d, y=d, z=float(geometry.cylinder.length))
    elif geometry.sphere is not None:
        m.type = Marker.SPHERE
        d = 2.0 * float(geometry.sphere.radius)
        m.scale = Vector3(x=d, y=d, z=d)
    elif geometry.mesh is not None:
        m.type = Marker.MESH_RESOURCE
        fname = str(geometry.mesh.filename)
        m.mesh_resource = fname if '://' in fname else 'file://' + fname
        s = np.broadcast_to(np.asarray(1.0 if geometry.mesh.scale is None else geometry.mesh.scale, float), (3,))
        m.scale = Vector3(x=float(s[0]), y=float(s[1]), z=float(s[2]))
    else:
        return None
    return m


def link_shapes(urdf_model: Any, link_names: Sequence[str]) -> list[tuple[int, np.ndarray, Marker]]:
    """(link index, origin in link frame, marker template) for every visual (or, failing that, collision) shape."""
    out = []
    for li, name in enumerate(link_names):
        link = urdf_model.link_map[name]
        for el in (list(link.visuals) or list(link.collisions)):
            m = _geometry_marker(el.geometry)
            if m is not None:
                origin = np.eye(4) if el.origin is None else np.asarray(el.origin, dtype=float)
                out.append((li, origin, m))
    return out


def link_poses(hand: Any, grasps: Sequence[Any]) -> np.ndarray:
    """(G, L, 4, 4) world poses of every link at each grasp (wrist = root link pose), via the hand's FK."""
    import torch  # local: only the marker path needs FK

    if not grasps:
        return np.zeros((0, len(hand.kinematics.link_names), 4, 4))
    q = torch.as_tensor(np.stack([np.asarray(g.joints, float) for g in grasps]), dtype=torch.float64)
    pos = torch.as_tensor(np.stack([np.asarray(g.position, float) for g in grasps]), dtype=torch.float64)
    rot = torch.as_tensor(Rotation.from_quat(np.stack([unit_quaternion(g.quaternion) for g in grasps])).as_matrix(),
                          dtype=torch.float64)
    with torch.no_grad():
        T = hand.kinematics.forward(q, pos, rot)
    return T.double().numpy()


def to_marker_array(hand: Any, grasps: Sequence[Any], header: Header, ns: str = 'unimorph_grasp',
                    alpha: float = 0.7, max_grasps: int | None = None) -> MarkerArray:
    """The hand's links at each grasp, coloured by score (green = best); a DELETEALL first so markers of an
    earlier, larger result do not linger in RViz."""
    grasps = list(grasps)[:max_grasps] if max_grasps is not None else list(grasps)
    out = MarkerArray(markers=[Marker(header=header, ns=ns, id=0, action=Marker.DELETEALL)])
    if not grasps:
        return out
    T = link_poses(hand, grasps)
    shapes = link_shapes(hand.urdf.model, hand.kinematics.link_names)
    colours = normalised_scores([g.score for g in grasps])
    mid = 0
    for gi in range(len(grasps)):
        colour = score_colour(colours[gi], alpha)
        for li, origin, template in shapes:
            mid += 1
            m = Marker(header=header, ns=f'{ns}/grasp_{gi}', id=mid, type=template.type, action=Marker.ADD,
                       pose=_matrix_to_pose(T[gi, li] @ origin), scale=template.scale, color=colour,
                       mesh_resource=template.mesh_resource, frame_locked=False)
            out.markers.append(m)
    return out
