"""Minimal Wavefront OBJ reading and writing by object group, the unit pybullet turns into one convex hull.

pybullet collides a mesh file of a moving body as one convex hull per `o` group; trimesh merges groups on load,
so groups are read here directly.
"""

from __future__ import annotations

import numpy as np
from scipy.spatial import ConvexHull


def read_obj_groups(path: str) -> list[np.ndarray]:
    """Vertex arrays, one per `o` group (all referenced vertices of the group's faces)."""
    verts: list[list[float]] = []
    groups: list[set[int]] = [set()]
    with open(path, errors='replace') as f:
        for line in f:
            if line.startswith('v '):
                verts.append([float(x) for x in line.split()[1:4]])
            elif line.startswith('o '):
                if groups[-1]:
                    groups.append(set())
            elif line.startswith('f '):
                for tok in line.split()[1:]:
                    i = int(tok.split('/')[0])
                    groups[-1].add(i - 1 if i > 0 else len(verts) + i)
    v = np.asarray(verts, dtype=float)
    out = [v[sorted(g)] for g in groups if len(g) >= 4]
    return out or ([v] if len(v) >= 4 else [])


def write_obj_hulls(path: str, hulls: list[np.ndarray]) -> None:
    """One `o` group per convex piece, faces from the piece's hull."""
    lines, base = [], 1
    for k, verts in enumerate(hulls):
        faces = ConvexHull(verts).simplices
        lines.append(f'o part{k}')
        lines += [f'v {x:.9g} {y:.9g} {z:.9g}' for x, y, z in verts]
        lines += [f'f {a + base} {b + base} {c + base}' for a, b, c in faces]
        base += len(verts)
    with open(path, 'w') as f:
        f.write('\n'.join(lines) + '\n')
