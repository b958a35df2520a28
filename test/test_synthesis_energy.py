"""Synthesis energy: the object field is a signed distance, every term decreases when optimized, hand analysis."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh
from scipy.spatial import cKDTree

from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.synthesis import GraspEnergy, ObjectField, OptimizerConfig, hand_info
from unimorph_grasp_ros.synthesis.energy import (
    _grid_points,
    _inside_depth,
    _nearest_on_body,
    _signed_distance,
    force_closure,
)
from unimorph_grasp_ros.synthesis.optimizer import contact_groups, initial_poses

pytestmark = pytest.mark.unit

BOX = (0.08, 0.06, 0.05)


@pytest.fixture(autouse=True, scope='module')
def one_thread():
    """Small ops: one intra-op thread is faster than two on a shared 2-core machine (see OptimizerConfig)."""
    n = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(n)


def _hand(name: str):
    return load_hand(embedded_hands_dir() / f'{name}.urdf')


@pytest.fixture(scope='module')
def box_field() -> ObjectField:
    mesh = trimesh.creation.box(extents=BOX)
    pts, faces = trimesh.sample.sample_surface(mesh, 4000, seed=1)
    return ObjectField.from_cloud(pts, mesh.face_normals[faces])


def test_field_is_a_signed_distance(box_field):
    mesh = trimesh.creation.box(extents=BOX)
    rng = np.random.default_rng(0)
    x = rng.uniform(-0.07, 0.07, size=(500, 3))
    exact = -trimesh.proximity.signed_distance(mesh, x)  # trimesh: positive inside
    got = box_field.distance(torch.as_tensor(x, dtype=torch.float32)).numpy()
    near = np.abs(exact) < 0.02
    assert np.all(np.sign(got[np.abs(exact) > 0.004]) == np.sign(exact[np.abs(exact) > 0.004]))
    assert np.abs(got - exact)[near].max() < 0.004
    # far beyond the grid the distance still grows toward the object
    far = box_field.distance(torch.tensor([[0.5, 0.0, 0.0], [1.0, 0.0, 0.0]]))
    assert 0.3 < far[0] < far[1]
    n = box_field.normal(torch.tensor([[0.04, 0.0, 0.0], [0.0, 0.0, -0.025]])).numpy()
    np.testing.assert_allclose(n, [[1, 0, 0], [0, 0, -1]], atol=0.1)


def test_narrow_band_field_is_the_full_field_near_the_surface():
    """The grid is computed exactly only near the surface (the rest interpolated from half the resolution): there
    it must equal the full computation, and the far field must still be a distance (sign and size)."""
    mesh = trimesh.creation.box(extents=BOX)
    pts, faces = trimesh.sample.sample_surface(mesh, 4000, seed=1)
    nrm = mesh.face_normals[faces]
    field = ObjectField.from_cloud(pts, nrm)
    x = _grid_points(pts.min(0) - 0.04, pts.max(0) + 0.04, 64)
    tree = cKDTree(pts)
    full = _signed_distance(x, pts, nrm, tree, float(np.median(tree.query(pts, k=2)[0][:, 1])))
    got = field.sd_grid[0, 0].numpy().ravel()
    near = np.abs(full) < 0.01
    assert near.sum() > 10_000
    np.testing.assert_allclose(got[near], full[near], atol=1e-6)
    far = np.flatnonzero(np.abs(full) > 0.01)[::20]
    exact = -trimesh.proximity.signed_distance(mesh, x[far])
    assert np.mean(np.sign(got[far]) == np.sign(exact)) > 0.99
    assert np.abs(got[far] - exact).max() < 0.01
    assert torch.equal(ObjectField.from_cloud(pts, nrm, workers=-1).sd_grid, field.sd_grid)  # threads change nothing


def _descend(energy: GraspEnergy, params: list[torch.Tensor], groups: torch.Tensor, term: str, steps: int,
             lr: tuple[float, float, float] = (2e-3, 2e-2, 4e-2)) -> tuple[dict, dict]:
    """Adam on one raw term (or 'total', the weighted sum); returns every term's batch mean before and after."""
    params = [p.clone().requires_grad_() for p in params]
    opt = torch.optim.Adam([{'params': [p], 'lr': r} for p, r in zip(params, lr)])

    def means() -> dict:
        with torch.no_grad():
            terms, _ = energy.terms(*params, groups, exact=True)
            return {**{k: float(v.mean()) for k, v in terms.items()}, 'total': float(energy.total(terms).mean())}

    first = means()
    for _ in range(steps):
        opt.zero_grad()
        terms, _ = energy.terms(*params, groups)
        (energy.total(terms) if term == 'total' else terms[term]).mean().backward()
        opt.step()
    return first, means()


