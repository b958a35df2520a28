"""Which canonical finger moves each link of a hand, and the colour its pictures give that finger (paper Fig. 7;
physics.render_mapping draws them)."""

from __future__ import annotations

from .hand import Hand

FINGER_COLOURS = {
    'wrist': '#7f7f7f', 'index': '#1f77b4', 'middle': '#2ca02c', 'ring': '#ff7f0e', 'pinky': '#9467bd',
    'thumb': '#d62728', 'palm': '#c7c7c7',
}


def link_fingers(hand: Hand) -> dict[str, str]:
    """Canonical finger of every link: the finger whose chain moves it ('palm' for links before any finger)."""
    out = {ln: 'palm' for ln in hand.kinematics.link_names}
    wrist = {j for j in hand.mapping.slot_joint[:2] if j}
    groups = [('wrist', list(wrist))] + [(f, c) for f, c in hand.mapping.fingers.items()]
    for finger, chain in groups:
        for joint in chain:
            if finger == 'wrist':
                continue
            for j in hand.tree.subtree_joints(joint):
                for ln in hand.tree.body_links(hand.tree.joints[j].child_link):
                    out[ln] = finger
    return out
