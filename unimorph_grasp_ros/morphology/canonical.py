"""The canonical 24-slot hand layout of the paper (Sec. 3.2, Appendix A), in Shadow-hand order."""

from __future__ import annotations

#: Finger groups in slot order: (name, number of slots).
#: Slots within a finger run from the base (J5/J4) to the tip (J1).
FINGER_SLOTS: tuple[tuple[str, int], ...] = (
    ('wrist', 2),
    ('index', 4),
    ('middle', 4),
    ('ring', 4),
    ('pinky', 5),
    ('thumb', 5),
)
_PREFIX = {'wrist': 'WR', 'index': 'FF', 'middle': 'MF', 'ring': 'RF', 'pinky': 'LF', 'thumb': 'TH'}

NUM_SLOTS = 24
#: Pose = translation (3) + rotation 6D (3) + 24 angles; the 24-bit mask travels beside it.
POSE_DIM = 3 + 6 + NUM_SLOTS
FEATURE_DIM = 11  # child-link bbox (3), lower/upper limit (2), origin xyz (3), axis (3)
NON_THUMB_FINGERS: tuple[str, ...] = ('index', 'middle', 'ring', 'pinky')


def _build() -> tuple[list[str], dict[str, range]]:
    names: list[str] = []
    ranges: dict[str, range] = {}
    for finger, n in FINGER_SLOTS:
        start = len(names)
        names += [f'{_PREFIX[finger]}J{n - k}' for k in range(n)]
        ranges[finger] = range(start, start + n)
    return names, ranges


#: Slot names: WRJ2, WRJ1, FFJ4..FFJ1, MFJ4..MFJ1, RFJ4..RFJ1, LFJ5..LFJ1, THJ5..THJ1.
SLOT_NAMES, FINGER_RANGES = _build()
SLOT_FINGER: list[str] = [f for f, r in FINGER_RANGES.items() for _ in r]
assert len(SLOT_NAMES) == NUM_SLOTS
