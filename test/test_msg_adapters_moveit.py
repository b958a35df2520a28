"""MoveIt-shaped Grasp fields and the moveit_msgs/Grasp conversion, checked on field values (moveit_msgs is not
on PyPI: a stand-in module is built here from moveit_msgs/Grasp's public field layout)."""

from __future__ import annotations

import math
import types
from dataclasses import dataclass

import numpy as np
import pytest
from std_msgs.msg import Header

import msg_adapters.moveit as mv

pytestmark = pytest.mark.unit

# moveit_msgs/msg/Grasp.msg and GripperTranslation.msg (Jazzy), field lines only
MOVEIT_GRASP_LAYOUT = """
string id
trajectory_msgs/JointTrajectory pre_grasp_posture
trajectory_msgs/JointTrajectory grasp_posture
geometry_msgs/PoseStamped grasp_pose
float64 grasp_quality
GripperTranslation pre_grasp_approach
GripperTranslation post_grasp_retreat
GripperTranslation post_place_retreat
float32 max_contact_force
string[] allowed_touch_objects
"""
MOVEIT_TRANSLATION_LAYOUT = """
geometry_msgs/Vector3Stamped direction
float32 desired_distance
float32 min_distance
"""


def _fields(layout: str) -> list[str]:
    return [line.split()[1] for line in layout.strip().splitlines()]


def _stand_in_class(name: str, layout: str) -> type:
    """A message-like class: keyword construction with only the layout's fields (like generated ROS classes,
    which reject unknown names), every field present afterwards (None = moveit's default)."""
    names = _fields(layout)

    def __init__(self, **kw):
        unknown = set(kw) - set(names)
        assert not unknown, f'{name} has no field(s) {unknown}'
        for n in names:
            setattr(self, n, kw.get(n))
    return type(name, (), {'__init__': __init__, '__slots__': names, 'FIELDS': names})


@pytest.fixture
def moveit_msgs() -> types.ModuleType:
    mod = types.ModuleType('moveit_msgs.msg')
    mod.Grasp = _stand_in_class('Grasp', MOVEIT_GRASP_LAYOUT)
    mod.GripperTranslation = _stand_in_class('GripperTranslation', MOVEIT_TRANSLATION_LAYOUT)
    return mod


@dataclass
class _Planned:
    position: np.ndarray
    quaternion: np.ndarray
    joints: np.ndarray
    pre_grasp: np.ndarray
    score: float = 0.8
    verified: bool = True
    displacement: float = 0.004
    verifier_profile: str = 'robust'


@dataclass
class _Translation:
    direction: np.ndarray
    desired_distance: float
    min_distance: float


@dataclass
class _Executable:
    grasp: _Planned
    id: str
    pose_link: str
    pose_position: np.ndarray
    pose_quaternion: np.ndarray
    posture_names: list
    pre_grasp_posture: np.ndarray
    grasp_posture: np.ndarray
    posture_time: float
    approach: _Translation
    retreat: _Translation
    quality: float


JOINTS = ['j_thumb', 'j_index', 'j_index_mimic']  # the third is a mimic joint: not in the postures
DOFS = ['j_thumb', 'j_index']


def _executable() -> _Executable:
    g = _Planned(np.array([0.1, 0.2, 0.3]), np.array([0.0, 0.0, 0.0, 2.0]), np.array([0.5, 0.6, 0.3]),
                 np.array([0.2, 0.3, 0.15]))
    return _Executable(g, 'hand/3/0', 'flange', np.array([0.1, 0.2, 0.25]), np.array([0.0, 0.0, 1.0, 1.0]),
                       DOFS, np.array([0.1, 0.2]), np.array([0.7, 0.8]), 1.25,
                       _Translation(np.array([0.0, 0.0, 2.0]), 0.1, 0.05),
                       _Translation(np.array([0.0, 0.0, -1.0]), 0.12, 0.06), 0.8)


HEADER = Header(frame_id='camera')


