"""Faults the running node must survive, over DDS with real processes (the installed server, a description publisher,
a client, a cloud streamer; loopback DDS on this module's own domain). Each fault is answered with a status and the
node serves the next request:

- a corrupt checkpoint given at start (and, on a second node, a missing one with the diffusion planner as default):
  logged at start, requests naming the planner FAILED with the reason, the optimization planner still serves;
- ~/.cache and $XDG_CACHE_HOME unwritable (a file where the folder should be, which stops root too);
- a verifier worker killed with SIGKILL while it simulates: the pool is replaced, the request finishes (or fails
  with the reason), two fresh workers serve the next request, the killed one's siblings are gone;
- a new URDF published while a request verifies: the request finishes on the hand it started with, the next
  request uses the new hand, the old hand's workers end;
- a cloud topic flooded at 200 Hz: memory stays bounded and a request uses one of the last clouds;
- SIGTERM (second node) and SIGINT (this module's node) while a request verifies: the process tree is gone
  within STOP_S (20 s), exit code 0, no traceback.
"""

from __future__ import annotations

import json
import os
import signal
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_harness import proc_stats
from unimorph_harness.node_harness import (
    ClientProc,
    DescriptionPublisher,
    Proc,
    harness_command,
    server_executable,
    write_duck_cloud,
)

pytestmark = [pytest.mark.system, pytest.mark.timeout(300)]
OK, NO_CLOUD, FAILED = 0, 2, 7
PARAMS = {'verifier.workers': 2, 'voxel_size': 0.0, 'max_points': 1024, 'verifier.profile': 'paper'}
# a verifying request that keeps the workers busy for several seconds (paper profile: one run per candidate); its
# timeout leaves a loaded machine time to propose before verifying. KILLED: a request the test ends by stopping the
# node, which must still be verifying then however slowly it got there
LONG = {'num_grasps': 40, 'num_samples': 16, 'timeout': 20.0, 'verify': True, 'seed': 3}
KILLED = {**LONG, 'timeout': 300.0}
# a stop signal ends the node and every process below it within this (benchmarks/faults.py measures how soon: about
# 2 s on a quiet machine); bounded generously, for a machine busy with other work
STOP_S = 20.0


def record(name: str, **values) -> None:
    """Measurements for benchmarks/faults.py: appended to $UNIMORPH_FAULTS_OUT (JSON lines) when it is set."""
    out = os.environ.get('UNIMORPH_FAULTS_OUT')
    if out:
        with open(out, 'a') as f:
            f.write(json.dumps({'fault': name, **values}) + '\n')


def hand_file(name: str) -> Path:
    return embedded_hands_dir() / f'{name}.urdf'


def start_server(log_dir: Path, params: dict, name: str, env: dict | None = None) -> Proc:
    args = []
    for k, v in params.items():
        args += ['-p', f'{k}:={v if isinstance(v, str) else str(v).lower() if isinstance(v, bool) else v}']
    proc = Proc([str(server_executable()), '--ros-args', *args], log_dir, name, env=env)
    end = time.monotonic() + 120
    while 'ready:' not in proc.stderr():
        if not proc.alive():
            raise RuntimeError(f'{name} exited with {proc.p.returncode}:\n{proc.stderr()[-3000:]}')
        if time.monotonic() > end:
            raise TimeoutError(proc.stderr()[-3000:])
        time.sleep(0.1)
    return proc


def busy_worker(pids: list[int], wait: float = 180.0) -> int:
    """The first worker whose CPU time rises by 0.3 s: it is simulating a candidate."""
    base = {p: proc_stats.cpu_seconds(p) for p in pids}
    end = time.monotonic() + wait
    while time.monotonic() < end:
        for p in pids:
            if proc_stats.cpu_seconds(p) - base[p] > 0.3:
                return p
        time.sleep(0.05)
    raise TimeoutError('no worker started simulating')


