"""A deadline that a cancel can move to "now": how a cancelled request reaches code that only knows deadlines.

Planners (`propose(..., deadline)`), the optimizer and the verifier already stop when `time.monotonic()` passes
their deadline. A `Deadline` is a float (time.monotonic() seconds) whose comparisons answer "passed" once
`cancel()` was called, so each of them honours a cancel at its next deadline check with no change to its
signature: a new planner that checks `time.monotonic() > deadline` between steps is cancellable for free.

Rules for code that receives a deadline (see planning.interface.Planner):
- compare it with the current time, `time.monotonic() > deadline` (or `>=`), at least every few hundred ms;
- never copy it into a plain float (`float(deadline)`, arithmetic like `deadline - now`): the copy cannot see a
  cancel. Python asks the subclass first when a float is compared with it, which is what makes this work.
A Deadline pickles as a plain float: worker processes get the time, and a cancel reaches them another way (the
verifier withdraws their tasks).
"""

from __future__ import annotations

import math
import threading
import time


class Deadline(float):
    """time.monotonic() seconds, or +inf for none; compares as already passed once cancelled."""

    _event: threading.Event
    _parent: float | None = None

    def __new__(cls, at: float = math.inf) -> Deadline:
        self = super().__new__(cls, at)
        self._event = threading.Event()
        return self

    @classmethod
    def after(cls, seconds: float) -> Deadline:
        return cls(time.monotonic() + seconds)

    @classmethod
    def within(cls, parent: float | None) -> Deadline:
        """A deadline at `parent`'s time (None: none) that a cancel of `parent` also ends, and that can be cancelled
        alone: how a search stops work it started on speculation without cancelling the request."""
        child = cls(math.inf if parent is None else float(parent))
        child._parent = parent
        return child

    # -- cancel -----------------------------------------------------------------------------------------------
    def cancel(self) -> None:
        self._event.set()

    @property
    def cancelled(self) -> bool:
        return self._event.is_set() or bool(getattr(self._parent, 'cancelled', False))

    def passed(self) -> bool:
        """Cancelled, or the time has come."""
        return self.cancelled or time.monotonic() >= float(self)

    def remaining(self) -> float:
        """Seconds left (0 once passed or cancelled)."""
        return 0.0 if self.cancelled else max(0.0, float(self) - time.monotonic())

    def wait(self, seconds: float) -> bool:
        """Sleep up to `seconds`, waking at once on a cancel (within 50 ms on a parent's); True if cancelled."""
        end = time.monotonic() + min(seconds, self.remaining())
        step = 0.05 if self._parent is not None else math.inf  # a parent's cancel sets no event of ours
        while not self.cancelled:
            left = end - time.monotonic()
            if left <= 0:
                return False
            if self._event.wait(min(left, step)):
                return True
        return True

    # -- comparisons: a cancelled deadline lies in the past ------------------------------------------------------
    def _value(self) -> float:
        return -math.inf if self.cancelled else float(self)

    def __lt__(self, other: object) -> bool:
        return self._value() < other  # type: ignore[operator]

    def __le__(self, other: object) -> bool:
        return self._value() <= other  # type: ignore[operator]

    def __gt__(self, other: object) -> bool:
        return self._value() > other  # type: ignore[operator]

    def __ge__(self, other: object) -> bool:
        return self._value() >= other  # type: ignore[operator]

    def __eq__(self, other: object) -> bool:
        return self is other

    def __hash__(self) -> int:
        return id(self)

    def __reduce__(self):
        return float, (float(self),)

    def __repr__(self) -> str:
        state = 'cancelled' if self.cancelled else f'in {float(self) - time.monotonic():.3f} s'
        return f'Deadline({state})'
