"""The object catalog: pybullet_data meshes and procedural primitives, normalised, sized and split by id.

Object ids are stable strings: `ru_000`..`ru_999` (pybullet_data `random_urdfs`), `pb_<name>` (named pybullet_data
meshes), `box_00`, `cyl_00`, `sph_00`, `cap_00` (procedural primitives, parameters drawn from a fixed seed).
Every mesh is normalised the same way (centred on its bounding-box centre, largest extent 1 m), so `(object_id, scale)`
reproduces the exact geometry: `normalized_mesh(id)` scaled by `scale` metres. The split of an object is a pure
function of its id (sha1 of the id, mod 10: 0 -> test, 1 -> val, else train), so it never changes when objects
are added, and validation/test objects never reach a training shard.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import lru_cache
from pathlib import Path

import numpy as np
import trimesh

SPLITS = ('train', 'val', 'test')
NUM_PRIMITIVES = 40  # per primitive kind
PRIMITIVE_KINDS = ('box', 'cyl', 'sph', 'cap')
# pybullet_data meshes that are single, closed-ish objects of graspable shape (relative to pybullet_data).
NAMED_MESHES: dict[str, str] = {
    'duck': 'duck_vhacd.obj',
    'teddy': 'teddy2_VHACD_CHs.obj',
    'bunny': 'bunny.obj',
    'soccerball': 'soccerball.obj',
    'sphere_smooth': 'sphere_smooth.obj',
    'cube': 'cube.obj',
    'mug': 'objects/mug.obj',
    'torus': 'torus/torus_textured.obj',
    'lego': 'lego/lego.obj',
    'jenga': 'jenga/jenga.obj',
    'domino': 'domino/domino.obj',
    'toy_cylinder': 'toys/cylinder.obj',
    'toy_prism': 'toys/prism.obj',
    'toy_cube': 'toys/cube.obj',
    'stone': 'stone.obj',
}
# Meshes that are empty (ru_168: NaN vertices) or not closed after vertex merging: no sane volume, mass or inside.
EXCLUDED = frozenset({
    'ru_168', 'ru_037', 'ru_099', 'ru_110', 'ru_121', 'ru_230', 'ru_295', 'ru_302', 'ru_315', 'ru_384', 'ru_395',
    'ru_429', 'ru_433', 'ru_439', 'ru_454', 'ru_523', 'ru_720', 'ru_741', 'ru_782', 'ru_815', 'ru_824', 'ru_853',
    'ru_922', 'pb_mug', 'pb_lego', 'pb_toy_cube',
})
SIZE_RANGE = (0.55, 1.0)  # per-object fraction of the hand's object size (largest extent), drawn from the id


def _pybullet_data() -> Path:
    import pybullet_data
    return Path(pybullet_data.getDataPath())


def _id_hash(object_id: str) -> int:
    return int(hashlib.sha1(object_id.encode()).hexdigest()[:12], 16)


def split_of(object_id: str) -> str:
    """Fixed split of an object id: 10 % test, 10 % validation, 80 % training."""
    r = _id_hash(object_id) % 10
    return 'test' if r == 0 else 'val' if r == 1 else 'train'


def size_fraction(object_id: str) -> float:
    """Deterministic per-object size in SIZE_RANGE, so one object always has the same size for a given hand."""
    u = (_id_hash(object_id) >> 8) % 10007 / 10006.0
    return SIZE_RANGE[0] + u * (SIZE_RANGE[1] - SIZE_RANGE[0])


@dataclass(frozen=True)
class ObjectSpec:
    """One object of the set; `source` is 'random_urdf', 'named' or 'primitive'."""

    object_id: str
    source: str
    path: str = ''  # relative to pybullet_data, meshes only

    @property
    def split(self) -> str:
        return split_of(self.object_id)


def all_objects() -> list[ObjectSpec]:
    """Every object id of the set (EXCLUDED removed), in a fixed order."""
    out = [ObjectSpec(f'ru_{i:03d}', 'random_urdf', f'random_urdfs/{i:03d}/{i:03d}.obj') for i in range(1000)]
    out += [ObjectSpec(f'pb_{k}', 'named', v) for k, v in NAMED_MESHES.items()]
    out += [ObjectSpec(f'{kind}_{i:02d}', 'primitive') for kind in PRIMITIVE_KINDS for i in range(NUM_PRIMITIVES)]
    return [o for o in out if o.object_id not in EXCLUDED]


def objects_in_split(split: str) -> list[ObjectSpec]:
    if split not in SPLITS:
        raise ValueError(f'unknown split {split!r}; use one of {SPLITS}')
    return [o for o in all_objects() if o.split == split]


@lru_cache(maxsize=1)
def _by_id() -> dict[str, ObjectSpec]:
    return {o.object_id: o for o in all_objects()}


def get_object(object_id: str) -> ObjectSpec:
    try:
        return _by_id()[object_id]
    except KeyError:
        raise KeyError(f'unknown object id {object_id!r}') from None


def _primitive(object_id: str) -> trimesh.Trimesh:
    """Procedural primitive: aspect ratios drawn from a generator seeded by the id (stable across runs)."""
    kind, idx = object_id.split('_')
    rng = np.random.default_rng(1000 + PRIMITIVE_KINDS.index(kind) * 100 + int(idx))
    if kind == 'box':
        return trimesh.creation.box(extents=np.concatenate([[1.0], rng.uniform(0.3, 1.0, 2)]))
    if kind == 'cyl':
        radius, height = rng.uniform(0.15, 0.5), rng.uniform(0.4, 1.0)
        return trimesh.creation.cylinder(radius=radius, height=height, sections=32)
    if kind == 'sph':
        return trimesh.creation.icosphere(subdivisions=3, radius=1.0).apply_scale(rng.uniform(0.6, 1.0, 3))
    radius = rng.uniform(0.12, 0.35)
    return trimesh.creation.capsule(height=rng.uniform(0.3, 1.0), radius=radius, count=[16, 16])


@lru_cache(maxsize=64)
def _normalized(object_id: str) -> trimesh.Trimesh:
    spec = get_object(object_id)
    if spec.source == 'primitive':
        mesh = _primitive(object_id)
    else:
        mesh = trimesh.load(_pybullet_data() / spec.path, force='mesh', process=True)
        mesh.merge_vertices(merge_tex=True, merge_norm=True)
        if not mesh.is_winding_consistent or mesh.volume < 0:
            trimesh.repair.fix_normals(mesh)
    lo, hi = mesh.bounds
    mesh.apply_translation(-(lo + hi) / 2)
    mesh.apply_scale(1.0 / float(np.max(hi - lo)))
    return mesh


def normalized_mesh(object_id: str) -> trimesh.Trimesh:
    """The object centred on its bounding box with largest extent 1 m (a copy: callers may scale it)."""
    return _normalized(object_id).copy()


def scaled_mesh(object_id: str, scale: float) -> trimesh.Trimesh:
    """The object at `scale` metres of largest extent: the geometry a dataset record's (id, scale) means."""
    mesh = normalized_mesh(object_id)
    mesh.apply_scale(scale)
    return mesh


def object_scale(object_id: str, hand_object_size: float) -> float:
    """Largest extent in metres for this object and a hand whose comfortable object size is `hand_object_size`."""
    return round(float(hand_object_size * size_fraction(object_id)), 4)


def sample_cloud(mesh: trimesh.Trimesh, count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Seeded area-uniform surface sample with outward face normals: (count, 3) points, (count, 3) normals."""
    pts, faces = trimesh.sample.sample_surface(mesh, count, seed=seed)
    return np.asarray(pts, dtype=np.float32), np.asarray(mesh.face_normals[faces], dtype=np.float32)
