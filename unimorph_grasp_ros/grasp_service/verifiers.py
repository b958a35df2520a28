"""Verifier lifetime: one warm physics.Verifier per (hand, profile, workers), lent to requests, never closed
under one.

Starting a verifier's worker processes costs seconds, so the idle one is kept for the next request; a new hand
or profile retires it. A retired verifier that a running request still holds is closed when that request gives
it back: a URDF update or a `ros2 param set` during a request cannot pull the simulation from under it.
Verifiers start in a background thread, so a request waiting for one can still be cancelled at once, and the
start can begin as soon as a hand arrives (`warm`), before the first request.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..morphology import Hand

VerifierFactory = Callable[[Hand, str, int], Any]  # (hand, profile, workers) -> started verifier


def default_factory(hand: Hand, profile: str, workers: int) -> Any:
    """A started physics.Verifier with no object yet (set_object before each batch)."""
    from ..physics import Verifier, VerifierConfig

    v = Verifier(hand, None, VerifierConfig.from_profile(profile), workers=workers)
    if workers > 1:  # one process: its world is built with the first object instead
        v.start()
    return v


@dataclass(frozen=True)
class VerifierObject:
    """What a request's grasps are checked against: the collision shape, and other shapes every grasp must also
    hold (physics.Verifier.set_object's alternatives)."""

    shape: Any
    alternatives: tuple = ()


@dataclass
class _Entry:
    key: tuple[str, str, int]
    ready: threading.Event = field(default_factory=threading.Event)
    verifier: Any = None
    error: BaseException | None = None
    users: int = 0
    retired: bool = False
    object_key: str = ''  # which object it holds, so an unchanged cloud is not rebuilt


class Lease:
    """A verifier lent to one request; `release()` (or the with-block) gives it back."""

    def __init__(self, cache: VerifierCache, entry: _Entry):
        self._cache, self._entry = cache, entry
        self.verifier = entry.verifier

    def set_object(self, key: str, make: Callable[[], VerifierObject]) -> None:
        """Point the verifier at an object, built by `make` only when `key` differs from the one it holds."""
        if self._entry.object_key != key:
            made = make()
            if made.alternatives:
                self.verifier.set_object(made.shape, made.alternatives)
            else:
                self.verifier.set_object(made.shape)
            self._entry.object_key = key

    def release(self) -> None:
        if self._entry is not None:
            self._cache._release(self._entry)
            self._entry = None

    def __enter__(self) -> Lease:
        return self

    def __exit__(self, *exc) -> None:
        self.release()


class VerifierCache:
    def __init__(self, factory: VerifierFactory = default_factory):
        self._factory = factory
        self._lock = threading.Lock()
        self._entries: list[_Entry] = []  # the current one last; retired ones until their users return them
        self._closed = False

    def warm(self, hand: Hand, profile: str, workers: int) -> None:
        """Start the verifier for this key in the background (no-op if it is current already)."""
        self._entry_for(hand, profile, workers)

    def lease(self, hand: Hand, profile: str, workers: int, deadline: Any = None) -> Lease | None:
        """The verifier for this key, started if needed; None if `deadline` (a Deadline) passed while waiting."""
        entry = self._entry_for(hand, profile, workers, use=True)
        while not entry.ready.wait(0.05):
            if deadline is not None and deadline.passed():
                self._release(entry)
                return None
        if entry.error is not None:
            self._release(entry)
            with self._lock:
                if entry in self._entries and not entry.users:
                    self._entries.remove(entry)  # a failed start is not kept: the next request tries again
            raise entry.error
        return Lease(self, entry)

    def retire_except(self, hand_sha1: str | None) -> None:
        """A new hand is in service: verifiers of other hands go (now if idle, else when given back)."""
        with self._lock:
            for e in self._entries:
                if e.key[0] != hand_sha1:
                    e.retired = True
            closing = self._sweep()
        _close_all(closing)

    def close(self) -> None:
        with self._lock:
            self._closed = True
            for e in self._entries:
                e.retired = True
            closing = self._sweep(force=True)
        _close_all(closing)

    @property
    def live(self) -> int:
        """Verifiers held now (started or starting): what a test checks for leaks."""
        with self._lock:
            return len(self._entries)

    # -- internals ------------------------------------------------------------------------------------------
    def _entry_for(self, hand: Hand, profile: str, workers: int, use: bool = False) -> _Entry:
        key = (hand.sha1, profile, int(workers))
        with self._lock:
            if self._closed:
                raise RuntimeError('the grasp service is shutting down')
            current = self._entries[-1] if self._entries else None
            if current is not None and current.key == key and not current.retired and current.error is None:
                entry = current
            else:
                if current is not None:
                    current.retired = True
                entry = _Entry(key)
                self._entries.append(entry)
                threading.Thread(target=self._start, args=(entry, hand), name='verifier-start', daemon=True).start()
            if use:
                entry.users += 1
            closing = self._sweep()
        _close_all(closing)
        return entry

    def _start(self, entry: _Entry, hand: Hand) -> None:
        try:
            verifier = self._factory(hand, entry.key[1], entry.key[2])
        except BaseException as exc:  # noqa: BLE001  reported to whoever leases it
            entry.error = exc
            entry.ready.set()
            return
        with self._lock:
            entry.verifier = verifier
            entry.ready.set()
            closing = self._sweep(force=self._closed)
        _close_all(closing)

    def _release(self, entry: _Entry) -> None:
        with self._lock:
            entry.users -= 1
            closing = self._sweep()
        _close_all(closing)

    def _sweep(self, force: bool = False) -> list[Any]:
        """Drop retired entries nobody uses (caller holds the lock); their verifiers, to close outside it."""
        out, keep = [], []
        for e in self._entries:
            if (e.retired or force) and e.users <= 0 and e.ready.is_set():
                if e.verifier is not None:
                    out.append(e.verifier)
            else:
                keep.append(e)
        self._entries = keep
        return out


def _close_all(verifiers: list[Any]) -> None:
    for v in verifiers:
        try:
            v.close()
        except Exception:  # noqa: BLE001  a worker that already died must not stop the others from closing
            pass
