"""Which diffusion weights serve a hand: its own (`unimorph-grasp specialize`, found by the description's hash in a
checkpoint folder) where a sound file is there, the base weights for every other hand.

A specialized file also says what it measured on held-out objects in the node's setting (its pass rates per
verifier profile): the search starts from that instead of from nothing (planners.PlannerCache gives it the first
part under `auto`; the first part is sized from its pass rate)."""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from ..planning import Planner


@dataclass(frozen=True)
class HandWeights:
    path: str | None  # the specialized checkpoint; None: the base weights
    message: str  # which weights and why (a refused file names its reason)
    measured: dict = field(default_factory=dict)  # profile -> (checked, passed) of its held-out node evaluation


class SpecializedWeights:
    """A checkpoint folder searched by hand hash, and how a diffusion planner on given weights is built."""

    def __init__(self, folder: str | Path, make: Callable[[str], Planner], base: str | None = None):
        self.folder, self.make, self.base = Path(folder), make, base or None
        self._lock = threading.Lock()
        self._found: dict[str, HandWeights] = {}

    def for_hand(self, description_sha1: str) -> HandWeights:
        """The weights for this hand (looked up once per hand and kept: the lookup loads the file)."""
        with self._lock:
            if description_sha1 in self._found:
                return self._found[description_sha1]
        found = self._lookup(description_sha1)
        with self._lock:
            return self._found.setdefault(description_sha1, found)

    def forget(self, description_sha1: str) -> None:
        """Look this hand up again next time (a file installed or replaced meanwhile)."""
        with self._lock:
            self._found.pop(description_sha1, None)

    def _lookup(self, sha1: str) -> HandWeights:
        from ..specialization.registry import base_identity, find_for_hand, meta_of

        try:
            identity = base_identity(self.base)
        except Exception as exc:  # noqa: BLE001  the planner's own loader reports the base when it starts
            return HandWeights(None, f'base weights unreadable ({exc}); no specialized weights looked up')
        path, message = find_for_hand(self.folder, sha1, identity, 'node')
        if path is None:
            return HandWeights(None, message)
        meta = meta_of(path) or {}
        row = (meta.get('evaluation') or {}).get('rows', {}).get('specialized|node', {})
        measured = {p: (int(row.get('proposed', 0)), int(row.get(p, 0))) for p in ('paper', 'robust') if p in row}
        return HandWeights(str(path), message, measured)
