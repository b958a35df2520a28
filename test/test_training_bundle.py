"""`unimorph-grasp train --bundle`: the tar trains under torchrun (2 gloo ranks on loopback) with nothing but its own
files and the compiled libraries it names (bundle.REQUIRES): every other import is refused as
on a machine without them, ROS and pybullet included, and the clouds come from the bundle, not from meshes. Rank 0
alone writes the export; a single process then resumes the 2-rank run at its step."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import tarfile
from pathlib import Path

import pytest
import torch
from packaging.requirements import Requirement

from unimorph_grasp_ros.cli import main as cli_main
from unimorph_grasp_ros.training.bundle import LIBRARIES, REQUIRES, ROOT
from unimorph_harness.install_meta import closure, top_level_modules
from unimorph_harness.paths import REPO

pytestmark = pytest.mark.system



def _guard(allowed: set[str], bundle: Path) -> str:
    """sitecustomize.py: a finder that refuses every top-level module but the standard library's, the allowed
    distributions' and the bundle's, and at exit checks that the bundle's own came from the bundle."""
    return f'''
import atexit, importlib.machinery, sys
ALLOWED = {sorted(allowed)!r}
OWN = {sorted({*LIBRARIES, 'unimorph_grasp_ros'})!r}
class OnlyThese(importlib.machinery.PathFinder):
    """The path finder for the allowed names; any other is not found, as where it is not installed."""
    @classmethod
    def find_spec(cls, name, path=None, target=None):
        top = name.partition('.')[0]
        if top in sys.stdlib_module_names or top in ALLOWED or top in OWN or top.startswith('_'):
            return super().find_spec(name, path, target)
        return None
sys.meta_path[:] = [OnlyThese if f is importlib.machinery.PathFinder else f for f in sys.meta_path]
def _check():
    for name, mod in list(sys.modules.items()):
        if name.partition('.')[0] in OWN and getattr(mod, '__file__', None):
            assert mod.__file__.startswith({str(bundle)!r}), f'{{name}} came from {{mod.__file__}}'
atexit.register(_check)
'''


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


@pytest.mark.timeout(400)
def test_a_bundle_trains_under_torchrun_with_its_own_files_only(tmp_path):
    ds = tmp_path / 'ds'
    made = subprocess.run([sys.executable, '-m', 'unimorph_grasp_ros.cli', 'synthesize', '--hands', 'barrett_like',
                           '--objects-per-hand', '2', '--grasps-per-object', '2', '--candidates', '8', '--steps', '30',
                           '--shard-size', '1', '--workers', '1', '--no-progress', '--out', str(ds)],
                          cwd=REPO, capture_output=True, text=True, timeout=300)
    assert made.returncode == 0 and json.loads((ds / 'manifest.json').read_text())['num_grasps'] > 0, made.stderr
    tar = tmp_path / 'b.tar'
    assert cli_main(['train', '--bundle', str(tar), '--data', str(ds), '--cloud-points', '256']) == 0
    with tarfile.open(tar) as t:
        t.extractall(tmp_path / 'there', filter='data')
    bundle = tmp_path / 'there' / ROOT
    allowed = set().union(*(top_level_modules(d) for d in closure([Requirement(n) for n in REQUIRES]).values()))
    assert 'rclpy' not in allowed and 'pybullet' not in allowed and 'yourdfpy' not in allowed
    guard = tmp_path / 'guard'
    guard.mkdir()
    (guard / 'sitecustomize.py').write_text(_guard(allowed, bundle))
    env = {**os.environ, 'PYTHONPATH': f'{guard}:site:.', 'UNIMORPH_CACHE': str(tmp_path / 'empty_cache'),
           'GLOO_SOCKET_IFNAME': 'lo', 'OMP_NUM_THREADS': '1'}
    probe = subprocess.run([sys.executable, '-c', 'import yourdfpy; print(yourdfpy.__file__); import pybullet'],
                           cwd=bundle, env=env, capture_output=True, text=True, timeout=120)
    assert probe.stdout.startswith(str(bundle)) and "No module named 'pybullet'" in probe.stderr, probe  # guard on
    train = ['-m', 'unimorph_grasp_ros.cli', 'train', '--data', f'data/{ds.name}', '--cloud-points', '256',
             '--steps', '2', '--warmup', '1', '--objects-per-batch', '1', '--grasps-per-object', '2', '--dim', '32',
             '--out', 'runs/r', '--export', 'runs/r/export.pt', '--no-progress']
    run = subprocess.run([sys.executable, '-m', 'torch.distributed.run', '--nnodes', '1', '--nproc-per-node', '2',
                          '--master-addr', '127.0.0.1', '--master-port', str(_free_port()), *train],
                         cwd=bundle, env=env, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-4000:]
    assert '; 2 ranks' in run.stderr and run.stderr.count('wrote runs/r/export.pt') == 1  # rank 0 alone exports
    assert json.loads(run.stdout.strip().splitlines()[-1])['step'] == 2
    ck = torch.load(bundle / 'runs/r/last.pt', weights_only=False)
    assert ck['world'] == 2 and len(ck['ranks']) == 2 and ck['step'] == 2
    assert not (tmp_path / 'empty_cache').exists()  # no cloud was sampled from a mesh
    # one process continues the 2-rank run at its step
    again = subprocess.run([sys.executable, *train[:train.index('--steps') + 1], '3',
                            *train[train.index('--steps') + 2:], '--resume'], cwd=bundle, env=env,
                           capture_output=True, text=True, timeout=300)
    assert again.returncode == 0, again.stderr[-4000:]
    assert json.loads(again.stdout.strip().splitlines()[-1])['step'] == 3
    assert len(json.loads((bundle / 'runs/r/history.json').read_text())) == 3
