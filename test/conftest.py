"""Shared fixtures: paths to embedded and shared test hands."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get('UNIMORPH_SHARED_DIR', REPO.parent / 'shared'))
SHARED_HANDS = SHARED / 'hands'


def shared_hand(name: str) -> Path:
    path = SHARED_HANDS / name / f'{name}.urdf'
    if not path.is_file():
        pytest.skip(f'shared test hand {path} not available')
    return path
