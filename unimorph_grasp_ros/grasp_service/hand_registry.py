"""The hand in service: robot_descriptions as they arrive, the one loaded, why the last was rejected, and waiting
for one (a request that comes with the stack's start finds the description still on its way or being loaded).

A rejected description leaves the previous hand in service. One hand identity keys everything per hand: the sha1
of the description text as received (`HandEntry.description_sha1`)."""

from __future__ import annotations

import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from ..morphology import HandModelError, MalformedURDFError, UnsupportedHandError
from .hands import HandEntry, HandOptions, check_options, description_sha1, load_entry


@dataclass
class HandStatus:
    """What became of the last robot_description (the node publishes it latched)."""

    loaded: bool
    sha1: str
    entry: HandEntry | None = None  # the hand in service afterwards (the kept one on rejection)
    error: str = ''
    error_type: str = ''
    weights: str = ''  # which diffusion weights serve it (grasp_service.weights), when a folder is configured


@dataclass(frozen=True)
class Arrival:
    """The registry when a wait for a hand ended: the hand in service (or None) and what explains its absence."""

    entry: HandEntry | None
    error: BaseException | None  # why the last description was rejected (None: it was not)
    loading: bool  # a description was still being loaded
    received: int  # descriptions received so far
    waited: float  # seconds


class HandRegistry:
    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._changed = threading.Condition(self._lock)  # a description finished loading (or failed to)
        self._entry: HandEntry | None = None
        self._text: str | None = None
        self._seen: tuple[str, str] | None = None  # (description sha1, options key) in service
        self._error: BaseException | None = None
        self._received = 0
        self._loading = 0

    def set_description(self, urdf_text: str, options: HandOptions) -> tuple[HandStatus, bool]:
        """Load the hand from a description (a repeat of the one in service costs nothing). Returns its status and
        whether a new hand went into service."""
        sha1 = description_sha1(urdf_text)
        with self._lock:
            self._received += 1
            entry = self._entry
            if entry is not None and self._seen == (sha1, options.key()) and self._text == urdf_text:
                self._error = None
                return HandStatus(True, sha1, entry), False
            self._loading += 1
        try:
            new = load_entry(urdf_text, options)
        except Exception as exc:  # noqa: BLE001  anything wrong with a description must not stop the node
            err = exc if isinstance(exc, HandModelError) else MalformedURDFError(f'{type(exc).__name__}: {exc}')
            with self._lock:
                self._error, kept = err, self._entry
                self._loading -= 1
                self._changed.notify_all()
            return HandStatus(False, sha1, kept, str(err), type(err).__name__), False
        with self._lock:
            self._entry, self._text, self._error = new, urdf_text, None
            self._seen = (sha1, options.key())
            self._loading -= 1
            self._changed.notify_all()
        return HandStatus(True, sha1, new), True

    @property
    def text(self) -> str | None:
        """The description in service (None before the first one loaded)."""
        with self._lock:
            return self._text

    @property
    def entry(self) -> HandEntry | None:
        with self._lock:
            return self._entry

    @property
    def loading(self) -> int:
        """Descriptions being loaded now."""
        with self._lock:
            return self._loading

    def check_options(self, options: HandOptions) -> str:
        """Why `options` would not work with the description in service ('' if they would)."""
        return check_options(self.text, options)

    def wait(self, grace: float, timeout: float, t0: float, cancelled: Callable[[], bool]) -> Arrival:
        """The hand in service, waiting where there is none yet and no rejection explains it: for a description
        being loaded until `timeout` s after `t0`, for one still to arrive until `min(grace, timeout)`; a cancel
        ends the wait at once."""
        with self._lock:
            while self._entry is None and not cancelled() and (self._error is None or self._loading):
                now = time.monotonic()
                end = t0 + (timeout if self._loading else min(grace, timeout))
                if now >= end:
                    break
                self._changed.wait(min(0.1, end - now))
            return Arrival(self._entry, self._error, bool(self._loading), self._received, time.monotonic() - t0)

    def ready(self) -> bool:
        """A hand is in service, or a rejection explains why none is (no wait would change the answer)."""
        with self._lock:
            return self._entry is not None or (self._error is not None and not self._loading)

    def rejection(self) -> BaseException | None:
        with self._lock:
            return self._error


def no_hand_reason(arrival: Arrival, topic: str, grace: float) -> tuple[str, str]:
    """(status name, message) of a request that found no hand when its wait ended."""
    error, waited = arrival.error, arrival.waited
    if isinstance(error, UnsupportedHandError):
        return 'UNSUPPORTED_HAND', f'robot_description cannot be mapped: {error}'
    if error is not None:
        return 'NO_HAND', f'no usable hand: robot_description rejected: {error}'
    if arrival.loading:
        return 'NO_HAND', (f'no hand yet: a robot_description arrived and was still being loaded when the request '
                           f'ran out of time ({waited:.1f} s)')
    return 'NO_HAND', (f'no hand: no URDF arrived on {topic!r} in {waited:.1f} s of waiting (parameter hand_wait '
                       f'{grace:g} s; descriptions received: {arrival.received})')
