"""Self-collision of a hand at a pose, in pybullet: the embedded and the random hands' tests share it."""

from __future__ import annotations

from pathlib import Path

import numpy as np


def overlaps(path: Path, hand, q: dict[str, float] | None = None, cid: int | None = None) -> dict:
    """Penetrating link pairs (pybullet self-collision; links joined by a joint are exempt) at a pose."""
    import pybullet as p
    own = cid is None
    cid = p.connect(p.DIRECT) if own else cid
    try:
        body = p.loadURDF(str(path), flags=p.URDF_USE_SELF_COLLISION, physicsClientId=cid)
        names, index = {-1: 'root'}, {}
        for k in range(p.getNumJoints(body, physicsClientId=cid)):
            info = p.getJointInfo(body, k, physicsClientId=cid)
            names[k], index[info[1].decode()] = info[12].decode(), k
        values = {n: float(np.clip(0.0, lo, hi)) for n, lo, hi in zip(hand.joint_names, hand.lower, hand.upper)}
        values.update(q or {})
        full = hand.joints_from_dict(values)
        for n, v in zip(hand.joint_names, full):
            p.resetJointState(body, index[n], v, physicsClientId=cid)
        p.performCollisionDetection(physicsClientId=cid)
        return {(names[c[3]], names[c[4]]): c[8] for c in p.getContactPoints(body, body, physicsClientId=cid)
                if c[8] < 0.0}
    finally:
        if own:
            p.disconnect(cid)
        else:
            p.resetSimulation(physicsClientId=cid)
