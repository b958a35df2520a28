"""Normals estimated from a bare cloud match the true outward normals of simple shapes."""

import numpy as np
import pytest
import trimesh

from unimorph_grasp_ros.clouds.normals import estimate_normals

pytestmark = pytest.mark.unit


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


def test_visibility_orientation_fixes_what_the_centroid_rule_gets_wrong():
    """An L-shaped object: on the inner faces of the bend the surface faces the centroid's side, so the centroid
    rule flips those normals inward; the visibility rule keeps them outward."""
    import pytest
    import trimesh

    from unimorph_grasp_ros.clouds.normals import estimate_normals
    a = trimesh.creation.box(extents=(0.10, 0.02, 0.03))
    b = trimesh.creation.box(extents=(0.02, 0.10, 0.03))
    a.apply_translation((0.04, -0.04, 0.0))
    mesh = trimesh.boolean.union([a, b], engine='manifold')
    pts, faces = trimesh.sample.sample_surface(mesh, 3000, seed=1)
    true = mesh.face_normals[faces]
    agree = {o: float((np.einsum('ij,ij->i', estimate_normals(pts, orientation=o), true) > 0).mean())
             for o in ('centroid', 'visibility')}
    assert agree['visibility'] > 0.95 and agree['visibility'] > agree['centroid'] + 0.1, agree  # 0.97 vs 0.77
    with pytest.raises(ValueError, match='orientation'):
        estimate_normals(pts, orientation='nope')
