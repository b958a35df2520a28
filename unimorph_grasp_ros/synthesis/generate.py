"""Dataset generation: hands x objects x grasps-per-object, in worker processes, resumable shard by shard.

Each worker takes a whole shard (one hand, a few objects), runs the synthesis job of every object with its own
in-process verifier, and writes the shard atomically. A rerun with the same arguments plans the same shards and
skips every shard file that exists, so an interrupted run loses at most the shards in flight.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import time
from dataclasses import dataclass, field
from pathlib import Path

from ..morphology import EMBEDDED_HANDS, Hand, embedded_hands_dir, load_hand
from .dataset import ShardPlan, hand_mesh_paths, plan_shards, shard_meta, update_manifest, write_hand, write_shard
from .engine import EngineConfig, synthesize_object
from .handinfo import hand_info
from .optimizer import OptimizerConfig


@dataclass
class HandSource:
    """Where a hand came from (recorded in the dataset), its URDF text, and the folders its mesh paths are
    resolved against (a URDF file's own folder: its text alone, copied into a dataset, has lost that)."""

    source: str
    urdf: str
    mesh_paths: tuple[str, ...] = ()

    def load(self) -> Hand:
        return load_hand(self.urdf, mesh_search_paths=list(self.mesh_paths))


def urdf_mesh_paths(path: str | os.PathLike) -> tuple[str, ...]:
    """The folders `load_urdf` searches for the meshes of a URDF read from `path` (its folder for relative
    paths, the folder above too for package:// URIs), as search paths: its text then loads the same meshes
    from anywhere, as `plan --urdf` loads the file itself."""
    folder = Path(path).resolve().parent
    return (str(folder), str(folder.parent))


def resolve_hands(specs: list[str], mesh_paths: list[str] | tuple[str, ...] = ()) -> list[HandSource]:
    """`embedded` (the three shipped hands), an embedded hand's name, `random:A-B` (random_hand seeds A..B,
    inclusive) or `random:S`, `coupled:A-B` / `coupled:S` (coupled_hand seeds), or a URDF path (its meshes
    looked up beside it, as `plan --urdf` does, then in `mesh_paths`)."""
    out: list[HandSource] = []
    extra = tuple(str(Path(p).resolve()) for p in mesh_paths)
    for spec in specs:
        if spec == 'embedded':
            out += resolve_hands(list(EMBEDDED_HANDS))
        elif spec in EMBEDDED_HANDS:
            out.append(HandSource(f'embedded:{spec}', (embedded_hands_dir() / f'{spec}.urdf').read_text()))
        elif spec.startswith(('random:', 'coupled:')):
            from ..morphology.random_hand import coupled_hand, random_hand
            kind, _, seeds = spec.partition(':')
            make, source = (random_hand, 'random_hand') if kind == 'random' else (coupled_hand, 'coupled_hand')
            lo, _, hi = seeds.partition('-')
            for s in range(int(lo), int(hi or lo) + 1):
                out.append(HandSource(f'{source}:{s}', make(s)))
        else:
            path = Path(spec)
            if not path.is_file():
                raise ValueError(f'hand {spec!r}: not "embedded", an embedded hand {EMBEDDED_HANDS}, random:A-B, '
                                 'coupled:A-B or a file')
            out.append(HandSource(f'file:{path.name}', path.read_text(), urdf_mesh_paths(path) + extra))
    return out


def dataset_hands(root: Path, mesh_paths: list[str] | tuple[str, ...] = ()) -> list[HandSource]:
    """The hands a dataset was made with, from its own copies (resume must not depend on generators that may
    have changed since), with the mesh folders recorded for them and then `mesh_paths`."""
    import json
    manifest = json.loads((Path(root) / 'manifest.json').read_text())
    return [HandSource(h['source'], (Path(root) / 'hands' / f'{h["hand_id"]}.urdf').read_text(),
                       hand_mesh_paths(root, h['hand_id']) + tuple(mesh_paths))
            for h in manifest['generator']['hands']]


def run_config_from_manifest(root: Path, workers: int) -> RunConfig:
    """The RunConfig recorded by the run that started a dataset (for --resume)."""
    import json
    g = json.loads((Path(root) / 'manifest.json').read_text())['generator']
    eng = EngineConfig(candidates=g['candidates'], grasps_per_object=g['grasps_per_object'],
                       cloud_points=g['cloud_points'], profile=g['profile'], robust_metric=g['robust_metric'],
                       optimizer=OptimizerConfig(steps=g['steps']))
    return RunConfig(Path(root), g['split'], g['objects_per_hand'], g['shard_size'], g['seed'], workers, eng)


def _code_version() -> str:
    import subprocess
    try:
        out = subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], cwd=Path(__file__).parent, text=True,
                             capture_output=True, timeout=10)
        return out.stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ''


