"""TrainingSet from a synthesized grasp dataset (synthesis/dataset.py format): hands, object clouds, grasps."""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np

from ..clouds.normals import estimate_normals
from ..model.network import INPUT_NORMALS
from ..synthesis.catalog import sample_cloud, scaled_mesh
from ..synthesis.dataset import load_dataset_hand, load_records
from .batches import TrainingSet


def training_set(root: str | os.PathLike, split: str = 'train', num_points: int = 2048,
                 min_quality: float = 0.0, hands: list[str] | None = None,
                 mesh_paths: tuple[str, ...] | list[str] = ()) -> TrainingSet:
    """Every verified grasp of `split`; one object cloud (seeded per object) for each (object, scale) pair,
    since the same object is synthesized at a different scale for each hand. The model's normals are estimated from
    the points as the diffusion planner estimates them from a request's cloud; the mesh's own normals are kept
    for the training losses and the probe, which measure contact and should measure it right. Hands load with their
    recorded mesh folders (a URDF file's own), then `mesh_paths`."""
    root = Path(root)
    rec = load_records(root, split, hands, mesh_paths=mesh_paths)
    keep = rec['quality'] >= min_quality
    hand_list = [load_dataset_hand(root, h, mesh_paths) for h in rec['hand_ids']]
    keys = [(o, round(float(s), 4)) for o, s in zip(rec['object_id'][keep], rec['object_scale'][keep])]
    uniq = sorted(set(keys))
    index = {k: i for i, k in enumerate(uniq)}
    clouds = [object_cloud(object_id, scale, num_points) for object_id, scale in uniq]
    pts, nrm, true = (list(c) for c in zip(*clouds)) if clouds else ([], [], [])
    return TrainingSet(hand_list, pts, nrm, rec['hand_index'][keep], np.array([index[k] for k in keys]),
                       rec['t'][keep], rec['rot6d'][keep], rec['angles'][keep], true)


def object_cloud(object_id: str, scale: float, num_points: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Seeded surface sample of a catalog object at a scale: points, the model's estimated normals, the mesh's
    normals. Cached on disk (UNIMORPH_CACHE, else ~/.cache/unimorph_grasp_ros/clouds): the normal estimate is
    ~0.2 s per cloud, minutes for a dataset, at every start of a training run."""
    path = cloud_cache_path(object_id, scale, num_points)
    if path.is_file():
        try:
            with np.load(path) as z:
                return z['points'], z['normals'], z['surface_normals']
        except (OSError, ValueError, KeyError):
            pass  # a damaged cache entry is rebuilt below
    seed = int(hashlib.sha1(object_id.encode()).hexdigest()[:8], 16)
    p, n = sample_cloud(scaled_mesh(object_id, scale), num_points, seed)
    out = (np.asarray(p, dtype=np.float32), estimate_normals(p, orientation=INPUT_NORMALS),
           np.asarray(n, dtype=np.float32))
    try:
        write_cached_cloud(path, *out)
    except OSError:  # an unwritable cache only costs time
        pass
    return out


def cloud_cache_path(object_id: str, scale: float, num_points: int) -> Path:
    """Where object_cloud keeps (object, scale, size): also how scripts/device_train.py hands clouds to a machine
    without the meshes."""
    key = hashlib.sha1(f'{object_id}|{scale:.4f}|{num_points}|{INPUT_NORMALS}|{CLOUD_VERSION}'.encode()).hexdigest()
    return _cache_dir() / f'{key[:16]}.npz'


def write_cached_cloud(path: Path, points: np.ndarray, normals: np.ndarray, surface_normals: np.ndarray) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    with open(tmp, 'wb') as f:
        np.savez(f, points=points, normals=normals, surface_normals=surface_normals)
    os.replace(tmp, path)


CLOUD_VERSION = 1  # bump when sampling or normal estimation changes


def _cache_dir() -> Path:
    root = os.environ.get('UNIMORPH_CACHE') or os.path.join(os.path.expanduser('~'), '.cache', 'unimorph_grasp_ros')
    return Path(root) / 'clouds'
