"""Shared fixtures: paths to embedded and shared test hands."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
SHARED = Path(os.environ.get('UNIMORPH_SHARED_DIR', REPO.parent / 'shared'))
SHARED_HANDS = SHARED / 'hands'


def fresh_urdf_model(hand):
    """A yourdfpy model of `hand` of the test's own: reference FK without touching the hand's cached model."""
    import io

    import yourdfpy

    return yourdfpy.URDF.load(io.StringIO(hand.xml), build_scene_graph=True, load_meshes=False,
                              filename_handler=yourdfpy.filename_handler_null)


def shared_hand(name: str) -> Path:
    path = SHARED_HANDS / name / f'{name}.urdf'
    if not path.is_file():
        pytest.skip(f'shared test hand {path} not available')
    return path
