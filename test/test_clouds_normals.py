"""Normals estimated from a bare cloud match the true outward normals of simple shapes."""

import numpy as np
import trimesh

from unimorph_grasp_ros.clouds.normals import estimate_normals


def test_sphere_and_box_normals_point_outward():
    rng = np.random.default_rng(0)
    p = rng.normal(size=(2000, 3))
    p = 0.04 * p / np.linalg.norm(p, axis=1, keepdims=True)
    n = estimate_normals(p)
    assert np.mean(np.einsum('ni,ni->n', n, p / 0.04)) > 0.99
    box = trimesh.creation.box(extents=(0.06, 0.04, 0.1))
    pts, faces = trimesh.sample.sample_surface(box, 3000, seed=1)
    n = estimate_normals(pts)
    agree = np.einsum('ni,ni->n', n, box.face_normals[faces])
    assert np.mean(agree > 0.9) > 0.85  # points within a neighbourhood of an edge blur
