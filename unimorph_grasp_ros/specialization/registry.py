"""Specialized checkpoints in a folder, one per hand, found by the hash of the hand's description.

A file `<folder>/<sha1>.pt` holds weights fine-tuned for the hand whose URDF text has that sha1 (the hash the node
keys hands by: `grasp_service.hands.description_sha1`, here `description_sha1`, the same function of the text).
Every other hand, and every file that cannot be trusted, gets the base weights: a lookup never fails, it says
which weights it chose and why. Refused: a file that does not load, one made for another hand (its recorded hash
differs from its name), one of another model version or configuration than the base weights (its layers would
not be the ones the planner runs), and one whose held-out evaluation lost in the setting asked for.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
from pathlib import Path

FORMAT = 'unimorph-specialized'
FORMAT_VERSION = 1
SETTINGS = ('pure', 'node')  # pure sampling (the paper's method) and the node's (model + refinement)
ENV_FOLDER = 'UNIMORPH_SPECIALIZED_DIR'


def description_sha1(urdf_text: str) -> str:
    """sha1 of a hand description's text: the identity the node and the specialized checkpoints share."""
    return hashlib.sha1(urdf_text.encode()).hexdigest()


def default_folder() -> Path:
    """Where `specialize` installs and the CLI looks: $UNIMORPH_SPECIALIZED_DIR, else the user's data folder."""
    if os.environ.get(ENV_FOLDER):
        return Path(os.environ[ENV_FOLDER])
    data = os.environ.get('XDG_DATA_HOME') or os.path.join(os.path.expanduser('~'), '.local', 'share')
    return Path(data) / 'unimorph_grasp_ros' / 'specialized'


def checkpoint_path(folder: str | os.PathLike, hand_sha1: str) -> Path:
    return Path(folder) / f'{hand_sha1}.pt'


def _load(path: Path) -> dict:
    import torch

    # weights_only: a file in a shared folder is data, never code to unpickle
    ck = torch.load(path, map_location='cpu', weights_only=True)
    if not isinstance(ck, dict) or 'model' not in ck or 'model_config' not in ck:
        raise ValueError('not a model checkpoint (no weights or model config)')
    return ck


def base_identity(path: str | os.PathLike | None = None) -> dict:
    """What a specialized checkpoint must share with the base weights it replaces: the model config (with its
    version). `path` None: the shipped checkpoint."""
    from ..model.checkpoint import DEFAULT_CHECKPOINT

    path = Path(path) if path else DEFAULT_CHECKPOINT
    ck = _load(path)
    return {'path': str(path), 'model_config': dict(ck['model_config'])}


def specialized_meta(ck: dict) -> dict | None:
    meta = (ck.get('meta') or {}).get('specialized')
    return meta if isinstance(meta, dict) and meta.get('format') == FORMAT else None


def meta_of(path: str | os.PathLike) -> dict | None:
    """The specialization record of the checkpoint at `path` (None if it has none)."""
    return specialized_meta(_load(Path(path)))


def check_checkpoint(path: str | os.PathLike, hand_sha1: str, base_meta: dict, setting: str | None = 'node') -> str:
    """Why the file at `path` must not serve hand `hand_sha1` in `setting` ('' if it may); `setting` None asks
    only whether it is a sound checkpoint for that hand."""
    from ..model.checkpoint import load_model

    path = Path(path)
    try:
        ck = _load(path)
    except Exception as exc:  # noqa: BLE001  any unreadable file is refused the same way
        return f'cannot be read ({type(exc).__name__}: {str(exc)[:200]})'
    meta = specialized_meta(ck)
    if meta is None:
        return 'is not a specialized checkpoint (no specialization record in its meta)'
    if int(meta.get('format_version', 0)) > FORMAT_VERSION:
        return f'has specialization format {meta.get("format_version")}, this code reads up to {FORMAT_VERSION}'
    if meta.get('hand_sha1') != hand_sha1:
        return f'was made for another hand (sha1 {str(meta.get("hand_sha1"))[:12]}, this hand {hand_sha1[:12]})'
    want, got = dict(base_meta['model_config']), dict(ck['model_config'])
    if got != want:
        if got.get('version') != want.get('version'):
            return (f'is model version {got.get("version")}, the base weights are version {want.get("version")}: '
                    'specialize the hand again')
        diff = sorted(k for k in set(want) | set(got) if want.get(k) != got.get(k))
        return f'has another model configuration than the base weights ({", ".join(diff)}): specialize again'
    if setting is not None and setting not in meta.get('use_for', ()):
        return f'lost the held-out evaluation in the {setting} setting to the base weights'
    try:
        load_model(path)
    except Exception as exc:  # noqa: BLE001
        return f'does not load ({str(exc)[:200]})'
    return ''


def find_for_hand(folder: str | os.PathLike | None, hand_sha1: str, base_meta: dict,
                  setting: str | None = 'node') -> tuple[Path | None, str]:
    """(the specialized checkpoint for hand `hand_sha1` in `folder`, or None for the base weights; a message
    saying which and why). Never raises for a bad file: it is refused with the reason."""
    if folder is None:
        return None, 'no specialized checkpoint folder: base weights'
    path = checkpoint_path(folder, hand_sha1)
    if not path.is_file():
        return None, f'no specialized checkpoint for hand {hand_sha1[:12]} in {folder}: base weights'
    why = check_checkpoint(path, hand_sha1, base_meta, setting)
    if why:
        return None, f'specialized checkpoint {path} refused: it {why}; using the base weights'
    return path, f'specialized weights for this hand: {path}'


def weights_for_hand(folder: str | os.PathLike | None, hand_sha1: str, base: str | os.PathLike | None = None,
                     setting: str | None = 'node') -> tuple[Path, str]:
    """The checkpoint to plan hand `hand_sha1` with: its specialized file where one is sound, else `base` (None:
    the shipped weights); and the message of `find_for_hand`."""
    from ..model.checkpoint import DEFAULT_CHECKPOINT

    base_path = Path(base) if base else DEFAULT_CHECKPOINT
    try:
        identity = base_identity(base_path)
    except Exception as exc:  # noqa: BLE001  the base's own loader reports it when the planner starts
        return base_path, f'base weights {base_path} unreadable ({exc}); no specialized weights looked up'
    found, message = find_for_hand(folder, hand_sha1, identity, setting)
    return (found or base_path), message


def install(checkpoint: str | os.PathLike, folder: str | os.PathLike) -> Path:
    """Copy a specialized checkpoint into `folder` as `<its hand's sha1>.pt` (atomically: a reader never sees half a
    file), with its meta beside it as JSON for people (the lookup trusts only the checkpoint)."""
    meta = specialized_meta(_load(Path(checkpoint)))
    if meta is None:
        raise ValueError(f'{checkpoint} is not a specialized checkpoint')
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    dest = checkpoint_path(folder, meta['hand_sha1'])
    tmp = dest.with_name(f'.{dest.name}.{os.getpid()}.tmp')
    shutil.copyfile(checkpoint, tmp)
    os.replace(tmp, dest)
    info = dest.with_suffix('.json')
    tmp = info.with_name(f'.{info.name}.{os.getpid()}.tmp')
    tmp.write_text(json.dumps(meta, indent=1, default=str) + '\n')
    os.replace(tmp, info)
    return dest


def uninstall(folder: str | os.PathLike, hand_sha1: str) -> bool:
    """Remove a hand's specialized checkpoint (and its JSON) from `folder`; False if there was none."""
    path = checkpoint_path(folder, hand_sha1)
    found = path.is_file()
    for p in (path, path.with_suffix('.json')):
        p.unlink(missing_ok=True)
    return found
