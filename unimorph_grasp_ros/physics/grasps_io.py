"""GRASPS.json: a list of grasps in the object's frame, the same shape the node's results convert to.

    [{"wrist": {"position": [x, y, z], "quaternion": [x, y, z, w]}, "joints": {"joint_name": angle, ...}}, ...]

Joints are named as in the hand's URDF; mimic joints may be left out (they follow their masters). A top-level
object {"grasps": [...]} is accepted too.
"""

from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from ..morphology.hand import Hand
from .sim.verdicts import GraspCandidate


def candidate_from_dict(hand: Hand, d: dict) -> GraspCandidate:
    try:
        wrist, joints = d['wrist'], d['joints']
        position, quaternion = wrist['position'], wrist['quaternion']
    except (KeyError, TypeError) as exc:
        raise ValueError(f'a grasp needs wrist.position, wrist.quaternion and joints: missing {exc}') from exc
    if not isinstance(joints, dict):
        raise ValueError('grasp "joints" must map joint names to angles')
    unknown = sorted(set(joints) - set(hand.joint_names))
    if unknown:
        raise ValueError(f'grasp names joints hand {hand.name!r} does not have: {unknown}')
    q = hand.joints_from_dict({k: float(v) for k, v in joints.items()})
    return GraspCandidate(np.asarray(position, dtype=float), np.asarray(quaternion, dtype=float), q)


def candidate_to_dict(hand: Hand, c: GraspCandidate) -> dict:
    return {'wrist': {'position': [float(v) for v in c.position], 'quaternion': [float(v) for v in c.quaternion]},
            'joints': {n: float(v) for n, v in zip(hand.joint_names, c.joints)}}


def load_grasps(hand: Hand, path: str | os.PathLike) -> list[GraspCandidate]:
    data = json.loads(Path(path).read_text())
    if isinstance(data, dict) and 'grasps' in data:
        data = data['grasps']
    if not isinstance(data, list):
        raise ValueError(f'{path}: expected a list of grasps')
    out = []
    for i, d in enumerate(data):
        try:
            out.append(candidate_from_dict(hand, d))
        except (ValueError, KeyError) as exc:
            raise ValueError(f'{path}: grasp {i}: {exc}') from exc
    return out


def save_grasps(hand: Hand, candidates: list[GraspCandidate], path: str | os.PathLike) -> None:
    Path(path).write_text(json.dumps([candidate_to_dict(hand, c) for c in candidates], indent=1) + '\n')
