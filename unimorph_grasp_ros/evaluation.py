"""The evaluation protocol (docs/evaluation.md): a planner's proposals for one held-out object, each verified in
pybullet on the object's true mesh in both profiles.

It measures the propose stage of the request path on its own: the planner the node builds (`planning.make_planner`)
proposes from a seeded surface cloud, and every proposal, not only the first that pass, goes to the node's verifier
(`physics.Verifier`). The node's later stages (scene filter, ranking, the anytime search) would hide how good the
proposals are, so the protocol leaves them out. `benchmarks/eval_planners.py` and the evaluation stage of
`unimorph-grasp specialize` both run these cells.
"""

from __future__ import annotations

import time

import numpy as np

CLOUD_POINTS = 2048
PROFILES = ('paper', 'robust')


def held_out_objects(count: int) -> list[str]:
    """`count` test-split objects (never synthesized, never trained on), spread over the catalogue's kinds."""
    from .synthesis.catalog import objects_in_split

    split = [o.object_id for o in objects_in_split('test')]
    return split[:: max(len(split) // max(count, 1), 1)][:count]


class Verifiers:
    """One started verifier per (hand, profile, workers) for a whole evaluation, switched between objects as the
    node does: worker processes and hand worlds start once, outside any timing."""

    def __init__(self) -> None:
        self._verifiers: dict = {}

    def get(self, hand, profile, obj, workers: int = 1):
        """The verifier of `hand` under `profile` (a profile name or a VerifierConfig), switched to `obj`."""
        from .physics import Verifier, VerifierConfig

        config = VerifierConfig.from_profile(profile) if isinstance(profile, str) else profile
        key = (hand.sha1, repr(config), workers)
        if key not in self._verifiers:
            self._verifiers[key] = Verifier(hand, obj, config, workers=workers)
            self._verifiers[key].start()
        verifier = self._verifiers[key]
        verifier.set_object(obj)
        return verifier

    def close(self) -> None:
        for v in self._verifiers.values():
            v.close()
        self._verifiers.clear()


def evaluate_cell(planner, hand, object_id: str, samples: int, seed: int, verifiers: Verifiers, workers: int = 1,
                  poses: bool = False) -> dict:
    """`samples` proposals of `planner` for one object, each verified in both profiles on the true mesh.

    The object is scaled to the hand (`synthesis.catalog.object_scale`) and its cloud seeded by `seed`, so every
    planner and every weights see the same cloud. `poses` keeps the wrist poses too (for rendering)."""
    from .physics import GraspCandidate, make_object
    from .synthesis.catalog import object_scale, sample_cloud, scaled_mesh
    from .synthesis.handinfo import hand_info

    scale = object_scale(object_id, hand_info(hand).object_size())
    mesh = scaled_mesh(object_id, scale)
    cloud = sample_cloud(mesh, CLOUD_POINTS, seed)[0].astype(np.float64)
    t0 = time.perf_counter()
    proposals = planner.propose(hand, cloud, samples, seed)[:samples]
    cell = {'object': object_id, 'scale': scale, 'proposed': len(proposals),
            'plan_seconds': round(time.perf_counter() - t0, 4),
            'joints': [np.asarray(g.joints, dtype=float).round(5).tolist() for g in proposals]}
    if poses:
        cell['grasps'] = [{'position': np.round(g.position, 5).tolist(),
                           'quaternion': np.round(g.quaternion, 6).tolist(), 'joints': np.round(g.joints, 5).tolist()}
                          for g in proposals]
    candidates = [GraspCandidate(g.position, g.quaternion, g.joints) for g in proposals]
    obj = make_object(mesh, name=object_id)
    for profile in PROFILES:
        results = verifiers.get(hand, profile, obj, workers).verify(candidates)
        cell[profile] = [bool(r.success) for r in results]
        cell[f'{profile}_displacement'] = [None if r.displacement is None else round(float(r.displacement), 5)
                                           for r in results]  # None: refused before simulation (penetrating)
        cell[f'{profile}_status'] = [r.status for r in results]
        if profile == 'paper':  # the start-pose overlap is the same in both profiles (same shapes, same pose)
            cell['penetration'] = [round(float(r.penetration), 5) for r in results]
            cell['penetration_links'] = [list(r.penetration_links) for r in results]
    return cell
