"""Training set in memory and object-grouped batches: each object in a batch is encoded once (DESIGN.md: the
object encoder is ~88 % of a step, so grouping grasps by object is the big lever on CPU)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from ..model.network import MorphologyBatch
from ..model.point_transformer import PointIndices, PointTransformerEncoder
from ..model.pose import encode
from ..morphology import Hand
from ..morphology.rotations import rot6d_to_matrix


@dataclass
class TrainingSet:
    """Grasps with indices into hands and objects; object clouds are centred at their centroid."""

    hands: list[Hand]
    object_points: list[np.ndarray]  # (N, 3) each, object frame
    object_normals: list[np.ndarray]
    hand_idx: np.ndarray  # (G,)
    object_idx: np.ndarray  # (G,)
    position: np.ndarray  # (G, 3) wrist position, object frame
    rot6d: np.ndarray  # (G, 6)
    q24: np.ndarray  # (G, 24)

    def __len__(self) -> int:
        return len(self.hand_idx)


@dataclass
class Batch:
    morph: MorphologyBatch  # (B, ...)
    x0: torch.Tensor  # (B, 33)
    mask: torch.Tensor  # (B, 24)
    hand_idx: torch.Tensor  # (B,)
    group: torch.Tensor  # (B,) index of the object copy in `points`
    points: torch.Tensor  # (O, N, 3) rotated, centred object clouds
    normals: torch.Tensor
    point_idx: PointIndices


def _random_rotations(n: int, rng: np.random.Generator) -> torch.Tensor:
    q = rng.normal(size=(n, 4))
    q /= np.linalg.norm(q, axis=1, keepdims=True)
    from ..morphology.rotations import quaternion_to_matrix
    return quaternion_to_matrix(torch.as_tensor(q, dtype=torch.float32))


class ObjectGroupedSampler:
    """Batches of `objects_per_batch` objects x `grasps_per_object` grasps, randomly rotated as a whole
    (object and its grasps together) so the model sees every orientation."""

    def __init__(self, data: TrainingSet, objects_per_batch: int = 16, grasps_per_object: int = 8,
                 num_points: int = 1024, seed: int = 0, rotate: bool = True):
        self.data, self.opb, self.gpo, self.num_points, self.rotate = data, objects_per_batch, grasps_per_object, \
            num_points, rotate
        self.rng = np.random.default_rng(seed)
        self.by_object = [np.flatnonzero(data.object_idx == o) for o in range(len(data.object_points))]
        self.objects = np.array([o for o, g in enumerate(self.by_object) if len(g)])
        self.morph = [MorphologyBatch.from_graph(h.graph) for h in data.hands]
        self.limits = [(m.features[0, :, 3], m.features[0, :, 4]) for m in self.morph]
        self.clouds = []
        for p, n in zip(data.object_points, data.object_normals):
            sel = np.random.default_rng(0).choice(len(p), self.num_points, replace=len(p) < self.num_points)
            c = p[sel].mean(0)
            self.clouds.append((torch.as_tensor(p[sel] - c, dtype=torch.float32),
                                torch.as_tensor(n[sel], dtype=torch.float32), c))
        self._indices: dict[int, PointIndices] = {}

    def state(self) -> dict:
        return {'rng': self.rng.bit_generator.state}

    def load_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state['rng']

    def __call__(self, encoder: PointTransformerEncoder) -> Batch:
        d = self.data
        objs = self.rng.choice(self.objects, size=min(self.opb, len(self.objects)), replace=False)
        rows, groups = [], []
        for k, o in enumerate(objs):
            pick = self.rng.choice(self.by_object[o], size=self.gpo, replace=len(self.by_object[o]) < self.gpo)
            rows.append(pick)
            groups.append(np.full(self.gpo, k))
        rows, groups = np.concatenate(rows), np.concatenate(groups)
        R_aug = _random_rotations(len(objs), self.rng) if self.rotate else torch.eye(3).expand(len(objs), 3, 3)
        pts = torch.stack([self.clouds[o][0] for o in objs]) @ R_aug.transpose(1, 2)
        nrm = torch.stack([self.clouds[o][1] for o in objs]) @ R_aug.transpose(1, 2)
        centre = torch.as_tensor(np.stack([self.clouds[o][2] for o in objs]), dtype=torch.float32)
        g = torch.as_tensor(groups)
        pos = torch.as_tensor(d.position[rows], dtype=torch.float32) - centre[g]
        pos = (R_aug[g] @ pos[..., None]).squeeze(-1)
        R = R_aug[g] @ rot6d_to_matrix(torch.as_tensor(d.rot6d[rows], dtype=torch.float32))
        hidx = torch.as_tensor(d.hand_idx[rows])
        morph = MorphologyBatch(*(torch.cat([getattr(self.morph[h], f) for h in hidx.tolist()])
                                  for f in ('features', 'spatial', 'parent', 'child', 'mask')))
        lo, hi = morph.features[..., 3], morph.features[..., 4]
        q24 = torch.as_tensor(d.q24[rows], dtype=torch.float32)
        x0 = encode(pos, R, q24, morph.mask, lo, hi)
        return Batch(morph, x0, morph.mask, hidx, g, pts, nrm, self.indices(encoder, objs))

    def indices(self, encoder: PointTransformerEncoder, objs: np.ndarray) -> PointIndices:
        """FPS/kNN indices of the objects' clouds, computed once per object: they depend on distances only, so the
        random rotation of a batch leaves them unchanged (FPS starts at the point farthest from the centroid)."""
        for o in objs:
            if int(o) not in self._indices:
                self._indices[int(o)] = encoder.indices(self.clouds[o][0][None])
        per = [self._indices[int(o)] for o in objs]

        def stacked(field: str) -> list[torch.Tensor]:
            return [torch.cat(level) for level in zip(*(getattr(p, field) for p in per))]

        return PointIndices(stacked('nbr'), stacked('centres'), stacked('groups'))
