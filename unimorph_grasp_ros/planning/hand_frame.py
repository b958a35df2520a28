"""A hand whose palm faces where no training hand's did, re-rooted so that it faces the way they did.

The diffusion model generates the pose of a URDF's root link, and a URDF's root frame is its author's choice. The
network learned that choice per hand, not where the palm faces: turning an embedded hand's root by 5-37 degrees
costs it most of its grasps (docs/evaluation.md "The hand's root frame"), and the real Allegro, whose palm faces
53 degrees away from any training hand's, got 5 % of its refined samples verified against the optimizer's 56 %.
So a hand whose approach axis (palm centre toward grasp centre, in its root frame) lies outside the training
hands' spread gets a fixed link above its root, turned so that the approach axis is the training hands' mean; the
network plans that hand, and each pose of the new root maps back to the URDF's root through the fixed joint
(`root_pose`). Hands inside the spread are planned as they are.
"""

from __future__ import annotations

import numpy as np
from lxml import etree
from scipy.spatial.transform import Rotation

from ..morphology import Hand, load_hand
from ..synthesis.handinfo import hand_info

FRAME_LINK = 'unimorph_grasp_frame'
#: mean approach axis (root frame) of the 33 hands the shipped network trained on (the 3 embedded, random_hand
#: 0-29); all of them lie within TRAINING_SPREAD of it (measured 1-37 degrees; test_hand_frame.py checks the
#: embedded three and three random ones). A network trained on other hands needs these measured again.
TRAINING_APPROACH = np.array([0.13444256, -0.47180216, 0.87139424])
TRAINING_SPREAD = float(np.deg2rad(37.0))


def approach_alignment(hand: Hand, spread: float = TRAINING_SPREAD) -> np.ndarray:
    """(3, 3) R turning the hand's approach axis a onto TRAINING_APPROACH by the smallest rotation (R a = A), or
    the identity when a is already within `spread` (rad) of it."""
    a = hand_info(hand).approach_axis
    A = TRAINING_APPROACH / np.linalg.norm(TRAINING_APPROACH)
    angle = float(np.arccos(np.clip(a @ A, -1.0, 1.0)))
    if angle <= spread or angle < 1e-9:
        return np.eye(3)
    axis = np.cross(a, A)
    if np.linalg.norm(axis) < 1e-9:  # opposite: any perpendicular axis
        axis = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    return Rotation.from_rotvec(axis / np.linalg.norm(axis) * angle).as_matrix()


def reframed(hand: Hand, spread: float = TRAINING_SPREAD) -> tuple[Hand, np.ndarray]:
    """(the hand to plan, R): the hand with a new root link FRAME_LINK above its root, R = the old root's
    orientation in the new root's frame (`approach_alignment`); the hand itself and the identity when there is
    nothing to turn. Joint names, their order and the canonical mapping are unchanged."""
    R = approach_alignment(hand, spread)
    if np.array_equal(R, np.eye(3)):
        return hand, R
    root = etree.fromstring(hand.xml.encode())
    joint = etree.Element('joint', name=f'{FRAME_LINK}_joint', type='fixed')
    etree.SubElement(joint, 'parent', link=FRAME_LINK)
    etree.SubElement(joint, 'child', link=hand.tree.root_link)
    rpy = Rotation.from_matrix(R).as_euler('xyz')  # URDF rpy: fixed axes x, y, z
    etree.SubElement(joint, 'origin', xyz='0 0 0', rpy=' '.join(f'{v:.12g}' for v in rpy))
    root.insert(0, joint)
    root.insert(0, etree.Element('link', name=FRAME_LINK))
    new = load_hand(etree.tostring(root, encoding='unicode'), override=hand.override,
                    num_surface_points=hand.num_surface_points)
    if new.joint_names != hand.joint_names or new.mapping.slot_joint != hand.mapping.slot_joint:
        raise ValueError(f're-rooting changed the joints or the canonical mapping of {hand.name!r}')
    return new, R


def root_pose(position: np.ndarray, rotation: np.ndarray, R: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pose of the URDF's root from the pose of the new root (positions (n, 3), rotations (n, 3, 3)): the fixed
    joint has no offset, so only the orientation changes."""
    return np.asarray(position), np.asarray(rotation) @ R
