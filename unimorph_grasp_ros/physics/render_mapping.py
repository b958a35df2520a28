"""PNG of a hand alone with its links coloured by canonical finger (`unimorph-grasp hand --png`): how the hand
maps onto the canonical slots, two framed views (physics.framing) above a legend.

The views follow the hand's own shape, not its root frame, so any URDF convention reads the same way: the fingers
point up the picture (the longest principal axis of the link origins, palm toward fingertips) and the two views
look at the flat side of the hand (its thinnest axis) from the front and the back, turned and raised a little so
the fingers do not hide one another.
"""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
from PIL import Image, ImageDraw, ImageFont

from ..morphology.hand import Hand
from ..morphology.render_hand import FINGER_COLOURS, link_fingers
from .framing import BACKGROUND, common_aspect, frame, shoot
from .render_grasp import GraspScene, save_png
from .sim.verdicts import GraspCandidate

LEGEND_HEIGHT = 52  # px below the views: the title, then one swatch per finger the hand has


def rgba(hex_colour: str) -> tuple[float, float, float, float]:
    h = hex_colour.lstrip('#')
    return tuple(int(h[i:i + 2], 16) / 255 for i in (0, 2, 4)) + (1.0,)


def hand_axes(scene: GraspScene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(along the fingers, across them, palm normal up to sign): along runs from the palm to the finger links'
    centroid, across is the finger links' widest spread at right angles to it; the principal axes of all link
    origins stand in for a hand without a mapped palm or fingers."""
    names = list(scene.link_index)
    pts = np.stack([scene.link_position(n) for n in names])
    along = np.linalg.svd(pts - pts.mean(0))[2][0]
    palm = scene.hand.mapping.palm_link
    fingers = [n for n, f in link_fingers(scene.hand).items() if f not in ('palm', 'wrist') and n in scene.link_index]
    if palm in scene.link_index and fingers:
        tips = np.stack([scene.link_position(n) for n in fingers])
        to_tips = tips.mean(0) - scene.link_position(palm)
        if np.linalg.norm(to_tips) > 1e-6:
            along = to_tips / np.linalg.norm(to_tips)
        pts = tips
    flat = (pts - pts.mean(0)) - np.outer((pts - pts.mean(0)) @ along, along)
    across = np.linalg.svd(np.vstack([flat, np.zeros((2, 3))]))[2][0]
    across = across - along * (across @ along)
    if np.linalg.norm(across) < 1e-6:
        across = np.cross(along, [1.0, 0.0, 0.0] if abs(along[0]) < 0.9 else [0.0, 1.0, 0.0])
    across /= np.linalg.norm(across)
    return along, across, np.cross(along, across)


def _legend_items(hand: Hand, used: set[str]) -> tuple[str, list[tuple[str, str]]]:
    title = f'{hand.name}: {len(hand.dof_names)} DoF, canonical mapping'
    return title, [(f, c) for f, c in FINGER_COLOURS.items() if f in used]


def legend_strip(hand: Hand, used: set[str], width: int = 0) -> np.ndarray:
    """The title above a swatch per finger in `used`, LEGEND_HEIGHT px tall and at least `width` wide (wider
    when the text needs it)."""
    font = ImageFont.load_default(size=14)
    title, items = _legend_items(hand, used)
    probe = ImageDraw.Draw(Image.new('RGB', (1, 1)))
    steps = [20 + int(probe.textlength(f, font=font)) + 16 for f, _ in items]
    width = max(width, 20 + int(probe.textlength(title, font=font)), 10 + sum(steps))
    img = Image.new('RGB', (width, LEGEND_HEIGHT), BACKGROUND)
    draw = ImageDraw.Draw(img)
    draw.text((10, LEGEND_HEIGHT // 4), title, fill=(40, 40, 40), font=font, anchor='lm')
    x, y = 10, 3 * LEGEND_HEIGHT // 4
    for (finger, colour), step in zip(items, steps):
        draw.rectangle((x, y - 7, x + 14, y + 7), fill=colour)
        draw.text((x + 20, y), finger, fill=(40, 40, 40), font=font, anchor='lm')
        x += step
    return np.asarray(img)


def render_mapping(hand: Hand, path: str | os.PathLike, q: np.ndarray | None = None, height: int = 400,
                   supersample: int = 2) -> Path:
    """Write the PNG (two views of `height` px, legend strip of LEGEND_HEIGHT px below); returns its path."""
    fingers = link_fingers(hand)
    colours = {link: rgba(FINGER_COLOURS[f]) for link, f in fingers.items()}
    q = hand.zero_joints() if q is None else np.asarray(q, float)
    with GraspScene(hand, None, link_rgba=colours) as scene:
        scene.place(GraspCandidate(np.zeros(3), np.array([0.0, 0.0, 0.0, 1.0]), q))
        along, across, normal = hand_axes(scene)
        centre, radius = scene.sphere()
        shots = [frame(scene.client, centre, radius, side * normal + 0.45 * side * across + 0.3 * along, along)
                 for side in (1.0, -1.0)]
        legend = legend_strip(hand, set(fingers.values()))
        width = max(round(height * common_aspect(shots)), -(-legend.shape[1] // 2))  # the legend fits below
        views = np.concatenate([shoot(scene.client, s, width, height, supersample) for s in shots], axis=1)
    legend = legend_strip(hand, set(fingers.values()), views.shape[1])
    return save_png(np.concatenate([views, legend], axis=0), path)