def in_background(fn, *args, **kw) -> tuple[threading.Thread, list]:
    """Run fn on a thread; its result (or the exception, e.g. once the node was stopped on purpose) lands in out."""
    out: list = []

    def run() -> None:
        try:
            out.append(fn(*args, **kw))
        except Exception as exc:  # noqa: BLE001  reported through `out`
            out.append(exc)
    t = threading.Thread(target=run, daemon=True)
    t.start()
    return t, out


def gone_within(pids: list[int], seconds: float) -> list[int]:
    end = time.monotonic() + seconds
    while any(proc_stats.alive(p) for p in pids) and time.monotonic() < end:
        time.sleep(0.05)
    return [p for p in pids if proc_stats.alive(p)]


@pytest.fixture(scope='module')
def cloud_file(logs) -> Path:
    """The duck in 1024 points: the node's flood and kill faults need no more."""
    return write_duck_cloud(logs / 'duck.npy', points=1024)


@pytest.fixture(scope='module')
def broken_home(logs) -> Path:
    """A HOME whose .cache is a regular file: nothing can be created below it, not even by root."""
    home = logs / 'home'
    home.mkdir()
    (home / '.cache').write_text('not a folder')
    return home


@pytest.fixture(scope='module')
def garbage_checkpoint(logs) -> Path:
    path = logs / 'garbage.pt'
    path.write_bytes(np.random.default_rng(0).bytes(8192))
    return path


@pytest.fixture(scope='module')
def server(ros_domain, logs, broken_home, garbage_checkpoint):
    env = {**os.environ, 'HOME': str(broken_home), 'XDG_CACHE_HOME': str(broken_home / '.cache' / 'xdg')}
    env.pop('UNIMORPH_CACHE', None)
    srv = start_server(logs, {**PARAMS, 'checkpoint': str(garbage_checkpoint)}, 'server', env)
    yield srv
    if srv.alive():
        srv.stop()


@pytest.fixture(scope='module')
def describer(server, logs):
    d = DescriptionPublisher(logs)
    yield d
    d.stop()


@pytest.fixture(scope='module')
def client(server, describer, logs):
    c = ClientProc(logs)
    c.wait_ready()
    sha = describer.publish(hand_file('barrett_like'))
    st = c.send('wait_hand', state='loaded', sha1=sha, wait=120)
    assert st.get('state') == 'loaded', st
    yield c
    c.close()


def test_a_corrupt_checkpoint_is_reported_at_start_and_optimization_serves(server, client, cloud_file,
                                                                           garbage_checkpoint):
    err = server.stderr()
    assert "planner 'diffusion' unavailable: cannot read diffusion checkpoint" in err and str(garbage_checkpoint) \
        in err, err[-2000:]
    res = client.send('call', request={'planner': 'diffusion', 'num_grasps': 1, 'timeout': 20.0}, cloud=str(cloud_file))
    assert res['status'] == FAILED and "planner 'diffusion' unavailable: cannot read" in res['message'], res
    ok = client.send('call', request={'planner': 'optimization', 'num_grasps': 1, 'num_samples': 8, 'timeout': 60.0,
                                      'verify': True}, cloud=str(cloud_file))
    assert ok['status'] == OK and ok['grasps'] and all(g['verified'] for g in ok['grasps']), ok['message']
    record('corrupt_checkpoint', diffusion_status=res['status'], diffusion_seconds=res['client_seconds'],
           optimization_status=ok['status'], optimization_seconds=ok['client_seconds'], message=res['message'])


def test_an_unwritable_cache_folder_does_not_matter(server, broken_home):
    """The verified request above ran with HOME/.cache and XDG_CACHE_HOME uncreatable; nothing was written."""
    assert (broken_home / '.cache').is_file() and 'Traceback' not in server.stderr()


