"""Hand surface points per link (paper App. B physics losses): a fixed, deterministic sample with link ids."""

from __future__ import annotations

import hashlib
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from .geometry import link_mesh
from .tree import HandTree


@dataclass
class SurfacePoints:
    """Points and outward normals in their link frames; `link_index` indexes `HandKinematics.link_names`."""

    points: np.ndarray  # (N, 3) float32
    normals: np.ndarray  # (N, 3) float32
    link_index: np.ndarray  # (N,) int64
    body_index: np.ndarray  # (N,) int64: rigid body (links fused through fixed joints)

    def world(self, link_poses: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Points and normals in the frame of `link_poses` (B, L, 4, 4) -> (B, N, 3) each."""
        T = link_poses[:, torch.as_tensor(self.link_index)]  # (B, N, 4, 4)
        p = torch.as_tensor(self.points, dtype=T.dtype)
        n = torch.as_tensor(self.normals, dtype=T.dtype)
        pts = (T[..., :3, :3] @ p[..., None]).squeeze(-1) + T[..., :3, 3]
        nrm = (T[..., :3, :3] @ n[..., None]).squeeze(-1)
        return pts, nrm


def sample_mesh_surface(mesh, count: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """Area-weighted uniform sample of a mesh surface, seeded so the same hand gives the same points."""
    rng = np.random.default_rng(seed)
    areas = np.asarray(mesh.area_faces, dtype=float)
    faces = rng.choice(len(areas), size=count, p=areas / areas.sum())
    u, v = rng.random(count), rng.random(count)
    flip = u + v > 1
    u[flip], v[flip] = 1 - u[flip], 1 - v[flip]
    tri = np.asarray(mesh.triangles)[faces]
    pts = tri[:, 0] + u[:, None] * (tri[:, 1] - tri[:, 0]) + v[:, None] * (tri[:, 2] - tri[:, 0])
    return pts, np.asarray(mesh.face_normals)[faces]


def surface_meshes(tree: HandTree, link_names: list[str]) -> dict:
    """Each link's collision (or visual) geometry as one mesh, for the links that have a surface."""
    meshes = {ln: link_mesh(tree.model.link_map[ln]) for ln in link_names}
    meshes = {k: m for k, m in meshes.items() if m is not None and m.area > 0}
    if not meshes:
        raise ValueError('hand has no collision or visual geometry to sample surface points from')
    return meshes


def sample_links(tree: HandTree, link_names: list[str], meshes: dict, counts: dict[str, int], oversample: int = 1,
                 select: Callable[[np.ndarray, int], np.ndarray] | None = None) -> SurfacePoints:
    """counts[link] area-weighted random points on each link's mesh (`surface_meshes`), seeded by the link's name;
    with `select`, `oversample` x counts[link] random points of which `select(points, count)` picks the indices
    kept (the synthesis energy spreads them by farthest-point sampling)."""
    body_of = tree.link_body
    pts, nrm, lid, bid = [], [], [], []
    for name, c in counts.items():
        c = int(c)
        if c <= 0:
            continue
        seed = int(hashlib.sha1(name.encode()).hexdigest()[:8], 16)
        p, n = sample_mesh_surface(meshes[name], c * oversample if select else c, seed)
        if select is not None:
            keep = select(p, c)
            p, n = p[keep], n[keep]
        pts.append(p)
        nrm.append(n)
        lid.append(np.full(len(p), link_names.index(name)))
        bid.append(np.full(len(p), body_of[name]))
    return SurfacePoints(np.concatenate(pts).astype(np.float32), np.concatenate(nrm).astype(np.float32),
                         np.concatenate(lid).astype(np.int64), np.concatenate(bid).astype(np.int64))


def sample_surface(tree: HandTree, link_names: list[str], total: int = 1024, min_per_link: int = 8) -> SurfacePoints:
    """`total` points over all links with geometry, shared by area with at least `min_per_link` each."""
    meshes = surface_meshes(tree, link_names)
    names = list(meshes)
    area = np.array([meshes[n].area for n in names])
    spare = max(total - min_per_link * len(names), 0)
    counts = min_per_link + np.floor(spare * area / area.sum()).astype(int)
    counts[np.argmax(area)] += total - counts.sum()  # exact total
    return sample_links(tree, link_names, meshes, dict(zip(names, counts)))


def adjacent_body_pairs(tree: HandTree) -> set[tuple[int, int]]:
    """Body pairs joined by one actuated joint: always touching, so self-collision checks skip them."""
    index = tree.link_body
    pairs = set()
    for j in tree.joints.values():
        a, b = index[j.parent_link], index[j.child_link]
        pairs.add((min(a, b), max(a, b)))
    return pairs
