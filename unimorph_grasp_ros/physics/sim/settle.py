"""When a phase of the protocol may end early: object and fingers at rest (`skip_settled`).

Two tests, either ends the phase:
- speeds: the object (and every joint) slower than the limits for `settle_periods` control periods in a row;
- window (contact jitter): a held object often trembles in place, ~0.06 mm per control period back and forth
  (6 mm/s measured, with under 0.1 mm net over a whole second), so the speed test never passes and the run costs
  the full 7 s. Over the last `settle_window` periods, the mean position of the second half is compared with that of
  the first half: the drift that remains is below `settle_window_speed` (object points; joints:
  `settle_joint_speed`), with the jitter averaged out. What a skipped rest of the phase could still add is bounded
  by that speed times the phase's remaining time (< 1 mm per phase at 1 mm/s and 1 s phases).
Measured against full runs: docs/decisions.md. Both tests run every control period, so the
window keeps running sums of its two halves rather than averaging 20 readings each time.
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
        self.size = int(cfg.settle_window) if cfg.settle_window >= 4 else 0
        self.half = self.size // 2
        self.span = self.half * cfg.time_step  # seconds between the two halves' centres
        self.reset()

    def reset(self) -> None:
        self.still = 0
        self.window: deque[np.ndarray] = deque()
        self.old_sum = self.new_sum = None  # sums of the oldest and the newest `half` readings, once full

    def update(self) -> bool:
        cfg = self.cfg
        rest, x = self.world.rest_reading(cfg.settle_speed, cfg.settle_joint_speed)
        self.still = self.still + 1 if rest else 0
        if self.still >= cfg.settle_periods:
            return True
        if not self.size:
            return False
        w, h = self.window, self.half
        w.append(x)
        if len(w) < self.size:
            return False
        if self.old_sum is None:
            self.old_sum = np.sum([w[i] for i in range(h)], axis=0)
            self.new_sum = np.sum([w[i] for i in range(len(w) - h, len(w))], axis=0)
        else:  # one reading in: the oldest leaves the old half, the one at the middle moves into it
            self.old_sum += w[h] - w[0]
            self.new_sum += x - w[len(w) - 1 - h]
            w.popleft()
        drift = (self.new_sum - self.old_sum) / h
        d = drift[:9]
        limit = (cfg.settle_window_speed * self.span) ** 2
        points_still = all(d[i] * d[i] + d[i + 1] * d[i + 1] + d[i + 2] * d[i + 2] <= limit for i in (0, 3, 6))
        return bool(points_still and (len(drift) == 9
                                      or np.abs(drift[9:]).max() <= cfg.settle_joint_speed * self.span))
