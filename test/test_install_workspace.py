"""The ROS-workspace recipe (docs) on a machine that has ROS: its pip step changes no ROS package, and the node starts.

The project's .venv (ROS 2 Jazzy wheels + the Python set) stands in for a system ROS install: a scratch venv made with
--system-site-packages sees it through a .pth, as a venv sees the system's dist-packages, and runs the recipe's pip
command (offline: --no-index). Why: that step used to install a second rclpy, RMW and message set in front of the
system's. Also: scripts/setup.sh picks the workspace path when a ROS 2 Jazzy is sourced, and refuses what would mix.
"""

from __future__ import annotations

import importlib.metadata as md
import json
import os
import shutil
import subprocess
import sys
import sysconfig
from collections.abc import Iterator
from pathlib import Path

import pytest

from unimorph_harness.install_meta import CLONE_DIR, REPO, read_package_xml, workspace_recipe
from unimorph_harness.node_harness import Proc, ServerProc, server_executable

pytestmark = pytest.mark.system


# Run by the scratch venv's Python: what it resolves (first distribution of each name wins, as imports do), where rclpy
# comes from, and a hash of every file of the watched ROS distributions.
SNAPSHOT = r'''
import hashlib, importlib.metadata as md, json, sys
watch = sys.argv[1:]
dists = {}
for d in md.distributions():
    dists.setdefault(d.metadata['Name'].lower(), [d.version, str(d.locate_file(''))])
files = {}
for name in watch:
    d = md.distribution(name)
    h = hashlib.sha256()
    for f in sorted(d.files or [], key=str):
        p = d.locate_file(f)
        if p.is_file():
            h.update(str(f).encode() + b'\0' + p.read_bytes())
    files[name] = [d.version, h.hexdigest(), len(d.files or [])]
import rclpy
print(json.dumps({'prefix': sys.prefix, 'rclpy': rclpy.__file__, 'dists': dists, 'files': files}))
'''


def watched_ros_distributions() -> list[str]:
    """Installed distributions of rclpy, the RMW and every ROS package package.xml declares that this env has."""
    providers = md.packages_distributions()
    names = {'ros-rmw-fastrtps-cpp', 'ros-rmw-implementation', 'ros-rcl'}
    for pkg in read_package_xml().exec:
        names |= {d for d in providers.get(pkg, []) if d.startswith('ros-')}
    have = {d.metadata['Name'] for d in md.distributions()}
    return sorted(names & have)


def snapshot(python: Path, watch: list[str], env: dict[str, str]) -> dict:
    out = subprocess.run([str(python), '-c', SNAPSHOT, *watch], capture_output=True, text=True, env=env, timeout=120)
    assert out.returncode == 0, out.stderr[-3000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@pytest.fixture(scope='module')
def ws_venv(tmp_path_factory) -> Iterator[tuple[Path, dict[str, str]]]:
    """A venv made as the recipe makes it (`-m venv --system-site-packages`) whose "system" is the project's .venv."""
    if 'rclpy' not in {d.metadata['Name'] for d in md.distributions()}:
        pytest.skip('no rclpy distribution here to stand in for a system ROS')
    root = tmp_path_factory.mktemp('ws')
    venv = root / 'venv'
    subprocess.run([sys.executable, '-m', 'venv', '--system-site-packages', '--without-pip', str(venv)], check=True,
                   timeout=120)
    site = next(venv.glob('lib/python*/site-packages'))
    standin = sysconfig.get_paths()['purelib']
    # addsitedir (not a plain path line) also runs the stand-in's own .pth files, as the real system site does.
    (site / '_standin_system_ros.pth').write_text(f'import site; site.addsitedir({standin!r})\n')
    # What sourcing a ROS setup.bash does: the system's libraries on LD_LIBRARY_PATH. (The wheels' bootstrapper would
    # look for them under the scratch venv's prefix, so it is told that this is done.)
    libs = [str(Path(sys.prefix) / 'lib'), *map(str, sorted(Path(standin).glob('ros_*.libs')))]
    env = {**os.environ, 'VIRTUAL_ENV': str(venv), 'PATH': f'{venv / "bin"}{os.pathsep}{os.environ["PATH"]}',
           'LD_LIBRARY_PATH': os.pathsep.join([*libs, os.environ.get('LD_LIBRARY_PATH', '')]).rstrip(os.pathsep),
           '_ROS_WHEELS_BOOTSTRAP_COMPLETE': '1'}
    yield venv, env
    shutil.rmtree(root, ignore_errors=True)


def recipe_pip_command(python: Path) -> list[str]:
    """The recipe's pip step, run by the venv's Python, with the clone path mapped onto this checkout."""
    pip = next(c for c in workspace_recipe() if c[:1] == ['pip'])
    args = [str(REPO / a.removeprefix(CLONE_DIR + '/')) if a.startswith(CLONE_DIR + '/') else a for a in pip[1:]]
    return [str(python), '-m', 'pip', *args]


def test_recipe_pip_step_changes_no_ros_package_and_the_node_starts(ws_venv, ros_domain, tmp_path):
    venv, env = ws_venv
    python = venv / 'bin' / 'python'
    watch = watched_ros_distributions()
    assert {'ros-rclpy', 'ros-sensor-msgs', 'ros-rmw-fastrtps-cpp'} <= set(watch)
    before = snapshot(python, watch, env)
    assert before['prefix'] == str(venv)
    standin = sysconfig.get_paths()['purelib']
    assert before['rclpy'].startswith(standin), f'rclpy should come from the stand-in system: {before["rclpy"]}'

    report = tmp_path / 'report.json'
    cmd = recipe_pip_command(python) + ['--no-index', '--report', str(report), '--quiet']
    run = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=300)
    assert run.returncode == 0, f'{" ".join(cmd)}\n{run.stdout[-2000:]}\n{run.stderr[-3000:]}'
    report_install = json.loads(report.read_text())['install']
    installed = [f'{i["metadata"]["name"]}=={i["metadata"]["version"]}' for i in report_install]
    assert installed == [], f'the recipe installed into the workspace venv: {installed}'

    after = snapshot(python, watch, env)
    assert after['files'] == before['files'], 'files or versions of ROS distributions changed'
    assert after['dists'] == before['dists'], 'the distributions the venv resolves changed'
    assert after['rclpy'] == before['rclpy']
    own = [p.name for p in Path(after['prefix']).glob('lib/python*/site-packages/*')
           if p.name not in ('_standin_system_ros.pth', '__pycache__')]
    assert not own, f'the workspace venv got packages of its own: {own}'

    # The node starts with the workspace venv's Python (how `ros2 run` runs it after a colcon build from that venv).
    class VenvServer(ServerProc):
        def __init__(self, log_dir: Path):
            Proc.__init__(self, [str(python), str(server_executable()), '--ros-args'], log_dir, 'server')

    server = VenvServer(tmp_path)
    try:
        server.wait_ready(timeout=120)
    finally:
        code = server.stop()
    assert code == 0 or code == -2, f'server exit code {code}:\n{server.stderr()[-2000:]}'


