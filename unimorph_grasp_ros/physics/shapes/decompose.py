"""Convex parts for a dynamic mesh object (pybullet only collides moving bodies as convex hulls).

Each connected component that is already nearly convex keeps its hull (exact and cheap: pybullet_data's random
objects are unions of convex blobs); the others go through V-HACD. V-HACD takes seconds, so results are cached on
disk by mesh content and parameters.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numpy as np
import trimesh

CONVEX_RATIO = 0.92  # component volume / hull volume above which the hull stands for the component


def cache_dir() -> Path:
    """Where decompositions are kept (UNIMORPH_CACHE, else ~/.cache/unimorph_grasp_ros)."""
    root = os.environ.get('UNIMORPH_CACHE') or os.path.join(os.path.expanduser('~'), '.cache', 'unimorph_grasp_ros')
    return Path(root) / 'vhacd'


def _vhacd(mesh: trimesh.Trimesh, max_hulls: int, resolution: int) -> list[np.ndarray]:
    import vhacdx

    key = hashlib.sha1(np.ascontiguousarray(mesh.vertices, dtype=np.float64).tobytes()
                       + np.ascontiguousarray(mesh.faces, dtype=np.int64).tobytes()
                       + f'{max_hulls}-{resolution}'.encode()).hexdigest()
    path = cache_dir() / f'{key}.npz'
    if path.is_file():
        with np.load(path) as data:
            return [data[k] for k in sorted(data.files, key=lambda s: int(s[1:]))]
    parts = vhacdx.compute_vhacd(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces, dtype=np.uint32),
                                 maxConvexHulls=max_hulls, resolution=resolution, asyncACD=False,
                                 maxNumVerticesPerCH=64)
    out = [np.asarray(v, dtype=np.float64) for v, _ in parts if len(v) >= 4]
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(f'.{os.getpid()}.tmp.npz')
        np.savez(tmp, **{f'p{i}': v for i, v in enumerate(out)})
        os.replace(tmp, path)
    except OSError:
        pass  # a read-only cache only costs time
    return out


def convex_parts(mesh: trimesh.Trimesh, max_hulls: int = 16, resolution: int = 100_000,
                 convex_ratio: float = CONVEX_RATIO) -> list[np.ndarray]:
    """Vertex arrays of convex pieces whose union approximates `mesh` (object frame).

    Vertices are merged by position first: exporters often write a vertex once per face (a box as 24 vertices and
    12 triangles, for per-face normals or texture seams), which would split the mesh into flat, unconnected faces."""
    parts: list[np.ndarray] = []
    mesh = merged(mesh)
    components = mesh.split(only_watertight=False) if len(mesh.faces) else []
    for comp in components or [mesh]:
        if len(comp.vertices) < 4:
            continue
        try:
            hull = comp.convex_hull
        except Exception:  # qhull fails on flat pieces: nothing solid to collide with
            continue
        if hull.volume <= 0:
            continue
        if comp.is_watertight and abs(comp.volume) / hull.volume >= convex_ratio:
            parts.append(np.asarray(hull.vertices, dtype=np.float64))
        else:
            parts += _vhacd(comp, max_hulls, resolution)
    if not parts:
        raise ValueError('mesh has no solid part to build a collision shape from')
    return parts


def merged(mesh: trimesh.Trimesh) -> trimesh.Trimesh:
    """A copy whose coincident vertices are one vertex (whatever their normals or texture coordinates)."""
    out = trimesh.Trimesh(np.asarray(mesh.vertices, dtype=np.float64), np.asarray(mesh.faces), process=False)
    out.merge_vertices(merge_tex=True, merge_norm=True)
    out.remove_unreferenced_vertices()
    return out