@dataclass
class RunConfig:
    root: Path
    split: str = 'train'
    objects_per_hand: int = 40
    shard_size: int = 8
    seed: int = 0
    workers: int = 2
    engine: EngineConfig = field(default_factory=EngineConfig)


def _worker_init() -> None:
    import torch
    os.environ['OMP_NUM_THREADS'] = '1'
    torch.set_num_threads(1)


def run_shard(root: Path, plan: ShardPlan, source: HandSource | str, cfg: EngineConfig, seed: int,
              events=None) -> dict:
    """Synthesize every object of one shard and write it; returns the shard's metadata."""
    hand = source.load() if isinstance(source, HandSource) else load_hand(source)
    info = hand_info(hand)
    results = []
    for oid in plan.object_ids:
        res = synthesize_object(hand, oid, seed, cfg, info=info, workers=1)
        results.append(res)
        if events is not None:
            events.put((plan.hand_id, res.candidates, res.verified, res.seconds_optimize + res.seconds_verify))
    write_shard(root, plan, hand, results)
    return shard_meta(Path(root) / plan.relpath)


def extension_error(old: dict, new: dict) -> str:
    """Why `new` settings cannot continue a dataset made with `old` ('' if they can). A dataset may grow: more
    hands appended to the list, or more objects per hand when the old count fills whole shards, because both
    leave every existing shard's plan unchanged; anything else would mix incompatible shards."""
    fixed = [k for k in old if k not in ('hands', 'objects_per_hand') and old[k] != new.get(k)]
    if fixed:
        return ', '.join(f'{k}: {old[k]!r} -> {new.get(k)!r}' for k in fixed)
    if new['hands'][:len(old['hands'])] != old['hands']:
        return 'the hand list must start with the hands of the dataset, in order'
    if new['objects_per_hand'] != old['objects_per_hand']:
        grows = 0 < old['objects_per_hand'] < new['objects_per_hand'] or new['objects_per_hand'] == 0
        if not grows or old['objects_per_hand'] % old['shard_size']:
            return (f'objects_per_hand {old["objects_per_hand"]} -> {new["objects_per_hand"]}: it may only grow, '
                    'from a multiple of shard_size')
    return ''


def _new_stats() -> dict:
    return {'objects': 0, 'candidates': 0, 'verified': 0, 'shards': 0, 'worker_seconds': 0.0}


def pending_shards(cfg: RunConfig, hands: list[Hand]) -> tuple[list[ShardPlan], list[ShardPlan]]:
    """(all planned shards, those without a shard file yet)."""
    plans = plan_shards(hands, cfg.split, cfg.objects_per_hand, cfg.shard_size)
    return plans, [p for p in plans if not (cfg.root / p.relpath).is_file()]


