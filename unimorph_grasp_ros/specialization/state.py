"""`state.json` of a specialization run: its hand, settings and finished stages, so a rerun resumes at the first
unfinished stage. Written atomically after every change: an interrupted run leaves the last finished stage."""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

STAGES = ('check', 'synthesize', 'finetune', 'evaluate', 'report')
STATE_FORMAT = 'unimorph-specialize-run'


def write_json(path: Path, data) -> None:
    """Atomic JSON write (tmp file + rename): a reader sees the old file or the new one, never half."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    tmp.write_text(json.dumps(data, indent=1, default=str) + '\n')
    os.replace(tmp, path)


class RunState:
    """The run folder's record. `stages[name]` holds a finished stage's results; `partial[name]` what an
    unfinished one must keep across an interruption (e.g. the fine-tuning's planned step count)."""

    def __init__(self, out: Path, data: dict):
        self.out, self.data = Path(out), data

    @property
    def path(self) -> Path:
        return self.out / 'state.json'

    @classmethod
    def open(cls, out: str | os.PathLike, hand_sha1: str, settings: dict) -> RunState:
        """The run in `out` (a new one if there is none). A folder of another hand is refused; settings are the
        recorded ones when the run exists (a resumed run must continue what it started)."""
        out = Path(out)
        path = out / 'state.json'
        if path.is_file():
            data = json.loads(path.read_text())
            if data.get('format') != STATE_FORMAT:
                raise ValueError(f'{path} is not a specialization run record')
            if data['hand_sha1'] != hand_sha1:
                raise ValueError(f'{out} holds a specialization of another hand (sha1 {data["hand_sha1"][:12]}, '
                                 f'this hand {hand_sha1[:12]}): use another --out')
            return cls(out, data)
        state = cls(out, {'format': STATE_FORMAT, 'hand_sha1': hand_sha1, 'settings': settings,
                          'started': time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime()), 'stages': {},
                          'partial': {}})
        state.save()
        return state

    @property
    def settings(self) -> dict:
        return self.data['settings']

    def done(self, stage: str) -> bool:
        return stage in self.data['stages']

    def result(self, stage: str) -> dict:
        return self.data['stages'][stage]

    def next_stage(self) -> str | None:
        return next((s for s in STAGES if not self.done(s)), None)

    def finish(self, stage: str, result: dict) -> None:
        self.data['stages'][stage] = result
        self.data['partial'].pop(stage, None)
        self.save()

    def partial(self, stage: str) -> dict:
        return self.data['partial'].setdefault(stage, {})

    def save(self) -> None:
        write_json(self.path, self.data)