@pytest.fixture(scope='module')
def allegro_setup(box_field):
    info = hand_info(_hand('allegro_like'))
    cfg = OptimizerConfig()
    g = torch.Generator().manual_seed(0)
    t, R, q = initial_poses(info, box_field, 12, cfg, g)
    groups = contact_groups(info, 12, cfg, g)
    r6 = torch.cat([R[..., 0], R[..., 1]], -1)
    return info, GraspEnergy(info, box_field), [t, r6, q], groups


def test_contact_distance_term_goes_down(allegro_setup):
    info, energy, params, groups = allegro_setup
    before, after = _descend(energy, params, groups, 'dis', 30)
    assert after['dis'] < 0.5 * before['dis']


def test_full_energy_goes_down(allegro_setup):
    info, energy, params, groups = allegro_setup
    before, after = _descend(energy, params, groups, 'total', 60)
    assert after['total'] < 0.5 * before['total']
    assert after['dis'] < 0.5 * before['dis']


def test_force_closure_term():
    c = torch.zeros(3)
    # an antipodal pair of unit normal forces balances; two forces on the same side do not
    pts = torch.tensor([[[1.0, 0, 0], [-1.0, 0, 0]], [[1.0, 0, 0], [1.0, 0.1, 0]]])
    nrm = torch.nn.functional.normalize(pts, dim=-1)
    e = force_closure(pts, nrm, torch.ones(2, 2), c, 1.0)
    assert e[0] < 1e-9 and e[1] > 3.0
    # contacts sliding on a sphere: descending the term spreads three of them into balance
    ang = torch.tensor([[0.1, 0.2], [0.5, 0.1], [0.3, 0.6]], requires_grad=True)  # all on one side
    opt = torch.optim.Adam([ang], lr=0.05)
    values = []
    for _ in range(150):
        p = torch.stack([torch.cos(ang[:, 0]) * torch.cos(ang[:, 1]), torch.sin(ang[:, 0]) * torch.cos(ang[:, 1]),
                         torch.sin(ang[:, 1])], -1)[None]
        value = force_closure(p, p, torch.ones(1, 3), c, 1.0).sum()
        values.append(value.item())
        opt.zero_grad()
        value.backward()
        opt.step()
    assert values[0] > 5.0 and values[-1] < 0.05


def test_penetration_term_goes_down(allegro_setup, box_field):
    info, energy, (t, r6, q), groups = allegro_setup
    t_in = t + (box_field.center - t) * 0.5  # pull every wrist halfway into the box
    before, after = _descend(energy, [t_in, r6, q], groups, 'pen', 40)
    assert before['pen'] > 0.01
    assert after['pen'] < 0.3 * before['pen']


def test_self_penetration_gradient_pushes_bodies_apart(box_field):
    """A full fist (fingertips into the palm and each other): the term's gradient is its true slope, and points
    downhill. Checked as a finite difference along the gradient, not as a long descent: the term is piecewise (each
    point's depth is a relu behind its nearest point of another body), and from a fist Adam at the optimizer's joint
    step oscillated between 0.2x and 3x its start with either sample of hand points; 1e-3 rad down the gradient
    already crosses kinks here."""
    info = hand_info(_hand('shadow_like'))
    energy = GraspEnergy(info, box_field)  # pairs refreshed every 8 calls: the second call below reuses them
    n = 6
    close_lim = torch.where(info.closing > 0, info.upper, info.lower)
    q = close_lim.expand(n, -1).clone().requires_grad_()
    t = torch.tensor([[0.5, 0.0, 0.0]]).expand(n, 3).clone()  # far from the object: only the hand matters
    r6 = torch.tensor([[1.0, 0, 0, 0, 1, 0]]).expand(n, 6).clone()
    groups = torch.zeros(n, len(info.fingers) + 1, dtype=torch.bool)
    terms, _ = energy.terms(t, r6, q, groups)
    terms['spen'].sum().backward()
    g = q.grad / q.grad.norm(dim=1, keepdim=True)
    h = 1e-4
    with torch.no_grad():
        after, _ = energy.terms(t, r6, q - h * g, groups)
    slope = (after['spen'] - terms['spen'].detach()) / h
    predicted = -q.grad.norm(dim=1)
    assert (terms['spen'] > 0.001).all() and (predicted < -0.001).all()
    assert torch.allclose(slope, predicted, rtol=0.1), (slope, predicted)


