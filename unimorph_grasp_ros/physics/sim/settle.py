"""When a phase of the protocol may end early: object and fingers at rest (`skip_settled`).

Two tests, either ends the phase:
- speeds: the object (and every joint) slower than the limits for `settle_periods` control periods in a row;
- window (contact jitter): a held object often trembles in place, ~0.06 mm per control period back and forth
  (6 mm/s measured, with under 0.1 mm net over a whole second), so the speed test never passes and the run costs
  the full 7 s. Over the last `settle_window` periods, the mean position of the second half is compared with that of
  the first half: the drift that remains is below `settle_window_speed` (object points; joints:
  `settle_joint_speed`), with the jitter averaged out. What a skipped rest of the phase could still add is bounded
  by that speed times the phase's remaining time (< 1 mm per phase at 1 mm/s and 1 s phases).
Measured against full runs in docs/verifier.md ("Settle window").
"""

from __future__ import annotations

from collections import deque

import numpy as np

from .config import VerifierConfig
from .world import World


class SettleDetector:
    """Feed one `update()` per control period; True once the phase may end. `reset()` at each phase start."""

    def __init__(self, world: World, cfg: VerifierConfig):
        self.world, self.cfg = world, cfg
        self.still = 0
        self.window: deque[np.ndarray] = deque(maxlen=max(int(cfg.settle_window), 0) or 1)

    def reset(self) -> None:
        self.still = 0
        self.window.clear()

    def update(self) -> bool:
        cfg = self.cfg
        self.still = self.still + 1 if self.world.at_rest(cfg.settle_speed, cfg.settle_joint_speed) else 0
        if self.still >= cfg.settle_periods:
            return True
        if cfg.settle_window < 4:
            return False
        self.window.append(self.world.rest_state())
        if len(self.window) < cfg.settle_window:
            return False
        w = np.asarray(self.window)
        half = len(w) // 2
        drift = w[-half:].mean(0) - w[:half].mean(0)
        span = half * cfg.time_step  # seconds between the two halves' centres
        points = np.linalg.norm(drift[:9].reshape(3, 3), axis=1)
        return bool(points.max() <= cfg.settle_window_speed * span
                    and (len(drift) == 9 or np.abs(drift[9:]).max() <= cfg.settle_joint_speed * span))
