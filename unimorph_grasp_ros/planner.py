"""The one interface the node calls: plan(hand, cloud, ...) -> ranked grasps. Planners register by name.

A planner proposes candidates (optimization, diffusion, ...); `plan` optionally verifies them in pybullet and
returns the best first. Keeping this here means the node never knows which planner it runs.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from .morphology import Hand


@dataclass
class PlannedGrasp:
    """One grasp in the cloud's frame: wrist (root link) pose and the hand's joints in URDF order."""

    position: np.ndarray  # (3,)
    quaternion: np.ndarray  # (4,) x, y, z, w
    joints: np.ndarray  # (J,) hand.joint_names order, mimic joints filled in
    pre_grasp: np.ndarray  # (J,) opened posture to approach with
    score: float = 0.0  # higher is better
    verified: bool = False
    displacement: float = float('nan')
    verifier_profile: str = ''
    metrics: dict = field(default_factory=dict)


@dataclass
class PlanResult:
    grasps: list[PlannedGrasp]  # best first
    num_candidates: int = 0
    num_verified: int = 0
    timed_out: bool = False
    time_sampling: float = 0.0
    time_verification: float = 0.0
    message: str = ''


class Planner(Protocol):
    """Anything that can propose grasp candidates for a hand and an object cloud."""

    name: str

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                deadline: float | None = None) -> list[PlannedGrasp]:
        """Return up to `num_samples` candidates, best first by the planner's own score."""
        ...


_REGISTRY: dict[str, type] = {}


def register_planner(name: str):
    """Class decorator: make a planner constructible by name (node parameter `planner`)."""
    def deco(cls):
        _REGISTRY[name] = cls
        cls.name = name
        return cls
    return deco


def make_planner(name: str, **kwargs) -> Planner:
    _load_builtin_planners()
    if name not in _REGISTRY:
        raise ValueError(f'unknown planner {name!r}; available: {sorted(_REGISTRY)}')
    return _REGISTRY[name](**kwargs)


def available_planners() -> list[str]:
    _load_builtin_planners()
    return sorted(_REGISTRY)


def _load_builtin_planners() -> None:
    import importlib
    for mod in ('unimorph_grasp_ros.synthesis.planner', 'unimorph_grasp_ros.model.planner'):
        try:
            importlib.import_module(mod)
        except ModuleNotFoundError as exc:
            if exc.name is None or not mod.startswith(exc.name):
                raise


def plan(planner: Planner, hand: Hand, cloud: np.ndarray, num_grasps: int, num_samples: int, *,
         verify: bool = True, verifier=None, seed: int = 0, deadline: float | None = None) -> PlanResult:
    """Propose, verify (stop once `num_grasps` passed) and rank. `verifier` is a physics.Verifier for this
    hand and object (the caller keeps it alive across calls to reuse its worlds)."""
    t0 = time.monotonic()
    candidates = planner.propose(hand, cloud, num_samples, seed, deadline)
    t1 = time.monotonic()
    result = PlanResult(grasps=[], num_candidates=len(candidates), time_sampling=t1 - t0)
    if deadline is not None and t1 > deadline:
        result.timed_out = True
    if not verify or not candidates:
        result.grasps = sorted(candidates, key=lambda g: -g.score)[:num_grasps]
        return result
    from .physics import GraspCandidate
    checks = verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints) for g in candidates],
                             stop_after=num_grasps, deadline=deadline)
    for g, r in zip(candidates, checks):
        if getattr(r, 'checked', True) and r.success:
            g.verified, g.displacement = True, float(r.displacement)
            g.verifier_profile = verifier.config.profile
            g.score = float(r.quality)
            result.grasps.append(g)
        if not getattr(r, 'checked', True):
            result.timed_out = True
    result.num_verified = len(result.grasps)
    result.grasps.sort(key=lambda g: -g.score)
    result.grasps = result.grasps[:num_grasps]
    result.time_verification = time.monotonic() - t1
    return result
