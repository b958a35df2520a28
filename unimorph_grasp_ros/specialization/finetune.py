"""Stage 3: the base weights fine-tuned on the hand's grasps (plus a replay share of the base dataset), for as
long as the time box allows, resumable from the run's last.pt.

The step count is not known before the first steps are timed, so the learning-rate schedule's length is
re-planned every few steps from the measured step time: warm-up, then a cosine that ends with the time box.
The export is planned in the hand's own root frame (its `training_frame` is the hand's): the planner then does
not re-root the hand, and the weights run in the frame they were fine-tuned in.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

import numpy as np
import torch

from ..synthesis.dataset import load_dataset_hand, load_records
from ..training.batches import TrainingSet
from ..training.data import object_cloud, training_set
from ..training.root_variants import training_frame
from ..training.train import TrainConfig, Trainer
from .config import FinetuneSettings

CHUNK = 25  # steps between re-plans of the schedule (and progress lines)


def replay_set(root: Path, share: float, own_objects: int, hands: int, seed: int,
               num_points: int) -> TrainingSet | None:
    """Grasps of the base dataset on about share / (1 - share) x `own_objects` objects of `hands` seeded hands:
    that share of the batches' objects then comes from the data the base weights learned. None for no replay."""
    if share <= 0 or root is None or not (Path(root) / 'manifest.json').is_file():
        return None
    import json
    rng = np.random.default_rng([seed, 4242])
    all_hands = sorted(json.loads((Path(root) / 'manifest.json').read_text())['per_hand'])
    chosen = sorted(rng.choice(all_hands, min(hands, len(all_hands)), replace=False).tolist())
    rec = load_records(root, 'train', chosen)
    keys = [(o, round(float(s), 4)) for o, s in zip(rec['object_id'], rec['object_scale'])]
    uniq = sorted(set(keys))
    want = min(len(uniq), max(1, round(own_objects * share / (1.0 - share))))
    picked = sorted(uniq[i] for i in rng.choice(len(uniq), want, replace=False))
    index = {k: i for i, k in enumerate(picked)}
    keep = np.array([k in index for k in keys])
    clouds = [object_cloud(o, s, num_points) for o, s in picked]
    return TrainingSet([load_dataset_hand(root, h) for h in rec['hand_ids']], [c[0] for c in clouds],
                       [c[1] for c in clouds], rec['hand_index'][keep],
                       np.array([index[k] for k, ok in zip(keys, keep) if ok]), rec['t'][keep], rec['rot6d'][keep],
                       rec['angles'][keep], [c[2] for c in clouds])


def merged(a: TrainingSet, b: TrainingSet | None) -> TrainingSet:
    """`a` then `b` in one set (b's hand and object indices shifted past a's)."""
    if b is None:
        return a
    cat = np.concatenate
    return TrainingSet(a.hands + b.hands, a.object_points + b.object_points, a.object_normals + b.object_normals,
                       cat([a.hand_idx, b.hand_idx + len(a.hands)]),
                       cat([a.object_idx, b.object_idx + len(a.object_points)]), cat([a.position, b.position]),
                       cat([a.rot6d, b.rot6d]), cat([a.q24, b.q24]),
                       (a.surface_normals or a.object_normals) + (b.surface_normals or b.object_normals))


def _spent(trainer: Trainer) -> float:
    return float(trainer.history[-1]['time']) if trainer.history else 0.0


def _step_seconds(trainer: Trainer) -> float | None:
    """Mean seconds per step of the run so far: steadier than a recent window on a shared machine, so the planned
    length (and with it the learning rate) moves little between re-plans."""
    return _spent(trainer) / len(trainer.history) if trainer.history else None


def train_for(trainer: Trainer, seconds: float, max_steps: int, progress: bool) -> None:
    """Train until `seconds` of training time (all calls of this run together) or `max_steps`, re-planning the
    schedule's length from the measured step time."""
    while True:
        left = seconds - _spent(trainer)
        if left <= 0 or (max_steps and trainer.step >= max_steps):
            return
        per = _step_seconds(trainer)
        total = trainer.step + (int(left / per) if per else 4 * CHUNK)
        if max_steps:
            total = min(total, max_steps)
        trainer.cfg.steps = max(total, trainer.step + 1)
        before = trainer.step
        trainer.fit(steps=min(trainer.step + CHUNK, trainer.cfg.steps), progress=False, time_limit=left)
        if trainer.step == before:  # the time ran out before a step
            return
        if progress:
            last = trainer.history[-1]
            print(f'[specialize] finetune step {trainer.step}/{trainer.cfg.steps} (planned), loss {last["total"]:.3f}, '
                  f'{_spent(trainer):.0f}/{seconds:.0f} s', file=sys.stderr, flush=True)


def finetune(data_root: Path, mesh_paths: tuple[str, ...], run_dir: Path, base: str | Path,
             base_data: Path | None, s: FinetuneSettings, seed: int, seconds: float, threads: int,
             progress: bool) -> dict:
    """Fine-tune `base` on the hand's dataset; writes `run_dir/export.pt` (planner weights, the hand's frame)."""
    torch.set_num_threads(threads or os.cpu_count() or 1)
    own = training_set(data_root, 'train', num_points=s.cloud_points, mesh_paths=mesh_paths)
    if len(own) == 0:
        raise ValueError(f'no grasps of the hand in {data_root} to fine-tune on')
    replay = replay_set(base_data, s.replay, len(own.object_points), s.replay_hands, seed, s.cloud_points)
    data = merged(own, replay)
    hand = own.hands[0]
    cfg = TrainConfig(steps=max(s.max_steps, 1) if s.max_steps else 10**6, lr=s.lr, warmup=s.warmup,
                      objects_per_batch=s.objects_per_batch, grasps_per_object=s.grasps_per_object, seed=seed,
                      checkpoint_every=CHUNK)
    trainer = Trainer(data, run_dir, None, cfg, init=base)
    if progress:
        print(f'[specialize] finetune: {len(own)} grasps of the hand on {len(own.object_points)} objects'
              + (f', replay {len(replay)} grasps of {len(replay.hands)} base hands on {len(replay.object_points)} '
                 'objects' if replay is not None else ', no replay') + f'; from step {trainer.step}',
              file=sys.stderr, flush=True)
    train_for(trainer, seconds, s.max_steps, progress)
    trainer.save()
    export = trainer.export(Path(run_dir) / 'export.pt', {'steps': trainer.step, 'init': str(base)})
    _own_frame(export, hand)
    last = trainer.history[-1] if trainer.history else {}
    return {'export': str(export), 'steps': trainer.step, 'train_seconds': round(_spent(trainer), 1),
            'grasps': len(own), 'objects': len(own.object_points),
            'replay_grasps': len(replay) if replay is not None else 0,
            'replay_objects': len(replay.object_points) if replay is not None else 0,
            'replay_share': s.replay if replay is not None else 0.0, 'lr': s.lr,
            'batch': f'{s.objects_per_batch} objects x {s.grasps_per_object} grasps',
            'final_loss': last.get('total'), 'first_loss': trainer.history[0]['total'] if trainer.history else None}


def _own_frame(path: Path, hand) -> None:
    """Set the export's training frame to the hand's own (the replay hands' frames would make the planner re-root
    it, into a frame these weights were not fine-tuned in)."""
    ck = torch.load(path, map_location='cpu', weights_only=True)
    ck['meta'] = dict(ck.get('meta') or {}) | {'training_frame': training_frame([hand])}
    tmp = path.with_name(path.name + '.tmp')
    torch.save(ck, tmp)
    os.replace(tmp, path)

