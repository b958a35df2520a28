"""Wrist rotations to generate grasps for: the diffusion model works in each grasp's canonical frame, so R is an
input the planner draws (paper Sec. 4.1), uniformly or with the hand's approach axis inside a cone."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation


@dataclass(frozen=True)
class ApproachCone:
    """Grasps whose approach direction (palm toward object, cloud frame) lies within `half_angle` rad of `axis`."""

    axis: np.ndarray
    half_angle: float

    def contains(self, directions: np.ndarray, tol: float = 1e-6) -> np.ndarray:
        a = np.asarray(self.axis, dtype=float) / np.linalg.norm(self.axis)
        cos = np.clip(np.asarray(directions) @ a, -1.0, 1.0)
        return np.arccos(cos) <= self.half_angle + tol


def uniform_rotations(n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 3, 3) rotations uniform on SO(3)."""
    return Rotation.random(n, random_state=rng).as_matrix()


def _directions_in_cone(n: int, axis: np.ndarray, half_angle: float, rng: np.random.Generator) -> np.ndarray:
    """(n, 3) unit vectors uniform on the spherical cap of `half_angle` around `axis`."""
    a = np.asarray(axis, dtype=float) / np.linalg.norm(axis)
    cos = 1.0 - rng.random(n) * (1.0 - np.cos(half_angle))  # area-uniform on the cap
    phi = rng.random(n) * 2 * np.pi
    sin = np.sqrt(np.clip(1 - cos ** 2, 0.0, 1.0))
    b = np.cross(a, [1.0, 0.0, 0.0] if abs(a[0]) < 0.9 else [0.0, 1.0, 0.0])
    b /= np.linalg.norm(b)
    c = np.cross(a, b)
    return cos[:, None] * a + sin[:, None] * (np.cos(phi)[:, None] * b + np.sin(phi)[:, None] * c)


def _frame(first: np.ndarray, roll: np.ndarray) -> np.ndarray:
    """(n, 3, 3) right-handed frames whose first column is `first` (n, 3), rolled by `roll` (n,) rad about it."""
    a = first / np.linalg.norm(first, axis=1, keepdims=True)
    helper = np.where(np.abs(a[:, :1]) < 0.9, [[1.0, 0.0, 0.0]], [[0.0, 1.0, 0.0]])
    b = np.cross(a, helper)
    b /= np.linalg.norm(b, axis=1, keepdims=True)
    c = np.cross(a, b)
    b, c = np.cos(roll)[:, None] * b + np.sin(roll)[:, None] * c, -np.sin(roll)[:, None] * b + np.cos(roll)[:, None] * c
    return np.stack([a, b, c], -1)


def rotation_proposals(n: int, rng: np.random.Generator, hand_axis: np.ndarray | None = None,
                       cone: ApproachCone | None = None) -> np.ndarray:
    """(n, 3, 3) wrist rotations: uniform, or with R @ hand_axis (the hand's approach axis in its root frame)
    uniform inside `cone` and a uniform roll about it."""
    if cone is None or cone.half_angle >= np.pi:
        return uniform_rotations(n, rng)
    if hand_axis is None:
        raise ValueError('an approach cone needs the hand approach axis')
    face = _directions_in_cone(n, cone.axis, cone.half_angle, rng)
    world = _frame(face, rng.random(n) * 2 * np.pi)
    hand = _frame(np.asarray(hand_axis, dtype=float)[None], np.zeros(1))[0]
    return world @ hand.T  # R @ hand_axis = face