def test_a_worker_killed_mid_request_is_replaced(server, client, cloud_file):
    before = proc_stats.wait_for_workers(server.p.pid, 2)
    t, out = in_background(client.send, 'call', request=LONG, cloud=str(cloud_file), wait=120)
    victim = busy_worker(before)
    t_kill = time.monotonic()
    os.kill(victim, signal.SIGKILL)
    t.join(120)
    res = out[0]
    t_answer = time.monotonic() - t_kill
    assert res['status'] in (OK, 5) or (res['status'] == FAILED and 'worker' in res['message']), res['message']
    assert not gone_within(before, 5.0), 'workers of the broken pool are still running'
    after = proc_stats.wait_for_workers(server.p.pid, 2)
    record('worker_killed', status=res['status'], message=res['message'], request_seconds=res['client_seconds'],
           kill_to_answer_seconds=t_answer, fresh_workers_seconds=time.monotonic() - t_kill)
    assert not set(after) & set(before)
    again = client.send('call', request={'num_grasps': 1, 'num_samples': 8, 'timeout': 60.0, 'verify': True},
                        cloud=str(cloud_file))
    assert again['status'] == OK and again['grasps'][0]['verified'], again['message']
    assert proc_stats.worker_pids(server.p.pid) == after  # the same two served it


def test_a_urdf_update_mid_request_finishes_on_the_old_hand(server, client, describer, cloud_file):
    old = proc_stats.wait_for_workers(server.p.pid, 2)
    n = client.send('status_count')['n']
    t, out = in_background(client.send, 'call', request=LONG, cloud=str(cloud_file), wait=120)
    busy_worker(old)
    sha = describer.publish(hand_file('allegro_like'))  # (the client process answers one command at a time)
    t.join(120)
    res = out[0]
    st = client.send('wait_hand', state='loaded', sha1=sha, after=n, wait=60)
    assert st.get('state') == 'loaded', st
    assert res['hand_name'] == 'barrett_like' and res['status'] in (OK, 5), res
    assert all(g['verified'] for g in res['grasps'])
    t_done = time.monotonic()
    assert not gone_within(old, 10.0), 'the old hand\'s workers outlived the request that held them'
    record('urdf_update', status=res['status'], hand=res['hand_name'], request_seconds=res['client_seconds'],
           old_workers_gone_seconds=time.monotonic() - t_done)
    nxt = client.send('call', request={'num_grasps': 1, 'num_samples': 8, 'timeout': 60.0, 'verify': True},
                      cloud=str(cloud_file))
    assert nxt['hand_name'] == 'allegro_like' and nxt['status'] in (OK, FAILED), nxt['message']
    assert 'planning failed' not in nxt['message'], nxt['message']
    assert len(proc_stats.wait_for_workers(server.p.pid, 2)) == 2


def test_a_cloud_flood_keeps_the_latest_and_memory_bounded(server, client, cloud_file, logs):
    before = proc_stats.sample(server.p.pid).rss_mb
    flood = Proc(harness_command('load_tools', 'stream-clouds', str(cloud_file), '--rate', '200', '--reliable'), logs,
                 'flood')
    peak = before
    quick = {'num_grasps': 1, 'num_samples': 4, 'timeout': 3.0, 'verify': False}
    try:
        end = time.monotonic() + 30.0  # a new DDS participant takes seconds to be discovered
        while client.send('call', request=quick)['status'] == NO_CLOUD and time.monotonic() < end:
            time.sleep(0.2)
        t0 = time.monotonic()
        end = t0 + 6.0  # ~1200 clouds at 200 Hz
        answers, trace = [], []
        while time.monotonic() < end:  # requests on the flooded topic's cloud, memory sampled between them
            answers.append(client.send('call', request=quick))
            rss = proc_stats.sample(server.p.pid).rss_mb
            trace.append((time.monotonic() - t0, rss))
            peak = max(peak, rss)
    finally:
        flood.stop(signal.SIGINT)
    done = json.loads([ln for ln in flood.stdout().splitlines() if '"done"' in ln][-1])
    assert done['rate'] > 100, done  # the flood really flooded (200 Hz asked)
    assert all(a['status'] in (OK, 5) for a in answers), [a['message'] for a in answers]
    assert peak - before < 150, f'node RSS {before:.0f} -> {peak:.0f} MB under the flood'
    last = client.send('call', request={'num_grasps': 1, 'num_samples': 4, 'timeout': 5.0, 'verify': False})
    assert last['status'] == OK, last['message']
    stamp = last['grasps'][0]['stamp'][0]
    record('cloud_flood', rate=done['rate'], published=done['published'], rss_before=before, rss_peak=peak,
           rss_trace=trace, requests=len(answers), request_seconds=[a['client_seconds'] for a in answers],
           stamp_lag=done['last_stamp'] - stamp)
    assert done['last_stamp'] - 10 <= stamp <= done['last_stamp'], (stamp, done)  # one of the latest, not an old one


