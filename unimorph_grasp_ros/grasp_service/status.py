"""How a request ends, ROS-free, with the numbers of GenerateGrasps / PlanGrasps (a test keeps them equal)."""

from __future__ import annotations

from enum import IntEnum


class Status(IntEnum):
    SUCCESS = 0
    NO_HAND = 1
    NO_CLOUD = 2
    INVALID_CLOUD = 3
    UNSUPPORTED_HAND = 4
    TIMEOUT = 5
    BUSY = 6
    FAILED = 7
    INVALID_REQUEST = 8
    CANCELED = 9  # action only


class InvalidRequest(ValueError):
    """A request the node cannot run as asked (unknown planner or profile, unusable value)."""
