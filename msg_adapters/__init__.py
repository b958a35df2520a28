"""The only place where ROS messages meet numpy: pure functions, no node state."""

from .grasps import (
    GraspRecord,
    from_grasp,
    from_pose,
    link_poses,
    normalised_scores,
    score_colour,
    to_grasp,
    to_joint_state,
    to_marker_array,
    to_pose,
    to_pose_array,
    unit_quaternion,
)
from .moveit import moveit_grasp_fields, to_executable_grasp, to_moveit_grasp
from .pointcloud2 import (
    DATATYPES,
    CloudFormatError,
    array_to_pointcloud2,
    dtype_to_fields,
    empty_cloud,
    fields_to_dtype,
    has_normals,
    is_unset,
    num_points,
    pointcloud2_to_points,
    pointcloud2_to_xyz,
    read_points,
    xyz_to_pointcloud2,
)
from .status import STATUS_CODES, STATUS_NAMES, status_name

__all__ = [
    'DATATYPES', 'STATUS_CODES', 'STATUS_NAMES', 'CloudFormatError', 'GraspRecord', 'array_to_pointcloud2',
    'dtype_to_fields', 'empty_cloud', 'fields_to_dtype', 'from_grasp', 'from_pose', 'is_unset', 'link_poses',
    'moveit_grasp_fields', 'normalised_scores', 'num_points', 'has_normals', 'pointcloud2_to_points',
    'pointcloud2_to_xyz', 'read_points', 'score_colour',
    'status_name', 'to_executable_grasp', 'to_grasp', 'to_joint_state', 'to_marker_array', 'to_moveit_grasp',
    'to_pose', 'to_pose_array', 'unit_quaternion', 'xyz_to_pointcloud2',
]
