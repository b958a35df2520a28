"""Grasp energy (DFC / DexGraspNet family), batched and differentiable through pytorch-kinematics FK.

E = w_dis E_dis + w_fc E_fc + w_pen E_pen + w_spen E_spen + w_joint E_joint, per candidate:
- E_dis: for each finger that must touch, the distance from its closest inner-surface contact candidate to the
  object surface (and the palm's, when the candidate asks for a palm contact);
- E_fc: squared norm of the net wrench of unit normal forces at those contacts (DFC's relaxed force closure);
- E_pen: depth of hand surface points inside the object plus depth of object points inside the hand;
- E_spen: depth of hand points inside non-adjacent bodies of the same hand;
- E_joint: distance outside the joint limits;
- with a scene (`SceneTerms`): E_plane, depth of hand points below a clearance over the support plane, and E_cone,
  how far the palm's approach axis leaves the approach cone (1 - cos beyond the cone's edge).
The object is an `ObjectField`: a signed-distance grid built from points with outward normals (what the node has),
sampled trilinearly so that every query is O(1) and smooth, instead of a cdist against the whole cloud.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
import torch.nn.functional as F
from scipy.ndimage import map_coordinates
from scipy.spatial import cKDTree

from ..morphology.rotations import rot6d_to_matrix
from .handinfo import HandInfo


class ObjectField:
    """Signed distance (positive outside) and outward normal of an object on a regular grid."""

    def __init__(self, grid: torch.Tensor, lo: np.ndarray, hi: np.ndarray, points: np.ndarray, normals: np.ndarray):
        self.sd_grid = grid[:, :1].contiguous()  # (1, 1, Z, Y, X)
        self.n_grid = grid[:, 1:].contiguous()  # (1, 3, Z, Y, X): unit gradient of the distance
        self.lo = torch.as_tensor(lo, dtype=torch.float32)
        self.hi = torch.as_tensor(hi, dtype=torch.float32)
        self.points = torch.as_tensor(points, dtype=torch.float32)
        self.normals = torch.as_tensor(normals, dtype=torch.float32)
        self.center = self.points.mean(0)
        self.radius = float((self.points - self.center).norm(dim=1).max())

    @classmethod
    def from_cloud(cls, points: np.ndarray, normals: np.ndarray, resolution: int = 64,
                   margin: float = 0.04, workers: int = 1) -> ObjectField:
        """Grid over the cloud's box plus `margin`; sign from normal votes of the 8 nearest points. `workers`:
        threads of the kNN queries (-1 = every core: the node builds the field while nothing else runs).

        Narrow band: the field is computed exactly on a grid of half the resolution, interpolated, and computed
        exactly again wherever the interpolated distance is within two coarse cells of the surface. Far from the
        surface the distance is smooth, so interpolating it changes nothing the energy sees; it cuts the kNN
        queries (the build's whole cost: 1 s of a 2048-point request, per new cloud) 4-5x. Measured on 6 test
        objects: identical within 1 cm of the surface, and fewer wrong signs than the full grid (docs/synthesis.md)."""
        points = np.asarray(points, dtype=np.float64)
        normals = np.asarray(normals, dtype=np.float64)
        normals = normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
        lo, hi = points.min(0) - margin, points.max(0) + margin
        tree = cKDTree(points)
        spacing = float(np.median(tree.query(points, k=2)[0][:, 1]))
        x = _grid_points(lo, hi, resolution)
        coarse = (resolution + 1) // 2
        if coarse < 8:
            sd = _signed_distance(x, points, normals, tree, spacing, workers)
        else:
            sd_coarse = _signed_distance(_grid_points(lo, hi, coarse), points, normals, tree, spacing, workers)
            f = np.arange(resolution) * (coarse - 1) / (resolution - 1)
            sd = map_coordinates(sd_coarse.reshape((coarse,) * 3), np.meshgrid(f, f, f, indexing='ij'),
                                 order=1).ravel()
            band = np.abs(sd) < 2.0 * np.linalg.norm((hi - lo) / (coarse - 1)) + 4.0 * max(spacing, 1e-4)
            sd[band] = _signed_distance(x[band], points, normals, tree, spacing, workers)
        sd = sd.reshape((resolution,) * 3)
        cell = (hi - lo) / (resolution - 1)
        gz, gy, gx = np.gradient(sd, cell[2], cell[1], cell[0])
        g = np.stack([gx, gy, gz], 0)
        g = g / np.maximum(np.linalg.norm(g, axis=0, keepdims=True), 1e-9)
        grid = torch.as_tensor(np.concatenate([sd[None], g], 0)[None], dtype=torch.float32)
        return cls(grid, lo, hi, points, normals)

    def _sample(self, grid: torch.Tensor, flat: torch.Tensor) -> torch.Tensor:
        clamped = torch.maximum(torch.minimum(flat, self.hi), self.lo)
        g = 2 * (clamped - self.lo) / (self.hi - self.lo) - 1
        out = F.grid_sample(grid, g.view(1, -1, 1, 1, 3), mode='bilinear', align_corners=True)
        return out.view(grid.shape[1], -1), flat - clamped

    def distance(self, x: torch.Tensor) -> torch.Tensor:
        """Signed distance (...,) at points x (..., 3), differentiable; beyond the grid it grows with the
        distance to the grid, so far points are still pulled in."""
        out, off = self._sample(self.sd_grid, x.reshape(-1, 3))
        return (out[0] + off.norm(dim=-1)).view(x.shape[:-1])

    def normal(self, x: torch.Tensor) -> torch.Tensor:
        """Unit outward normal (..., 3) at points x, without gradient (the force-closure term treats the
        normal at a contact as a direction, as DFC does)."""
        with torch.no_grad():
            out, _ = self._sample(self.n_grid, x.reshape(-1, 3))
            return F.normalize(out.T, dim=-1).view(x.shape)


def _grid_points(lo: np.ndarray, hi: np.ndarray, resolution: int) -> np.ndarray:
    """(resolution^3, 3) grid points, z slowest and x fastest (the layout grid_sample reads)."""
    axes = [np.linspace(lo[i], hi[i], resolution) for i in range(3)]
    zz, yy, xx = np.meshgrid(axes[2], axes[1], axes[0], indexing='ij')
    return np.stack([xx, yy, zz], -1).reshape(-1, 3)


def _signed_distance(x: np.ndarray, points: np.ndarray, normals: np.ndarray, tree: cKDTree,
                     spacing: float, workers: int = 1) -> np.ndarray:
    """Signed distance at x (n, 3): near the cloud the distance-weighted distance to the tangent planes of the 8
    nearest points, blending into the distance to the nearest point beyond two point spacings; the sign is the
    planes' vote."""
    d, idx = tree.query(x, k=8, workers=workers)
    plane = np.einsum('nkj,nkj->nk', x[:, None] - points[idx], normals[idx])
    w = 1.0 / (d ** 2 + spacing ** 2)
    s = (w * plane).sum(1) / w.sum(1)
    h = 2.0 * max(spacing, 1e-4)
    blend = np.clip((d[:, 0] - h) / h, 0.0, 1.0)
    return np.sign(s) * ((1 - blend) * np.abs(s) + blend * d[:, 0])


@dataclass
class EnergyWeights:
    dis: float = 100.0
    fc: float = 1.0
    pen: float = 300.0
    spen: float = 100.0
    joint: float = 10.0
    pen_margin: float = 0.0035  # m of clearance asked of hand points (see `penetration`; chosen in docs/synthesis.md)


TERMS = ('dis', 'fc', 'pen', 'spen', 'joint')
SCENE_TERMS = ('plane', 'cone')
NEIGHBOURS = 4  # surface points whose tangent planes decide whether a point is inside their body


@dataclass(frozen=True)
class SceneTerms:
    """The scene around the object in the object's frame: support plane (unit normal toward free space, offset) and
    approach cone (unit axis the palm's approach axis should follow, cosine of the half angle); None = absent."""

    plane_normal: np.ndarray | None = None
    plane_offset: float = 0.0
    plane_margin: float = 0.005  # m of clearance asked of hand points over the plane
    cone_axis: np.ndarray | None = None
    cone_cos: float = -1.0
    w_plane: float = 300.0
    w_cone: float = 30.0


@dataclass
class HandState:
    """World-frame quantities of a batch of hand poses, shared by the energy terms and the filters."""

    link_poses: torch.Tensor  # (B, L, 4, 4)
    contacts: torch.Tensor  # (B, M, 3)
    pen: torch.Tensor  # (B, P, 3)
    pen_normals: torch.Tensor  # (B, P, 3)


def hand_state(info: HandInfo, t: torch.Tensor, r6: torch.Tensor, q_dof: torch.Tensor) -> HandState:
    T = info.hand.kinematics.forward(info.full_joints(q_dof), t, rot6d_to_matrix(r6))
    c, _ = info.contacts.world(T)
    p, n = info.pen.world(T)
    return HandState(T, c, p, n)


def contact_distance(info: HandInfo, field: ObjectField, state: HandState,
                     groups: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Per contact group (fingers, then palm): distance of its closest candidate to the surface (B, G), that
    candidate's position (B, G, 3) and the object normal there (B, G, 3). `groups` (B, G) selects nothing here;
    it is applied by the caller."""
    sd = field.distance(state.contacts)  # (B, M)
    G = groups.shape[1]
    member = info.contacts.group[None, :] == torch.arange(G)[:, None]  # (G, M)
    big = torch.where(member, 0.0, 1e3)  # (G, M)
    d = sd.abs()[:, None, :] + big[None]  # (B, G, M)
    dmin, arg = d.min(-1)
    B = sd.shape[0]
    bi = torch.arange(B)[:, None]
    points = state.contacts[bi, arg]
    return dmin, points, field.normal(points)


def force_closure(points: torch.Tensor, normals: torch.Tensor, active: torch.Tensor, center: torch.Tensor,
                  radius: float) -> torch.Tensor:
    """|sum of the wrenches of unit inward normal forces at the active contacts|^2 (B,): zero when they balance.
    Torques are divided by the object radius so that force and torque count alike."""
    f = -normals * active[..., None]
    tau = torch.cross(points - center, f, dim=-1) / max(radius, 1e-3)
    w = torch.cat([f.sum(1), tau.sum(1)], -1)
    return (w ** 2).sum(-1)


def penetration(field: ObjectField, state: HandState, object_points: torch.Tensor, group: torch.Tensor,
                arg: torch.Tensor | None = None, reach: float = 0.01,
                margin: float = 0.0) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Sum and max (B,) of penetration depths: hand points inside the object and object points inside the hand
    (`_inside_depth`: behind the outward normals of the nearest hand points of one body, within `reach`; `group`
    (P,) the hand points' body ids).
    `arg` (B, K, NEIGHBOURS) are nearest hand points from an earlier call (they move slowly); returned for reuse.
    The sum counts hand points closer than `margin` to the surface too: simulators see shapes slightly fatter than
    the sampled surface (collision margins), so the optimum keeps that clearance; the max is the true depth."""
    sd = field.distance(state.pen)
    depth_h = torch.relu(-sd)
    soft_h = torch.relu(margin - sd)
    if arg is None:
        arg = _nearest_on_body(object_points[None].expand(state.pen.shape[0], -1, -1), state.pen, group)
    depth_o = _inside_depth(object_points[None], state.pen, state.pen_normals, arg, reach)
    total = soft_h.sum(-1) + depth_o.sum(-1)
    worst = torch.maximum(depth_h.max(-1).values, depth_o.max(-1).values)
    return total, worst, arg


def self_penetration(info: HandInfo, state: HandState, subset: torch.Tensor, arg: torch.Tensor | None = None,
                     reach: float = 0.01) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Sum and max (B,) of depths of hand points inside another, non-adjacent body (`_inside_depth`);
    `arg` as in `penetration`."""
    p, n = state.pen[:, subset], state.pen_normals[:, subset]
    body = info.pen.group[subset]
    allowed = info.nonadjacent[body][:, body]  # (S, S)
    if arg is None:
        arg = _nearest_on_body(p, p, body, torch.where(allowed, 0.0, 1e3))
    # a point whose body has no non-adjacent body (a gripper's palm) found its own body: that is no contact
    pair_ok = allowed[torch.arange(len(body))[:, None], arg]  # (B, S, NEIGHBOURS)
    depth = _inside_depth(p, p, n, arg, reach, pair_ok)
    return depth.sum(-1), depth.max(-1).values, arg


def hand_surface_depth(info: HandInfo, field: ObjectField, link_poses: torch.Tensor) -> torch.Tensor:
    """Deepest point (B,) of the hand's full surface sample inside the object: the filter before verification."""
    p, _ = info.hand.surface.world(link_poses)
    sd = field.distance(p)
    return torch.relu(-sd).max(-1).values


def _within(rel: torch.Tensor, reach: float) -> torch.Tensor:
    with torch.no_grad():
        return (rel * rel).sum(-1) < reach * reach


def _nearest_on_body(a: torch.Tensor, b: torch.Tensor, group: torch.Tensor,
                     penalty: torch.Tensor | None = None) -> torch.Tensor:
    """Indices (B, K, NEIGHBOURS) into b (B, P, 3) of the NEIGHBOURS nearest points to each of a (B, K, 3) on the
    rigid body (`group` (P,) body ids) of the nearest one, without autograd: the gradient only needs the chosen
    pairs, and the distance matrix is the costly part. `penalty` (K, P) is added to the squared distances (pairs
    that must not match)."""
    with torch.no_grad():
        d2 = (a * a).sum(-1)[..., None] - 2 * a @ b.transpose(1, 2) + (b * b).sum(-1)[:, None, :]
        if penalty is not None:
            d2 = d2 + penalty
        first = d2.argmin(-1)  # (B, K)
        other = group[first][..., None] != group  # (B, K, P)
        d2 = d2 + other * 1e3
        return d2.topk(min(NEIGHBOURS, b.shape[1]), dim=-1, largest=False).indices


def _inside_depth(x: torch.Tensor, h: torch.Tensor, n: torch.Tensor, arg: torch.Tensor, reach: float,
                  ok: torch.Tensor | None = None) -> torch.Tensor:
    """Depth (B, K) of points x (B or 1, K, 3) inside the body of their nearest surface points `arg` (B, K, k,
    nearest first) of h (B, P, 3) with outward normals n: the distance behind the nearest of those points' tangent
    planes, 0 where any of them has x in front or the nearest is beyond `reach`; `ok` (B, K, k) masks pairs out.
    A convex link is the intersection of its tangent half-spaces, so this test does not misread a point beside an
    edge, where the nearest point's plane alone says inside (the jaws of a closed gripper)."""
    bi = torch.arange(h.shape[0])[:, None, None]
    rel = x[:, :, None, :] - h[bi, arg]  # (B, K, k, 3)
    s = (rel * n[bi, arg]).sum(-1)
    use = torch.ones_like(s, dtype=torch.bool) if ok is None else ok
    front = torch.where(use, s, torch.full_like(s, -1e3)).max(-1).values
    return torch.relu(-front) * (_within(rel[:, :, 0], reach) & use[..., 0])


def joint_violation(info: HandInfo, q_dof: torch.Tensor) -> torch.Tensor:
    return (torch.relu(q_dof - info.upper) + torch.relu(info.lower - q_dof)).sum(-1)


class GraspEnergy:
    """All terms for one hand and one object: `terms` returns the raw terms, `total` their weighted sum."""

    def __init__(self, info: HandInfo, field: ObjectField, weights: EnergyWeights | None = None,
                 object_points: int = 192, self_points: int = 192, refresh: int = 8, seed: int = 0,
                 scene: SceneTerms | None = None):
        self.info, self.field = info, field
        self.scene = scene
        self.weights = weights or EnergyWeights()
        g = torch.Generator().manual_seed(seed)
        k = min(object_points, len(field.points))
        self.object_points = field.points[torch.randperm(len(field.points), generator=g)[:k]]
        s = min(self_points, len(info.pen.points))
        self.self_subset = torch.randperm(len(info.pen.points), generator=g)[:s].sort().values
        self.num_groups = len(info.fingers) + 1
        self.refresh = refresh
        self._calls = 0
        self._arg_pen: torch.Tensor | None = None
        self._arg_spen: torch.Tensor | None = None

    def terms(self, t: torch.Tensor, r6: torch.Tensor, q_dof: torch.Tensor, groups: torch.Tensor,
              exact: bool = False) -> tuple[dict[str, torch.Tensor], dict[str, torch.Tensor]]:
        """Raw energy terms (B,) and diagnostics: per-group contact distances, max penetration depths.
        Nearest-neighbour pairs for the penetration terms are recomputed every `refresh` calls (always if `exact`)."""
        state = hand_state(self.info, t, r6, q_dof)
        dmin, cp, cn = contact_distance(self.info, self.field, state, groups)
        active = groups.to(dmin.dtype)
        stale = exact or self._calls % self.refresh == 0 or self._arg_pen is None \
            or self._arg_pen.shape[0] != t.shape[0]
        self._calls += 1
        pen_sum, pen_max, arg_p = penetration(self.field, state, self.object_points, self.info.pen.group,
                                              None if stale else self._arg_pen,
                                              margin=self.weights.pen_margin)
        spen_sum, spen_max, arg_s = self_penetration(self.info, state, self.self_subset,
                                                     None if stale else self._arg_spen)
        self._arg_pen, self._arg_spen = arg_p, arg_s
        if exact:  # final check on the hand's full surface sample, not the optimization subset
            dense = hand_surface_depth(self.info, self.field, state.link_poses)
            pen_max = torch.maximum(pen_max, dense)
        terms = {
            'dis': (dmin * active).sum(-1),
            'fc': force_closure(cp, cn, active, self.field.center, self.field.radius),
            'pen': pen_sum,
            'spen': spen_sum,
            'joint': joint_violation(self.info, q_dof),
        }
        if self.scene is not None:
            terms.update(scene_terms(self.info, self.scene, state, r6))
        diag = {'contact': torch.where(groups, dmin, torch.zeros_like(dmin)).max(-1).values,
                'pen_depth': pen_max, 'spen_depth': spen_max}
        return terms, diag

    def total(self, terms: dict[str, torch.Tensor]) -> torch.Tensor:
        out = sum(getattr(self.weights, k) * terms[k] for k in TERMS)
        if self.scene is not None:
            out = out + self.scene.w_plane * terms['plane'] + self.scene.w_cone * terms['cone']
        return out


def scene_terms(info: HandInfo, scene: SceneTerms, state: HandState, r6: torch.Tensor) -> dict[str, torch.Tensor]:
    """E_plane and E_cone (B,) (zeros for an absent plane or cone)."""
    B = r6.shape[0]
    plane = torch.zeros(B)
    if scene.plane_normal is not None:
        n = torch.as_tensor(scene.plane_normal, dtype=state.pen.dtype)
        height = state.pen @ n + scene.plane_offset
        plane = torch.relu(scene.plane_margin - height).sum(-1)
    cone = torch.zeros(B)
    if scene.cone_axis is not None:
        a = rot6d_to_matrix(r6) @ torch.as_tensor(info.approach_axis, dtype=r6.dtype)
        cos = a @ torch.as_tensor(scene.cone_axis, dtype=r6.dtype)
        cone = torch.relu(scene.cone_cos - cos)
    return {'plane': plane, 'cone': cone}
