"""Stage 1: the hand loads, maps onto the canonical slots and has a grasp geometry, before minutes go into it."""

from __future__ import annotations

from pathlib import Path

from ..morphology import load_hand
from ..morphology.canonical import SLOT_NAMES
from ..synthesis.generate import urdf_mesh_paths
from .registry import description_sha1


def hand_mesh_paths(urdf: Path, extra: list[str] | tuple[str, ...] = ()) -> tuple[str, ...]:
    """Where the hand's meshes are looked up: beside the file first (as `plan --urdf`), then `extra`."""
    return urdf_mesh_paths(urdf) + tuple(str(Path(p).resolve()) for p in extra)


def check_hand(urdf: Path, mesh_paths: tuple[str, ...]) -> dict:
    """Load and map the hand (HandModelError with the reason if it cannot be used); its identity and mapping."""
    from ..synthesis.handinfo import hand_info

    text = Path(urdf).read_text()
    hand = load_hand(urdf, mesh_search_paths=list(mesh_paths))
    info = hand_info(hand)
    return {'urdf': str(Path(urdf).resolve()), 'name': hand.name, 'hand_id': hand.hand_id,
            'sha1': description_sha1(text), 'dof': len(hand.dof_names), 'joints': len(hand.joint_names),
            'fingers': {f: list(c) for f, c in hand.mapping.fingers.items()}, 'palm_link': hand.mapping.palm_link,
            'active_slots': [s for s, j in zip(SLOT_NAMES, hand.mapping.slot_joint) if j],
            'object_size_m': round(float(info.object_size()), 4), 'warnings': list(hand.urdf.warnings)}
