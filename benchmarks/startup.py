"""What every benchmark starts with: the repository on sys.path, hand paths, and verifiers kept for a whole run.

    from startup import REPO, EMBEDDED_HANDS, hand_path, VerifierCache   # benchmarks/ is the script's folder
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
for _p in (REPO, REPO / 'test'):  # the library, and the calibration grasps that live with the tests
    if str(_p) not in sys.path:
        sys.path.insert(0, str(_p))

from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir  # noqa: E402

SHARED_HANDS = Path(os.environ.get('UNIMORPH_SHARED_DIR', REPO.parent / 'shared')) / 'hands'
RESULTS = REPO / 'benchmarks' / 'results'
__all__ = ['EMBEDDED_HANDS', 'REPO', 'RESULTS', 'SHARED_HANDS', 'VerifierCache', 'hand_path', 'latency_requests',
           'request_cloud', 'table_cell']


def hand_path(name: str) -> Path | None:
    """URDF of an embedded hand, else of a shared (vendor, test-only) hand; None when neither exists here."""
    if name in EMBEDDED_HANDS:
        return embedded_hands_dir() / f'{name}.urdf'
    shared = SHARED_HANDS / name / f'{name}.urdf'
    return shared if shared.is_file() else None


def request_cloud(object_id: str, seed: int, points: int = 2048):
    """The cloud of the node's latency requests (docs/node.md "Latency"): `points` points (float64, (N, 3)) sampled
    from the catalogue object's mesh scaled to 8 cm, seeded."""
    import numpy as np

    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    return sample_cloud(scaled_mesh(object_id, 0.08), points, seed=seed)[0].astype(np.float64)


def latency_requests(repeats: int, points: int = 2048) -> tuple[list[str], list]:
    """The objects and clouds of `repeats` latency requests (request i: the i-th test-split object, cycling, its
    cloud seeded i), shared by the latency benchmarks so their rows compare."""
    from unimorph_grasp_ros.synthesis.catalog import objects_in_split

    test_objects = [o.object_id for o in objects_in_split('test')]
    objects = [test_objects[i % len(test_objects)] for i in range(repeats)]
    return objects, [request_cloud(o, i, points) for i, o in enumerate(objects)]


def by_profile_and_hand(rows: list[dict], profiles: list[str], hands: list[str]):
    """(profile, hand, rows) for each profile and each hand plus 'all' that has rows: the groups the verifier
    studies summarize (rows carry 'profile' and 'hand')."""
    for profile in profiles:
        for hand in [*hands, 'all']:
            sel = [r for r in rows if r['profile'] == profile and hand in ('all', r['hand'])]
            if sel:
                yield profile, hand, sel


def table_cell(value, spec: str) -> str:
    """A report table cell: `value` formatted with `spec`, '-' when there is none."""
    return '-' if value is None else format(value, spec)


class VerifierCache:
    """One Verifier per (hand, config, workers) for the whole run, switched between objects as the node does:
    its worker processes and hand worlds start once, outside any timing."""

    def __init__(self) -> None:
        self._verifiers: dict = {}

    def get(self, hand, obj, config, workers: int):
        from unimorph_grasp_ros.physics import Verifier

        key = (hand.sha1, repr(config), workers)
        if key not in self._verifiers:
            self._verifiers[key] = Verifier(hand, obj, config, workers=workers)
            self._verifiers[key].start()
        verifier = self._verifiers[key]
        verifier.set_object(obj)
        return verifier

    def close(self) -> None:
        for v in self._verifiers.values():
            v.close()
        self._verifiers.clear()


def option_value(text: str) -> int | float | str:
    """A planner option's value as written in a spec ('name:key=value,...'): int, else float, else the string (a
    checkpoint path)."""
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text
