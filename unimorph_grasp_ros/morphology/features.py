"""Morphology graph of a mapped hand (paper Sec. 3.3, 3.5): per-slot joint features, tree matrices, L_m weights."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .canonical import FEATURE_DIM, NUM_SLOTS
from .geometry import link_mesh
from .mapping import CanonicalMapping
from .tree import HandTree

UNREACHABLE = -1  # spatial distance entry for pairs involving an inactive slot


@dataclass
class MorphologyGraph:
    """Everything the morphology encoder and the kinematic-tree loss need, over the 24 canonical slots."""

    features: np.ndarray  # (24, 11) float32: bbox l,w,h | lower, upper | origin xyz | axis xyz ; zeros when inactive
    mask: np.ndarray  # (24,) bool
    spatial: np.ndarray  # (24, 24) int64 shortest-path distance in the joint tree, UNREACHABLE for inactive pairs
    parent: np.ndarray  # (24, 24) int64: parent[i, j] = 1 when slot j is the parent joint of slot i
    child: np.ndarray  # (24, 24) int64: transpose of parent
    descendants: np.ndarray  # (24,) int64: c_i, number of active descendant slots
    loss_weights: np.ndarray  # (24,) float32: w_i = sqrt((c_i+1)/G), geometric mean 1 over active slots


def _body_bbox(tree: HandTree, poses: dict[str, np.ndarray], link: str) -> np.ndarray:
    """Extents of the axis-aligned box around the rigid body that starts at `link`, in `link`'s frame."""
    model = tree.model
    pts = []
    base_inv = np.linalg.inv(poses[link])
    for ln in tree.body_links(link):
        mesh = link_mesh(model.link_map[ln])
        if mesh is None:
            continue
        T = base_inv @ poses[ln]
        pts.append(np.asarray(mesh.vertices, dtype=float) @ T[:3, :3].T + T[:3, 3])
    if not pts:
        return np.zeros(3)
    allp = np.concatenate(pts)
    return allp.max(0) - allp.min(0)


def _slot_parent(tree: HandTree, mapping: CanonicalMapping) -> list[int | None]:
    """Parent slot of each slot: the nearest ancestor joint that occupies a slot (mimic joints skipped)."""
    out: list[int | None] = [None] * NUM_SLOTS
    for s, joint in enumerate(mapping.slot_joint):
        if joint is None:
            continue
        cur = tree.joints[joint].parent_joint
        while cur is not None and mapping.slot_of(cur) is None:
            cur = tree.joints[cur].parent_joint
        out[s] = mapping.slot_of(cur) if cur is not None else None
    return out


def kinematic_tree_weights(descendants: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """w_i = sqrt((c_i + 1) / G) with G the geometric mean of (c_j + 1) over active slots (paper Eq. 8-9)."""
    c = np.where(mask, descendants, 0).astype(float)
    if not mask.any():
        return np.zeros(NUM_SLOTS, dtype=np.float32)
    log_g = np.log(c[mask] + 1.0).mean()
    w = np.sqrt((c + 1.0) / np.exp(log_g))
    return np.where(mask, w, 0.0).astype(np.float32)


def build_graph(tree: HandTree, mapping: CanonicalMapping) -> MorphologyGraph:
    """Compute features and graph matrices once per hand (cached by the caller with the URDF hash)."""
    poses = tree.link_poses()  # zero configuration
    mask = mapping.mask
    feats = np.zeros((NUM_SLOTS, FEATURE_DIM), dtype=np.float32)
    for s, joint in enumerate(mapping.slot_joint):
        if joint is None:
            continue
        j = tree.joints[joint]
        # joint frame relative to the rigid body it is mounted on (fixed joints folded in)
        T = np.linalg.inv(poses[tree.body_root(j.parent_link)]) @ poses[j.parent_link] @ j.origin
        feats[s, 0:3] = _body_bbox(tree, poses, j.child_link)
        feats[s, 3:5] = (j.lower, j.upper)
        feats[s, 5:8] = T[:3, 3]
        feats[s, 8:11] = T[:3, :3] @ j.axis
    parents = _slot_parent(tree, mapping)
    parent = np.zeros((NUM_SLOTS, NUM_SLOTS), dtype=np.int64)
    for s, p in enumerate(parents):
        if p is not None:
            parent[s, p] = 1
    # shortest paths in the slot tree; slots without a parent hang off one virtual root (the palm)
    n = NUM_SLOTS + 1
    adj = np.full((n, n), np.inf)
    np.fill_diagonal(adj, 0.0)
    for s in np.flatnonzero(mask):
        p = parents[s] if parents[s] is not None else NUM_SLOTS
        adj[s, p] = adj[p, s] = 1.0
    for k in range(n):  # Floyd-Warshall on 25 nodes
        adj = np.minimum(adj, adj[:, k:k + 1] + adj[k:k + 1, :])
    spatial = np.full((NUM_SLOTS, NUM_SLOTS), UNREACHABLE, dtype=np.int64)
    both = mask[:, None] & mask[None, :]
    spatial[both] = adj[:NUM_SLOTS, :NUM_SLOTS][both].astype(np.int64)
    descendants = np.zeros(NUM_SLOTS, dtype=np.int64)
    for s in np.flatnonzero(mask):
        p = parents[s]
        while p is not None:
            descendants[p] += 1
            p = parents[p]
    return MorphologyGraph(feats, mask, spatial, parent, parent.T.copy(), descendants,
                           kinematic_tree_weights(descendants, mask))
