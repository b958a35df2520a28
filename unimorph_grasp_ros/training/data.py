"""TrainingSet from a synthesized grasp dataset (synthesis/dataset.py format): hands, object clouds, grasps."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np

from ..morphology import load_hand
from ..synthesis.dataset import load_records
from ..synthesis.objects import sample_cloud, scaled_mesh
from .batches import TrainingSet


def training_set(root: str | os.PathLike, split: str = 'train', num_points: int = 2048,
                 min_quality: float = 0.0, hands: list[str] | None = None) -> TrainingSet:
    """Every verified grasp of `split`; one object cloud (seeded per object) for each (object, scale) pair,
    since the same object is synthesized at a different scale for each hand."""
    root = Path(root)
    rec = load_records(root, split, hands)
    keep = rec['quality'] >= min_quality
    hand_list = [load_hand((root / 'hands' / f'{h}.urdf').read_text()) for h in rec['hand_ids']]
    keys = [(o, round(float(s), 4)) for o, s in zip(rec['object_id'][keep], rec['object_scale'][keep])]
    uniq = sorted(set(keys))
    index = {k: i for i, k in enumerate(uniq)}
    pts, nrm = [], []
    for object_id, scale in uniq:
        seed = int(hashlib.sha1(object_id.encode()).hexdigest()[:8], 16)
        p, n = sample_cloud(scaled_mesh(object_id, scale), num_points, seed)
        pts.append(np.asarray(p, dtype=np.float32))
        nrm.append(np.asarray(n, dtype=np.float32))
    return TrainingSet(hand_list, pts, nrm, rec['hand_index'][keep], np.array([index[k] for k in keys]),
                       rec['t'][keep], rec['rot6d'][keep], rec['angles'][keep])
