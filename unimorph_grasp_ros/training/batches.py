"""Training set in memory and object-grouped batches in the paper's canonical frame.

Each object in a batch is encoded once (the object encoder is the costliest part of a step and is rotation
invariant, so one encoding serves every grasp of that object, each in its own frame); each distinct hand is
encoded once. Grasps are drawn without replacement (epoch-wise per object), objects too.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from ..model.network import MorphologyBatch
from ..model.point_transformer import PointIndices, PointTransformerEncoder
from ..model.pose import canonical_position, encode
from ..morphology import Hand
from ..morphology.rotations import rot6d_to_matrix


@dataclass
class TrainingSet:
    """Grasps with indices into hands and objects. Object clouds are in the object (mesh) frame, with the normals
    the planner would estimate from the same points (clouds.normals, model.network.INPUT_NORMALS), so the model
    sees in training what it sees at inference; `surface_normals` (the mesh's, when known) serve the losses and
    the probe."""

    hands: list[Hand]
    object_points: list[np.ndarray]  # (N, 3) each, object frame
    object_normals: list[np.ndarray]
    hand_idx: np.ndarray  # (G,)
    object_idx: np.ndarray  # (G,)
    position: np.ndarray  # (G, 3) wrist position, object frame
    rot6d: np.ndarray  # (G, 6)
    q24: np.ndarray  # (G, 24)
    surface_normals: list[np.ndarray] | None = None  # None: use object_normals
    # per hand of the data: [(index into hands of a re-rooted copy, R), ...] (training/root_variants.py)
    root_variants: list[list[tuple[int, np.ndarray]]] | None = None

    def __len__(self) -> int:
        return len(self.hand_idx)


@dataclass
class Batch:
    hands: MorphologyBatch  # (H, ...) the distinct hands of the batch
    hand_row: torch.Tensor  # (B,) row of each grasp's hand in `hands`
    hand_idx: torch.Tensor  # (B,) index into TrainingSet.hands
    group: torch.Tensor  # (B,) index of each grasp's object in `points`
    rotation: torch.Tensor  # (B, 3, 3) wrist rotation in the object frame: the canonical frame's axes
    x0: torch.Tensor  # (B, 27) canonical pose
    mask: torch.Tensor  # (B, 24)
    lower: torch.Tensor  # (B, 24)
    upper: torch.Tensor  # (B, 24)
    points: torch.Tensor  # (O, N, 3) centred object clouds (object frame)
    normals: torch.Tensor  # (O, N, 3) the model's (estimated)
    surface_normals: torch.Tensor  # (O, N, 3) the losses' (the mesh's when known)
    point_idx: PointIndices

    def canonical_clouds(self, surface: bool = False) -> tuple[torch.Tensor, torch.Tensor]:
        """Each grasp's object cloud and normals (the model's, or with `surface` the losses') in its canonical
        frame (B, N, 3)."""
        nrm = self.surface_normals if surface else self.normals
        return self.points[self.group] @ self.rotation, nrm[self.group] @ self.rotation


class _Cycle:
    """Endless draws without replacement from range(n): a fresh permutation each pass."""

    def __init__(self, n: int, rng: np.random.Generator):
        self.n, self.rng, self.order, self.pos = n, rng, np.empty(0, dtype=int), 0

    def take(self, k: int) -> np.ndarray:
        """k distinct indices (k <= n): the rest of this pass, then the start of a new pass that puts the ones
        just taken last, so no index repeats within one call."""
        k = min(k, self.n)
        got = self.order[self.pos:self.pos + k]
        self.pos += len(got)
        if len(got) < k:
            fresh = self.rng.permutation(self.n)
            fresh = np.concatenate([fresh[~np.isin(fresh, got)], fresh[np.isin(fresh, got)]])
            self.order, self.pos = fresh, k - len(got)
            got = np.concatenate([got, fresh[:self.pos]])
        return got

    def state(self) -> dict:
        return {'order': self.order.tolist(), 'pos': self.pos}

    def load(self, s: dict) -> None:
        self.order, self.pos = np.asarray(s['order'], dtype=int), int(s['pos'])


class ObjectGroupedSampler:
    """Batches of `objects_per_batch` objects x up to `grasps_per_object` of their grasps (fewer when an object
    has fewer: no grasp is repeated within a batch). Each draw of an object uses one of `subsets` random point
    subsets of its cloud (kept with their FPS/kNN indices), so the encoder never sees just one fixed sample. With
    root variants in the data, each hand of a batch is, with probability `variant_share`, one random re-rooted copy
    of itself for all its grasps in that batch (one copy per hand keeps the batch's distinct hands, and so the
    morphology encoder's and the physics losses' work, as without). As rank `rank` of `world` training processes it
    draws only from every world-th object with at least one grasp (a partition: no object is in two ranks'
    batches of one step)."""

    def __init__(self, data: TrainingSet, objects_per_batch: int = 16, grasps_per_object: int = 8,
                 num_points: int = 1024, seed: int | list[int] = 0, subsets: int = 4, variant_share: float = 0.0,
                 rank: int = 0, world: int = 1):
        self.data, self.opb, self.gpo, self.num_points, self.subsets = (data, objects_per_batch, grasps_per_object,
                                                                         num_points, subsets)
        self.variant_share = float(variant_share) if data.root_variants else 0.0
        self.rng = np.random.default_rng(seed)
        by_object = [np.flatnonzero(data.object_idx == o) for o in range(len(data.object_points))]
        self.objects = np.array([o for o, g in enumerate(by_object) if len(g)])[rank::world]
        if len(self.objects) == 0:
            raise ValueError(f'rank {rank} of {world} has no object to draw: fewer objects with grasps than ranks')
        self.by_object = {int(o): by_object[o] for o in self.objects}
        self.object_cycle = _Cycle(len(self.objects), self.rng)
        self.grasp_cycles = {o: _Cycle(len(g), self.rng) for o, g in self.by_object.items()}
        self.morph = [MorphologyBatch.from_graph(h.graph) for h in data.hands]
        self._clouds: dict[int, dict[int, tuple]] = {}  # object -> subset -> (points, normals, indices, ...)
        self._made: dict[int, int] = {}  # object -> subsets drawn so far (a checkpoint keeps the count)

    def state(self) -> dict:
        return {'rng': self.rng.bit_generator.state, 'objects': self.object_cycle.state(),
                'grasps': {str(o): c.state() for o, c in self.grasp_cycles.items()},
                'subsets': {str(o): n for o, n in self._made.items()}}

    def load_state(self, state: dict) -> None:
        self.rng.bit_generator.state = state['rng']
        if 'objects' in state:
            self.object_cycle.load(state['objects'])
            for o, s in state['grasps'].items():
                self.grasp_cycles[int(o)].load(s)
        self._made = {int(o): int(n) for o, n in state.get('subsets', {}).items()}

    def cloud(self, o: int, encoder: PointTransformerEncoder
              ) -> tuple[torch.Tensor, torch.Tensor, PointIndices, torch.Tensor, torch.Tensor]:
        """A centred point subset of object o, its normals, encoder indices, centroid in the object frame and
        surface normals (one of `subsets` per object, made on first use from a seed of (object, subset), so a
        resume, which knows how many were made, draws the same)."""
        cache = self._clouds.setdefault(o, {})
        k = int(self.rng.integers(self.subsets))
        made = self._made.get(o, 0)
        if k >= made:  # a subset not drawn yet: take the next one (each costs an FPS + kNN pass)
            k = made
            self._made[o] = made + 1
        if k not in cache:
            p, n = self.data.object_points[o], self.data.object_normals[o]
            sel = np.random.default_rng([o, k]).choice(len(p), self.num_points, replace=len(p) < self.num_points)
            pts = torch.as_tensor(p[sel], dtype=torch.float32)
            c = pts.mean(0)
            nrm = torch.as_tensor(n[sel], dtype=torch.float32)
            sn = self.data.surface_normals
            true = torch.as_tensor(sn[o][sel], dtype=torch.float32) if sn is not None else nrm
            cache[k] = (pts - c, nrm, encoder.indices((pts - c)[None]), c, true)
        return cache[k]

    def _root_variants(self, hidx: torch.Tensor, R: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Hand indices and root orientations with some hands swapped for a re-rooted copy (Q' = Q R_v^T)."""
        hidx, R = hidx.clone(), R.clone()
        for h in torch.unique(hidx).tolist():
            if self.rng.random() >= self.variant_share:
                continue
            copy, Rv = self.data.root_variants[h][int(self.rng.integers(len(self.data.root_variants[h])))]
            sel = hidx == h
            hidx[sel] = copy
            R[sel] = R[sel] @ torch.as_tensor(Rv, dtype=R.dtype).T
        return hidx, R

    def __call__(self, encoder: PointTransformerEncoder) -> Batch:
        d = self.data
        objs = self.objects[self.object_cycle.take(min(self.opb, len(self.objects)))]
        rows, groups, clouds, centres = [], [], [], []
        for k, o in enumerate(objs.tolist()):
            g = self.by_object[o]
            pick = g[self.grasp_cycles[o].take(min(self.gpo, len(g)))]
            rows.append(pick)
            groups.append(np.full(len(pick), k))
            cloud = self.cloud(o, encoder)
            clouds.append(cloud)
            centres.append(cloud[3])
        rows, groups = np.concatenate(rows), np.concatenate(groups)
        g = torch.as_tensor(groups)
        R = rot6d_to_matrix(torch.as_tensor(d.rot6d[rows], dtype=torch.float32))
        hidx = torch.as_tensor(d.hand_idx[rows])
        if self.variant_share > 0:
            hidx, R = self._root_variants(hidx, R)
        centre = torch.stack(centres)[g]
        t_prime = canonical_position(torch.as_tensor(d.position[rows], dtype=torch.float32), centre, R)
        uniq, hand_row = torch.unique(hidx, return_inverse=True)
        hands = MorphologyBatch.cat([self.morph[h] for h in uniq.tolist()])
        mask, lo, hi = hands.mask[hand_row], hands.lower[hand_row], hands.upper[hand_row]
        q24 = torch.as_tensor(d.q24[rows], dtype=torch.float32)
        x0 = encode(t_prime, q24, mask, lo, hi)
        return Batch(hands, hand_row, hidx, g, R, x0, mask, lo, hi, torch.stack([c[0] for c in clouds]),
                     torch.stack([c[1] for c in clouds]), torch.stack([c[4] for c in clouds]),
                     PointIndices.cat([c[2] for c in clouds]))
