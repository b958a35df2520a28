"""Matplotlib renders of a hand with links coloured by canonical finger (paper Fig. 7), optionally with an object."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use('Agg')
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402
from mpl_toolkits.mplot3d.art3d import Poly3DCollection  # noqa: E402

from .geometry import link_mesh  # noqa: E402
from .hand import Hand  # noqa: E402

FINGER_COLOURS = {
    'wrist': '#7f7f7f', 'index': '#1f77b4', 'middle': '#2ca02c', 'ring': '#ff7f0e', 'pinky': '#9467bd',
    'thumb': '#d62728', 'palm': '#c7c7c7',
}


def link_fingers(hand: Hand) -> dict[str, str]:
    """Canonical finger of every link: the finger whose chain moves it ('palm' for links before any finger)."""
    out = {ln: 'palm' for ln in hand.kinematics.link_names}
    wrist = {j for j in hand.mapping.slot_joint[:2] if j}
    groups = [('wrist', list(wrist))] + [(f, c) for f, c in hand.mapping.fingers.items()]
    for finger, chain in groups:
        for joint in chain:
            if finger == 'wrist':
                continue
            for j in hand.tree.subtree_joints(joint):
                for ln in hand.tree.body_links(hand.tree.joints[j].child_link):
                    out[ln] = finger
    return out


def _world_meshes(hand: Hand, q: np.ndarray, position=None, rotation=None, max_faces: int = 600):
    T = hand.kinematics.forward(torch.as_tensor(q, dtype=torch.float32)[None],
                                None if position is None else torch.as_tensor(position, dtype=torch.float32)[None],
                                None if rotation is None else torch.as_tensor(rotation, dtype=torch.float32)[None])[0]
    T = T.double().numpy()
    fingers = link_fingers(hand)
    for li, name in enumerate(hand.kinematics.link_names):
        mesh = link_mesh(hand.urdf.model.link_map[name])
        if mesh is None:
            continue
        if len(mesh.faces) > max_faces:  # keep vendor meshes light for matplotlib
            keep = np.linspace(0, len(mesh.faces) - 1, max_faces).astype(int)
            tris = mesh.triangles[keep]
        else:
            tris = mesh.triangles
        tris = tris @ T[li, :3, :3].T + T[li, :3, 3]
        yield name, fingers[name], tris


def draw_hand(ax, hand: Hand, q: np.ndarray, position=None, rotation=None, alpha: float = 0.85,
              colour: str | None = None) -> np.ndarray:
    """Draw the hand's links on a 3D axis; returns all drawn vertices (for axis limits)."""
    verts = []
    for _name, finger, tris in _world_meshes(hand, q, position, rotation):
        c = colour or FINGER_COLOURS[finger]
        ax.add_collection3d(Poly3DCollection(tris, facecolor=c, edgecolor='none', alpha=alpha))
        verts.append(tris.reshape(-1, 3))
    return np.concatenate(verts) if verts else np.zeros((0, 3))


def set_equal(ax, pts: np.ndarray) -> None:
    lo, hi = pts.min(0), pts.max(0)
    c, r = (lo + hi) / 2, (hi - lo).max() / 2 + 1e-3
    ax.set_xlim(c[0] - r, c[0] + r)
    ax.set_ylim(c[1] - r, c[1] + r)
    ax.set_zlim(c[2] - r, c[2] + r)
    ax.set_box_aspect((1, 1, 1))


def render_hand(hand: Hand, out: str | Path, q: np.ndarray | None = None) -> Path:
    """PNG of the hand in two views, links coloured by canonical finger, with a legend."""
    if q is None:
        q = hand.zero_joints()
    fig = plt.figure(figsize=(10, 5))
    for k, (elev, azim) in enumerate([(20, -60), (70, 30)]):
        ax = fig.add_subplot(1, 2, k + 1, projection='3d')
        pts = draw_hand(ax, hand, q)
        set_equal(ax, pts)
        ax.view_init(elev=elev, azim=azim)
        ax.set_xlabel('x')
        ax.set_ylabel('y')
        ax.set_zlabel('z')
    used = set(link_fingers(hand).values())
    handles = [plt.Rectangle((0, 0), 1, 1, color=c) for f, c in FINGER_COLOURS.items() if f in used]
    fig.legend(handles, [f for f in FINGER_COLOURS if f in used], loc='lower center', ncol=len(handles))
    fig.suptitle(f'{hand.name}: {len(hand.dof_names)} DoF, canonical mapping')
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=110)
    plt.close(fig)
    return out
