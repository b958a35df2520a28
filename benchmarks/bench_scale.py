"""Scaling of the three jobs that a cluster or several GPUs speed up (docs/scale.md quotes what this writes).

    python benchmarks/bench_scale.py synthesis   # grasps/s: local pool and Ray, 1 and 2 workers, same seeds
    python benchmarks/bench_scale.py eval        # cells/s of eval_planners.py: local and Ray, 1 and 2 workers
    python benchmarks/bench_scale.py train       # samples/s: 1 process (1 and 2 threads), 2 DDP ranks (gloo)
    python benchmarks/bench_scale.py report      # the markdown table from the results, and the extrapolation
    python benchmarks/bench_scale.py train --configs 1x1 --steps 1 --warm 0 --out /tmp/scale.json   # smoke

Every timing is end to end: a command's wall clock, Ray's start and its workers' imports included (what a user
waits for), next to the seconds of work inside. Ray runs in a network namespace of its own with only loopback
(`unshare -n`, root) unless `--no-netns`: it binds its workers to the machine's network address otherwise.
Results: benchmarks/results/scale.json, one part per job (synthesis, eval, train), each with the command, date and
machine of the run that measured it; a run replaces its own part.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from unimorph_harness.bench import REPO, Run, read_result, result_path, write_result

PARTS = ('synthesis', 'eval', 'train')
LOOPBACK_NS = ['unshare', '-n', 'sh', '-c', 'ip link set lo up && exec "$0" "$@"']
HANDS = ('barrett_like', 'allegro_like')
PAPER_GRASPS = 436_000  # the paper's dataset (five hands)
PAPER_STEPS = 1_000_000  # the paper's training steps ...
PAPER_BATCH = 128  # ... of this many grasps (docs/evaluation.md)


def _run(cmd: list[str], ray: bool, netns: bool) -> tuple[float, str]:
    """Wall seconds and output of one command (in the loopback namespace when it starts Ray)."""
    cmd = [*LOOPBACK_NS, *cmd] if ray and netns else cmd
    t0 = time.monotonic()
    out = subprocess.run(cmd, cwd=REPO, capture_output=True, text=True, check=False)
    wall = time.monotonic() - t0
    if out.returncode != 0:
        raise RuntimeError(f'{" ".join(cmd)} failed:\n{out.stdout[-2000:]}\n{out.stderr[-3000:]}')
    return wall, out.stdout + out.stderr


def _load() -> float:
    return round(os.getloadavg()[0], 2)


def _grasp_arrays(root: Path) -> dict[str, np.ndarray]:
    """Every shard's grasp columns (the clock's columns left out): equal runs give equal arrays."""
    out = {}
    for path in sorted(root.glob('shards/*/*.npz')):
        with np.load(path) as z:
            for k in z.files:
                if k not in ('meta', 'sim_seconds'):
                    out[f'{path.relative_to(root)}:{k}'] = z[k]
    return out


def synthesis(args) -> dict:
    base = [sys.executable, '-m', 'unimorph_grasp_ros.cli', 'synthesize', '--hands', *HANDS, '--objects-per-hand',
            str(args.objects), '--grasps-per-object', '16', '--candidates', '48', '--steps', '150', '--shard-size',
            '1', '--no-progress']
    rows, ref = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for ray in runners(args):
            for workers in args.workers:
                out = Path(tmp) / f'{"ray" if ray else "pool"}{workers}'
                load = _load()
                wall, text = _run([*base, '--workers', str(workers), '--out', str(out),
                                   *(['--ray'] if ray else [])], ray, args.netns)
                manifest = json.loads((out / 'manifest.json').read_text())
                jobs = [o for s in manifest['shards'] for o in _objects(out / s['file'])]
                busy = sum(o['seconds_optimize'] + o['seconds_verify'] for o in jobs)
                # CPU seconds of the jobs in their processes: a per-core rate that other work on the machine,
                # which takes cores away from the wall clock, does not change
                cpu = sum(o['cpu_seconds'] for o in jobs)
                arrays = _grasp_arrays(out)
                ref = ref or arrays
                same = arrays.keys() == ref.keys() and all(np.array_equal(arrays[k], ref[k]) for k in ref)
                inside = float(re.search(r'^time (\d+) s', text, re.M).group(1))
                rows.append({'runner': 'ray' if ray else 'pool', 'workers': workers, 'wall_s': round(wall, 1),
                             'generate_s': inside, 'grasps': manifest['num_grasps'],
                             'jobs': len(HANDS) * args.objects, 'worker_busy_s': round(busy, 1),
                             'grasps_per_s': round(manifest['num_grasps'] / wall, 3),
                             'grasps_per_worker_busy_s': round(manifest['num_grasps'] / busy, 3),
                             'cpu_s': round(cpu, 1), 'grasps_per_cpu_s': round(manifest['num_grasps'] / cpu, 3),
                             'load_before': load, 'same_grasps_as_first': same})
                print(rows[-1], flush=True)
    return {'rows': rows, 'settings': {'hands': HANDS, 'objects_per_hand': args.objects, 'candidates': 48,
                                       'steps': 150, 'grasps_per_object': 16, 'shard_size': 1}}


def _objects(path: Path) -> list[dict]:
    from unimorph_grasp_ros.synthesis.dataset import shard_meta
    return shard_meta(path)['objects']


def evaluation(args) -> dict:
    base = [sys.executable, 'benchmarks/eval_planners.py', 'run', '--planners', 'optimization', 'diffusion:steps=10',
            '--seen', *HANDS, '--unseen', '--real', '--objects', str(args.objects), '--samples', '8']
    rows, ref = [], None
    with tempfile.TemporaryDirectory() as tmp:
        for ray in runners(args):
            for workers in args.workers:
                out = Path(tmp) / f'{"ray" if ray else "local"}{workers}.json'
                extra = ['--ray'] if ray else ['--threads', str(workers)]  # local: a verifier pool of `workers`
                load = _load()
                wall, _ = _run([*base, '--workers', str(workers), '--out', str(out), *extra], ray, args.netns)
                data = json.loads(out.read_text())
                cells = {k: {f: v for f, v in c.items() if f != 'plan_seconds'} for k, c in data['cells'].items()}
                ref = ref if ref is not None or not ray else cells
                rows.append({'runner': 'ray' if ray else 'local', 'workers': workers, 'wall_s': round(wall, 1),
                             'cells': len(cells), 'cells_per_s': round(len(cells) / wall, 4),
                             'inside_s': data['runs'][-1]['seconds'], 'load_before': load,
                             'same_cells_as_ray1': None if not ray else cells == ref})
                print(rows[-1], flush=True)
    return {'rows': rows, 'settings': {'planners': ['optimization', 'diffusion:steps=10'], 'hands': HANDS,
                                       'objects': args.objects, 'samples': 8}}


def _train_rank(rank: int, world: int, threads: int, port: int, steps: int, warm: int, out: Path) -> None:
    """One training process: the default model and batch (8 objects x 16 grasps per rank), timed over `steps`."""
    import torch

    from unimorph_grasp_ros.training import distributed
    from unimorph_grasp_ros.training.data import training_set
    from unimorph_grasp_ros.training.train import TrainConfig, Trainer
    torch.set_num_threads(threads)
    if world > 1:
        os.environ.update(MASTER_ADDR='127.0.0.1', MASTER_PORT=str(port), GLOO_SOCKET_IFNAME='lo', RANK=str(rank),
                          WORLD_SIZE=str(world), LOCAL_RANK=str(rank))
        distributed.join('cpu')
    root = REPO / 'data' / 'grasps_v1'
    ids = [h for h in json.loads((root / 'manifest.json').read_text())['per_hand'] if h.split('-')[0] in
           ('barrett_like', 'allegro_like', 'shadow_like')]
    data = training_set(root, 'train', hands=ids)
    with tempfile.TemporaryDirectory() as tmp:
        trainer = Trainer(data, tmp, cfg=TrainConfig(steps=100000, warmup=100, objects_per_batch=8,
                                                     grasps_per_object=16, checkpoint_every=10 ** 9))
        grasps = 0
        for i in range(warm + steps):
            if i == warm:
                t0, c0, grasps = time.monotonic(), time.process_time(), 0
            batch = trainer.sampler(trainer.model.point_encoder)
            grasps += trainer.train_step(batch, with_physics=True)[1]
        seconds, cpu = time.monotonic() - t0, time.process_time() - c0
    cpus = distributed.gather(cpu)  # every rank's CPU seconds of the timed steps
    if rank == 0:
        (out / 'rank0.json').write_text(json.dumps({'seconds': seconds, 'grasps': grasps, 'steps': steps,
                                                    'cpu_s': sum(cpus)}))
    distributed.leave()


def train(args) -> dict:
    import torch.multiprocessing as mp
    rows = []
    for world, threads in (tuple(int(x) for x in c.split('x')) for c in args.configs):
        with tempfile.TemporaryDirectory() as tmp:
            with socket.socket() as s:
                s.bind(('127.0.0.1', 0))
                port = s.getsockname()[1]
            load = _load()
            mp.spawn(_train_rank, args=(world, threads, port, args.steps, args.warm, Path(tmp)), nprocs=world)
            r = json.loads((Path(tmp) / 'rank0.json').read_text())
        rows.append({'ranks': world, 'threads_per_rank': threads, 'steps': r['steps'],
                     'global_batch': r['grasps'] // r['steps'], 'seconds': round(r['seconds'], 1),
                     'samples_per_s': round(r['grasps'] / r['seconds'], 2),
                     'steps_per_s': round(r['steps'] / r['seconds'], 4), 'cpu_s': round(r['cpu_s'], 1),
                     'samples_per_cpu_s': round(r['grasps'] / r['cpu_s'], 2), 'load_before': load})
        print(rows[-1], flush=True)
    return {'rows': rows, 'settings': {'data': 'data/grasps_v1, embedded hands', 'model': 'default (dim 128)',
                                       'batch_per_rank': '8 objects x 16 grasps', 'physics': 'every step'}}


def runners(args) -> list[bool]:
    """Whether each run of a job uses Ray: the local pool first, then Ray (--runners)."""
    return [r == 'ray' for r in ('local', 'ray') if r in args.runners]


def report(path: Path) -> str:
    lines = []
    load = (read_result(path, 'scale') or {}).get('parts', {})
    if 'synthesis' in load:
        lines += ['| synthesis | workers | wall (s) | verified grasps | grasps/s (wall) | grasps per job CPU-s | '
                  'load before | same grasps |', '|---|---|---|---|---|---|---|---|']
        lines += [f'| {r["runner"]} | {r["workers"]} | {r["wall_s"]} | {r["grasps"]} | {r["grasps_per_s"]:.2f} | '
                  f'{r["grasps_per_cpu_s"]:.2f} | {r["load_before"]} | '
                  f'{"yes" if r["same_grasps_as_first"] else "NO"} |' for r in load['synthesis']['rows']]
    if 'eval' in load:
        lines += ['', '| evaluation | workers | wall (s) | cells | cells/s (wall) | load | same cells as Ray, 1 |',
                  '|---|---|---|---|---|---|---|']
        lines += [f'| {r["runner"]} | {r["workers"]} | {r["wall_s"]} | {r["cells"]} | {r["cells_per_s"]:.3f} | '
                  f'{r["load_before"]} | '
                  f'{"-" if r["same_cells_as_ray1"] is None else "yes" if r["same_cells_as_ray1"] else "NO"} |'
                  for r in load['eval']['rows']]
    if 'train' in load:
        lines += ['', '| training | threads per rank | global batch | s / step | samples/s (wall) | '
                  'samples per CPU-s | load before |', '|---|---|---|---|---|---|---|']
        lines += [f'| {r["ranks"]} rank{"s" if r["ranks"] > 1 else ""} | {r["threads_per_rank"]} | '
                  f'{r["global_batch"]} | {1 / r["steps_per_s"]:.2f} | {r["samples_per_s"]:.1f} | '
                  f'{r["samples_per_cpu_s"]:.1f} | {r["load_before"]} |' for r in load['train']['rows']]
    if {'synthesis', 'train'} <= set(load):
        lines += ['', extrapolate(load['synthesis']['rows'], load['train']['rows'])]
    return '\n'.join(lines)


def dataset_rate(root: Path = REPO / 'data' / 'grasps_v1') -> float:
    """Verified grasps per worker-second of job time over a whole dataset (its shard metadata): the mix of hands
    and objects a real data set has, where the two embedded hands of the benchmark yield more than most."""
    from unimorph_grasp_ros.synthesis.dataset import shard_meta
    manifest = json.loads((root / 'manifest.json').read_text())
    jobs = [o for e in manifest['shards'] for o in shard_meta(root / e['file'])['objects']]
    return sum(o['verified'] for o in jobs) / sum(o['seconds_optimize'] + o['seconds_verify'] for o in jobs)


def extrapolate(syn: list[dict], tr: list[dict]) -> str:
    """On paper, from one worker's measured rate (per CPU-second of its jobs: one core that nothing else uses, and
    the committed dataset's own mix): N such workers, no scaling loss assumed."""
    per_core = next((r['grasps_per_cpu_s'] for r in syn if r['runner'] == 'ray' and r['workers'] == 1), None)
    samples = next((r['samples_per_cpu_s'] for r in tr if r['ranks'] == 1 and r['threads_per_rank'] == 1), None)
    if per_core is None or samples is None:
        return '(no extrapolation: it needs the Ray synthesis row of 1 worker and the 1 x 1 training row)'
    mix = dataset_rate()
    rows = [f'| CPU workers | to {PAPER_GRASPS // 1000}k verified grasps: embedded hands ({per_core:.2f}/s each) | '
            f'the grasps_v1 mix ({mix:.2f}/s each) | to the paper\'s 1M steps x {PAPER_BATCH} grasps = 128M samples '
            f'({samples:.0f} samples/s each) |', '|---|---|---|---|']
    for n in (1, 2, 16, 64, 256, 1024):
        rows.append(f'| {n} | {_days(PAPER_GRASPS / (per_core * n) / 86400)} | '
                    f'{_days(PAPER_GRASPS / (mix * n) / 86400)} | '
                    f'{_days(PAPER_STEPS * PAPER_BATCH / (samples * n) / 86400)} |')
    return '\n'.join(rows)


