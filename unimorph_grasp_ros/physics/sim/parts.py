"""Picklable description of a simulated hand (built by physics/parts_builder.py, loaded by sim/world.World).

Kept free of torch and the morphology package so that worker processes start fast.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

BASE_LINK = 'unimorph_chain_base'


@dataclass(frozen=True)
class ChainPart:
    """A finger (or any free subtree): a fixed-base multibody whose base sits at `parent_link`'s pose."""

    root_joint: str
    parent_link: str
    urdf: str
    joints: tuple[str, ...]  # actuated joints inside, URDF order


@dataclass(frozen=True)
class StaticPart:
    """One rigid body of the held part (a link and its fixed children), placed at `link`'s pose."""

    link: str
    urdf: str


@dataclass(frozen=True)
class HandParts:
    """Picklable description of the simulated hand: what a worker process needs to build it."""

    statics: tuple[StaticPart, ...]
    chains: tuple[ChainPart, ...]
    joint_names: tuple[str, ...]  # the hand's actuated joints, URDF order
    max_force: tuple[float, ...]  # per joint (same order), N m or N
    held: frozenset[str]  # joints frozen into the static part
    meshes: tuple[tuple[str, tuple[np.ndarray, ...]], ...] = ()  # simplified collision meshes the URDFs refer to
