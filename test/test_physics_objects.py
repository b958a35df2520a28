"""Objects from meshes, trimesh objects and point clouds: collision pieces, volume, mass, file formats."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh

from unimorph_grasp_ros.physics import make_object
from unimorph_grasp_ros.physics.shapes import from_cloud
from unimorph_grasp_ros.physics.shapes.from_cloud import CLOUD_SHAPES
from unimorph_grasp_ros.physics.shapes.sim_object import load_points

pytestmark = pytest.mark.unit

BOX = (0.05, 0.04, 0.06)


def _box_cloud(n: int = 3000) -> np.ndarray:
    return trimesh.sample.sample_surface(trimesh.creation.box(extents=BOX), n, seed=3)[0]


def test_box_mesh_mass_from_density_and_given_mass():
    obj = make_object(trimesh.creation.box(extents=BOX))
    vol = float(np.prod(BOX))
    assert obj.volume == pytest.approx(vol, rel=1e-6)
    np.testing.assert_allclose(obj.com, 0.0, atol=1e-9)
    assert obj.mass(500.0) == pytest.approx(500.0 * vol)
    assert obj.mass(500.0, override=0.2) == 0.2
    assert make_object(trimesh.creation.box(extents=BOX), mass=0.3).mass(500.0) == 0.3
    assert make_object(trimesh.creation.box(extents=BOX), density=1000.0).mass(500.0) == pytest.approx(1000 * vol)
    # inertia of a solid box about its centre, per unit mass
    expect = np.diag([BOX[1] ** 2 + BOX[2] ** 2, BOX[0] ** 2 + BOX[2] ** 2, BOX[0] ** 2 + BOX[1] ** 2]) / 12
    np.testing.assert_allclose(obj.inertia_per_mass, expect, rtol=1e-6, atol=1e-12)


def test_non_convex_mesh_keeps_its_gap_as_separate_pieces(tmp_path):
    a = trimesh.creation.box(extents=(0.02, 0.02, 0.02))
    b = a.copy()
    b.apply_translation((0.06, 0.0, 0.0))
    pair = trimesh.util.concatenate([a, b])
    path = tmp_path / 'pair.obj'
    pair.export(path)
    obj = make_object(path)
    assert obj.source == 'mesh' and len(obj.hulls) == 2
    assert obj.volume == pytest.approx(2 * 0.02 ** 3, rel=0.05)  # not the hull of both (2x larger)
    np.testing.assert_allclose(obj.com, (0.03, 0.0, 0.0), atol=1e-4)
    hull = make_object(path, shape='hull')
    assert len(hull.hulls) == 1 and hull.volume > 1.8 * obj.volume


def test_overlapping_pieces_are_not_counted_twice():
    a = trimesh.creation.box(extents=(0.04, 0.04, 0.04))
    b = a.copy()
    b.apply_translation((0.02, 0.0, 0.0))
    obj = make_object(trimesh.util.concatenate([a, b]))
    assert obj.volume == pytest.approx(0.06 * 0.04 * 0.04, rel=0.08)


def _covered(hulls: list[np.ndarray], pts: np.ndarray) -> float:
    from scipy.spatial import Delaunay

    inside = np.zeros(len(pts), dtype=bool)
    for h in hulls:
        inside |= Delaunay(h).find_simplex(pts) >= 0
    return float(inside.mean())


@pytest.mark.parametrize('shape', CLOUD_SHAPES)
def test_cloud_shapes_approximate_the_box(shape):
    obj = make_object(_box_cloud(), shape=shape)
    assert obj.source == 'cloud' and obj.shape == shape
    assert obj.volume == pytest.approx(float(np.prod(BOX)), rel=0.15)
    np.testing.assert_allclose(obj.com, 0.0, atol=2e-3)
    if shape != 'spheres':  # hull pieces fill the box (not a hollow shell); the sphere compound is a shell
        rng = np.random.default_rng(0)
        inner = rng.uniform(-0.45, 0.45, size=(400, 3)) * np.array(BOX)
        # what fingers touch: points 1-4 mm under the faces must be inside a piece (no seams to wedge into)
        shell = rng.uniform(-0.5, 0.5, size=(2000, 3)) * np.array(BOX)
        axis, side = rng.integers(0, 3, len(shell)), rng.choice([-1.0, 1.0], len(shell))
        depth = rng.uniform(0.001, 0.004, len(shell))
        shell[np.arange(len(shell)), axis] = side * (np.array(BOX)[axis] / 2 - depth)
        assert _covered(obj.hulls, shell) > 0.85
        assert _covered(obj.hulls, inner) > 0.7
    assert obj.extent == pytest.approx(max(BOX), rel=0.15)


def test_cloud_shape_is_deterministic():
    pts = _box_cloud()
    a, b = make_object(pts, shape='clusters'), make_object(pts, shape='clusters')
    assert a.key == b.key


def test_cluster_count_is_selectable():
    pts = _box_cloud()
    few, default = make_object(pts, shape='clusters:4'), make_object(pts, shape='clusters')
    assert 1 <= len(few.hulls) <= 4 < len(default.hulls) <= from_cloud.CLUSTERS
    assert len(make_object(pts, shape='clusters:32').hulls) > len(default.hulls)
    assert abs(few.volume - default.volume) < 1e-12  # mass comes from the cloud's cells, not the hulls
    with pytest.raises(ValueError, match='positive integer'):
        make_object(pts, shape='clusters:x')


def test_cloud_files_and_errors(tmp_path):
    pts = _box_cloud(500)
    np.save(tmp_path / 'c.npy', pts)
    np.savetxt(tmp_path / 'c.xyz', pts)
    trimesh.PointCloud(pts).export(tmp_path / 'c.ply')
    for name in ('c.npy', 'c.xyz', 'c.ply'):
        np.testing.assert_allclose(load_points(tmp_path / name), pts, atol=1e-6)
        assert make_object(tmp_path / name).source == 'cloud'
    with pytest.raises(ValueError):
        make_object(np.zeros((3, 3)))
    with pytest.raises(FileNotFoundError):
        make_object(tmp_path / 'missing.obj')
    with pytest.raises(ValueError):
        make_object(pts, shape='voxels')


def test_behind_surface_keeps_inner_cells_and_drops_outer_ones():
    """Cells the occupancy closing put in front of the surface (in a concavity) must not join a cluster hull."""
    from unimorph_grasp_ros.physics.shapes.from_cloud import behind_surface

    pts = _box_cloud()
    half = np.array(BOX) / 2
    rng = np.random.default_rng(1)
    inner = rng.uniform(-0.6, 0.6, size=(200, 3)) * half
    outer = rng.uniform(-0.6, 0.6, size=(200, 3)) * half
    outer[:, 2] = half[2] + 0.003  # 3 mm above the top face
    kept = behind_surface(pts, np.concatenate([inner, outer]), pitch=0.003)
    assert len(kept) == len(inner)
    np.testing.assert_array_equal(kept, inner)