def _days(d: float) -> str:
    return (f'{d * 1440:.0f} min' if d < 1 / 24 else f'{d * 24:.1f} h' if d < 2 else f'{d:.0f} days' if d < 730
            else f'{d / 365:.0f} years')


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('what', choices=(*PARTS, 'report'))
    p.add_argument('--objects', type=int, default=4, help='objects per hand (synthesis: 4, eval: pass 3)')
    p.add_argument('--steps', type=int, default=12, help='timed training steps')
    p.add_argument('--warm', type=int, default=3, help='training steps before the clock starts')
    p.add_argument('--runners', nargs='+', choices=('local', 'ray'), default=['local', 'ray'],
                   help='synthesis, eval: the local process pool, Ray, or both')
    p.add_argument('--workers', type=int, nargs='+', default=[1, 2], help='synthesis, eval: worker counts')
    p.add_argument('--configs', nargs='+', default=['1x1', '1x2', '2x1'],
                   help='train: RANKSxTHREADS per rank, one timed run each')
    p.add_argument('--no-netns', dest='netns', action='store_false', help='start Ray without unshare -n')
    p.add_argument('--out', default=str(result_path('scale')))
    args = p.parse_args(argv)
    if args.what == 'report':
        print(report(Path(args.out)))
        return 0
    run = Run('scale')
    result = {'synthesis': synthesis, 'eval': evaluation, 'train': train}[args.what](args)
    result['run'] = {**run.header(), 'load_average_end': [round(x, 2) for x in os.getloadavg()]}
    parts = (read_result(args.out, 'scale') or {}).get('parts', {})
    parts[args.what] = result
    write_result(args.out, run.record({'parts': {k: parts[k] for k in PARTS if k in parts}}))
    print(report(Path(args.out)))
    return 0


if __name__ == '__main__':
    sys.exit(main())
