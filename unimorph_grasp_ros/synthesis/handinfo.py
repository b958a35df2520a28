"""What the optimizer needs to know about a hand, derived from its geometry alone (no annotation).

- closing sign per joint: the direction that moves the joint's child links toward the hand's grasp centre, the
  centroid of the fingers' surface in a half-closed posture (half-closed = each joint halfway toward its farther
  limit), i.e. the middle of the space the closing fingers enclose;
- contact candidates: a few points per link on the inner surface (outward normal within 60 degrees of the link's
  closing motion) of the two most distal links of every finger, plus the palm's face toward the grasp centre;
- penetration points: a fixed, evenly spread sample of the hand's surface, with their rigid-body index; a link
  behind the palm (forearm, wrist) gets at most the share of the largest finger link;
- a length scale (palm centre to fingertips) that sizes objects and the initial stand-off.
"""

from __future__ import annotations

import hashlib
from dataclasses import dataclass
from functools import lru_cache

import numpy as np
import torch

from ..clouds.sampling import farthest_point_indices
from ..morphology import Hand
from ..morphology.geometry import link_mesh
from ..morphology.surface import SurfacePoints, sample_links, sample_mesh_surface, surface_meshes

FINGER_ORDER = ('thumb', 'index', 'middle', 'ring', 'pinky')


