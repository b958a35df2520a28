"""The pre-grasp every planner returns: the verifier controller's outer pose, so a robot approaches as tested.

Closing directions come from morphology.closing with the object's centroid as target (as the verifier takes
them), and the posture is `open_fraction` of each joint's span more open (morphology.closing.move_along).
"""

from __future__ import annotations

import numpy as np

from ..morphology import Hand
from ..morphology.closing import closing_directions, move_along
from ..physics import VerifierConfig

OPEN_FRACTION = VerifierConfig.open_fraction  # the verifier's default controller


def object_in_root_frames(position: np.ndarray, rotation: np.ndarray, centre: np.ndarray) -> np.ndarray:
    """(B, 3) the object centroid `centre` (cloud frame) in each grasp's root frame (position (B, 3), R (B, 3, 3))."""
    return np.einsum('bji,bj->bi', rotation, centre - position)


def pre_grasp(hand: Hand, joints: np.ndarray, target_root: np.ndarray,
              open_fraction: float = OPEN_FRACTION) -> np.ndarray:
    """(B, J) opened postures for grasps `joints` (B, J) whose object centroid is `target_root` (B, 3)."""
    directions = closing_directions(hand, joints, target_root)
    return move_along(hand, joints, directions, -open_fraction)
