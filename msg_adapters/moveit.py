"""Executable grasps -> the MoveIt-shaped fields of unimorph_grasp_interfaces/Grasp, and Grasp -> moveit_msgs/Grasp.

A manipulation stack executes a grasp as: move `pose_link` to `grasp_pose` minus the approach, open to
`pre_grasp_posture`, approach along `approach`, close to `grasp_posture`, retreat along `retreat`. Those fields are
filled here from a ROS-free executable grasp (`unimorph_grasp_ros.grasp_service.ExecutableGrasp`: any object with
the attributes below), so the node, the demo and the tests build identical messages:

    grasp                 the planner's grasp (PlannedGrasp fields: position, quaternion, joints, pre_grasp, ...)
    id, pose_link         str
    pose_position (3,), pose_quaternion (4, x y z w)   pose of pose_link in the grasp's frame
    posture_names         the hand's actuated non-mimic joints
    pre_grasp_posture (D,), grasp_posture (D,), posture_time (s)
    approach, retreat     with .direction (3,), .desired_distance, .min_distance
    quality               float

moveit_msgs is not on PyPI; `to_moveit_grasp` imports it where it is installed (or takes the module), and
`moveit_grasp_fields` gives the same mapping as plain field values for tests and for code without it.
"""

from __future__ import annotations

from collections.abc import Sequence
from types import ModuleType
from typing import Any

import numpy as np
from builtin_interfaces.msg import Duration
from geometry_msgs.msg import PoseStamped, Vector3, Vector3Stamped
from std_msgs.msg import Header
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from unimorph_grasp_interfaces.msg import Grasp, GripperTranslation

from .grasps import from_pose, to_grasp, to_pose

#: moveit_msgs/Grasp fields (Jazzy), in message order; what `moveit_grasp_fields` fills each one from.
MOVEIT_GRASP_FIELDS: dict[str, str] = {
    'id': 'id',
    'pre_grasp_posture': 'pre_grasp_posture',
    'grasp_posture': 'grasp_posture',
    'grasp_pose': 'grasp_pose',
    'grasp_quality': 'grasp_quality',
    'pre_grasp_approach': 'approach',
    'post_grasp_retreat': 'retreat',
    'post_place_retreat': '(left default: the place location decides how to leave a placed object)',
    'max_contact_force': '(left default 0: disabled, the verifier does not bound contact forces)',
    'allowed_touch_objects': '[object_id] when given',
}


def duration(seconds: float) -> Duration:
    """builtin_interfaces/Duration from seconds (>= 0)."""
    ns = int(round(max(float(seconds), 0.0) * 1e9))
    return Duration(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)


def to_joint_trajectory(names: Sequence[str], positions: Sequence[float], header: Header,
                        time_from_start: float) -> JointTrajectory:
    """A one-point JointTrajectory: the posture `names` should reach `time_from_start` after it starts (the
    shape MoveIt's Grasp postures take; velocities and efforts are left empty)."""
    pos = np.asarray(positions, dtype=np.float64).reshape(-1)
    if len(names) != pos.size:
        raise ValueError(f'{len(names)} joint names but {pos.size} positions')
    if not np.isfinite(pos).all():
        raise ValueError(f'non-finite posture {pos.tolist()}')
    point = JointTrajectoryPoint(positions=[float(v) for v in pos], time_from_start=duration(time_from_start))
    return JointTrajectory(header=header, joint_names=list(names), points=[point])


def to_pose_stamped(position: Sequence[float], quaternion_xyzw: Sequence[float], header: Header) -> PoseStamped:
    return PoseStamped(header=header, pose=to_pose(position, quaternion_xyzw))


def to_gripper_translation(t: Any, header: Header) -> GripperTranslation:
    """Direction (normalised) + desired/min distance; a zero or non-finite direction is an error, not a message."""
    d = np.asarray(t.direction, dtype=np.float64).reshape(3)
    n = float(np.linalg.norm(d))
    if not np.isfinite(d).all() or n < 1e-9:
        raise ValueError(f'invalid approach/retreat direction {d.tolist()}')
    d = d / n
    return GripperTranslation(direction=Vector3Stamped(header=header, vector=Vector3(x=d[0], y=d[1], z=d[2])),
                              desired_distance=float(t.desired_distance), min_distance=float(t.min_distance))


