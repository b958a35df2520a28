"""Exported weights <-> a ready model: the file the package ships and the planner loads (fp16 on disk)."""

from __future__ import annotations

from pathlib import Path

import torch

from .network import MODEL_VERSION, ModelConfig, UniMorphGrasp

DEFAULT_CHECKPOINT = Path(__file__).resolve().parent.parent / 'checkpoints' / 'unimorph_v2.pt'


class CheckpointError(ValueError):
    """A checkpoint that cannot be used: missing, unreadable, or of another model version."""


def load_model(path: str | Path | None = None) -> UniMorphGrasp:
    """Weights exported by training/train.py (fp16 on disk, fp32 in memory), in eval mode."""
    path = Path(path) if path else DEFAULT_CHECKPOINT
    if not path.is_file():
        raise FileNotFoundError(f'no diffusion checkpoint at {path}: train one (unimorph-grasp train) or use '
                                'the optimization planner')
    try:
        ck = torch.load(path, map_location='cpu', weights_only=False)
        cfg = dict(ck['model_config'])
        state = ck['model']
    except Exception as exc:  # noqa: BLE001 - any unreadable file is the same error to the caller
        raise CheckpointError(f'cannot read diffusion checkpoint {path}: {exc}') from exc
    if cfg.get('version', 1) != MODEL_VERSION:
        raise CheckpointError(f'checkpoint {path} is model version {cfg.get("version", 1)}, this code runs '
                              f'version {MODEL_VERSION}: retrain or use a matching checkpoint')
    cfg.setdefault('support', False)  # exports made before the support embedding existed
    model = UniMorphGrasp(ModelConfig(**cfg))
    try:
        model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in state.items()})
    except RuntimeError as exc:
        raise CheckpointError(f'checkpoint {path} does not fit its model config: {exc}') from exc
    return model.eval()
