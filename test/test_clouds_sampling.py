"""Farthest-point sampling: coverage, determinism, edge cases, and the callers that share it."""

from __future__ import annotations

import numpy as np
import pytest

from unimorph_grasp_ros.clouds.sampling import farthest_point_indices

pytestmark = pytest.mark.unit


def test_farthest_point_sampling_covers_better_than_random():
    rng = np.random.default_rng(1)
    # dense cluster plus a sparse far part: random sampling misses the far part, FPS must not
    pts = np.vstack([rng.normal(0, 0.01, (5000, 3)), rng.uniform(0.5, 0.6, (20, 3))])
    idx = farthest_point_indices(pts, 64, start=7)
    assert len(np.unique(idx)) == 64 and idx[0] == 7
    assert (pts[idx][:, 0] > 0.4).sum() >= 10
    np.testing.assert_array_equal(idx, farthest_point_indices(pts, 64, start=7))  # same input, same output


def test_each_pick_is_the_farthest_from_those_taken():
    pts = np.random.default_rng(2).uniform(size=(300, 3))
    idx = farthest_point_indices(pts, 20, start=0)
    for i in range(1, len(idx)):
        d = np.min(np.linalg.norm(pts[:, None] - pts[idx[:i]][None], axis=-1), axis=1)
        assert d[idx[i]] == d.max()


def test_asking_for_all_points_returns_every_index():
    pts = np.zeros((5, 3))
    np.testing.assert_array_equal(farthest_point_indices(pts, 5), np.arange(5))
    np.testing.assert_array_equal(farthest_point_indices(pts, 9), np.arange(5))


def test_hull_thinning_uses_the_shared_sampler():
    from unimorph_grasp_ros.physics.shapes.hulls import farthest_points

    pts = np.random.default_rng(3).normal(size=(200, 3))
    start = int(np.argmin(pts @ np.array([1.0, 1e-3, 1e-6])))
    np.testing.assert_array_equal(farthest_points(pts, 16), pts[farthest_point_indices(pts, 16, start)])
