"""Where the repository and the shared test material are: one definition for every harness module and test.

The shared folder (UNIMORPH_SHARED_DIR, default ../shared beside the checkout) holds vendor hands and the ROS 2
command-line tools' sources; it is optional, and tests that need it skip without it.
"""

from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get('UNIMORPH_SHARED_DIR', REPO.parent / 'shared'))
SHARED_HANDS = SHARED / 'hands'


def shared_hand_path(name: str) -> Path | None:
    """URDF of a shared (vendor) hand, None when this machine has no such hand."""
    path = SHARED_HANDS / name / f'{name}.urdf'
    return path if path.is_file() else None
