"""Outcome of a grasp request -> GenerateGrasps status code and a message a person can act on.

The node's decisions (which code for which failure) live here, next to the message types, so a client reading
`status` and the node setting it agree by construction.
"""

from __future__ import annotations

from typing import Any

from unimorph_grasp_interfaces.action import PlanGrasps
from unimorph_grasp_interfaces.srv import GenerateGrasps

R = GenerateGrasps.Response

STATUS_NAMES: dict[int, str] = {
    R.SUCCESS: 'SUCCESS', R.NO_HAND: 'NO_HAND', R.NO_CLOUD: 'NO_CLOUD', R.INVALID_CLOUD: 'INVALID_CLOUD',
    R.UNSUPPORTED_HAND: 'UNSUPPORTED_HAND', R.TIMEOUT: 'TIMEOUT', R.BUSY: 'BUSY', R.FAILED: 'FAILED',
    R.INVALID_REQUEST: 'INVALID_REQUEST', PlanGrasps.Result.CANCELED: 'CANCELED',
}
STATUS_CODES: dict[str, int] = {v: k for k, v in STATUS_NAMES.items()}


def status_name(code: int) -> str:
    return STATUS_NAMES.get(int(code), f'UNKNOWN({code})')


def status_for_error(exc: BaseException) -> tuple[int, str]:
    """Status for an exception raised while preparing or planning a request."""
    from unimorph_grasp_ros.clouds.preprocess import InvalidCloudError
    from unimorph_grasp_ros.morphology import HandModelError, UnsupportedHandError

    from .pointcloud2 import CloudFormatError

    if isinstance(exc, (CloudFormatError, InvalidCloudError)):
        return R.INVALID_CLOUD, f'invalid cloud: {exc}'
    if isinstance(exc, UnsupportedHandError):
        return R.UNSUPPORTED_HAND, f'unsupported hand: {exc}'
    if isinstance(exc, HandModelError):
        return R.NO_HAND, f'hand model error: {exc}'
    return R.FAILED, f'planning failed: {type(exc).__name__}: {exc}'


def status_for_no_hand(last_error: BaseException | None) -> tuple[int, str]:
    """Status when no hand is in service: UNSUPPORTED_HAND if the only description seen could not be mapped."""
    from unimorph_grasp_ros.morphology import UnsupportedHandError

    if last_error is None:
        return R.NO_HAND, 'no hand yet: waiting for a URDF on robot_description'
    if isinstance(last_error, UnsupportedHandError):
        return R.UNSUPPORTED_HAND, f'robot_description cannot be mapped: {last_error}'
    return R.NO_HAND, f'no usable hand: robot_description rejected: {last_error}'


def status_for_result(result: Any, num_grasps: int, verify: bool) -> tuple[int, str]:
    """Status for a planner.PlanResult: TIMEOUT if the deadline cut it short before `num_grasps` were found,
    SUCCESS with at least one grasp, FAILED with none."""
    n = len(result.grasps)
    what = 'verified grasps' if verify else 'grasps (unverified)'
    found = f'{n} of {num_grasps} {what} from {result.num_candidates} candidates'
    if result.timed_out and n < num_grasps:
        return R.TIMEOUT, f'timeout: {found}'
    if n == 0:
        why = 'no candidate passed the force test' if verify else 'the planner proposed no candidate'
        return R.FAILED, f'{why} ({result.num_candidates} candidates)'
    extra = f'; {result.message}' if getattr(result, 'message', '') else ''
    return R.SUCCESS, found + extra
