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

from ..evaluation import PROFILES, Verifiers, evaluate_cell
from .state import write_json

#: planner options of each setting (DiffusionPlanner defaults otherwise: the measured best of each)
SETTING_OPTIONS = {'pure': {'refine_steps': 0}, 'node': {}}


def evaluate(hand, weights: dict[str, str], objects: list[str], settings: tuple[str, ...], samples: int, seed: int,
             workers: int, seconds: float, cells_path: Path, progress: bool) -> dict:
    """Cells of every (weights label, setting) on as many of `objects` as `seconds` allow (at least one, and each
    object with every weights and setting, so the comparison stays paired); returns the summary."""
    import json

    import torch

    from ..planning import make_planner

    data = json.loads(cells_path.read_text()) if cells_path.is_file() else {'cells': {}}
    planners = {}
    verifiers = Verifiers()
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
                cell = evaluate_cell(planners[(w, s)], hand, object_id, samples, seed + i, verifiers, workers,
                                     poses=True)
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