def test_sigint_mid_request_leaves_no_process_behind(server, client, cloud_file):
    tree = proc_stats.descendants(server.p.pid)
    pids = proc_stats.wait_for_workers(server.p.pid, 2)
    in_background(client.send, 'call', request=KILLED, cloud=str(cloud_file), wait=300)
    busy_worker(pids)
    t0 = time.monotonic()
    server.p.send_signal(signal.SIGINT)
    try:
        rc = server.p.wait(STOP_S)
    except subprocess.TimeoutExpired:
        rc = None
    t_exit = time.monotonic() - t0
    left = gone_within(tree + [server.p.pid], max(0.0, STOP_S - (time.monotonic() - t0)))
    record('sigint', exit_code=rc, exit_seconds=t_exit, tree_gone_seconds=time.monotonic() - t0, tree=len(tree))
    assert rc == 0 and not left, f'exit {rc} after {time.monotonic() - t0:.1f} s; left: {left}'
    assert 'Traceback' not in server.stderr(), server.stderr()[-3000:]


def test_a_missing_checkpoint_for_the_default_planner_then_sigterm_mid_request(ros_domain, logs, cloud_file,
                                                                               describer):
    """A second node whose default planner is diffusion with a checkpoint that does not exist: it starts, says why,
    serves the optimization planner, and a SIGTERM while that request verifies ends its whole tree within STOP_S.
    The module's description publisher sends the hand: a second latched publisher would hand the new node both
    its URDF and the module's last one, in either order."""
    missing = logs / 'no_such_checkpoint.pt'
    srv = start_server(logs, {**PARAMS, 'planner': 'diffusion', 'checkpoint': str(missing)}, 'server_b')
    c = ClientProc(logs, name='client_b')
    try:
        assert "planner 'diffusion' unavailable: no diffusion checkpoint at" in srv.stderr()
        c.wait_ready()
        sha = describer.publish(hand_file('barrett_like'))
        assert c.send('wait_hand', state='loaded', sha1=sha, wait=120).get('state') == 'loaded'
        res = c.send('call', request={'num_grasps': 1, 'timeout': 20.0}, cloud=str(cloud_file))
        assert res['status'] == FAILED and str(missing) in res['message'] and 'optimization' in res['message'], res
        record('missing_checkpoint', status=res['status'], seconds=res['client_seconds'], message=res['message'])
        tree = proc_stats.descendants(srv.p.pid)
        pids = proc_stats.wait_for_workers(srv.p.pid, 2)
        in_background(c.send, 'call', request={**KILLED, 'planner': 'optimization'}, cloud=str(cloud_file), wait=300)
        busy_worker(pids)
        t0 = time.monotonic()
        srv.p.send_signal(signal.SIGTERM)
        try:
            rc = srv.p.wait(STOP_S)
        except subprocess.TimeoutExpired:
            rc = None
        t_exit = time.monotonic() - t0
        left = gone_within(tree + [srv.p.pid], max(0.0, STOP_S - (time.monotonic() - t0)))
        record('sigterm', exit_code=rc, exit_seconds=t_exit, tree_gone_seconds=time.monotonic() - t0, tree=len(tree))
        assert rc == 0 and not left, f'exit {rc} after {time.monotonic() - t0:.1f} s; left: {left}'
        assert 'Traceback' not in srv.stderr(), srv.stderr()[-3000:]
    finally:
        c.close()
        srv.stop()