@dataclass
class PointSet:
    """Points fixed on links: local coordinates, local normals, link index; `group` is user data (finger id)."""

    points: torch.Tensor  # (N, 3)
    normals: torch.Tensor  # (N, 3)
    link_index: torch.Tensor  # (N,) long
    group: torch.Tensor  # (N,) long

    def world(self, link_poses: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """(B, L, 4, 4) link poses -> world points and normals (B, N, 3)."""
        T = link_poses[:, self.link_index]
        R, t = T[..., :3, :3], T[..., :3, 3]
        return (R @ self.points[:, :, None]).squeeze(-1) + t, (R @ self.normals[:, :, None]).squeeze(-1)


@dataclass
class HandInfo:
    hand: Hand
    dof_index: np.ndarray  # rows of hand.joint_names that are independent DoFs
    lower: torch.Tensor  # (D,) limits of the DoFs
    upper: torch.Tensor
    rest: torch.Tensor  # (D,) in-limits posture nearest zero
    closing: torch.Tensor  # (D,) +1 / -1 per DoF
    fingers: list[str]  # canonical finger names present, FINGER_ORDER order
    contacts: PointSet  # group = finger position in `fingers`, len(fingers) for the palm
    pen: PointSet  # group = rigid-body index
    palm_center: np.ndarray  # (3,) root frame, rest posture
    grasp_center: np.ndarray  # (3,) root frame
    length: float  # mean distance palm centre -> fingertips at rest (m)
    nonadjacent: torch.Tensor  # (Nb, Nb) bool: body pairs checked for self-penetration

    @property
    def approach_axis(self) -> np.ndarray:
        """Unit vector from the palm centre toward the grasp centre, in the root frame (where the palm faces)."""
        v = self.grasp_center - self.palm_center
        return v / max(np.linalg.norm(v), 1e-9)

    @property
    def dof_scale(self) -> torch.Tensor:
        """(D,) size of one optimizer unit per DoF: 1 rad for revolute joints, `length` metres for prismatic ones,
        so a step moves a jaw as far as a revolute joint with the hand's length as lever arm moves its tip (a
        step sized in radians would cross a 4 cm jaw stroke at once)."""
        names = self.hand.joint_names
        prismatic = torch.tensor([self.hand.tree.joints[names[d]].type == 'prismatic' for d in self.dof_index])
        return torch.where(prismatic, torch.tensor(max(self.length, 0.02)), torch.tensor(1.0))

    def full_joints(self, q_dof: torch.Tensor) -> torch.Tensor:
        """(B, D) independent DoFs -> (B, J) joints in URDF order with mimic joints filled in."""
        q = torch.zeros(q_dof.shape[0], len(self.hand.joint_names), dtype=q_dof.dtype)
        q = q.index_copy(1, torch.as_tensor(self.dof_index), q_dof)
        return self.hand.expand_mimic(q)

    def object_size(self) -> float:
        """Comfortable largest object extent for this hand: about its finger reach, clamped to 5-25 cm."""
        return float(np.clip(0.8 * self.length, 0.05, 0.25))


def _spread(points: np.ndarray, k: int) -> np.ndarray:
    """k indices spread over a face by farthest-point sampling (a fixed seeded start), instead of clustered."""
    return farthest_point_indices(points, k, start=int(np.random.default_rng(0).integers(len(points))))


def _sample_link(hand: Hand, link: str, count: int) -> tuple[np.ndarray, np.ndarray]:
    mesh = link_mesh(hand.tree.model.link_map[link])
    if mesh is None or mesh.area <= 0:
        return np.zeros((0, 3)), np.zeros((0, 3))
    # seeded by the link name's digest: Python's str hash changes from process to process
    return sample_mesh_surface(mesh, count, int(hashlib.sha1(link.encode()).hexdigest()[:8], 16))


def penetration_weights(hand: Hand, area: dict[str, float]) -> dict[str, float]:
    """How `penetration_points` shares its points out: by link `area` (link -> m^2), except that a link behind the
    palm (forearm, wrist: a body neither palm nor finger) weighs at most as much as the largest finger link. The
    vendor Shadow forearm mesh is two thirds of that hand's surface and left its finger links 2-10 of 384 points
    each; the optimizer's proposals then went into objects with the fingers (docs/synthesis.md "Penetration
    points")."""
    tree = hand.tree
    body_of = tree.link_body
    palm = body_of[hand.mapping.palm_link]
    fingers = {body_of[ln] for chain in hand.mapping.fingers.values() for j in chain
               for ln in tree.body_links(tree.joints[j].child_link)}
    cap = max((a for ln, a in area.items() if body_of[ln] in fingers), default=0.0)
    return {ln: a if body_of[ln] == palm or body_of[ln] in fingers or cap <= 0 else min(a, cap)
            for ln, a in area.items()}


def penetration_points(hand: Hand, count: int, oversample: int = 16, min_per_link: int = 4) -> SurfacePoints:
    """About `count` surface points for the penetration terms, shared out over the links by `penetration_weights`
    and spread on each link by farthest-point sampling of `oversample` times as many random points: the energy sees
    penetration only at these points, and a random subset leaves gaps that a fingertip or an object's edge slips
    through (docs/synthesis.md "Penetration points")."""
    tree, names = hand.tree, hand.kinematics.link_names
    meshes = surface_meshes(tree, names)
    weights = penetration_weights(hand, {ln: float(m.area) for ln, m in meshes.items()})
    w = np.array(list(weights.values()))
    counts = np.maximum(min_per_link, np.round(count * w / w.sum()).astype(int))
    return sample_links(tree, names, meshes, dict(zip(weights, counts)), oversample, _spread)


def _fk(hand: Hand, q_full: np.ndarray) -> np.ndarray:
    with torch.no_grad():
        return hand.kinematics.forward(torch.as_tensor(q_full, dtype=torch.float32)[None])[0].double().numpy()


@lru_cache(maxsize=32)
def _hand_info_cached(key: str, hand: Hand, contacts_per_link: int, palm_contacts: int,
                      pen_points: int) -> HandInfo:
    del key
    return _build(hand, contacts_per_link, palm_contacts, pen_points)


def hand_info(hand: Hand, contacts_per_link: int = 6, palm_contacts: int = 10, pen_points: int = 384) -> HandInfo:
    """Cached HandInfo for a hand (built once per URDF)."""
    return _hand_info_cached(hand.sha1, hand, contacts_per_link, palm_contacts, pen_points)


def _build(hand: Hand, contacts_per_link: int, palm_contacts: int, pen_points: int) -> HandInfo:
    tree, kin, names = hand.tree, hand.kinematics, hand.joint_names
    dof_index = np.array([names.index(n) for n in hand.dof_names])
    lo, hi = hand.lower[dof_index], hand.upper[dof_index]
    rest = hand.zero_joints()[dof_index]
    body_of = tree.link_body
    link_idx = {n: i for i, n in enumerate(kin.link_names)}
    surf = hand.surface

    def full(q_dof: np.ndarray) -> np.ndarray:
        q = np.zeros(len(names))
        q[dof_index] = q_dof
        return hand.expand_mimic(q)

    def world_surface(T: np.ndarray) -> np.ndarray:
        Tp = T[surf.link_index]
        return np.einsum('nij,nj->ni', Tp[:, :3, :3], surf.points) + Tp[:, :3, 3]

    fingers = [f for f in FINGER_ORDER if f in hand.mapping.fingers and hand.mapping.fingers[f]]
    chain_bodies = {f: [body_of[tree.joints[j].child_link] for j in hand.mapping.fingers[f]] for f in fingers}

    def tips(T: np.ndarray) -> np.ndarray:
        pts = world_surface(T)
        out = []
        for f in fingers:
            last = hand.mapping.fingers[f][-1]
            sel = surf.body_index == body_of[tree.joints[last].child_link]
            if not sel.any():
                continue
            jpos = (T[link_idx[tree.joints[last].parent_link]] @ tree.joints[last].origin)[:3, 3]
            d = np.linalg.norm(pts[sel] - jpos, axis=1)
            out.append(pts[sel][np.argmax(d)])
        return np.array(out)

    T_rest = _fk(hand, full(rest))
    palm_body = body_of[hand.mapping.palm_link]
    pts_rest = world_surface(T_rest)
    palm_sel = surf.body_index == palm_body
    palm_center = pts_rest[palm_sel].mean(0) if palm_sel.any() else T_rest[link_idx[hand.mapping.palm_link]][:3, 3]
    far = np.where(hi - rest > 1.5 * (rest - lo), 1.0, np.where(rest - lo > 1.5 * (hi - rest), -1.0, 0.0))
    half = rest + 0.5 * np.where(far > 0, hi - rest, np.where(far < 0, lo - rest, 0.0))
    finger_bodies = {b for f in fingers for b in chain_bodies[f]}
    finger_sel = np.isin(surf.body_index, list(finger_bodies))
    grasp_center = world_surface(_fk(hand, full(half)))[finger_sel].mean(0)
    # closing sign: the direction that brings the joint's subtree closer to the grasp centre
    closing = np.ones(len(dof_index))
    eps = 0.02
    for k, d in enumerate(dof_index):
        moved = {body_of[tree.joints[j].child_link] for j in tree.subtree_joints(names[d])}
        for j in tree.subtree_joints(names[d]):
            moved.update(body_of[ln] for ln in tree.body_links(tree.joints[j].child_link))
        sel = np.isin(surf.body_index, list(moved))
        dist = []
        for s in (1.0, -1.0):
            q = rest.copy()
            q[k] += s * eps
            dist.append(np.linalg.norm(world_surface(_fk(hand, full(q)))[sel] - grasp_center, axis=1).mean())
        slope = (dist[0] - dist[1]) / (2 * eps)
        if abs(slope) > 1e-4:
            closing[k] = -np.sign(slope)
        elif far[k] != 0:
            closing[k] = far[k]

    # contact candidates on the inner faces of the two most distal bodies of each finger, and the palm face
    closing_full = {names[d]: closing[k] for k, d in enumerate(dof_index)}
    for n in names:
        if n not in closing_full:  # a mimic joint closes with its independent joint, or against it
            src, mult, _ = tree.mimic_source(n)
            closing_full[n] = closing_full[src] * np.sign(mult or 1.0)
    c_pts, c_nrm, c_link, c_grp = [], [], [], []

    def take(p: np.ndarray, n: np.ndarray, inner: np.ndarray, k: int, link: int, group: int) -> None:
        """Keep k inner-face samples of one link, spread over the face, as contact candidates of `group`."""
        pick = np.flatnonzero(inner)[_spread(p[inner], k)]
        c_pts.append(p[pick])
        c_nrm.append(n[pick])
        c_link.append(np.full(len(pick), link))
        c_grp.append(np.full(len(pick), group))

    u_palm = grasp_center - palm_center
    u_palm = u_palm / max(np.linalg.norm(u_palm), 1e-9)
    for fi, f in enumerate(fingers):
        chain = hand.mapping.fingers[f]
        for jn in chain[-2:]:
            j = tree.joints[jn]
            Tj = T_rest[link_idx[j.parent_link]] @ j.origin
            axis_w, origin_w = Tj[:3, :3] @ j.axis, Tj[:3, 3]
            for ln in tree.body_links(j.child_link):
                p, n = _sample_link(hand, ln, 400)
                if not len(p):
                    continue
                Tl = T_rest[link_idx[ln]]
                pw, nw = p @ Tl[:3, :3].T + Tl[:3, 3], n @ Tl[:3, :3].T
                v = axis_w[None].repeat(len(p), 0) if j.type == 'prismatic' else np.cross(axis_w, pw - origin_w)
                v = closing_full[jn] * v / np.maximum(np.linalg.norm(v, axis=1, keepdims=True), 1e-9)
                inner = (nw * v).sum(1) > 0.5
                if inner.sum() < 3:
                    continue
                take(p, n, inner, contacts_per_link, link_idx[ln], fi)
    for ln in tree.body_links(hand.mapping.palm_link):
        p, n = _sample_link(hand, ln, 600)
        if not len(p):
            continue
        Tl = T_rest[link_idx[ln]]
        inner = (n @ Tl[:3, :3].T @ u_palm) > 0.7
        if inner.sum() < 3:
            continue
        take(p, n, inner, palm_contacts, link_idx[ln], len(fingers))
    contacts = PointSet(*(torch.as_tensor(np.concatenate(a), dtype=torch.float32) for a in (c_pts, c_nrm)),
                        torch.as_tensor(np.concatenate(c_link), dtype=torch.long),
                        torch.as_tensor(np.concatenate(c_grp), dtype=torch.long))
    pen_surf = penetration_points(hand, pen_points)
    pen = PointSet(torch.as_tensor(pen_surf.points), torch.as_tensor(pen_surf.normals),
                   torch.as_tensor(pen_surf.link_index), torch.as_tensor(pen_surf.body_index))
    nb = int(surf.body_index.max()) + 1
    nonadj = ~torch.eye(nb, dtype=torch.bool)
    for a, b in hand.self_collision_pairs:
        nonadj[a, b] = nonadj[b, a] = False
    tip_pts = tips(T_rest)
    length = float(np.linalg.norm(tip_pts - palm_center, axis=1).mean())
    t = torch.float32
    return HandInfo(hand, dof_index, torch.as_tensor(lo, dtype=t), torch.as_tensor(hi, dtype=t),
                    torch.as_tensor(rest, dtype=t), torch.as_tensor(closing, dtype=t), fingers, contacts, pen,
                    palm_center, grasp_center, length, nonadj)
