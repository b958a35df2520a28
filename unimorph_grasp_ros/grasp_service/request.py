"""A grasp request, the node's settings at the time it arrives, and the rules that turn both into one plan.

Status codes (grasp_service.status) have the same numbers as GenerateGrasps / PlanGrasps (a test keeps them
equal), so the core decides the outcome and the node only copies the number into a message.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np

from ..clouds.preprocess import CloudConfig
from ..clouds.viewpoint import DETECT_MODES
from .parameters import SPECS, cloud_config, defaults, setting_defaults
from .scene_input import SceneSettings
from .status import InvalidRequest, Status

__all__ = ['CloudSource', 'GraspRequest', 'InvalidRequest', 'Plan', 'Settings', 'Status', 'request_timeout', 'resolve',
           'round_seed']


CloudSource = np.ndarray | Callable[[], np.ndarray] | None


@dataclass
class GraspRequest:
    """What a caller asks for; 0 / '' mean "the node's parameter". `cloud` is (N, 3) points in the cloud's frame,
    or a callable that decodes them (so decoding counts against the deadline and its errors become
    INVALID_CLOUD), or None when the caller has no cloud at all (NO_CLOUD)."""

    cloud: CloudSource = None
    num_grasps: int = 0
    num_samples: int = 0
    timeout: float = 0.0
    seed: int = 0
    verify: bool = True
    planner: str = ''
    verifier_profile: str = ''
    # the scene (grasp_service.scene_input): support plane a, b, c, d (zeros / None = the node's rule), approach
    # cone (half angle 0 = the node parameter), standoff [m], the sensor's position in the cloud frame
    support_plane: Sequence[float] | None = None
    approach_axis: Sequence[float] | None = None
    approach_half_angle: float = 0.0
    approach_standoff: float = 0.0
    viewpoint: Sequence[float] | None = None
    single_view: str = ''  # 'auto' | 'always' | 'never': is the cloud one sensor's view ('' = the node parameter)
    frame_id: str = ''  # the cloud's frame (a camera's optical frame puts the sensor at its origin)


_DEFAULTS = setting_defaults()  # the node parameters' defaults (grasp_service.parameters), by Settings field
_RANGES = {name: SPECS[name].range for name in ('num_grasps', 'num_samples', 'timeout')}


@dataclass(frozen=True)
class Settings:
    """The node's parameters when a request arrives (read per request, so `ros2 param set` applies to the next).
    Every default is the parameter's (grasp_service.parameters, `Spec.feeds` names the field), except
    `verifier_workers`: the parameter's 0 means one per core, resolved by parameters.settings()."""

    num_grasps: int = _DEFAULTS['num_grasps']
    num_samples: int = _DEFAULTS['num_samples']
    timeout: float = _DEFAULTS['timeout']
    seed: int = _DEFAULTS['seed']
    planner: str = _DEFAULTS['planner']  # 'auto' = grasp_service.choice: per hand, the planner verifying best
    verifier_profile: str = _DEFAULTS['verifier_profile']
    verifier_workers: int = 1
    num_grasps_range: tuple[int, int] = _RANGES['num_grasps']
    num_samples_range: tuple[int, int] = _RANGES['num_samples']
    timeout_range: tuple[float, float] = _RANGES['timeout']
    max_rounds: int = _DEFAULTS['max_rounds']  # 0 = until num_grasps passed or the deadline
    part_size: int = _DEFAULTS['part_size']  # candidates per verified part of a round (0 = the whole round)
    prefetch: bool = _DEFAULTS['prefetch']  # propose the next part while the verifier checks this one
    adaptive_first_part: bool = _DEFAULTS['adaptive_first_part']  # first part sized to the hand's pass rate
    cloud: CloudConfig = field(default_factory=lambda: cloud_config(defaults()))
    approach_distance: tuple[float, float] = _DEFAULTS['approach_distance']  # desired, min [m]
    retreat_distance: tuple[float, float] = _DEFAULTS['retreat_distance']
    cloud_topic: str = _DEFAULTS['cloud_topic']  # named in NO_CLOUD messages
    description_topic: str = _DEFAULTS['description_topic']  # named in NO_HAND messages
    hand_wait: float = _DEFAULTS['hand_wait']  # s a request waits for a hand to arrive or load (within its timeout)
    scene: SceneSettings = field(default_factory=SceneSettings)


@dataclass(frozen=True)
class Plan:
    """A request resolved against the settings: every value usable, `notes` saying what was clamped."""

    num_grasps: int
    num_samples: int
    timeout: float
    seed: int
    verify: bool
    planner: str
    verifier_profile: str
    notes: tuple[str, ...] = ()


def _clamp(name: str, value: float, lo: float, hi: float, notes: list[str]) -> float:
    if value < lo or value > hi:
        clamped = min(max(value, lo), hi)
        notes.append(f'{name} {value:g} clamped to {clamped:g} (allowed {lo:g} .. {hi:g})')
        return clamped
    return value


def resolve(request: GraspRequest, settings: Settings, planners: list[str], profiles: tuple[str, ...]) -> Plan:
    """Defaults for zeros, sizes clamped into the parameter ranges (noted), InvalidRequest for the rest."""
    notes: list[str] = []
    planner = request.planner or settings.planner
    if planner not in planners:
        raise InvalidRequest(f'unknown planner {planner!r}; available: {", ".join(planners) or "none"}')
    profile = request.verifier_profile or settings.verifier_profile
    if profile not in profiles:
        raise InvalidRequest(f'unknown verifier profile {profile!r}; choose one of {", ".join(profiles)}')
    if request.single_view not in ('', *DETECT_MODES):
        raise InvalidRequest(f'single_view must be one of {", ".join(DETECT_MODES)} or empty (the node parameter '
                             f'single_view.detect), got {request.single_view!r}')
    timeout = float(request.timeout)
    if not math.isfinite(timeout) or timeout < 0:
        raise InvalidRequest(f'timeout must be a finite number of seconds >= 0 (0 = default), got {timeout}')
    timeout = _clamp('timeout', timeout or settings.timeout, *settings.timeout_range, notes)
    for name in ('num_grasps', 'num_samples', 'seed'):
        value = getattr(request, name)
        if int(value) < 0:
            raise InvalidRequest(f'{name} must be >= 0, got {value}')
    num_grasps = int(_clamp('num_grasps', int(request.num_grasps) or settings.num_grasps,
                            *settings.num_grasps_range, notes))
    num_samples = int(_clamp('num_samples', int(request.num_samples) or settings.num_samples,
                             *settings.num_samples_range, notes))
    return Plan(num_grasps, num_samples, timeout, int(request.seed) or settings.seed, bool(request.verify),
                planner, profile, tuple(notes))


def request_timeout(request: GraspRequest, settings: Settings) -> float:
    """The seconds a request may take: its own timeout (0 or unusable: the parameter), clamped into the range."""
    t = float(request.timeout) if math.isfinite(float(request.timeout)) and float(request.timeout) > 0 else 0.0
    return min(max(t or settings.timeout, settings.timeout_range[0]), settings.timeout_range[1])


def round_seed(seed: int, round_index: int) -> int:
    """Seed of round `round_index` (0-based): the request's own seed first, then well-spread distinct ones."""
    return int((seed + round_index * 1_000_003) % (2**31 - 1)) if round_index else int(seed)
