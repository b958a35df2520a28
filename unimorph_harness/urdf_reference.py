"""An independent kinematics reference for tests: a yourdfpy model of a hand's URDF of the test's own, so forward
kinematics is checked against a library the hand model does not share state with (its cached model untouched)."""

from __future__ import annotations

import io


def fresh_urdf_model(hand):
    """A new yourdfpy model of `hand`'s URDF text (scene graph built, meshes not loaded)."""
    import yourdfpy

    return yourdfpy.URDF.load(io.StringIO(hand.xml), build_scene_graph=True, load_meshes=False,
                              filename_handler=yourdfpy.filename_handler_null)
