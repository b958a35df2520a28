"""Outcomes of the grasp service -> GenerateGrasps responses, PlanGrasps results and feedback, HandStatus, and
the messages a result is published as (~/grasps, ~/grasp_poses, ~/best_grasp/joint_states, ~/markers).

The response and the action result carry the same fields, so one function fills either. Inputs are the
ROS-free objects of unimorph_grasp_ros.grasp_service (Outcome, Feedback, HandStatus), read by attribute.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from geometry_msgs.msg import PoseArray
from std_msgs.msg import Header

from unimorph_grasp_interfaces.msg import Grasp, GraspArray, HandStatus
from unimorph_grasp_interfaces.srv import GenerateGrasps

from .grasps import to_marker_array
from .moveit import to_executable_grasp
from .status import status_name

RESULT_FIELDS = ('status', 'message', 'grasps', 'hand_name', 'num_points', 'num_candidates', 'num_verified', 'rounds',
                 'time_preprocess', 'time_sampling', 'time_verification', 'time_total')


def grasp_messages(grasps: Sequence[Any], entry: Any, header: Header) -> list[Grasp]:
    """Executable grasps of the hand in `entry` (grasp_service.HandEntry) as Grasp messages."""
    if not grasps:
        return []
    hand = entry.hand
    return [to_executable_grasp(e, hand.joint_names, header, entry.root_link) for e in grasps]


def fill_result(msg: Any, outcome: Any, header: Header) -> Any:
    """Fill a GenerateGrasps.Response or a PlanGrasps.Result from a grasp_service.Outcome."""
    msg.status, msg.message = int(outcome.status), outcome.message
    entry = outcome.entry
    msg.hand_name = entry.hand.name if entry is not None else ''
    msg.grasps = grasp_messages(outcome.grasps, entry, header) if entry is not None else []
    msg.num_points, msg.num_candidates = int(outcome.num_points), int(outcome.num_candidates)
    msg.num_verified, msg.rounds = int(outcome.num_verified), int(outcome.rounds)
    msg.time_preprocess, msg.time_sampling = float(outcome.time_preprocess), float(outcome.time_sampling)
    msg.time_verification, msg.time_total = float(outcome.time_verification), float(outcome.time_total)
    return msg


def fill_answer(msg: Any, outcome: Any, header: Header) -> Any:
    """fill_result, where a result that cannot be expressed as messages answers FAILED with the reason."""
    try:
        return fill_result(msg, outcome, header)
    except Exception as exc:  # noqa: BLE001  a result that cannot be expressed is a failure, not a crash
        msg.status, msg.message, msg.grasps = GenerateGrasps.Response.FAILED, f'result not expressible: {exc}', []
        return msg


def refusal(msg: Any, status: int, message: str) -> Any:
    """A response or result that answers without planning (BUSY, the node inactive): status and message only."""
    msg.status, msg.message = int(status), message
    return msg


def summary(msg: Any) -> str:
    """One log line for a filled response or result."""
    return (f'{status_name(msg.status)}: {msg.message} [{msg.hand_name}, {msg.num_points} points, preprocess '
            f'{msg.time_preprocess:.2f} s, sampling {msg.time_sampling:.2f} s, verification '
            f'{msg.time_verification:.2f} s, total {msg.time_total:.2f} s]')


def outputs(outcome: Any, grasps: list[Grasp], header: Header, alpha: float,
            max_grasps: int) -> tuple[dict[str, Any], str]:
    """What one result is published as, by output topic (~/grasps, ~/grasp_poses, ~/best_grasp/joint_states,
    ~/markers), for an outcome whose Grasp messages (`grasps`, best first) are built; and why the markers are
    missing where they cannot be drawn ('' otherwise)."""
    out: dict[str, Any] = {'grasps': grasp_array(outcome, header, grasps),
                           'grasp_poses': PoseArray(header=header, poses=[g.grasp_pose.pose for g in grasps])}
    if grasps:
        out['best_grasp/joint_states'] = grasps[0].joint_state
    try:
        out['markers'] = to_marker_array(outcome.entry.hand, [e.grasp for e in outcome.grasps], header, alpha=alpha,
                                         max_grasps=max_grasps)
    except Exception as exc:  # noqa: BLE001  markers are for people; never fail a request over them
        return out, str(exc)
    return out, ''


def grasp_array(outcome: Any, header: Header, grasps: list[Grasp] | None = None) -> GraspArray:
    """What ~/grasps carries for an outcome (`grasps`: its messages, if already built)."""
    entry = outcome.entry
    if grasps is None:
        grasps = grasp_messages(outcome.grasps, entry, header) if entry is not None else []
    return GraspArray(header=header, hand_name=entry.hand.name if entry is not None else '', grasps=grasps)


STAGES = {'preprocessing': 0, 'proposing': 1, 'verifying': 2, 'waiting for hand': 3}


def fill_feedback(msg: Any, feedback: Any, header: Header) -> Any:
    """Fill a PlanGrasps.Feedback from a grasp_service.Feedback (its `entry`: the request's hand)."""
    msg.stage = STAGES[feedback.stage]
    msg.round, msg.num_candidates = int(feedback.round), int(feedback.num_candidates)
    msg.num_checked, msg.num_verified = int(feedback.num_checked), int(feedback.num_verified)
    msg.elapsed = float(feedback.elapsed)
    msg.best_grasps = grasp_messages(feedback.best, feedback.entry, header) if feedback.best else []
    return msg


def hand_status(status: Any, header: Header) -> HandStatus:
    """HandStatus for a grasp_service.HandStatus: the hand now in service (LOADED) or why the description was
    refused and which hand stays (REJECTED)."""
    msg = HandStatus(header=header, sha1=status.sha1)
    entry = status.entry
    if status.loaded:
        msg.state = HandStatus.LOADED
        msg.hand_name, msg.hand_root_link, msg.pose_link = entry.hand.name, entry.root_link, entry.pose_link
        msg.joint_names, msg.dof_names = list(entry.hand.joint_names), list(entry.hand.dof_names)
        msg.ignored_joints, msg.seconds = list(entry.ignored_joints), float(entry.seconds)
    else:
        msg.state = HandStatus.REJECTED
        msg.error, msg.error_type = status.error, status.error_type
        msg.kept_hand = entry.hand.name if entry is not None else ''
    return msg


def hand_summary(status: Any) -> str:
    """One log line for a grasp_service.HandStatus: the hand now in service, or why the description was refused."""
    entry = status.entry
    if not status.loaded:
        return (f'robot_description rejected ({status.error_type}): {status.error}; '
                + (f'keeping hand {entry.hand.name!r}' if entry else 'no hand in service'))
    ignored = f', ignoring {len(entry.ignored_joints)} joints outside the hand' if entry.ignored_joints else ''
    return (f'hand {entry.hand.name!r} (root {entry.root_link!r}): {len(entry.hand.joint_names)} joints '
            f'({len(entry.hand.dof_names)} DoF), grasp poses of {entry.pose_link!r}{ignored}, mapped in '
            f'{entry.seconds:.2f} s' + (f'; {status.weights}' if getattr(status, 'weights', '') else ''))


def hand_status_record(msg: HandStatus) -> dict[str, Any]:
    """A HandStatus as plain values (clients, tests, logs)."""
    loaded = msg.state == HandStatus.LOADED
    return {'state': 'loaded' if loaded else 'rejected', 'sha1': msg.sha1,
            'hand': msg.hand_name if loaded else (msg.kept_hand or None), 'hand_root_link': msg.hand_root_link,
            'joints': list(msg.joint_names), 'dof_names': list(msg.dof_names), 'dof': len(msg.dof_names),
            'ignored_joints': list(msg.ignored_joints), 'pose_link': msg.pose_link, 'seconds': msg.seconds,
            'error': msg.error, 'error_type': msg.error_type}
