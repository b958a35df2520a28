"""When a protocol phase may end early (physics/sim/settle.py): the speed test and the settle window.

A stand-in world feeds the detector positions (the logic alone; the verdicts it gives on real runs against full
runs are measured in benchmarks/study_settle.py, docs/verifier.md "Settle window")."""

from __future__ import annotations

import numpy as np

from unimorph_grasp_ros.physics.sim.config import VerifierConfig
from unimorph_grasp_ros.physics.sim.settle import SettleDetector


class TremblingWorld:
    """Object points and two joints moving by `drift` per period (m, rad) plus alternating `jitter`; the speed test
    sees the jitter as speed (what pybullet's contact solver reports for a held object)."""

    def __init__(self, drift: float = 0.0, jitter: float = 6e-5, joint_drift: float = 0.0, cfg=None):
        self.drift, self.jitter, self.joint_drift, self.k = drift, jitter, joint_drift, 0
        self.cfg = cfg or VerifierConfig.robust()

    def at_rest(self, speed: float, joint_speed: float) -> bool:
        return self.jitter / self.cfg.time_step <= speed and self.joint_drift / self.cfg.time_step <= joint_speed

    def rest_state(self) -> np.ndarray:
        self.k += 1
        wobble = self.jitter * (1 if self.k % 2 else -1)
        p = np.array([0.1, 0.0, 0.0]) + (self.k * self.drift + wobble) * np.array([1.0, 0.0, 0.0])
        return np.concatenate([p, p + [0.05, 0, 0], p + [0, 0.05, 0], [0.3 + self.k * self.joint_drift, -0.2]])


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
