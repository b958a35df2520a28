"""Exported weights -> a ready model: the file the package ships and the planner loads (fp16 on disk).

Every difference between the formats that training has written over time is resolved here, so that the planner
and the probe get one kind of model: configs without later fields, weights in fp16 or fp32, and a meta with, without
or with an older form of the training hands' frame (`TrainingFrame`).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from .network import MODEL_VERSION, ModelConfig, UniMorphGrasp

DEFAULT_CHECKPOINT = Path(__file__).resolve().parent.parent / 'checkpoints' / 'unimorph_v2.pt'
#: mean approach axis (root frame) of the 33 hands the step-6000 network trained on (the 3 embedded, random_hand
#: 0-29); all of them lie within TRAINING_SPREAD of it (measured 1-37 degrees; test_hand_frame.py checks the embedded
#: three and three random ones). Exports since carry their own (meta 'training_frame', training/root_variants.py);
#: these stand in for files that predate that meta.
TRAINING_APPROACH = np.array([0.13444256, -0.47180216, 0.87139424])
TRAINING_SPREAD = float(np.deg2rad(37.0))  # already rounded up: no SPREAD_TOLERANCE on top
#: added to a file's measured spread: the training hand that sets the spread must not be re-rooted by rounding
#: (barrett_like sits on the edge)
SPREAD_TOLERANCE = float(np.deg2rad(1.0))


class CheckpointError(ValueError):
    """A checkpoint that cannot be used: missing, unreadable, or of another model version."""


@dataclass(frozen=True)
class TrainingFrame:
    """Where the training hands' palms faced in their own root frames: the mean approach axis, and the angle (rad)
    from it within which a hand is planned as it is; outside it is re-rooted (planning/hand_frame.py)."""

    approach: np.ndarray
    spread: float


def training_frame(meta: dict) -> TrainingFrame:
    """The frame of a file's meta: the hands' own frames when recorded (`own_approach` / `own_spread`), else all
    hands' (root-variant copies included: exports that record only those), else the step-6000 constants."""
    frame = meta.get('training_frame')
    if not frame:
        return TrainingFrame(TRAINING_APPROACH, TRAINING_SPREAD)
    spread = float(frame.get('own_spread', frame['spread'])) + SPREAD_TOLERANCE
    return TrainingFrame(np.asarray(frame.get('own_approach', frame['approach'])), spread)


def read_weights(path: str | Path) -> tuple[dict, dict]:
    """fp32 state dict and complete model config of an export or a run's last.pt (what `--init` starts from)."""
    ck = torch.load(path, map_location='cpu', weights_only=False)
    return _fp32(ck['model']), _config(ck['model_config'])


def load_model(path: str | Path | None = None) -> UniMorphGrasp:
    """Weights exported by training/train.py in eval mode, with the file's meta (what it was trained on) as
    `meta` and its training hands' frame as `training_frame`."""
    path = Path(path) if path else DEFAULT_CHECKPOINT
    if not path.is_file():
        raise FileNotFoundError(f'no diffusion checkpoint at {path}: train one (unimorph-grasp train) or use '
                                'the optimization planner')
    try:
        ck = torch.load(path, map_location='cpu', weights_only=False)
        cfg, state, meta = _config(ck['model_config']), ck['model'], dict(ck.get('meta') or {})
        frame = training_frame(meta)
    except Exception as exc:  # noqa: BLE001 - any unreadable file is the same error to the caller
        raise CheckpointError(f'cannot read diffusion checkpoint {path}: {exc}') from exc
    if cfg['version'] != MODEL_VERSION:
        raise CheckpointError(f'checkpoint {path} is model version {cfg["version"]}, this code runs '
                              f'version {MODEL_VERSION}: retrain or use a matching checkpoint')
    model = UniMorphGrasp(ModelConfig(**cfg))
    try:
        model.load_state_dict(_fp32(state))
    except RuntimeError as exc:
        raise CheckpointError(f'checkpoint {path} does not fit its model config: {exc}') from exc
    model.meta, model.training_frame = meta, frame
    return model.eval()


def _config(cfg: dict) -> dict:
    """A file's model config with the fields it predates: version 1 files have none, exports made before the
    support embedding have no 'support' (and were trained without it)."""
    return {'version': 1, 'support': False} | dict(cfg)


def _fp32(state: dict) -> dict:
    return {k: v.float() if v.is_floating_point() else v for k, v in state.items()}
