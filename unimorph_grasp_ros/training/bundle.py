"""`unimorph-grasp train --bundle OUT.tar`: everything a training machine needs in one file, for machines without ROS,
pybullet or the object meshes (a GPU box, a cluster node): this package's code, the pure-Python libraries the
training imports, the datasets (grasps and hand URDFs) and each dataset's object clouds, and the weights to start
from. There, with torch, numpy, scipy, lxml and matplotlib installed (REQUIRES), `PYTHONPATH=site:. python -m
unimorph_grasp_ros.cli train ...` (or torchrun) trains as here; the bundle's README.txt gives the commands.

Clouds are packed as the training reads them (training/data.py `read_cloud_pack`): `--cloud-points` points per (object,
scale), fp16 coordinates (0.1 mm at 10 cm) and int8 normals (the model's estimated and the mesh's): the bundle of
the 54-hand dataset and its validation set at 1024 points, with the start weights, is 59 MB.
"""

from __future__ import annotations

import hashlib
import io
import json
import os
import shutil
import tarfile
import tempfile
from pathlib import Path

import numpy as np

from ..synthesis.dataset import hand_mesh_paths, load_records
from .data import CLOUD_PACK, object_cloud

ROOT = 'unimorph_bundle'  # the folder the tar unpacks to
#: pure-Python libraries that training imports and a machine with only REQUIRES lacks (yaml without its C part)
LIBRARIES = ('yourdfpy', 'six', 'yaml', 'pytorch_kinematics', 'arm_pytorch_utilities', 'pytorch_seed', 'trimesh',
             'tqdm')
#: compiled libraries, installed there, never copied (matplotlib: pytorch_kinematics imports it when it loads)
REQUIRES = ('torch', 'numpy', 'scipy', 'lxml', 'matplotlib')


def write_bundle(out: str | os.PathLike, datasets: list[tuple[str, str]], cloud_points: int,
                 init: str | os.PathLike | None = None, mesh_paths: tuple[str, ...] | list[str] = ()) -> Path:
    """Write the tar; `datasets`: (dataset root, split whose clouds the training reads there) pairs (the
    training data, the probe's held-out data). A dataset keeps its folder name under data/."""
    out = Path(out)
    with tempfile.TemporaryDirectory() as tmp:
        top = Path(tmp) / ROOT
        _copy_package(top / 'unimorph_grasp_ros')
        for name in LIBRARIES:
            _copy_module(name, top / 'site')
        names = []
        for root, split in datasets:
            dest = top / 'data' / Path(root).resolve().name
            if dest.exists():
                raise ValueError(f'two datasets named {dest.name}: give them different folder names')
            _copy_dataset(Path(root), dest)
            pack_clouds(Path(root), split, cloud_points, dest / CLOUD_PACK.format(points=cloud_points), mesh_paths)
            names.append(dest.name)
        if init is not None:
            shutil.copy(init, top / 'init.pt')
        (top / 'README.txt').write_text(_readme(names, cloud_points, init is not None))
        out.parent.mkdir(parents=True, exist_ok=True)
        tmp_tar = out.with_name(f'.{out.name}.{os.getpid()}.tmp')
        with tarfile.open(tmp_tar, 'w') as tar:
            tar.add(top, arcname=ROOT)
        os.replace(tmp_tar, out)
    return out


def _copy_module(name: str, site: Path) -> None:
    """A library as this environment has it: a package folder, or a one-file module."""
    path = Path(__import__(name).__file__)
    site.mkdir(parents=True, exist_ok=True)
    if path.name == '__init__.py':
        shutil.copytree(path.parent, site / name, ignore=shutil.ignore_patterns('__pycache__', '*.pyc', '*.so'))
    else:
        shutil.copy(path, site / path.name)


