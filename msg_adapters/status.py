"""Status codes of GenerateGrasps / PlanGrasps by name, for logs and clients.

Which code a request gets is decided by the ROS-free core (unimorph_grasp_ros.grasp_service.request.Status, kept
equal to these constants by a test); here the numbers only get their names back.
"""

from __future__ import annotations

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
