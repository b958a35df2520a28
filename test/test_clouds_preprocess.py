"""Cloud preprocessing (library side, no ROS): invalid points, crop box, table removal, voxel grid, budget."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.clouds.preprocess import (
    CloudConfig,
    InvalidCloudError,
    crop_box,
    finite_points,
    limit_points,
    preprocess,
    remove_table,
    voxel_downsample,
)

pytestmark = pytest.mark.unit


def sphere(n: int, radius: float, center, rng) -> np.ndarray:
    v = rng.normal(size=(n, 3))
    return center + radius * v / np.linalg.norm(v, axis=1, keepdims=True)


def table_scene(rng, tilt: Rotation | None = None, offset=(0.0, 0.0, 0.0)):
    """A 0.6 m square table at z=0 (1 mm noise) with a 4 cm sphere resting on it; optionally rotated/moved."""
    table = np.column_stack([rng.uniform(-0.3, 0.3, (6000, 2)), rng.normal(0, 0.001, 6000)])
    obj = sphere(1500, 0.04, np.array([0.05, -0.02, 0.0415]), rng)
    R = tilt.as_matrix() if tilt is not None else np.eye(3)
    t = np.asarray(offset)
    return table @ R.T + t, obj @ R.T + t


def test_finite_points_drops_any_bad_coordinate():
    pts = np.array([[0, 0, 0], [np.nan, 0, 0], [0, np.inf, 0], [0, 0, -np.inf], [1, 2, 3]], dtype=float)
    np.testing.assert_array_equal(finite_points(pts), [[0, 0, 0], [1, 2, 3]])


def test_crop_box_is_inclusive_and_accepts_infinite_bounds():
    pts = np.array([[0, 0, 0], [1, 1, 1], [2, 0, 0], [-5, 0, 0.5]], dtype=float)
    np.testing.assert_array_equal(crop_box(pts, [0, 0, 0], [1, 1, 1]), pts[:2])
    np.testing.assert_array_equal(crop_box(pts, [-np.inf] * 3, [np.inf, np.inf, 0.6]), pts[[0, 2, 3]])


def test_voxel_downsample_one_centroid_per_cell():
    rng = np.random.default_rng(0)
    cells = rng.integers(0, 20, size=(50, 3))
    cells = np.unique(cells, axis=0)
    pts = np.repeat(cells * 0.01 + 0.005, 7, axis=0) + rng.uniform(-0.004, 0.004, (len(cells) * 7, 3))
    out = voxel_downsample(pts, 0.01)
    assert out.shape == (len(cells), 3)
    keys = np.floor(pts / 0.01).astype(int)
    for c in out:
        k = np.floor(c / 0.01).astype(int)
        members = pts[(keys == k).all(axis=1)]
        np.testing.assert_allclose(c, members.mean(axis=0), atol=1e-12)
    assert voxel_downsample(pts, 0.0) is pts


def test_limit_points_budget():
    rng = np.random.default_rng(2)
    pts = rng.normal(size=(20000, 3))
    out = limit_points(pts, 2048, rng)
    assert out.shape == (2048, 3)
    assert limit_points(pts[:100], 2048, rng).shape == (100, 3)
    # every output point is an input point
    assert np.isin(out.view([('', float)] * 3), pts.view([('', float)] * 3)).all()


@pytest.mark.parametrize('seed', [0, 1, 2])
def test_table_removal_keeps_the_object_on_tilted_tables(seed):
    rng = np.random.default_rng(seed)
    tilt = Rotation.from_rotvec(rng.normal(size=3) * 0.6)
    table, obj = table_scene(rng, tilt, offset=rng.normal(size=3))
    pts = np.vstack([table, obj])
    kept, plane = remove_table(pts, 0.01, 0.2, np.random.default_rng(seed))
    assert plane is not None
    normal = tilt.apply([0, 0, 1.0])
    assert abs(abs(plane[:3] @ normal) - 1) < 1e-3  # found the table's plane
    assert plane[:3] @ normal > 0  # oriented towards the object
    heights = (kept - rng.normal(size=3) * 0) @ normal
    table_heights = table @ normal
    assert (heights > table_heights.mean() + 0.005).all()  # nothing of the table survives
    # the object survives except its lowest cap within 1 cm of the table
    obj_heights = obj @ normal - table_heights.mean()
    assert len(kept) >= (obj_heights > 0.011).sum()
    assert len(kept) <= len(obj)


def test_table_removal_leaves_an_object_only_cloud_alone():
    rng = np.random.default_rng(3)
    obj = sphere(2000, 0.04, np.zeros(3), rng)
    kept, plane = remove_table(obj, 0.01, 0.2, rng)
    assert plane is None and kept is obj


def test_table_removal_keeps_a_segmented_box_whole():
    """A box's flat bottom face holds > 20 % of its points and has everything on one side, but is no table."""
    import trimesh

    box = trimesh.creation.box(extents=(0.08, 0.06, 0.04))
    pts = np.asarray(trimesh.sample.sample_surface_even(box, 3000, seed=0)[0])
    kept, plane = remove_table(pts, 0.005, 0.2, np.random.default_rng(0))
    assert plane is None and len(kept) == len(pts)


def test_preprocess_pipeline_and_stats():
    rng = np.random.default_rng(4)
    table, obj = table_scene(rng)
    far = rng.uniform(2, 3, (500, 3))  # background outside the crop box
    nan = np.full((300, 3), np.nan)
    pts = np.vstack([table, obj, far, nan])
    cfg = CloudConfig(crop_min=(-0.5, -0.5, -0.5), crop_max=(0.5, 0.5, 0.5), remove_table=True, voxel_size=0.003,
                      max_points=512)
    res = preprocess(pts, cfg, seed=0)
    s = res.stats
    assert s['input'] == len(pts) and s['finite'] == len(pts) - 300
    assert s['cropped'] == len(table) + len(obj)
    assert s['after_table'] <= len(obj) and s['output'] == 512
    assert res.points.shape == (512, 3) and np.isfinite(res.points).all()
    assert (res.points[:, 2] > 0.005).all()
    np.testing.assert_array_equal(res.points, preprocess(pts, cfg, seed=0).points)  # deterministic


@pytest.mark.parametrize('pts, why', [
    (np.zeros((0, 3)), 'no finite point'),
    (np.full((100, 3), np.nan), 'no finite point'),
    (np.array([[np.inf, 0, 0]] * 50), 'no finite point'),
    (np.ones((10, 3)), 'usable points'),
    (np.full((500, 3), 9.0), 'usable points'),  # all cropped away
])
def test_preprocess_rejects_unusable_clouds(pts, why):
    cfg = CloudConfig(crop_min=(-1, -1, -1), crop_max=(1, 1, 1), min_points=32)
    with pytest.raises(InvalidCloudError, match=why):
        preprocess(pts, cfg)
