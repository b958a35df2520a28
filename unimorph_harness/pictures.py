"""Checks of rendered pictures: is the subject framed (fills the picture, nothing cut off), which colours show.

A picture's content is every pixel that differs from the white background; its bounding box must span `fill` of
the picture in at least one axis and leave every border row and column background. Colour tests classify pixels
by chromaticity, so shading (any brightness of the same colour) counts as the colour.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
from PIL import Image

BACKGROUND_TOLERANCE = 12  # per channel, against white


def load_rgb(path: str | Path) -> np.ndarray:
    return np.asarray(Image.open(path).convert('RGB')).astype(int)


def content_box(img: np.ndarray) -> tuple[int, int, int, int] | None:
    """(first row, last row, first column, last column) of the non-background pixels; None when blank."""
    content = (255 - img).max(axis=2) > BACKGROUND_TOLERANCE
    rows, cols = np.flatnonzero(content.any(1)), np.flatnonzero(content.any(0))
    if not len(rows):
        return None
    return int(rows[0]), int(rows[-1]), int(cols[0]), int(cols[-1])


def framing_problems(img: np.ndarray, fill: float = 0.8) -> list[str]:
    """Why `img` is not framed on its content (empty list when it is)."""
    box = content_box(img)
    if box is None:
        return ['blank picture']
    r0, r1, c0, c1 = box
    h, w = img.shape[:2]
    problems = []
    span_h, span_w = (r1 - r0 + 1) / h, (c1 - c0 + 1) / w
    if max(span_h, span_w) < fill:
        problems.append(f'content spans {span_w:.0%} of the width and {span_h:.0%} of the height')
    if r0 == 0 or c0 == 0 or r1 == h - 1 or c1 == w - 1:
        problems.append(f'content touches the border (rows {r0}..{r1} of {h}, columns {c0}..{c1} of {w})')
    return problems


def panels(img: np.ndarray, n: int) -> list[np.ndarray]:
    """`img` cut into `n` side-by-side panels of equal width."""
    w = img.shape[1]
    assert w % n == 0, f'width {w} is not {n} equal panels'
    return [img[:, k * w // n:(k + 1) * w // n] for k in range(n)]


def chromaticity(img: np.ndarray) -> np.ndarray:
    return img / np.maximum(img.sum(axis=2, keepdims=True), 1)


def colour_pixels(img: np.ndarray, rgb: tuple[float, float, float], tol: float = 0.03) -> int:
    """How many pixels are `rgb` (0..1) at some brightness: chromaticity within `tol`, not near white."""
    target = np.asarray(rgb, float) / sum(rgb)
    near = np.abs(chromaticity(img) - target).max(axis=2) < tol
    return int((near & ((255 - img).max(axis=2) > 3 * BACKGROUND_TOLERANCE)).sum())
