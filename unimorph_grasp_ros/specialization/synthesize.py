"""Stage 2: verified grasps of the hand on training-split objects, by the data engine, time-boxed and resumable
(whole shards: a rerun skips every shard file that exists)."""

from __future__ import annotations

import json
from pathlib import Path

from ..synthesis.dataset import shard_meta
from ..synthesis.engine import EngineConfig
from ..synthesis.generate import HandSource, RunConfig, generate
from ..synthesis.optimizer import OptimizerConfig
from .config import SynthesisSettings


def synthesize_hand(urdf: Path, mesh_paths: tuple[str, ...], root: Path, s: SynthesisSettings, seed: int,
                    workers: int, seconds: float, progress: bool) -> dict:
    """Grow the hand's dataset in `root` for up to `seconds`; its statistics (grasps, yield, pass rate)."""
    source = HandSource(f'file:{Path(urdf).name}', Path(urdf).read_text(), tuple(mesh_paths))
    engine = EngineConfig(candidates=s.candidates, grasps_per_object=s.grasps_per_object, profile=s.profile,
                          optimizer=OptimizerConfig(steps=s.steps))
    cfg = RunConfig(Path(root), 'train', s.max_objects, s.shard_size, seed, workers, engine)
    out = generate(cfg, [source], command='unimorph-grasp specialize', progress=progress, time_limit=seconds)
    stats = dataset_stats(root)
    return stats | {'seconds': round(out['seconds'], 1), 'complete': out['remaining'] == 0}


def dataset_stats(root: Path) -> dict:
    """Totals of a one-hand dataset from its shards' metadata: what the engine tried and what passed."""
    manifest = json.loads((Path(root) / 'manifest.json').read_text())
    keys = ('candidates', 'plausible', 'checked', 'verified')
    tot = dict.fromkeys(keys, 0) | {'objects': 0, 'worker_seconds': 0.0}
    for entry in manifest['shards']:
        for o in shard_meta(Path(root) / entry['file'])['objects']:
            tot['objects'] += 1
            tot['worker_seconds'] += o['seconds_optimize'] + o['seconds_verify']
            for k in keys:
                tot[k] += o[k]
    return {'grasps': manifest['num_grasps'], 'objects': tot['objects'],
            'objects_with_grasps': manifest['num_objects_with_grasps'], 'candidates': tot['candidates'],
            'checked': tot['checked'], 'verified': tot['verified'],
            'yield': round(tot['verified'] / max(tot['candidates'], 1), 4),
            'pass_rate': round(tot['verified'] / max(tot['checked'], 1), 4),
            'worker_seconds': round(tot['worker_seconds'], 1), 'profile': manifest['generator']['profile']}
