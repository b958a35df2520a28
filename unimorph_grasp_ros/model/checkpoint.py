"""Exported weights <-> a ready model: the file the package ships and the planner loads (fp16 on disk).

A file may carry a low-noise expert beside the base network (`low_noise`: its weights, config and max_t;
model/experts.py); it then loads as a NoiseExperts pair."""

from __future__ import annotations

from pathlib import Path

import torch

from .experts import NoiseExperts
from .network import MODEL_VERSION, ModelConfig, UniMorphGrasp

DEFAULT_CHECKPOINT = Path(__file__).resolve().parent.parent / 'checkpoints' / 'unimorph_v2.pt'


class CheckpointError(ValueError):
    """A checkpoint that cannot be used: missing, unreadable, or of another model version."""


def load_model(path: str | Path | None = None) -> UniMorphGrasp | NoiseExperts:
    """Weights exported by training/train.py (fp16 on disk, fp32 in memory), in eval mode; the file's meta (what
    it was trained on, e.g. 'training_frame') as the model's `meta`."""
    path = Path(path) if path else DEFAULT_CHECKPOINT
    if not path.is_file():
        raise FileNotFoundError(f'no diffusion checkpoint at {path}: train one (unimorph-grasp train) or use '
                                'the optimization planner')
    try:
        ck = torch.load(path, map_location='cpu', weights_only=False)
        cfg, state = dict(ck['model_config']), ck['model']
        low, meta = ck.get('low_noise'), dict(ck.get('meta') or {})
        low_parts = None if low is None else (dict(low['model_config']), low['model'], int(low['max_t']))
    except Exception as exc:  # noqa: BLE001 - any unreadable file is the same error to the caller
        raise CheckpointError(f'cannot read diffusion checkpoint {path}: {exc}') from exc
    base = _network(path, cfg, state)
    if low_parts is None:
        model = base.eval()
    else:
        try:
            model = NoiseExperts(base, _network(path, low_parts[0], low_parts[1]), low_parts[2]).eval()
        except ValueError as exc:
            raise CheckpointError(f'checkpoint {path}: {exc}') from exc
    model.meta = meta
    return model


def _network(path: Path, cfg: dict, state: dict) -> UniMorphGrasp:
    if cfg.get('version', 1) != MODEL_VERSION:
        raise CheckpointError(f'checkpoint {path} is model version {cfg.get("version", 1)}, this code runs '
                              f'version {MODEL_VERSION}: retrain or use a matching checkpoint')
    cfg.setdefault('support', False)  # exports made before the support embedding existed
    model = UniMorphGrasp(ModelConfig(**cfg))
    try:
        model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in state.items()})
    except RuntimeError as exc:
        raise CheckpointError(f'checkpoint {path} does not fit its model config: {exc}') from exc
    return model


def with_low_noise_expert(base_path: str | Path, low_path: str | Path, max_t: int, out: str | Path) -> Path:
    """One file holding the base network of `base_path` and, as its low-noise expert for t <= max_t, the network
    of `low_path` (both exports of training/train.py; a base that already has an expert keeps only its base)."""
    base = torch.load(base_path, map_location='cpu', weights_only=False)
    low = torch.load(low_path, map_location='cpu', weights_only=False)
    ck = {'model': base['model'], 'model_config': base['model_config'], 'step': base.get('step'),
          'meta': dict(base.get('meta', {})) | {'low_noise_from': str(low_path)},
          'low_noise': {'model': low['model'], 'model_config': low['model_config'], 'max_t': int(max_t),
                        'step': low.get('step'), 'meta': low.get('meta', {})}}
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    tmp = out.with_name(out.name + '.tmp')
    torch.save(ck, tmp)
    try:
        load_model(tmp)  # fails here, not in the planner, if the pair does not fit together
    except Exception:
        tmp.unlink()
        raise
    tmp.replace(out)
    return out
