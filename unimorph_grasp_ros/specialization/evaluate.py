"""Stage 4: base and specialized weights on held-out objects, the protocol of docs/evaluation.md.

For each test-split object (never synthesized, never trained on) the diffusion planner proposes `samples` grasps
from a seeded 2048-point surface cloud with each weights, in each setting: `pure` (the paper's method: 20 DDIM
steps with physics guidance, no refinement) and `node` (the node's: 10 DDIM steps + 50 refinement steps). Every
proposal is checked in pybullet on the object's true mesh in both profiles (`paper`, `robust`). The same cloud and
seed serve both weights, so the comparison is paired. Cells are written after every object: a rerun resumes.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from .state import write_json

CLOUD_POINTS = 2048
PROFILES = ('paper', 'robust')
#: planner options of each setting (DiffusionPlanner defaults otherwise: the measured best of each)
SETTING_OPTIONS = {'pure': {'refine_steps': 0}, 'node': {}}


def held_out_objects(count: int) -> list[str]:
    """`count` test-split objects spread over the catalogue's kinds (the selection of benchmarks/eval_planners)."""
    from ..synthesis.catalog import objects_in_split

    split = [o.object_id for o in objects_in_split('test')]
    return split[:: max(len(split) // max(count, 1), 1)][:count]


class _Verifiers:
    """One verifier per profile for the hand, switched between objects (worlds and workers start once)."""

    def __init__(self, hand, workers: int):
        self.hand, self.workers, self._v = hand, workers, {}

    def get(self, profile: str, obj):
        from ..physics import Verifier, VerifierConfig

        if profile not in self._v:
            self._v[profile] = Verifier(self.hand, obj, VerifierConfig.from_profile(profile), workers=self.workers)
            self._v[profile].start()
        self._v[profile].set_object(obj)
        return self._v[profile]

    def close(self) -> None:
        for v in self._v.values():
            v.close()


def evaluate_cell(planner, hand, object_id: str, samples: int, seed: int, verifiers: _Verifiers) -> dict:
    """Proposals of one planner on one object, each verified in both profiles."""
    from ..physics import GraspCandidate, make_object
    from ..synthesis.catalog import object_scale, sample_cloud, scaled_mesh
    from ..synthesis.handinfo import hand_info

    scale = object_scale(object_id, hand_info(hand).object_size())
    mesh = scaled_mesh(object_id, scale)
    cloud = sample_cloud(mesh, CLOUD_POINTS, seed)[0].astype(np.float64)
    t0 = time.perf_counter()
    proposals = planner.propose(hand, cloud, samples, seed)[:samples]
    cell = {'object': object_id, 'scale': scale, 'proposed': len(proposals),
            'plan_seconds': round(time.perf_counter() - t0, 3),
            'grasps': [{'position': np.round(g.position, 5).tolist(), 'quaternion': np.round(g.quaternion, 6).tolist(),
                        'joints': np.round(g.joints, 5).tolist()} for g in proposals]}
    cands = [GraspCandidate(g.position, g.quaternion, g.joints) for g in proposals]
    obj = make_object(mesh, name=object_id)
    for profile in PROFILES:
        cell[profile] = [bool(r.success) for r in verifiers.get(profile, obj).verify(cands)]
    return cell


def evaluate(hand, weights: dict[str, str], objects: list[str], settings: tuple[str, ...], samples: int, seed: int,
             workers: int, seconds: float, cells_path: Path, progress: bool) -> dict:
    """Cells of every (weights label, setting) on as many of `objects` as `seconds` allow (at least one, and each
    object with every weights and setting, so the comparison stays paired); returns the summary."""
    import json

    import torch

    from ..planning import make_planner

    data = json.loads(cells_path.read_text()) if cells_path.is_file() else {'cells': {}}
    planners = {}
    verifiers = _Verifiers(hand, workers)
    threads = torch.get_num_threads()
    prior, started, done = data.get('seconds', 0.0), time.monotonic(), []

    def spent() -> float:  # this stage's time, earlier (interrupted) calls included
        return prior + time.monotonic() - started

    try:
        for i, object_id in enumerate(objects):
            keys = [(w, s) for w in weights for s in settings]
            cached = all(f'{w}|{s}|{object_id}' in data['cells'] for w, s in keys)
            if not cached and done and spent() * (1 + 1 / len(done)) > seconds:
                break  # the next object would end past the time box (at the mean time per object so far)
            for w, s in keys:
                key = f'{w}|{s}|{object_id}'
                if key in data['cells']:
                    continue
                if (w, s) not in planners:
                    planners[(w, s)] = make_planner('diffusion', checkpoint=weights[w], **SETTING_OPTIONS[s])
                cell = evaluate_cell(planners[(w, s)], hand, object_id, samples, seed + i, verifiers)
                data['cells'][key] = cell | {'weights': w, 'setting': s}
            if not cached:
                data['seconds'] = round(spent(), 1)
                write_json(cells_path, data)
            done.append(object_id)
            if progress:
                line = ', '.join(f'{w} {s} {sum(data["cells"][f"{w}|{s}|{object_id}"]["robust"])}/'
                                 f'{sum(data["cells"][f"{w}|{s}|{object_id}"]["paper"])}' for w, s in keys)
                print(f'[specialize] evaluate {object_id} ({len(done)}/{len(objects)}), robust/paper of {samples}: '
                      f'{line}', file=sys.stderr, flush=True)
    finally:
        verifiers.close()
        torch.set_num_threads(threads)
    return summarize(data['cells'], done, weights, settings, samples) | {'seconds': data.get('seconds', 0.0)}


def summarize(cells: dict, objects: list[str], weights: dict, settings: tuple[str, ...], samples: int) -> dict:
    """Passes per (weights, setting, profile) over `objects`, and where the specialized weights win."""
    rows = {}
    for w in weights:
        for s in settings:
            sel = [cells[f'{w}|{s}|{o}'] for o in objects]
            n = sum(c['proposed'] for c in sel)
            rows[f'{w}|{s}'] = {'weights': w, 'setting': s, 'proposed': n,
                                **{p: sum(sum(c[p]) for c in sel) for p in PROFILES},
                                **{f'{p}_rate': round(sum(sum(c[p]) for c in sel) / max(n, 1), 4) for p in PROFILES},
                                'plan_seconds': round(sum(c['plan_seconds'] for c in sel), 2)}
    wins = {s: wins_over(rows.get(f'specialized|{s}'), rows.get(f'base|{s}')) for s in settings}
    return {'objects': list(objects), 'samples_per_object': samples, 'rows': rows, 'wins': wins}


def wins_over(spec: dict | None, base: dict | None) -> bool:
    """The specialized weights win a setting when they are no worse in either profile and better in one."""
    if spec is None or base is None:
        return False
    no_worse = all(spec[p] >= base[p] for p in PROFILES)
    return no_worse and any(spec[p] > base[p] for p in PROFILES)