def _copy_package(dest: Path) -> None:
    """The package's Python files and embedded hands; no checkpoints (the run's start weights travel as init.pt)."""
    src = Path(__file__).resolve().parents[1]
    for path in sorted(src.rglob('*')):
        rel = path.relative_to(src)
        if path.is_file() and path.suffix in ('.py', '.urdf') and '__pycache__' not in rel.parts:
            (dest / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(path, dest / rel)


def _copy_dataset(root: Path, dest: Path) -> None:
    """manifest.json, hands/ and shards/ of a dataset (its own files, nothing derived). Hands made from URDF files
    with meshes are refused: their mesh folders are the user's, of any size, and stay where they are."""
    manifest = json.loads((root / 'manifest.json').read_text())
    meshed = [h for h in manifest.get('per_hand', {}) if hand_mesh_paths(root, h)]
    if meshed:
        raise ValueError(f'{root}: hands {meshed} load meshes from their own folders, which a bundle does not '
                         'carry; train where those folders are (or copy them there and pass --mesh-path)')
    dest.mkdir(parents=True)
    shutil.copy(root / 'manifest.json', dest / 'manifest.json')
    shutil.copytree(root / 'hands', dest / 'hands')
    for entry in manifest['shards']:
        (dest / entry['file']).parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(root / entry['file'], dest / entry['file'])


def pack_clouds(root: Path, split: str, points: int, path: Path, mesh_paths=()) -> int:
    """Every (object, scale) cloud of a dataset's split as the training reads it, subset to `points` (a seeded
    choice when the cloud is larger): the pack training/data.py reads instead of sampling meshes."""
    rec = load_records(root, split, None, mesh_paths=mesh_paths)
    keys = sorted({(str(o), round(float(s), 4)) for o, s in zip(rec['object_id'], rec['object_scale'])})
    pts, nrm, srf = [], [], []
    for object_id, scale in keys:
        p, n, s = object_cloud(object_id, scale, max(points, 2048))
        if len(p) != points:  # a fixed subset of the 2048-point cloud: the normals of the full cloud's estimate
            seed = int(hashlib.sha1(f'{object_id}|{scale}'.encode()).hexdigest()[:8], 16)
            sel = np.random.default_rng(seed).choice(len(p), points, replace=len(p) < points)
            p, n, s = p[sel], n[sel], s[sel]
        pts.append(p.astype(np.float16))
        nrm.append(np.round(n * 127).astype(np.int8))
        srf.append(np.round(s * 127).astype(np.int8))
    empty = np.zeros((0, points, 3))
    buf = io.BytesIO()
    np.savez_compressed(buf, object_id=np.array([k[0] for k in keys], dtype='<U24'),
                        scale=np.array([k[1] for k in keys], dtype=np.float64),
                        points=np.stack(pts) if pts else empty.astype(np.float16),
                        normals=np.stack(nrm) if nrm else empty.astype(np.int8),
                        surface_normals=np.stack(srf) if srf else empty.astype(np.int8))
    path.write_bytes(buf.getvalue())
    return len(keys)


def _readme(datasets: list[str], points: int, init: bool) -> str:
    data = f'data/{datasets[0]}'
    probe = f' --probe-data data/{datasets[1]}' if len(datasets) > 1 else ''
    start = ' --init init.pt' if init else ''
    return f"""A training bundle of unimorph_grasp_ros (`unimorph-grasp train --bundle`; docs/scale.md of the project).

Needs Python >= 3.10 with {', '.join(REQUIRES)} (`pip install scipy lxml matplotlib` beside a CUDA torch).
site/ holds the pure-Python libraries the training imports; data/ the datasets with their clouds ({points} points).

    cd {ROOT}
    export PYTHONPATH=site:.
    # one GPU
    python -m unimorph_grasp_ros.cli train --data {data}{probe} --cloud-points {points}{start} --device cuda \\
        --out runs/run --export runs/run/export.pt
    # N GPUs of this machine (each rank one GPU, NCCL); several machines: torchrun's --nnodes / --rdzv-endpoint
    torchrun --nproc-per-node N -m unimorph_grasp_ros.cli train --data {data}{probe} --cloud-points {points}{start} \\
        --device cuda --out runs/run --export runs/run/export.pt

`--resume` is implicit: the same --out continues from runs/run/last.pt. The export is a planner checkpoint.
"""
