"""When a protocol phase may end early (physics/sim/settle.py): the speed test and the settle window.

A stand-in world feeds the detector positions (the logic alone; how its verdicts on real runs compare with full
runs is in docs/decisions.md, "Phases end when the grasp has settled")."""

from __future__ import annotations

import numpy as np
import pytest

from unimorph_grasp_ros.physics.sim.config import VerifierConfig
from unimorph_grasp_ros.physics.sim.settle import SettleDetector

pytestmark = pytest.mark.unit


class TremblingWorld:
    """Object points and two joints moving by `drift` per period (m, rad) plus alternating `jitter`; the speed test
    sees the jitter as speed (what pybullet's contact solver reports for a held object)."""

    def __init__(self, drift: float = 0.0, jitter: float = 6e-5, joint_drift: float = 0.0, cfg=None):
        self.drift, self.jitter, self.joint_drift, self.k = drift, jitter, joint_drift, 0
        self.cfg = cfg or VerifierConfig.robust()

    def rest_reading(self, speed: float, joint_speed: float) -> tuple[bool, np.ndarray]:
        rest = self.jitter / self.cfg.time_step <= speed and self.joint_drift / self.cfg.time_step <= joint_speed
        self.k += 1
        wobble = self.jitter * (1 if self.k % 2 else -1)
        p = np.array([0.1, 0.0, 0.0]) + (self.k * self.drift + wobble) * np.array([1.0, 0.0, 0.0])
        return rest, np.concatenate([p, p + [0.05, 0, 0], p + [0, 0.05, 0], [0.3 + self.k * self.joint_drift, -0.2]])


class RecordedWorld:
    """Replays given readings (at_rest flags and state vectors)."""

    def __init__(self, readings):
        self.readings = iter(readings)

    def rest_reading(self, speed: float, joint_speed: float) -> tuple[bool, np.ndarray]:
        return next(self.readings)


def reference_window(states: list[np.ndarray], cfg: VerifierConfig) -> bool:
    """The window test written out: mean of the newest half minus mean of the oldest half of the last readings."""
    w = np.asarray(states[-cfg.settle_window:])
    half = len(w) // 2
    drift = w[-half:].mean(0) - w[:half].mean(0)
    span = half * cfg.time_step
    return bool(np.linalg.norm(drift[:9].reshape(3, 3), axis=1).max() <= cfg.settle_window_speed * span
                and np.abs(drift[9:]).max() <= cfg.settle_joint_speed * span)


def periods_until_settled(world: TremblingWorld, cfg: VerifierConfig, limit: int = 100) -> int | None:
    d = SettleDetector(world, cfg)
    for s in range(1, limit + 1):
        if d.update():
            return s
    return None


def test_a_still_object_settles_after_the_speed_periods():
    cfg = VerifierConfig.robust()
    assert periods_until_settled(TremblingWorld(jitter=0.0), cfg) == cfg.settle_periods


def test_a_trembling_held_object_settles_within_the_window_and_not_without_it():
    cfg = VerifierConfig.robust()
    assert periods_until_settled(TremblingWorld(), cfg) == cfg.settle_window  # 6 mm/s of jitter, no drift
    assert periods_until_settled(TremblingWorld(), cfg.replace(settle_window=0)) is None


def test_a_drifting_object_or_finger_never_settles_whatever_the_jitter():
    cfg = VerifierConfig.robust()
    creep = 2 * cfg.settle_window_speed * cfg.time_step  # twice the window's speed limit, per period
    assert periods_until_settled(TremblingWorld(drift=creep), cfg) is None
    assert periods_until_settled(TremblingWorld(drift=0.4 * creep), cfg) == cfg.settle_window
    finger = 2 * cfg.settle_joint_speed * cfg.time_step
    assert periods_until_settled(TremblingWorld(joint_drift=finger), cfg) is None


def test_reset_starts_the_window_again():
    cfg = VerifierConfig.robust()
    d = SettleDetector(TremblingWorld(), cfg)
    assert not any(d.update() for _ in range(cfg.settle_window - 1))
    d.reset()
    assert not any(d.update() for _ in range(cfg.settle_window - 1)) and d.update()


def test_the_running_window_decides_as_the_window_written_out():
    """Running sums of the two halves (settle.py) against the direct means, on random walks that cross the limit
    both ways; windows of even and odd size."""
    rng = np.random.default_rng(0)
    for size in (20, 9):
        cfg = VerifierConfig.robust(settle_window=size)
        for trial in range(20):
            steps = rng.normal(size=(200, 12)) * rng.choice([2e-6, 1e-5, 4e-5]) + rng.normal(size=12) * 3e-6
            states = list(np.cumsum(steps, axis=0) + 0.1)
            d = SettleDetector(RecordedWorld((False, s) for s in states), cfg)
            start = 0  # the window restarts after each settled phase, as at each phase of a run
            for k in range(len(states)):
                got = d.update()
                seen = states[start:k + 1]
                assert got == (len(seen) >= size and reference_window(seen, cfg)), (size, trial, k)
                if got:
                    d.reset()
                    start = k + 1