def run_setup_plan(env_update: dict[str, str | None], tmp_path: Path) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k != 'ROS_DISTRO'}
    for k, v in env_update.items():
        if v is None:
            env.pop(k, None)
        else:
            env[k] = v
    return subprocess.run(['bash', str(REPO / 'scripts' / 'setup.sh'), '--plan'], capture_output=True, text=True,
                          env=env, timeout=60)


def fake_ros_prefix(tmp_path: Path) -> Path:
    """A prefix that looks like /opt/ros/jazzy to the detection (rclpy in its ament index)."""
    prefix = tmp_path / 'opt_ros_jazzy'
    marker = prefix / 'share' / 'ament_index' / 'resource_index' / 'packages' / 'rclpy'
    marker.parent.mkdir(parents=True)
    marker.touch()
    return prefix


def test_setup_without_ros_installs_both_sets(tmp_path):
    """No ROS sourced (CI): the wheels path, both requirement sets; the repo's own prefixes do not count as a ROS."""
    out = run_setup_plan({'UNIMORPH_VENV': str(tmp_path / 'venv')}, tmp_path)
    assert out.returncode == 0, out.stderr
    assert 'mode: ros-wheels' in out.stdout
    assert '--system-site-packages' not in out.stdout
    assert 'pip install -r requirements.txt -r requirements-ros.txt' in out.stdout


def test_setup_with_ros_jazzy_installs_the_python_set_into_a_system_site_venv(tmp_path):
    prefix = fake_ros_prefix(tmp_path)
    ament = f'{prefix}:{os.environ.get("AMENT_PREFIX_PATH", "")}'
    out = run_setup_plan({'ROS_DISTRO': 'jazzy', 'AMENT_PREFIX_PATH': ament, 'PYTHON': sys.executable,
                          'UNIMORPH_VENV': str(tmp_path / 'venv')}, tmp_path)
    assert out.returncode == 0, out.stderr
    assert f'mode: ros-system:{prefix}' in out.stdout
    assert f'-m venv --system-site-packages {tmp_path / "venv"}' in out.stdout
    install = next(line for line in out.stdout.splitlines() if 'would install' in line)
    assert install.endswith('pip install -r requirements.txt'), install


def test_setup_refuses_what_would_mix(tmp_path):
    prefix = fake_ros_prefix(tmp_path)
    ament = f'{prefix}:{os.environ.get("AMENT_PREFIX_PATH", "")}'
    # another distro sourced
    out = run_setup_plan({'ROS_DISTRO': 'humble'}, tmp_path)
    assert out.returncode != 0 and 'Jazzy' in out.stderr
    # ROS_DISTRO=jazzy without a sourced ROS (no rclpy outside this repository)
    out = run_setup_plan({'ROS_DISTRO': 'jazzy', 'AMENT_PREFIX_PATH': f'{REPO / ".venv"}'}, tmp_path)
    assert out.returncode != 0 and 'no rclpy' in out.stderr
    # a venv that holds the wheels must not be reused against a system ROS (and the other way round)
    venv = tmp_path / 'venv'
    (venv / 'bin').mkdir(parents=True)
    (venv / 'bin' / 'python').symlink_to(sys.executable)
    (venv / '.setup_mode').write_text('ros-wheels\n')
    out = run_setup_plan({'ROS_DISTRO': 'jazzy', 'AMENT_PREFIX_PATH': ament, 'PYTHON': sys.executable,
                          'UNIMORPH_VENV': str(venv)}, tmp_path)
    assert out.returncode != 0 and 'make clean' in out.stderr
    (venv / '.setup_mode').write_text(f'ros-system:{prefix}\n')
    out = run_setup_plan({'UNIMORPH_VENV': str(venv)}, tmp_path)
    assert out.returncode != 0 and 'make clean' in out.stderr
