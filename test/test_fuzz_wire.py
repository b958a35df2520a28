"""Hostile input over the wire: hypothesis draws cloud, request and URDF specs (test/hostile.py), a client process
(test/load_tools.py fuzz-client) builds the messages and sends them to the installed node over loopback DDS. Every
case is answered with a status (clouds and requests) or a ~/hand_status (URDFs) within its deadline + 2 s, requests
too long to wait for are sent as goals and cancelled (answered within 2 s of the cancel), and the node is alive,
serving and without a traceback at the end. Fixed seed, bounded examples; benchmarks/fuzz.py is the large run."""

from __future__ import annotations

import math
import queue
import sys
import time
from pathlib import Path

import hostile
import node_harness
import pytest
from hypothesis import HealthCheck, given, settings
from node_harness import TOOLS, ClientProc, Proc, ServerProc

from unimorph_grasp_ros.morphology import embedded_hands_dir

pytestmark = pytest.mark.timeout(900)
ros_domain = node_harness.ros_domain
NODE = {'verifier.workers': 2, 'timeout': 3.0, 'num_samples': 4, 'num_grasps': 1, 'max_points': 1024}
SLACK = 2.0  # s: every answer within its deadline + SLACK
WAIT_LIMIT = 4.0  # s: requests with a longer deadline go as goals and are cancelled after CANCEL_AFTER
CANCEL_AFTER = 1.0
OK, INVALID_CLOUD, TIMEOUT, FAILED, INVALID_REQUEST, CANCELED = 0, 3, 5, 7, 8, 9
WIRE = settings(max_examples=40, derandomize=True, database=None, deadline=None,
                suppress_health_check=list(HealthCheck))


class FuzzClientProc(ClientProc):
    """The fuzz client process (same JSON-lines protocol as ClientProc's)."""

    def __init__(self, log_dir: Path):
        Proc.__init__(self, [sys.executable, str(TOOLS.parent / 'load_tools.py'), 'fuzz-client'], log_dir,
                      'fuzz_client', stdin=True)
        self._out.close()
        self.p.stdout = None
        self._lines = queue.Queue()
        self._reader = None


@pytest.fixture(scope='module')
def logs(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp('fuzz_wire')


@pytest.fixture(scope='module')
def assets(tmp_path_factory):
    return hostile.mesh_assets(tmp_path_factory.mktemp('wire_meshes'))


@pytest.fixture(scope='module')
def server(ros_domain, logs):
    srv = ServerProc(logs, NODE)
    srv.wait_ready()
    yield srv
    if srv.alive():
        srv.stop()


@pytest.fixture(scope='module')
def fuzz(server, logs):
    c = FuzzClientProc(logs)
    c.wait_ready()
    st = c.send('urdf', text=(embedded_hands_dir() / 'barrett_like.urdf').read_text(), wait=120)
    assert st.get('state') == 0, st
    yield c
    c.close()


def _check_answer(out: dict, deadline: float) -> None:
    assert 'error' not in out and not out.get('lost'), out
    assert out['latency'] <= deadline + SLACK, f'{out["latency"]:.2f} s > {deadline} + {SLACK} s: {out}'
    if out['status'] == FAILED:
        assert not out['message'].startswith('planning failed'), out['message']


@WIRE
@given(spec=hostile.cloud_specs())
def test_hostile_clouds_over_the_wire(fuzz, spec):
    out = fuzz.send('cloud', spec=spec, wait=30)
    _check_answer(out, 2.0)
    assert out['status'] in (OK, INVALID_CLOUD, TIMEOUT, FAILED), out


def test_five_million_points_over_the_wire(fuzz):
    out = fuzz.send('cloud', spec='five_million', wait=120)
    _check_answer(out, 2.0 + 10.0)  # + the 60 MB's transfer through DDS, which no deadline of the node covers
    assert out['status'] == INVALID_CLOUD and 'at most 4194304' in out['message'], out


def _effective_timeout(t: float) -> float | None:
    """The deadline the node gives a request with `timeout` (None: the request is invalid, answered at once)."""
    if not math.isfinite(t) or t < 0:
        return None
    return min(max(t or NODE['timeout'], 0.01), 3600.0)


@WIRE
@given(spec=hostile.request_specs())
def test_extreme_requests_over_the_wire(fuzz, spec):
    eff = _effective_timeout(spec['timeout'])
    if eff is not None and eff > WAIT_LIMIT:
        out = fuzz.send('request', request=spec, via='action', cancel_after=CANCEL_AFTER, wait=60)
        assert 'error' not in out and not out.get('lost'), out
        if out.get('after_cancel') is not None:
            assert out['after_cancel'] <= SLACK, out
        assert out['latency'] <= CANCEL_AFTER + SLACK + 1.0 or out.get('after_cancel') is None, out
        if out['status'] == FAILED:
            assert not out['message'].startswith('planning failed'), out['message']
        return
    out = fuzz.send('request', request=spec, via='service', wait=60)
    _check_answer(out, eff or 0.0)
    assert out['status'] in (OK, TIMEOUT, FAILED, INVALID_REQUEST), out


@settings(max_examples=25, derandomize=True, database=None, deadline=None, suppress_health_check=list(HealthCheck))
@given(spec=hostile.urdf_specs())
def test_mutated_urdfs_over_the_wire(fuzz, assets, spec):
    out = fuzz.send('urdf', text=hostile.build_urdf(spec, assets), wait=30)
    assert 'state' in out and not out.get('lost'), out  # (a rejection's reason is in out['error'])
    assert out['latency'] <= 10.0, out
    assert out['state'] == 0 or out['error_type'] in ('MalformedURDFError', 'MeshNotFoundError',
                                                      'MeshTooLargeError', 'UnsupportedHandError'), out


def test_the_node_still_serves_after_the_fuzz(fuzz, server):
    st = fuzz.send('urdf', text=(embedded_hands_dir() / 'barrett_like.urdf').read_text(), wait=60)
    assert st['state'] == 0, st
    t0 = time.monotonic()
    out = fuzz.send('request', request={'num_grasps': 1, 'num_samples': 8, 'timeout': 30.0, 'verify': True},
                    via='service', wait=60)
    assert out['status'] == OK, (out, time.monotonic() - t0)
    assert server.alive() and 'Traceback' not in server.stderr(), server.stderr()[-3000:]
