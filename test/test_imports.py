"""What the code really loads when it runs, each in a fresh interpreter: the library without rclpy, the node's
request path and a default synthesis without Ray, the physics workers without torch, and optimizing grasps without
torch._dynamo (the 2 s every node start paid for it). The source-level rules: test_layout.py."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import pytest

from unimorph_harness.paths import REPO

pytestmark = [pytest.mark.integration, pytest.mark.timeout(300)]
PKG = 'unimorph_grasp_ros'


def _python(code: str) -> str:
    out = subprocess.run([sys.executable, '-c', textwrap.dedent(code)], cwd=REPO, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-3000:]
    return out.stdout.strip()


def _library_modules() -> list[str]:
    """Every module of the package except the node (server) and the `python -m` entry points."""
    names = []
    for path in sorted((REPO / PKG).rglob('*.py')):
        rel = path.relative_to(REPO).with_suffix('')
        parts = rel.parts[:-1] if rel.name == '__init__' else rel.parts
        if len(parts) > 1 and parts[1] == 'server' or parts[-1] == '__main__':
            continue
        names.append('.'.join(parts))
    return names


def test_the_library_loads_without_rclpy():
    modules = _library_modules()
    assert f'{PKG}.grasp_service' in modules and not any(m.startswith(f'{PKG}.server') for m in modules)
    loaded = _python(f"""
        import importlib, sys
        for m in {modules!r}:
            importlib.import_module(m)
        print('rclpy' in sys.modules)""")
    assert loaded == 'False', 'importing the library pulled in rclpy'


def test_the_node_and_the_default_synthesis_never_load_ray(tmp_path):
    """The node's module, the request path and a default (process-pool) synthesis run leave `ray` unloaded."""
    loaded = _python(f"""
        import sys
        import unimorph_grasp_ros.server, unimorph_grasp_ros.grasp_service, unimorph_grasp_ros.ray_tasks
        from unimorph_grasp_ros.cli import main
        code = main(['synthesize', '--hands', 'barrett_like', '--objects-per-hand', '1', '--grasps-per-object', '1',
                     '--candidates', '4', '--steps', '5', '--workers', '1', '--no-progress',
                     '--out', {str(tmp_path / 'ds')!r}])
        print(code, sorted(m for m in sys.modules if m == 'ray' or m.startswith('ray.')))""")
    assert loaded.splitlines()[-1] == '0 []', loaded


def test_physics_workers_import_no_torch():
    """A real pool: its workers build worlds and run a grasp, then report whether torch was ever imported."""
    out = _python("""
        import numpy as np, trimesh
        from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
        from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
        hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
        box = make_object(trimesh.creation.box(extents=(0.04,) * 3))
        far = GraspCandidate(np.array([0.5, 0.0, 0.0]), np.array([0.0, 0.0, 0.0, 1.0]), hand.zero_joints())
        with Verifier(hand, box, VerifierConfig.paper(), workers=2) as v:
            v.verify([far] * 4)
            probe = "sorted(m for m in ('torch', 'unimorph_grasp_ros.morphology') if m in __import__('sys').modules)"
            print([v.pool.executor.submit(eval, probe).result() for _ in range(4)])""")
    assert out == str([[]] * 4), f'modules loaded in the workers: {out}'


def test_optimizing_grasps_imports_no_dynamo():
    """The optimizer's written-out Adam (synthesis/adam.py) keeps torch.optim, and with it torch._dynamo, unloaded."""
    out = _python("""
        import sys, numpy as np
        from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
        from unimorph_grasp_ros.planning.optimization import OptimizationPlanner
        hand = load_hand(embedded_hands_dir() / "barrett_like.urdf")
        rng = np.random.default_rng(0)
        cloud = rng.normal(size=(512, 3)); cloud = 0.03 * cloud / np.linalg.norm(cloud, axis=1, keepdims=True)
        assert OptimizationPlanner(steps=3).propose(hand, cloud, 4, seed=0) is not None
        print("torch._dynamo" in sys.modules)""")
    assert out.splitlines()[-1] == 'False'
