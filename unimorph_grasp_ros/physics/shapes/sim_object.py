"""Objects to grasp, from a mesh file, a trimesh, or a point cloud, as the collision pieces pybullet will simulate.

The object's frame is the frame of its mesh or cloud (no re-centring), so grasp poses given in that frame stay valid.
Mass comes from density x volume unless given: the volume of the mesh's collision pieces, or for a cloud the volume
its filled occupancy grid encloses.
"""

from __future__ import annotations

import os
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import trimesh

from . import from_cloud
from .decompose import convex_parts
from .mass import cell_mass_properties, mass_properties

MESH_SHAPES = ('convex_parts', 'hull')
DEFAULT_CLOUD_SHAPE = 'clusters'
CLOUD_SUFFIXES = ('.npy', '.npz', '.xyz', '.pts', '.txt', '.csv', '.pcd')


@dataclass
class SimObject:
    """A rigid object as simulated: convex hull pieces and/or spheres (object frame), volume, COM, inertia."""

    hulls: list[np.ndarray]  # vertex arrays, one convex piece each
    spheres: np.ndarray  # (S, 4) centre + radius; may be empty
    volume: float  # m^3, of the union of the pieces
    com: np.ndarray  # (3,)
    inertia_per_mass: np.ndarray  # (3, 3) about the COM, m^2
    given_mass: float | None  # from make_object(mass=...) or (density=...); else the verifier's density applies
    source: str  # 'mesh', 'trimesh' or 'cloud'
    shape: str  # which collision shape was built (see from_cloud.CLOUD_SHAPES / MESH_SHAPES)
    name: str = 'object'
    surface: trimesh.Trimesh | None = field(default=None, repr=False)  # for rendering; not sent to workers
    points: np.ndarray | None = field(default=None, repr=False)  # the input cloud, if any
    # the surface the object stands on (a, b, c, d; normal toward free space), a static body of the scene: hands
    # that start below it are refused, and it stops fingers (not the object: the force test stays a grasp test)
    support_plane: np.ndarray | None = None

    @cached_property
    def key(self) -> str:
        """Fingerprint of what the simulation sees (shape, volume, given mass): worlds cache shapes by it."""
        import hashlib

        h = hashlib.sha1()
        for a in (*self.hulls, self.spheres, self.com):
            h.update(np.ascontiguousarray(a, dtype=np.float64).tobytes())
        h.update(repr((self.volume, self.given_mass)).encode())
        if self.support_plane is not None:
            h.update(np.ascontiguousarray(self.support_plane, dtype=np.float64).tobytes())
        return h.hexdigest()

    def on_plane(self, plane) -> SimObject:
        """This object standing on the support plane `plane` (a, b, c, d, normal toward free space; None: none)."""
        import dataclasses

        coef = None if plane is None else np.asarray(plane, dtype=float).reshape(4)
        if coef is not None:
            coef = coef / max(float(np.linalg.norm(coef[:3])), 1e-12)
        return dataclasses.replace(self, support_plane=coef)

    def mass(self, density: float = 500.0, override: float | None = None) -> float:
        """kg: `override`, else the mass given at construction, else density x volume."""
        if override is not None:
            return float(override)
        return self.given_mass if self.given_mass is not None else density * self.volume

    @property
    def extent(self) -> float:
        pts = np.concatenate(self.hulls + ([self.spheres[:, :3]] if len(self.spheres) else []))
        return float(np.max(np.ptp(pts, axis=0)))

    def for_worker(self) -> SimObject:
        """A copy without the render-only fields, cheap to pickle to a worker process."""
        return SimObject(self.hulls, self.spheres, self.volume, self.com, self.inertia_per_mass, self.given_mass,
                         self.source, self.shape, self.name, support_plane=self.support_plane)

    def display_mesh(self) -> trimesh.Trimesh:
        """Surface for pictures: the given mesh, else the union of the collision pieces."""
        if self.surface is not None:
            return self.surface
        meshes = [trimesh.Trimesh(h).convex_hull for h in self.hulls]
        for c, r in self.spheres:
            s = trimesh.creation.icosphere(subdivisions=1, radius=r)
            s.apply_translation(c)
            meshes.append(s)
        return trimesh.util.concatenate(meshes)


def _finish(hulls: list[np.ndarray], spheres: np.ndarray | None, source: str, shape: str, name: str,
            mass: float | None, density: float | None, surface=None, points=None, props=None) -> SimObject:
    spheres = np.zeros((0, 4)) if spheres is None else np.asarray(spheres, dtype=float)
    hulls = [h for h in hulls if _solid_piece(h)]  # qhull rejects flat pieces, and they hold nothing
    if not hulls and not len(spheres):
        raise ValueError(f'{name}: no solid collision piece could be built')
    props = props or mass_properties(hulls, spheres)
    if not props.volume > 0:
        raise ValueError('object collision shape has no volume')
    given = float(mass) if mass is not None else (density * props.volume if density is not None else None)
    if given is not None and not given > 0:
        raise ValueError(f'object mass must be positive (got {given})')
    return SimObject(hulls, spheres, props.volume, props.com, props.inertia_per_mass, given, source, shape, name,
                     surface, points)


def _solid_piece(verts: np.ndarray) -> bool:
    from scipy.spatial import ConvexHull

    try:
        return len(verts) >= 4 and ConvexHull(verts).volume > 1e-12
    except Exception:  # QhullError on flat or degenerate sets
        return False