def to_executable_grasp(e: Any, joint_names: Sequence[str], header: Header, wrist_link: str) -> Grasp:
    """The full Grasp message of an executable grasp: the hand's own fields (to_grasp) plus the MoveIt ones."""
    msg = to_grasp(e.grasp, joint_names, header, wrist_link)
    msg.id = str(e.id)
    msg.grasp_pose = to_pose_stamped(e.pose_position, e.pose_quaternion, header)
    msg.pose_link = str(e.pose_link)
    msg.pre_grasp_posture = to_joint_trajectory(e.posture_names, e.pre_grasp_posture, header, e.posture_time)
    msg.grasp_posture = to_joint_trajectory(e.posture_names, e.grasp_posture, header, e.posture_time)
    msg.approach = to_gripper_translation(e.approach, header)
    msg.retreat = to_gripper_translation(e.retreat, header)
    msg.grasp_quality = float(e.quality)
    return msg


# -- Grasp -> moveit_msgs/Grasp -----------------------------------------------------------------------------------

def moveit_grasp_fields(msg: Grasp, object_id: str = '') -> dict[str, Any]:
    """moveit_msgs/Grasp field name -> value (ROS messages of types that moveit_msgs shares: trajectory_msgs,
    geometry_msgs; GripperTranslation with moveit's layout). Fields left out keep moveit's defaults; see
    MOVEIT_GRASP_FIELDS for why."""
    out: dict[str, Any] = {
        'id': msg.id,
        'pre_grasp_posture': msg.pre_grasp_posture,
        'grasp_posture': msg.grasp_posture,
        'grasp_pose': msg.grasp_pose,
        'grasp_quality': float(msg.grasp_quality),
        'pre_grasp_approach': msg.approach,
        'post_grasp_retreat': msg.retreat,
    }
    if object_id:
        out['allowed_touch_objects'] = [object_id]
    return out


def to_moveit_grasp(msg: Grasp, object_id: str = '', moveit_msgs: ModuleType | None = None) -> Any:
    """A moveit_msgs/msg/Grasp for MoveIt's pick pipeline (or moveit_task_constructor's grasp stages).

    `object_id` (the object's name in the planning scene) goes into allowed_touch_objects. `moveit_msgs` is the
    imported `moveit_msgs.msg` module; by default it is imported here, and an ImportError says what is missing.
    GripperTranslation is copied field by field into moveit's own type (same layout)."""
    if moveit_msgs is None:
        try:
            import moveit_msgs.msg as moveit_msgs  # noqa: PLC0415  optional: only where MoveIt is installed
        except ImportError as exc:
            raise ImportError('moveit_msgs is not installed (it comes with a ROS install of MoveIt); '
                              'moveit_grasp_fields() gives the same mapping without it') from exc
    fields = moveit_grasp_fields(msg, object_id)
    for key in ('pre_grasp_approach', 'post_grasp_retreat'):
        t = fields[key]
        fields[key] = moveit_msgs.GripperTranslation(direction=t.direction, desired_distance=t.desired_distance,
                                                     min_distance=t.min_distance)
    return moveit_msgs.Grasp(**fields)


# -- back to numbers (clients, tests) ------------------------------------------------------------------------------

def trajectory_posture(traj: JointTrajectory) -> dict[str, Any]:
    """{names, positions, time} of a one-point posture."""
    point = traj.points[0] if traj.points else JointTrajectoryPoint()
    t = point.time_from_start
    return {'names': list(traj.joint_names), 'positions': [float(v) for v in point.positions],
            'time': float(t.sec) + 1e-9 * float(t.nanosec)}


def translation_record(t: GripperTranslation) -> dict[str, Any]:
    v = t.direction.vector
    return {'frame_id': t.direction.header.frame_id, 'direction': [v.x, v.y, v.z],
            'desired_distance': float(t.desired_distance), 'min_distance': float(t.min_distance)}


def executable_record(msg: Grasp) -> dict[str, Any]:
    """The MoveIt-shaped fields of a Grasp as plain JSON-able values."""
    p, q = from_pose(msg.grasp_pose.pose)
    return {'id': msg.id, 'pose_link': msg.pose_link,
            'grasp_pose': {'frame_id': msg.grasp_pose.header.frame_id, 'position': p.tolist(),
                           'quaternion': q.tolist()},
            'pre_grasp_posture': trajectory_posture(msg.pre_grasp_posture),
            'grasp_posture': trajectory_posture(msg.grasp_posture),
            'approach': translation_record(msg.approach), 'retreat': translation_record(msg.retreat),
            'grasp_quality': float(msg.grasp_quality)}
