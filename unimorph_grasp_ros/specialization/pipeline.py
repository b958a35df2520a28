"""`specialize`: check -> synthesize -> finetune -> evaluate -> report for one hand, in a run folder that a rerun
resumes at its first unfinished stage (`state.json`).

Run folder:
    state.json            hand, settings, each finished stage's results
    hand.json             the check: identity (description sha1), mapping
    data/                 the hand's verified grasps (the data engine's dataset format)
    finetune/             the training run (last.pt: resume point) and export.pt
    evaluation.json       every held-out cell (proposals and verdicts)
    specialized.pt/.json  the checkpoint with its meta; report.png
Where the specialized weights win a setting, the checkpoint is installed into the checkpoint folder as
`<sha1>.pt` (registry), which the CLI and the node look the hand up in.
"""

from __future__ import annotations

import os
import shlex
import sys
import time
from collections.abc import Callable
from pathlib import Path

import torch

from .check import check_hand, hand_mesh_paths
from .config import SpecializeConfig, repo_base_data
from .registry import FORMAT, FORMAT_VERSION, description_sha1, install
from .state import STAGES, RunState, write_json


def _log(msg: str) -> None:
    print(f'[specialize] {msg}', file=sys.stderr, flush=True)


def _file_sha1(path: Path) -> str:
    import hashlib
    return hashlib.sha1(Path(path).read_bytes()).hexdigest()


