"""Collision geometry of each link as trimesh meshes in the link frame (box, cylinder, sphere, mesh)."""

from __future__ import annotations

import os
from functools import lru_cache

import numpy as np
import trimesh
import yourdfpy

from .errors import MeshNotFoundError, MeshTooLargeError

# Size guards for hand meshes (a robot_description names them, so they come from outside): vendor hand meshes hold
# 1-50 k triangles per link; surface sampling, mapping and the verifier's hull simplification grow with the count.
MAX_MESH_BYTES = 64 * 1024 * 1024
MAX_MESH_TRIANGLES = 500_000


@lru_cache(maxsize=256)
def _load_mesh_file(path: str) -> trimesh.Trimesh:
    try:
        size = os.path.getsize(path)
    except OSError as exc:
        raise MeshNotFoundError(f'mesh file {path!r} could not be read: {exc}') from exc
    if size > MAX_MESH_BYTES:
        raise MeshTooLargeError(f'mesh file {path!r} is {size} bytes; at most {MAX_MESH_BYTES} are accepted '
                                '(decimate it for collision)')
    try:
        mesh = trimesh.load(path, force='mesh', process=False)
    except Exception as exc:  # trimesh raises many types on unreadable files
        raise MeshNotFoundError(f'mesh file {path!r} could not be read: {exc}') from exc
    if not isinstance(mesh, trimesh.Trimesh) or len(mesh.faces) == 0:
        raise MeshNotFoundError(f'mesh file {path!r} holds no triangles')
    if len(mesh.faces) > MAX_MESH_TRIANGLES:
        raise MeshTooLargeError(f'mesh file {path!r} has {len(mesh.faces)} triangles; at most '
                                f'{MAX_MESH_TRIANGLES} are accepted (decimate it for collision)')
    if not np.isfinite(mesh.vertices).all():
        raise MeshNotFoundError(f'mesh file {path!r} has non-finite vertices')
    return mesh


def geometry_mesh(geometry: yourdfpy.Geometry) -> trimesh.Trimesh | None:
    """One URDF <geometry> as a mesh in its own frame (None for an empty element)."""
    if geometry.box is not None:
        return trimesh.creation.box(extents=np.asarray(geometry.box.size, dtype=float))
    if geometry.cylinder is not None:
        return trimesh.creation.cylinder(radius=geometry.cylinder.radius, height=geometry.cylinder.length, sections=24)
    if geometry.sphere is not None:
        return trimesh.creation.icosphere(subdivisions=2, radius=geometry.sphere.radius)
    if geometry.mesh is not None:
        mesh = _load_mesh_file(geometry.mesh.filename).copy()
        scale = geometry.mesh.scale
        if scale is not None:
            mesh.apply_scale(np.broadcast_to(np.asarray(scale, dtype=float), (3,)))
        return mesh
    return None


def link_meshes(link: yourdfpy.Link, use_visual_fallback: bool = True) -> list[trimesh.Trimesh]:
    """Collision shapes of a link in the link frame; visual shapes if it has no collision element."""
    elements = list(link.collisions) or (list(link.visuals) if use_visual_fallback else [])
    out = []
    for el in elements:
        mesh = geometry_mesh(el.geometry)
        if mesh is None:
            continue
        if el.origin is not None:
            mesh.apply_transform(np.asarray(el.origin, dtype=float))
        out.append(mesh)
    return out


def link_mesh(link: yourdfpy.Link) -> trimesh.Trimesh | None:
    """All shapes of a link merged into one mesh (None when the link has no geometry)."""
    meshes = link_meshes(link)
    if not meshes:
        return None
    return meshes[0] if len(meshes) == 1 else trimesh.util.concatenate(meshes)
