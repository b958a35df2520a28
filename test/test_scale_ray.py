"""`unimorph-grasp synthesize --ray` on a real local Ray instance: the same grasps as the local pool with 1 and with 2
workers and after a worker dies mid-shard (Ray's retry re-runs it); an interrupted run, resumed, re-does no finished
shard. Ray binds to the machine's network address, so every Ray run here is in a network namespace of its own that
has only loopback (`unshare -n`): its traffic never leaves the machine."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from unimorph_grasp_ros.ray_tasks import FAULT_ENV
from unimorph_harness.paths import REPO

pytestmark = pytest.mark.system

HANDS = ('barrett_like', 'allegro_like')
# 2 hands x 2 objects, one object per shard: 4 shards of ~0.5 s each
ARGS = ['synthesize', '--hands', *HANDS, '--objects-per-hand', '2', '--grasps-per-object', '2', '--candidates', '8',
        '--steps', '30', '--shard-size', '1', '--no-progress']
TIMINGS = {'meta', 'sim_seconds'}  # what differs between two runs of the same shard: the clock, not the grasp
LOOPBACK_NS = ['unshare', '-n', 'sh', '-c', 'ip link set lo up && exec "$0" "$@"']


@pytest.fixture(scope='module')
def netns() -> None:
    try:
        ok = subprocess.run([*LOOPBACK_NS, 'true'], capture_output=True, timeout=30).returncode == 0
    except (OSError, subprocess.TimeoutExpired):
        ok = False
    if not ok:
        pytest.skip('needs `unshare -n` (root, as in CI) to keep Ray on loopback in a network namespace of its own')


@pytest.fixture(scope='module')
def reference(tmp_path_factory) -> Path:
    """The dataset of the local path (no Ray, one worker): what every Ray run must reproduce. In a process of its
    own, as the Ray runs: nothing that this test process loaded before can reach it."""
    out = tmp_path_factory.mktemp('local') / 'ds'
    run = subprocess.run([sys.executable, '-m', 'unimorph_grasp_ros.cli', *ARGS, '--workers', '1', '--out', str(out)],
                         cwd=REPO, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stderr[-3000:]
    assert len(_shards(out)) == 4
    return out


def _shards(root: Path) -> list[Path]:
    return sorted(p.relative_to(root) for p in root.glob('shards/*/*.npz'))


def _relpath(reference: Path, hand: str, index: int) -> str:
    """A shard of the plan, by hand name, as the reference run named it."""
    (hand_id,) = (p.stem for p in (reference / 'hands').glob('*.json') if json.loads(p.read_text())['name'] == hand)
    return f'shards/{hand_id}/{index:04d}.npz'


def _assert_same_grasps(root: Path, reference: Path) -> None:
    assert _shards(root) == _shards(reference)
    total = 0
    for rel in _shards(reference):
        with np.load(reference / rel) as a, np.load(root / rel) as b:
            assert set(a.files) == set(b.files)
            for k in set(a.files) - TIMINGS:
                assert a[k].dtype == b[k].dtype and np.array_equal(a[k], b[k]), f'{rel}: {k} differs'
            total += len(a['t'])
    assert total > 0  # grasps were compared, not empty files


def _terminal_signals() -> None:
    """Ctrl-C reaches the run as it does from a terminal: a suite started as a background job (`make test &`)
    has SIGINT ignored, children inherit that, and Python then never raises KeyboardInterrupt."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _ray(args: list[str], env: dict | None = None, **kw) -> subprocess.Popen:
    # a session of its own: a run that fails the test is killed with the local Ray instance it started
    return subprocess.Popen([*LOOPBACK_NS, sys.executable, '-m', 'unimorph_grasp_ros.cli', *args, '--ray'],
                            cwd=REPO, env={**os.environ, **(env or {})}, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, preexec_fn=_terminal_signals,
                            start_new_session=True, **kw)


def _kill(proc: subprocess.Popen) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:
        pass


def _stopped(proc: subprocess.Popen, timeout: float) -> str:
    """The output of a run told to stop; one still running after `timeout` fails the test with its stacks."""
    try:
        return proc.communicate(timeout=timeout)[0]
    except subprocess.TimeoutExpired:
        proc.send_signal(signal.SIGUSR1)  # the CLI prints every thread's stack (faulthandler)
        time.sleep(5)
        _kill(proc)
        stacks = proc.communicate(timeout=60)[0][-8000:]
        pytest.fail(f'still running {timeout:.0f} s after the signal; its stacks:\n{stacks}')


def _finish(proc: subprocess.Popen, timeout: float = 240) -> str:
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        _kill(proc)
        raise
    assert proc.returncode == 0, out[-3000:]
    return out


@pytest.mark.timeout(600)
def test_ray_gives_the_local_grasps_with_1_and_2_workers_and_when_a_worker_dies(netns, reference, tmp_path):
    one = tmp_path / 'one'
    _finish(_ray([*ARGS, '--workers', '1', '--out', str(one)]))
    _assert_same_grasps(one, reference)
    # 2 workers; the first attempt of one shard ends its worker process after its first object
    marker = tmp_path / 'killed'
    two = tmp_path / 'two'
    killed = _relpath(reference, 'allegro_like', 0)
    _finish(_ray([*ARGS, '--workers', '2', '--out', str(two)], {FAULT_ENV: f'exit-once:{killed}:{marker}'}))
    assert marker.is_file(), 'the fault hook never ran: no worker was killed'
    _assert_same_grasps(two, reference)


@pytest.mark.timeout(600)
def test_an_interrupted_ray_run_resumes_without_redoing_finished_shards(netns, reference, tmp_path):
    out = tmp_path / 'ds'
    stuck = _relpath(reference, 'barrett_like', 1)
    proc = _ray([*ARGS, '--workers', '2', '--out', str(out)], {FAULT_ENV: f'hang:{stuck}'})
    deadline = time.monotonic() + 240
    while len(_shards(out)) < 3 and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.2)  # waiting for the condition: every shard but the stuck one on disk
    if len(_shards(out)) < 3 or proc.poll() is not None:
        _kill(proc)
        pytest.fail(f'3 finished shards expected while one hangs: {proc.communicate(timeout=60)[0][-3000:]}')
    proc.send_signal(signal.SIGINT)  # Ctrl-C: the driver stops, its local Ray instance with it
    text = _stopped(proc, 120)
    assert proc.returncode == 130, text[-3000:]
    finished = {rel: os.stat(out / rel) for rel in _shards(out)}
    assert Path(stuck) not in finished
    text = _finish(_ray(['synthesize', '--resume', '--out', str(out), '--workers', '2', '--no-progress']))
    assert 'total (this run)                      1 ' in text, text[-2000:]  # one shard made, the stuck one
    for rel, st in finished.items():
        now = os.stat(out / rel)
        assert (now.st_ino, now.st_mtime_ns) == (st.st_ino, st.st_mtime_ns), f'{rel} was made again'
    _assert_same_grasps(out, reference)