class Specialization:
    """One run: the hand, its folder and settings; `run()` does what is left."""

    def __init__(self, urdf: str | os.PathLike, out: str | os.PathLike, config: SpecializeConfig | None = None,
                 checkpoint_dir: str | os.PathLike | None = None, mesh_paths: list[str] | tuple[str, ...] = (),
                 progress: bool = True, command: str = ''):
        from ..model.checkpoint import DEFAULT_CHECKPOINT

        self.urdf = Path(urdf).resolve()
        self.out = Path(out)
        self.mesh_paths = hand_mesh_paths(self.urdf, mesh_paths)
        self.sha1 = description_sha1(self.urdf.read_text())
        cfg = config or SpecializeConfig()
        settings = cfg.to_dict() | {'base': str(Path(cfg.base).resolve()) if cfg.base else str(DEFAULT_CHECKPOINT)}
        if settings['base_data'] is None:
            settings['base_data'] = str(repo_base_data()) if repo_base_data() else None
        self.state = RunState.open(self.out, self.sha1, settings)
        self.config = SpecializeConfig.from_dict(self.state.settings)
        paths = {'base': None, 'base_data': None}  # recorded resolved: compare the rest
        if cfg.to_dict() | paths != self.config.to_dict() | paths:
            _log(f'resuming {self.out} with its recorded settings (minutes {self.config.minutes}, seed '
                 f'{self.config.seed}); the command line\'s differ')
        self.checkpoint_dir = Path(checkpoint_dir) if checkpoint_dir is not None else None
        self.progress, self.command = progress, command

    # -- stages ---------------------------------------------------------------------------------------------
    def run(self, stop_after: str | None = None, on_stage: Callable[[str], None] | None = None) -> dict:
        """Every unfinished stage in order (up to `stop_after`); the record of the finished ones."""
        if stop_after is not None and stop_after not in STAGES:
            raise ValueError(f'stop_after must be one of {STAGES}')
        for stage in STAGES:
            if self.state.done(stage):
                _log(f'{stage}: done earlier, kept')
            else:
                if on_stage is not None:
                    on_stage(stage)
                t0 = time.monotonic()
                _log(f'{stage}: {self._describe(stage)}')
                result = getattr(self, f'_{stage}')()
                result['stage_seconds'] = round(time.monotonic() - t0, 1)
                self.state.finish(stage, result)
            if stage == stop_after:
                break
        return self.state.data['stages']

    def _describe(self, stage: str) -> str:
        c = self.config
        return {'check': f'{self.urdf}',
                'synthesize': f'verified grasps on training objects for up to {c.seconds("synthesize"):.0f} s',
                'finetune': f'the base weights on them for up to {c.seconds("finetune"):.0f} s',
                'evaluate': f'base vs specialized on held-out objects for up to {c.seconds("evaluate"):.0f} s',
                'report': 'checkpoint, meta, PNG'}[stage]

    def _check(self) -> dict:
        result = check_hand(self.urdf, self.mesh_paths)
        write_json(self.out / 'hand.json', result)
        _log(f'hand {result["name"]}: {result["dof"]} DoF, fingers {", ".join(result["fingers"])}, sha1 '
             f'{result["sha1"][:12]}')
        return result

    def _hand(self):
        from ..morphology import load_hand
        return load_hand(self.urdf, mesh_search_paths=list(self.mesh_paths))

    def _synthesize(self) -> dict:
        from .synthesize import synthesize_hand
        c = self.config
        result = synthesize_hand(self.urdf, self.mesh_paths, self.out / 'data', c.synthesis, c.seed, c.workers,
                                 c.seconds('synthesize'), self.progress)
        _log(f'synthesize: {result["grasps"]} verified grasps on {result["objects_with_grasps"]} of '
             f'{result["objects"]} objects, yield {result["yield"]:.1%}, pass rate {result["pass_rate"]:.1%}, '
             f'{result["seconds"]:.0f} s')
        if result['grasps'] == 0:
            raise ValueError(f'the data engine verified no grasp of this hand on {result["objects"]} objects: '
                             'nothing to fine-tune on (check its mapping with `unimorph-grasp hand`)')
        return result

    def _finetune(self) -> dict:
        from .finetune import finetune
        c = self.config
        base_data = Path(c.base_data) if c.base_data and c.finetune.replay > 0 else None
        if c.finetune.replay > 0 and base_data is None:
            _log('finetune: no base dataset (--base-data) here: the hand\'s data alone')
        result = finetune(self.out / 'data', self.mesh_paths, self.out / 'finetune', c.base, base_data, c.finetune,
                          c.seed, c.seconds('finetune'), c.threads, self.progress)
        _log(f'finetune: {result["steps"]} steps in {result["train_seconds"]:.0f} s, loss {result["first_loss"]:.3f}'
             f' -> {result["final_loss"]:.3f}')
        return result

    def _evaluate(self) -> dict:
        from ..evaluation import held_out_objects
        from .evaluate import evaluate
        c, e = self.config, self.config.evaluation
        weights = {'base': c.base, 'specialized': self.state.result('finetune')['export']}
        result = evaluate(self._hand(), weights, held_out_objects(e.objects), e.settings, e.samples, c.seed + 1,
                          c.workers, c.seconds('evaluate'), self.out / 'evaluation.json', self.progress)
        for s in e.settings:
            b, sp = result['rows'][f'base|{s}'], result['rows'][f'specialized|{s}']
            _log(f'evaluate {s}: base {b["paper"]} / {b["robust"]}, specialized {sp["paper"]} / {sp["robust"]} of '
                 f'{b["proposed"]} (paper / robust): specialized {"wins" if result["wins"][s] else "does not win"}')
        return result

    def _report(self) -> dict:
        from .report import plot_report
        ev = self.state.result('evaluate')
        use_for = [s for s, won in ev['wins'].items() if won]
        path = self._write_checkpoint(use_for)
        installed = None
        if use_for and self.checkpoint_dir is not None:
            installed = str(install(path, self.checkpoint_dir))
            _log(f'report: specialized weights win ({", ".join(use_for)}): installed as {installed}')
        elif use_for:
            _log(f'report: specialized weights win ({", ".join(use_for)}); no checkpoint folder given, so not '
                 f'installed: {path}')
        else:
            _log(f'report: the specialized weights do not beat the base weights on the held-out objects: nothing '
                 f'installed; the base weights stay in use for this hand ({path} is kept for inspection)')
        import json
        cells = json.loads((self.out / 'evaluation.json').read_text())['cells']
        hand = self.state.result('check')
        png = plot_report(ev, f'{hand["name"]} ({hand["dof"]} DoF): base vs specialized weights',
                          self.out / 'report.png', self._hand(), cells)
        _log(f'report: {png}')
        return {'checkpoint': str(path), 'use_for': use_for, 'installed': installed, 'png': str(png)}

    def _write_checkpoint(self, use_for: list[str]) -> Path:
        """The export with its specialization record: what the lookup checks (hand hash, use_for) and what a
        person wants to know (data, steps, evaluation, pass rates)."""
        st = self.state
        ck = torch.load(st.result('finetune')['export'], map_location='cpu', weights_only=True)
        syn = st.result('synthesize')
        record = {'format': FORMAT, 'format_version': FORMAT_VERSION, 'hand_sha1': self.sha1,
                  'hand_name': st.result('check')['name'], 'hand_id': st.result('check')['hand_id'],
                  'urdf': str(self.urdf), 'use_for': use_for,
                  'base': self.config.base, 'base_sha1': _file_sha1(Path(self.config.base)),
                  'data': {k: syn[k] for k in ('grasps', 'objects', 'objects_with_grasps', 'candidates', 'checked',
                                               'verified', 'yield', 'pass_rate', 'profile', 'seconds')},
                  'finetune': {k: v for k, v in st.result('finetune').items() if k != 'export'},
                  'evaluation': {k: st.result('evaluate')[k] for k in ('objects', 'samples_per_object', 'rows',
                                                                        'wins')},
                  'minutes': self.config.minutes, 'seed': self.config.seed, 'command': self.command,
                  'created': time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())}
        ck['meta'] = dict(ck.get('meta') or {}) | {'specialized': record}
        path = self.out / 'specialized.pt'
        tmp = path.with_name(path.name + '.tmp')
        torch.save(ck, tmp)
        os.replace(tmp, path)
        write_json(self.out / 'specialized.json', record)
        return path


def command_line() -> str:
    return 'unimorph-grasp ' + ' '.join(shlex.quote(a) for a in sys.argv[1:])