def test_joint_limit_term_goes_down(allegro_setup):
    info, energy, (t, r6, q), groups = allegro_setup
    q_out = info.upper + 0.3 + 0.0 * q  # every joint 0.3 rad beyond its upper limit
    before, after = _descend(energy, [t, r6, q_out], groups, 'joint', 30)
    assert before['joint'] == pytest.approx(0.3 * len(info.rest), rel=1e-3)
    assert after['joint'] < 0.2 * before['joint']


@pytest.mark.parametrize('name', ['barrett_like', 'allegro_like', 'shadow_like'])
def test_hand_info_is_derived_from_geometry(name):
    hand = _hand(name)
    info = hand_info(hand)
    assert set(info.fingers) == {f for f, c in hand.mapping.fingers.items() if c}
    groups = set(info.contacts.group.tolist())
    assert groups == set(range(len(info.fingers) + 1))  # every finger and the palm have candidates
    assert 0.05 < info.object_size() < 0.25
    # closing a finger brings its contact candidates toward the grasp centre
    q0 = info.rest[None]
    q1 = (info.rest + 0.3 * (torch.where(info.closing > 0, info.upper, info.lower) - info.rest))[None]
    d = []
    for q in (q0, q1):
        c, _ = info.contacts.world(hand.kinematics.forward(info.full_joints(q)))
        fingers = info.contacts.group < len(info.fingers)
        d.append(float((c[0, fingers] - torch.as_tensor(info.grasp_center, dtype=torch.float32)).norm(dim=-1).mean()))
    assert d[1] < d[0]


def test_penetration_points_keep_the_fingers_share(shared_hand):
    """A link behind the palm gets no more points than the largest finger link, so the fingers keep their share: the
    vendor Shadow forearm is two thirds of that hand's surface (the area-shared sample gave each finger link 2-10 of
    384 points, and pybullet found those links inside the object in a third of the optimizer's proposals). Every link
    with geometry gets points; a hand whose links are not capped keeps the seeded subset of its surface sample it always
    had (the optimizer's results on it are unchanged)."""
    from unimorph_grasp_ros.morphology.geometry import link_mesh
    from unimorph_grasp_ros.synthesis.handinfo import penetration_points, penetration_weights

    hand = load_hand(shared_hand('shadow_hand'))
    names = hand.kinematics.link_names
    pts = penetration_points(hand, 384)
    counts = {n: int((pts.link_index == names.index(n)).sum()) for n in names}
    meshes = {n: link_mesh(hand.tree.model.link_map[n]) for n in names}
    area = {n: m.area for n, m in meshes.items() if m is not None and m.area > 0}
    weights = penetration_weights(hand, area)
    assert {n for n, c in counts.items() if c} == set(area) == set(weights)
    assert all(counts[n] >= 4 for n in weights) and abs(len(pts.points) - 384) <= len(weights)
    assert meshes['forearm'].area > 4 * meshes['palm'].area
    largest = max(meshes[n].area for n in weights if n not in ('forearm', 'wrist', 'palm'))
    assert weights['forearm'] == pytest.approx(largest) and counts['forearm'] <= max(counts[n] for n in weights
                                                                                      if n != 'palm')
    held = [names.index(n) for n in ('forearm', 'wrist', 'palm')]
    surf = hand.surface  # shared by area: the forearm takes most of it
    assert (~np.isin(surf.link_index, held)).mean() < 0.3 < 0.45 < (~np.isin(pts.link_index, held)).mean()


