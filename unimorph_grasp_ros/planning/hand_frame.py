"""A hand whose palm faces where no training hand's did, re-rooted so that it faces the way they did.

The diffusion model generates the pose of a URDF's root link, and a URDF's root frame is its author's choice. The
network learned that choice per hand, not where the palm faces: turning an embedded hand's root by 5-37 degrees
costs it most of its grasps (docs/decisions.md), and the real Allegro, whose palm faces
53 degrees away from any training hand's, got 5 % of its refined samples verified against the optimizer's 56 %.
So a hand whose approach axis (palm centre toward grasp centre, in its root frame) lies outside the training
hands' spread gets a fixed link above its root, turned so that the approach axis is the training hands' mean; the
network plans that hand, and each pose of the new root maps back to the URDF's root through the fixed joint
(`root_pose`). Hands inside the spread are planned as they are.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial.transform import Rotation

from ..model.checkpoint import TRAINING_APPROACH, TRAINING_SPREAD
from ..morphology import Hand
from ..morphology.rerooting import FRAME_LINK, old_root_rotation, rerooted
from ..synthesis.handinfo import hand_info

__all__ = ['FRAME_LINK', 'TRAINING_APPROACH', 'TRAINING_SPREAD', 'approach_alignment', 'reframed', 'root_pose']


def approach_alignment(hand: Hand, spread: float = TRAINING_SPREAD,
                       approach: np.ndarray = TRAINING_APPROACH) -> np.ndarray:
    """(3, 3) R turning the hand's approach axis a onto the training mean `approach` by the smallest rotation
    (R a = A), or the identity when a is already within `spread` (rad) of it."""
    a = hand_info(hand).approach_axis
    A = np.asarray(approach, dtype=float) / np.linalg.norm(approach)
    angle = float(np.arccos(np.clip(a @ A, -1.0, 1.0)))
    if angle <= spread or angle < 1e-9:
        return np.eye(3)
    axis = np.cross(a, A)
    if np.linalg.norm(axis) < 1e-9:  # opposite: any perpendicular axis
        axis = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle).as_matrix()


def reframed(hand: Hand, spread: float = TRAINING_SPREAD,
             approach: np.ndarray = TRAINING_APPROACH) -> tuple[Hand, np.ndarray]:
    """(the hand to plan, R): the hand with a new root link FRAME_LINK above its root, R = the old root's
    orientation in the new root's frame (`approach_alignment`); the hand itself and the identity when there is
    nothing to turn. Joint names, their order and the canonical mapping are unchanged."""
    R = approach_alignment(hand, spread, approach)
    if np.array_equal(R, np.eye(3)):
        return hand, R
    return rerooted(hand, R), R


def root_pose(position: np.ndarray, rotation: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pose of the URDF's root from the pose of the new root (positions (n, 3), rotations (n, 3, 3)): the fixed
    joint has no offset, so only the orientation changes."""
    return np.asarray(position), old_root_rotation(rotation, R)
