"""The layout's rules, checked on the source: imports flow one way, physics workers import no torch, nothing below the
node imports rclpy, Ray is imported only where it is used, and every module says its job in its opening docstring (what
the modules really load when they run: test_imports.py).

Rooms (docs/architecture.md): server -> msg_adapters, grasp_service, planning -> model / synthesis / physics ->
morphology; specialization (fine-tuning to one hand) sits beside grasp_service, which may read its checkpoint registry,
and evaluates with the planners' evaluation protocol (evaluation, on synthesis and physics); clouds (numpy point clouds)
and deadline serve every room; physics/sim and physics/shapes, what worker processes import, use neither torch nor the
morphology package."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

from unimorph_harness.paths import REPO

pytestmark = pytest.mark.unit

PKG = 'unimorph_grasp_ros'
BASE = {'clouds', 'deadline', 'ray_tasks'}  # shared utilities every room may use
BELOW_NODE = {'morphology', 'clouds', 'deadline', 'ray_tasks', 'physics', 'model', 'synthesis', 'training', 'planning',
              'specialization', 'grasp_service', 'local_dds', 'evaluation'}
# room -> the rooms its modules may import (besides itself)
ALLOWED: dict[str, set[str]] = {
    'morphology': set(),
    'clouds': set(),
    'deadline': set(),
    'ray_tasks': set(),
    'local_dds': set(),
    'physics.sim': {'physics.shapes'},  # only for type hints: a worker receives objects pickled
    'physics.shapes': {'clouds'},
    'physics': {'physics.sim', 'physics.shapes', 'morphology'} | BASE,
    'model': {'morphology'} | BASE,
    'synthesis': {'physics', 'morphology'} | BASE,
    'training': {'model', 'synthesis', 'morphology'} | BASE,
    'planning': {'model', 'synthesis', 'physics', 'morphology'} | BASE,
    'evaluation': {'synthesis', 'physics', 'morphology'} | BASE,  # the evaluation protocol's cells
    'specialization': {'evaluation', 'training', 'planning', 'model', 'synthesis', 'physics', 'morphology'} | BASE,
    'grasp_service': {'specialization', 'planning', 'model', 'synthesis', 'physics', 'morphology'} | BASE,
    'commands': BELOW_NODE - {'local_dds'},
    'cli': {'commands'},
    'server': BELOW_NODE | {'msg_adapters'},
    'msg_adapters': {'clouds', 'morphology', 'planning', 'grasp_service'},  # grasp_service: GraspRequest
}


def _room(module: str) -> str:
    """'unimorph_grasp_ros.physics.sim.world' -> 'physics.sim'; 'msg_adapters.grasps' -> 'msg_adapters'."""
    parts = module.split('.')
    if parts[0] == 'msg_adapters':
        return 'msg_adapters'
    if len(parts) > 2 and parts[1] == 'physics' and parts[2] in ('sim', 'shapes'):
        return f'physics.{parts[2]}'
    return parts[1] if len(parts) > 1 else ''


def _modules() -> list[tuple[Path, str]]:
    out = []
    for root in (REPO / PKG, REPO / 'msg_adapters'):
        for path in sorted(root.rglob('*.py')):
            rel = path.relative_to(REPO).with_suffix('')
            name = '.'.join(rel.parts[:-1] if rel.name == '__init__' else rel.parts)
            out.append((path, name))
    return out


def _imports(path: Path, module: str) -> list[str]:
    """Absolute names of everything `path` imports (relative imports resolved, function-level ones included)."""
    tree = ast.parse(path.read_text())
    package = module if path.name == '__init__.py' else module.rpartition('.')[0]
    out = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out += [a.name for a in node.names]
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split('.')[: len(package.split('.')) - node.level + 1]
                target = '.'.join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ''
            out.append(target)
            out += [f'{target}.{a.name}' for a in node.names]  # `from . import planning` names a module
    return out


def test_every_room_is_known():
    rooms = {_room(m) for _, m in _modules() if m not in (PKG,)}
    assert rooms <= set(ALLOWED), f'new rooms {rooms - set(ALLOWED)}: give them a place in ALLOWED (and the docs)'


def test_imports_flow_one_way():
    bad = []
    for path, module in _modules():
        rel = str(path.relative_to(REPO))
        if module == PKG:
            continue
        room = _room(module)
        for target in _imports(path, module):
            if not (target.startswith(PKG + '.') or target.startswith('msg_adapters')):
                continue
            other = _room(target)
            if other and other != room and other not in ALLOWED[room]:
                bad.append(f'{rel}: {room} imports {target} ({other})')
    assert not sorted(set(bad)), '\n'.join(sorted(set(bad)))


def test_only_the_node_imports_rclpy_and_workers_import_no_torch_statically():
    rclpy, torch = [], []
    for path, module in _modules():
        names = _imports(path, module)
        if any(n == 'rclpy' or n.startswith('rclpy.') for n in names) and module != f'{PKG}.server':
            rclpy.append(str(path.relative_to(REPO)))
        if _room(module) in ('physics.sim', 'physics.shapes') and any(
                n.split('.')[0] == 'torch' or _room(n) in ('morphology', 'model') for n in names if n):
            torch.append(str(path.relative_to(REPO)))
    assert not rclpy, f'rclpy imported below the node: {rclpy}'
    assert not torch, f'worker-side physics modules import torch or the morphology package: {torch}'


def test_ray_is_imported_only_inside_the_ray_paths_functions():
    """`import ray` only in ray_tasks.py and only inside its functions: a module-level import would load Ray (and
    its 2 s of start-up, its threads) into the node and every command."""
    bad = []
    for path, module in _modules():
        tree = ast.parse(path.read_text())
        top = {id(n) for n in tree.body}
        for node in ast.walk(tree):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ''] if isinstance(node, ast.ImportFrom) and not node.level else []
            if any(n == 'ray' or n.startswith('ray.') for n in names):
                if module != f'{PKG}.ray_tasks' or id(node) in top:
                    bad.append(f'{path.relative_to(REPO)}:{node.lineno}')
    assert not bad, f'ray imported outside the functions of ray_tasks.py: {bad}'


def test_the_command_line_parser_loads_no_torch():
    """Every subcommand's `--help` answers at once: the parser is built without torch, trimesh or the hand model."""
    code = ('import sys; from unimorph_grasp_ros.cli import build_parser; build_parser(); '
            'print(sorted(m for m in ("torch", "trimesh", "unimorph_grasp_ros.morphology") if m in sys.modules))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert out.returncode == 0 and out.stdout.strip() == '[]', out.stdout + out.stderr


def test_a_run_prints_its_stacks_on_sigusr1_and_goes_on():
    """`kill -USR1` on a run that seems stuck shows where every thread is, without ending it; called in-process
    (stderr not a file) the CLI goes without."""
    code = ('import io, os, signal, sys; from unimorph_grasp_ros import cli; cli._stacks_on_sigusr1(); '
            'os.kill(os.getpid(), signal.SIGUSR1); print("alive"); '
            'sys.stderr = io.StringIO(); cli._stacks_on_sigusr1()')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True, timeout=120, cwd=REPO)
    assert out.returncode == 0 and out.stdout.strip() == 'alive', out.stdout + out.stderr
    assert 'most recent call first' in out.stderr and '<string>' in out.stderr, out.stderr


def test_every_module_says_its_job():
    missing = [str(p.relative_to(REPO)) for p, _ in _modules()
               if p.stat().st_size and not ast.get_docstring(ast.parse(p.read_text()))]
    assert not missing, f'modules without an opening docstring: {missing}'