def test_penetration_points_cover_each_link_evenly():
    """The points are spread on each link (farthest-point sampling of 16x as many): the largest gap, a surface
    point's distance to the nearest penetration point of its link, is smaller than with a random subset of the same
    links and counts, which let fingertips and object edges slip between the points."""
    from unimorph_grasp_ros.synthesis.handinfo import penetration_points

    hand = _hand('allegro_like')
    pts, surf = penetration_points(hand, 384), hand.surface
    rng = np.random.default_rng(0)
    gaps_spread, gaps_random = [], []
    for link in np.unique(pts.link_index):
        dense = surf.points[surf.link_index == link]
        count = int((pts.link_index == link).sum())
        random = dense[rng.choice(len(dense), min(count, len(dense)), replace=False)]
        gaps_spread.append(cKDTree(pts.points[pts.link_index == link]).query(dense)[0].max())
        gaps_random.append(cKDTree(random).query(dense)[0].max())
    assert np.median(gaps_spread) < 0.8 * np.median(gaps_random), (np.median(gaps_spread), np.median(gaps_random))
    assert np.array_equal(pts.points, penetration_points(hand, 384).points)  # deterministic


def test_inside_depth_is_safe_beside_an_edge():
    """A point is inside a body only behind the tangent planes of all of its nearest points on that body (a convex
    link is the intersection of its half-spaces): a point beside a box's edge, in front of the side face but behind
    the top face's plane, read the top face's depth with the nearest point's plane alone (a closed gripper's jaws
    read 4 mm of self-penetration). Inside, the depth is the distance to the nearest face."""
    mesh = trimesh.creation.box(extents=(0.02, 0.02, 0.02))
    p, f = trimesh.sample.sample_surface_even(mesh, 600, seed=0)
    h = torch.as_tensor(np.asarray(p), dtype=torch.float32)[None]
    n = torch.as_tensor(mesh.face_normals[f], dtype=torch.float32)[None]
    group = torch.zeros(h.shape[1], dtype=torch.long)
    x = torch.tensor([[[0.0115, 0.0, 0.0095],  # beside the x face, under the top face's plane: outside
                       [0.0, 0.0, 0.007],  # 3 mm under the top face: inside
                       [0.008, 0.0, 0.008],  # 2 mm from two faces: inside
                       [0.0, 0.0, 0.03]]])  # beyond reach
    arg = _nearest_on_body(x, h, group)
    depth = _inside_depth(x, h, n, arg, reach=0.01)[0]
    assert depth[0] == 0.0 and depth[3] == 0.0
    assert depth[1] == pytest.approx(0.003, abs=3e-4) and depth[2] == pytest.approx(0.002, abs=3e-4)
    one = _inside_depth(x, h, n, arg[..., :1], reach=0.01)[0]  # the nearest point's plane alone misreads the edge
    assert one[0] > 0.0005


def test_optimize_starts_from_given_hands(box_field):
    """`init` replaces the random start (the diffusion planner refines its samples this way)."""
    from unimorph_grasp_ros.synthesis.optimizer import optimize

    info = hand_info(_hand('allegro_like'))
    cfg = OptimizerConfig(steps=0)
    t, R, q = initial_poses(info, box_field, 6, cfg, torch.Generator().manual_seed(3))
    same = optimize(info, box_field, 6, 0, cfg, init=(t, R, q))
    np.testing.assert_allclose(same.position, t.numpy(), atol=1e-6)
    np.testing.assert_allclose(same.rotation, R.numpy(), atol=1e-6)
    np.testing.assert_allclose(same.joints[:, info.dof_index], q.numpy(), atol=1e-6)
    refined = optimize(info, box_field, 6, 0, OptimizerConfig(steps=60, noise=0.0), init=(t, R, q))
    assert refined.energy.mean() < 0.5 * same.energy.mean()
    with pytest.raises(ValueError, match='init shapes'):
        optimize(info, box_field, 5, 0, cfg, init=(t, R, q))
