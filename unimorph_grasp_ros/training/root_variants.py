"""Training hands in random root frames, so that the network reads where a palm faces from the morphology.

The network generates the root link's pose in each URDF's own root frame and, trained on one frame per hand, it
learned those frames per hand: the same hand turned by 5-37 degrees loses most of its grasps, and a real hand
whose palm faces elsewhere needs re-rooting at inference (docs/model.md, choice 9). Here each training hand gets
`per_hand` copies under a fixed root link turned by a random rotation (morphology/rerooting.py); a grasp drawn for
a copy is the same grasp, its root orientation expressed in the copy's frame (Q' = Q R^T). The features of the
joints mounted on the palm are stated in the root frame, so a turned frame is visible to the morphology encoder.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
from scipy.spatial.transform import Rotation

from ..morphology.rerooting import rerooted
from ..synthesis.handinfo import hand_info
from .batches import TrainingSet


def random_rotations(n: int, max_angle: float, rng: np.random.Generator) -> np.ndarray:
    """(n, 3, 3) rotations about uniformly random axes by angles uniform in [0, max_angle] (rad)."""
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=1, keepdims=True)
    return Rotation.from_rotvec(axis * rng.uniform(0.0, max_angle, size=(n, 1))).as_matrix()


def with_root_variants(data: TrainingSet, per_hand: int, max_angle: float, seed: int = 0) -> TrainingSet:
    """`data` with `per_hand` re-rooted copies of each hand appended to its hands (seeded: a resumed run rebuilds
    the same ones) and `root_variants[h]` = [(index of the copy, R), ...]; the grasps themselves are unchanged
    (the sampler re-expresses a grasp when it draws a copy)."""
    if per_hand <= 0:
        return data
    if data.root_variants is not None:
        raise ValueError('the training set already has root variants')
    rng = np.random.default_rng([seed, 7919])
    hands, variants = list(data.hands), []
    for hand in data.hands:
        mine = []
        for R in random_rotations(per_hand, max_angle, rng):
            mine.append((len(hands), R))
            hands.append(rerooted(hand, R))
        variants.append(mine)
    return replace(data, hands=hands, root_variants=variants)


def _frame(hands: list) -> tuple[list[float], float]:
    axes = np.array([hand_info(h).approach_axis for h in hands])
    mean = axes.mean(0)
    mean /= np.linalg.norm(mean)
    return mean.tolist(), float(np.arccos(np.clip(axes @ mean, -1.0, 1.0)).max())


def training_frame(hands: list, own: int | None = None) -> dict:
    """Mean approach axis of the hands (root frames) and the largest angle (rad) of any of them from it, over all
    hands trained on ('approach', 'spread') and over the first `own` of them, the hands in their own frames without
    the root-variant copies ('own_approach', 'own_spread'; all of them when None). The planner re-roots a new hand
    whose palm faces outside the own spread (planning/hand_frame.py): the copies teach the network to read turned
    frames, but it still plans best in the frames its hands came in (docs/decisions.md). Stored in exported
    checkpoints."""
    approach, spread = _frame(hands)
    own_approach, own_spread = _frame(hands[:own]) if own is not None else (approach, spread)
    return {'approach': approach, 'spread': spread, 'hands': len(hands), 'own_approach': own_approach,
            'own_spread': own_spread}