def generate(cfg: RunConfig, sources: list[HandSource], command: str = '', progress: bool = True,
             max_shards: int | None = None, time_limit: float = 0.0) -> dict:
    """Run (or resume) a generation; returns {'manifest', 'run': per-hand stats of this run, 'seconds',
    'remaining': planned shards still to do}. `time_limit` > 0 (seconds): no shard starts after that much time
    (those running finish), so a time-boxed run ends with whole shards and resumes from there."""
    from tqdm import tqdm

    root = Path(cfg.root)
    root.mkdir(parents=True, exist_ok=True)
    hands = [s.load() for s in sources]
    for h, s in zip(hands, sources):
        write_hand(root, h, s.source, s.mesh_paths)
    source_of = {h.hand_id: s for h, s in zip(hands, sources)}
    plans, todo = pending_shards(cfg, hands)
    if max_shards is not None:
        todo = todo[:max_shards]
    settings = {'split': cfg.split, 'objects_per_hand': cfg.objects_per_hand, 'shard_size': cfg.shard_size,
                'seed': cfg.seed, 'candidates': cfg.engine.candidates,
                'grasps_per_object': cfg.engine.grasps_per_object, 'cloud_points': cfg.engine.cloud_points,
                'profile': cfg.engine.profile, 'robust_metric': cfg.engine.robust_metric,
                'steps': cfg.engine.optimizer.steps,
                'hands': [{'source': s.source, 'hand_id': h.hand_id} for h, s in zip(hands, sources)]}
    old = update_manifest(root)
    why = extension_error(old.get('generator', settings), settings)
    if why:
        raise ValueError(f'{root} was made with other settings ({why}); use --resume, or another --out')
    commands = list(old.get('commands', []))
    if command:
        commands.append({'command': command, 'code': _code_version(),
                         'started': time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())})
    update_manifest(root, {'generator': settings, 'commands': commands})
    run: dict[str, dict] = {}
    t0 = time.monotonic()
    bar = tqdm(total=sum(len(p.object_ids) for p in todo), unit='obj', disable=not progress,
               desc=f'{len(todo)}/{len(plans)} shards to do')

    def note(hand_id: str, cands: int, verified: int, seconds: float) -> None:
        r = run.setdefault(hand_id, _new_stats())
        r['objects'] += 1
        r['candidates'] += cands
        r['verified'] += verified
        r['worker_seconds'] += seconds
        bar.update(1)
        bar.set_postfix(verified=sum(v['verified'] for v in run.values()))

    def may_start() -> bool:
        return time_limit <= 0 or time.monotonic() - t0 < time_limit

    waiting = list(todo)
    if cfg.workers <= 1:
        while waiting and may_start():
            p = waiting.pop(0)
            meta = run_shard(root, p, source_of[p.hand_id], cfg.engine, cfg.seed)
            for o in meta['objects']:
                note(p.hand_id, o['candidates'], o['verified'], o['seconds_optimize'] + o['seconds_verify'])
            run.setdefault(p.hand_id, _new_stats())['shards'] += 1
            update_manifest(root)
    elif todo:
        ctx = mp.get_context('spawn')
        with ctx.Manager() as manager, ctx.Pool(cfg.workers, initializer=_worker_init) as pool:
            events = manager.Queue()
            jobs: dict = {}

            def submit() -> None:  # as many shards in flight as workers: a time limit then stops within a shard
                while waiting and len(jobs) < cfg.workers and may_start():
                    p = waiting.pop(0)
                    jobs[p] = pool.apply_async(run_shard, (root, p, source_of[p.hand_id], cfg.engine, cfg.seed,
                                                           events))

            submit()
            while jobs:
                try:
                    note(*events.get(timeout=1.0))
                except queue.Empty:
                    pass
                for p in [p for p, j in jobs.items() if j.ready()]:
                    jobs.pop(p).get()  # re-raises a worker's error
                    run.setdefault(p.hand_id, _new_stats())
                    run[p.hand_id]['shards'] += 1
                    update_manifest(root)
                submit()
            while True:
                try:
                    note(*events.get_nowait())
                except queue.Empty:
                    break
    bar.close()
    remaining = len(pending_shards(cfg, hands)[1])
    return {'manifest': update_manifest(root), 'run': run, 'seconds': time.monotonic() - t0, 'remaining': remaining}