def load_points(path: str | os.PathLike) -> np.ndarray:
    """Read an (N, 3) cloud from .npy/.npz (first array), whitespace/CSV text, or a .ply/.pcd point cloud."""
    p = Path(path)
    suffix = p.suffix.lower()
    if suffix == '.npy':
        return np.load(p).reshape(-1, 3)
    if suffix == '.npz':
        with np.load(p) as data:
            return np.asarray(data[data.files[0]]).reshape(-1, 3)
    if suffix in ('.xyz', '.pts', '.txt', '.csv'):
        return np.loadtxt(p, delimiter=',' if suffix == '.csv' else None, ndmin=2)[:, :3]
    loaded = trimesh.load(p)
    if isinstance(loaded, trimesh.PointCloud):
        return np.asarray(loaded.vertices)
    raise ValueError(f'{p} is not a point cloud')


def is_cloud_file(path: str | os.PathLike) -> bool:
    p = Path(path)
    if p.suffix.lower() in CLOUD_SUFFIXES:
        return True
    if p.suffix.lower() == '.ply':
        return isinstance(trimesh.load(p), trimesh.PointCloud)
    return False


def object_from_mesh(mesh: trimesh.Trimesh, source: str = 'trimesh', shape: str = 'convex_parts',
                     mass: float | None = None, density: float | None = None, name: str = 'object',
                     max_hulls: int = 16, parts: list[trimesh.Trimesh] | None = None) -> SimObject:
    """`parts`: the mesh's parts as its file holds them (multi-part OBJ): each is decomposed on its own, so parts
    that touch are not merged into one non-convex piece."""
    if shape not in MESH_SHAPES:
        raise ValueError(f'unknown mesh collision shape {shape!r}; choose one of {MESH_SHAPES}')
    if shape == 'convex_parts':
        hulls = [h for part in (parts or [mesh]) for h in convex_parts(part, max_hulls=max_hulls)]
    else:
        hulls = [np.asarray(mesh.convex_hull.vertices, dtype=float)]
    return _finish(hulls, None, source, shape, name, mass, density, surface=mesh)


def object_from_points(points: np.ndarray, shape: str = DEFAULT_CLOUD_SHAPE, mass: float | None = None,
                       density: float | None = None, name: str = 'cloud') -> SimObject:
    pts = from_cloud.clean_points(points)
    if shape == 'hull':
        hulls, spheres = from_cloud.hull_shape(pts), None
    elif shape == 'clusters' or shape.startswith('clusters:'):  # 'clusters:K' sets the cluster count
        k = shape.partition(':')[2]
        if k and not (k.isdigit() and int(k) > 0):
            raise ValueError(f'cloud shape {shape!r}: the cluster count after ":" must be a positive integer')
        hulls, spheres = from_cloud.cluster_shape(pts, **({'k': int(k)} if k else {})), None
    elif shape == 'reconstruct':
        hulls, spheres = from_cloud.reconstruct_shape(pts), None
    elif shape == 'spheres':
        hulls, spheres = [], from_cloud.sphere_shape(pts)
    else:
        raise ValueError(f'unknown point-cloud collision shape {shape!r}; choose one of {from_cloud.CLOUD_SHAPES}')
    # mass from the volume the cloud encloses, the same for every collision shape (a sphere shell has none)
    props = cell_mass_properties(*from_cloud.solid_cells(pts))
    return _finish(hulls, spheres, 'cloud', shape, name, mass, density, points=pts, props=props)


def make_object(source: str | os.PathLike | trimesh.Trimesh | np.ndarray, shape: str | None = None,
                mass: float | None = None, density: float | None = None, scale: float = 1.0,
                name: str | None = None) -> SimObject:
    """Object from a mesh path, a point-cloud path, a trimesh.Trimesh, or an (N, 3) array of points.

    mass (kg) or density (kg/m^3) fix the mass; without either the verifier's density applies (500 by default).
    shape: collision shape; for meshes 'convex_parts' (default) or 'hull', for clouds one of
    from_cloud.CLOUD_SHAPES (default DEFAULT_CLOUD_SHAPE). scale multiplies coordinates (e.g. 0.001 for mm).
    """
    if isinstance(source, trimesh.Trimesh):
        mesh = source.copy()
        if scale != 1.0:
            mesh.apply_scale(scale)
        return object_from_mesh(mesh, 'trimesh', shape or 'convex_parts', mass, density, name or 'object')
    if isinstance(source, np.ndarray):
        return object_from_points(source * scale, shape or DEFAULT_CLOUD_SHAPE, mass, density, name or 'cloud')
    path = Path(source)
    if not path.is_file():
        raise FileNotFoundError(f'object file {path} does not exist')
    if is_cloud_file(path):
        return object_from_points(load_points(path) * scale, shape or DEFAULT_CLOUD_SHAPE, mass, density,
                                  name or path.stem)
    parts = load_mesh_parts(path)
    if scale != 1.0:
        for part in parts:
            part.apply_scale(scale)
    mesh = parts[0] if len(parts) == 1 else trimesh.util.concatenate(parts)
    return object_from_mesh(mesh, 'mesh', shape or 'convex_parts', mass, density, name or path.stem,
                            parts=parts if len(parts) > 1 else None)


def load_mesh_parts(path: str | os.PathLike) -> list[trimesh.Trimesh]:
    """The triangle meshes of a mesh file, one per object (`o`) of an OBJ file or node of a COLLADA (.dae) scene,
    as a convex decomposition exports its parts; ValueError if it holds no triangles."""
    p = Path(path)
    kw = {'split_object': True, 'group_material': False} if p.suffix.lower() == '.obj' else {}
    loaded = trimesh.load(p, **kw)
    if isinstance(loaded, trimesh.Scene):
        parts = [g for g in loaded.dump(concatenate=False) if isinstance(g, trimesh.Trimesh) and len(g.faces)]
    else:
        parts = [loaded] if isinstance(loaded, trimesh.Trimesh) and len(loaded.faces) else []
    if not parts:
        raise ValueError(f'{p} holds no triangle mesh')
    return parts
