"""A hand with a new root link above its URDF root, turned by a fixed joint: the same hand in another root frame.

A URDF's root frame is its author's choice, and the diffusion model generates the root link's pose in it. Both the
planner (a hand whose palm faces where no training hand's did, planning/hand_frame.py) and training (random root
frames, training/root_variants.py) need the same hand expressed in a turned frame; joint names, their order and the
canonical mapping must not change, only the frame the pose and the morphology features are stated in.
"""

from __future__ import annotations

import numpy as np
from lxml import etree
from scipy.spatial.transform import Rotation

from .hand import Hand, load_hand

FRAME_LINK = 'unimorph_grasp_frame'


def rerooted(hand: Hand, R: np.ndarray, link: str = FRAME_LINK) -> Hand:
    """The hand under a new root `link` whose fixed joint (no offset) holds the old root at orientation R (3, 3)
    in the new root's frame: a pose (p, Q) of the new root is the pose (p, Q R) of the old one (`old_root_rotation`).
    A hand re-rooted before (its root already named `link`) gets `link`_2, _3, ...: names stay unique."""
    root = etree.fromstring(hand.xml.encode())
    taken = {e.get('name') for e in root.iter('link', 'joint')}
    base, k = link, 1
    while link in taken or f'{link}_joint' in taken:
        k += 1
        link = f'{base}_{k}'
    joint = etree.Element('joint', name=f'{link}_joint', type='fixed')
    etree.SubElement(joint, 'parent', link=link)
    etree.SubElement(joint, 'child', link=hand.tree.root_link)
    rpy = Rotation.from_matrix(R).as_euler('xyz')  # URDF rpy: fixed axes x, y, z
    etree.SubElement(joint, 'origin', xyz='0 0 0', rpy=' '.join(f'{v:.12g}' for v in rpy))
    root.insert(0, joint)
    root.insert(0, etree.Element('link', name=link))
    new = load_hand(etree.tostring(root, encoding='unicode'), override=hand.override,
                    num_surface_points=hand.num_surface_points)
    if new.joint_names != hand.joint_names or new.mapping.slot_joint != hand.mapping.slot_joint:
        raise ValueError(f're-rooting changed the joints or the canonical mapping of {hand.name!r}')
    return new


def old_root_rotation(rotation: np.ndarray, R: np.ndarray) -> np.ndarray:
    """Orientation(s) (..., 3, 3) of the URDF's root from those of the new root."""
    return np.asarray(rotation) @ R