def test_executable_grasp_fills_every_moveit_field_and_keeps_the_hand_fields():
    msg = mv.to_executable_grasp(_executable(), JOINTS, HEADER, 'hand_root')
    assert msg.id == 'hand/3/0' and msg.pose_link == 'flange' and msg.wrist_link == 'hand_root'
    assert msg.grasp_pose.header.frame_id == 'camera'
    q = msg.grasp_pose.pose.orientation
    assert (q.x, q.y, q.z, q.w) == pytest.approx((0, 0, math.sqrt(0.5), math.sqrt(0.5)))
    assert msg.grasp_pose.pose.position.z == pytest.approx(0.25)
    for traj, want in ((msg.pre_grasp_posture, [0.1, 0.2]), (msg.grasp_posture, [0.7, 0.8])):
        assert traj.joint_names == DOFS and traj.header.frame_id == 'camera' and len(traj.points) == 1
        assert list(traj.points[0].positions) == pytest.approx(want)
        assert (traj.points[0].time_from_start.sec, traj.points[0].time_from_start.nanosec) == (1, 250_000_000)
    a = msg.approach
    assert (a.direction.vector.x, a.direction.vector.y, a.direction.vector.z) == (0.0, 0.0, 1.0)  # normalised
    assert a.direction.header.frame_id == 'camera'
    assert a.desired_distance == pytest.approx(0.1) and a.min_distance == pytest.approx(0.05)
    assert msg.retreat.direction.vector.z == -1.0 and msg.retreat.desired_distance == pytest.approx(0.12)
    assert msg.grasp_quality == pytest.approx(0.8)
    # the hand's own view stays: every actuated joint (mimic included) in joint_state
    assert list(msg.joint_state.name) == JOINTS and list(msg.pre_grasp.name) == JOINTS
    assert msg.verified and msg.score == pytest.approx(0.8)


def test_executable_record_round_trip():
    rec = mv.executable_record(mv.to_executable_grasp(_executable(), JOINTS, HEADER, 'hand_root'))
    assert rec['grasp_posture'] == {'names': DOFS, 'positions': pytest.approx([0.7, 0.8]), 'time': 1.25}
    assert rec['approach']['direction'] == [0.0, 0.0, 1.0] and rec['approach']['frame_id'] == 'camera'
    assert rec['grasp_pose']['position'] == pytest.approx([0.1, 0.2, 0.25])


def test_moveit_conversion_fills_every_field_it_should(moveit_msgs):
    assert list(mv.MOVEIT_GRASP_FIELDS) == _fields(MOVEIT_GRASP_LAYOUT)  # the documented mapping covers the layout
    msg = mv.to_executable_grasp(_executable(), JOINTS, HEADER, 'hand_root')
    m = mv.to_moveit_grasp(msg, object_id='bottle', moveit_msgs=moveit_msgs)
    assert isinstance(m, moveit_msgs.Grasp)
    assert m.id == msg.id and m.grasp_quality == msg.grasp_quality
    assert m.grasp_pose == msg.grasp_pose
    assert m.pre_grasp_posture == msg.pre_grasp_posture and m.grasp_posture == msg.grasp_posture
    assert m.grasp_posture.joint_names == DOFS
    for got, want in ((m.pre_grasp_approach, msg.approach), (m.post_grasp_retreat, msg.retreat)):
        assert isinstance(got, moveit_msgs.GripperTranslation)  # moveit's own type, same layout
        assert got.direction == want.direction
        assert (got.desired_distance, got.min_distance) == (want.desired_distance, want.min_distance)
    assert m.allowed_touch_objects == ['bottle']
    # left to moveit's defaults, on purpose (see MOVEIT_GRASP_FIELDS)
    assert m.post_place_retreat is None and m.max_contact_force is None
    assert mv.to_moveit_grasp(msg, moveit_msgs=moveit_msgs).allowed_touch_objects is None


def test_moveit_conversion_without_moveit_says_what_is_missing():
    import importlib.util

    if importlib.util.find_spec('moveit_msgs') is not None:
        pytest.skip('moveit_msgs is installed here')
    msg = mv.to_executable_grasp(_executable(), JOINTS, HEADER, 'hand_root')
    with pytest.raises(ImportError, match='moveit_grasp_fields'):
        mv.to_moveit_grasp(msg)
    assert set(mv.moveit_grasp_fields(msg)) <= set(_fields(MOVEIT_GRASP_LAYOUT))


def test_bad_postures_and_directions_are_refused():
    e = _executable()
    e.approach.direction = np.zeros(3)
    with pytest.raises(ValueError, match='direction'):
        mv.to_executable_grasp(e, JOINTS, HEADER, 'hand_root')
    with pytest.raises(ValueError, match='2 joint names'):
        mv.to_joint_trajectory(DOFS, [0.1], HEADER, 1.0)
    with pytest.raises(ValueError, match='non-finite'):
        mv.to_joint_trajectory(DOFS, [0.1, float('nan')], HEADER, 1.0)
    assert (mv.duration(0.0).sec, mv.duration(0.0).nanosec) == (0, 0)
    assert (mv.duration(2.9999999999).sec, mv.duration(2.9999999999).nanosec) == (3, 0)
