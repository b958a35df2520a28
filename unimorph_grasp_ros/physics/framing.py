"""Cameras framed on what a pybullet scene draws, so that a picture shows its subject and little else.

A camera looks at the scene's bounding sphere from one direction. A small probe render (segmentation only) finds
where the drawn bodies fall on the image plane; the final camera keeps the same eye and crops its frustum to that
rectangle plus a margin (an off-axis frustum), so the subject fills the picture whatever its size, shape or offset,
with no iteration and no geometry of its own. A probe that finds the bodies cut by its border widens and looks
again (visual meshes may reach past the collision boxes the sphere was estimated from).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from PIL import Image

from .sim.bullet import pb

MARGIN = 0.05  # of the picture's width and height, on each side
PROBE_PX = 200
ASPECT_RANGE = (0.6, 1.8)  # width / height a picture may take when its subject chooses
BACKGROUND = (255, 255, 255)
LIGHT = {'lightAmbientCoeff': 0.55, 'lightDiffuseCoeff': 0.6, 'shadow': 0}


@dataclass(frozen=True)
class Shot:
    """One framed camera: eye, target, image-up vector and the frustum's window on the near plane."""

    eye: np.ndarray
    target: np.ndarray
    up: np.ndarray
    near: float
    far: float
    window: tuple[float, float, float, float]  # left, right, bottom, top

    @property
    def aspect(self) -> float:
        left, right, bottom, top = self.window
        return (right - left) / (top - bottom)

    def widened(self, aspect: float) -> Shot:
        """The same shot with its short side grown about the centre to width / height = `aspect`."""
        left, right, bottom, top = self.window
        cx, cy, w, h = (left + right) / 2, (bottom + top) / 2, right - left, top - bottom
        w, h = (h * aspect, h) if w / h < aspect else (w, w / aspect)
        return replace(self, window=(cx - w / 2, cx + w / 2, cy - h / 2, cy + h / 2))

    def matrices(self) -> tuple[list[float], list[float]]:
        view = pb.computeViewMatrix(self.eye.tolist(), self.target.tolist(), self.up.tolist())
        proj = pb.computeProjectionMatrix(*self.window, self.near, self.far)
        return view, proj


def image_up(direction: np.ndarray, up: np.ndarray) -> np.ndarray:
    """`up` made orthogonal to the viewing direction (any orthogonal vector when they are parallel)."""
    d = direction / np.linalg.norm(direction)
    u = np.asarray(up, float) - d * (d @ up)
    if np.linalg.norm(u) < 1e-6:
        u = np.cross(d, [1.0, 0.0, 0.0] if abs(d[0]) < 0.9 else [0.0, 1.0, 0.0])
    return u / np.linalg.norm(u)


def _segmentation(client: int, shot: Shot, width: int, height: int) -> np.ndarray:
    view, proj = shot.matrices()
    _, _, _, _, seg = pb.getCameraImage(width, height, view, proj, renderer=pb.ER_TINY_RENDERER,
                                        physicsClientId=client)
    return np.asarray(seg).reshape(height, width)


def sphere_shot(centre: np.ndarray, radius: float, direction: np.ndarray,
                up: np.ndarray = np.array([0.0, 0.0, 1.0])) -> Shot:
    """The square shot from `direction` (target toward eye) that holds the sphere (`centre`, `radius`)."""
    d = np.asarray(direction, float) / np.linalg.norm(direction)
    radius = max(float(radius), 1e-3)
    distance = 3.0 * radius  # a mild perspective, as a person standing back a little sees it
    centre = np.asarray(centre, float)
    near = 0.2 * radius
    half = near * np.tan(np.arcsin(1.0 / 3.0) * 1.15)
    return Shot(centre + distance * d, centre, image_up(d, up), near, distance + 20.0 * radius,
                (-half, half, -half, half))


def visible_pixels(client: int, shot: Shot, bodies: list[int], size: int = 96) -> list[int]:
    """How many pixels of a `size`-square picture of `shot` show each of `bodies` (not hidden behind another)."""
    seg = _segmentation(client, shot, size, size)
    return [int((seg == b).sum()) for b in bodies]


def frame(client: int, centre: np.ndarray, radius: float, direction: np.ndarray,
          up: np.ndarray = np.array([0.0, 0.0, 1.0]), margin: float = MARGIN) -> Shot:
    """The shot from `direction` (target toward eye) that fits every body drawn in `client`; the sphere
    (`centre`, `radius`) should hold them and only sets the distance and the probe's first field of view."""
    base = sphere_shot(centre, radius, direction, up)
    half = base.window[1]
    for _ in range(5):
        probe = replace(base, window=(-half, half, -half, half))
        mask = _segmentation(client, probe, PROBE_PX, PROBE_PX) >= 0
        if not mask.any():
            return probe
        rows, cols = np.flatnonzero(mask.any(1)), np.flatnonzero(mask.any(0))
        cut = rows[0] == 0 or cols[0] == 0 or rows[-1] == PROBE_PX - 1 or cols[-1] == PROBE_PX - 1
        if not cut:
            break
        half *= 1.8
    px = 2 * half / PROBE_PX
    left, right = -half + px * (cols[0] - 1), -half + px * (cols[-1] + 2)  # one probe pixel of slack each side
    top, bottom = half - px * (rows[0] - 1), half - px * (rows[-1] + 2)
    grow_x, grow_y = (right - left) * margin / (1 - 2 * margin), (top - bottom) * margin / (1 - 2 * margin)
    return replace(base, window=(left - grow_x, right + grow_x, bottom - grow_y, top + grow_y))


def common_aspect(shots: list[Shot], lo: float = ASPECT_RANGE[0], hi: float = ASPECT_RANGE[1]) -> float:
    """One width / height for pictures shown together: the shots' geometric mean, kept within [lo, hi]."""
    return float(np.clip(np.exp(np.mean([np.log(s.aspect) for s in shots])), lo, hi))


def shoot(client: int, shot: Shot, width: int, height: int, supersample: int = 2) -> np.ndarray:
    """(height, width, 3) uint8 picture of `shot` (widened to the picture's aspect), background white; rendered
    `supersample` times larger and scaled down, which smooths the edges TinyRenderer leaves jagged."""
    view, proj = shot.widened(width / height).matrices()
    toward_eye = (shot.eye - shot.target) / np.linalg.norm(shot.eye - shot.target)
    light = toward_eye + 0.7 * shot.up + 0.4 * np.cross(shot.up, toward_eye)  # over the viewer's right shoulder
    W, H = width * supersample, height * supersample
    _, _, rgba, _, seg = pb.getCameraImage(W, H, view, proj, renderer=pb.ER_TINY_RENDERER, physicsClientId=client,
                                           lightDirection=light.tolist(), **LIGHT)
    rgb = np.asarray(rgba, dtype=np.uint8).reshape(H, W, 4)[:, :, :3].copy()
    rgb[np.asarray(seg).reshape(H, W) < 0] = BACKGROUND
    if supersample == 1:
        return rgb
    return np.asarray(Image.fromarray(rgb).resize((width, height), Image.Resampling.LANCZOS))
