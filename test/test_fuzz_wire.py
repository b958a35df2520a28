"""Hostile input over the wire: hypothesis draws cloud, request and URDF specs (unimorph_harness/hostile.py), a client
process (unimorph_harness/load_tools.py fuzz-client) builds the messages and sends them to the installed node over
loopback DDS. Every case is answered with a status (clouds and requests) or a ~/hand_status (URDFs) within its deadline
+ 2 s, requests too long to wait for are sent as goals and cancelled (answered within 2 s of the cancel), and the node
is alive, serving and without a traceback at the end. Fixed seed, bounded examples; benchmarks/fuzz.py is the large run.
"""

from __future__ import annotations

import time

import pytest
from hypothesis import HealthCheck, given, settings

from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_harness import hostile
from unimorph_harness.node_harness import ServerProc

pytestmark = [pytest.mark.system, pytest.mark.timeout(900)]
WIRE = settings(max_examples=40, derandomize=True, database=None, deadline=None,
                suppress_health_check=list(HealthCheck))


@pytest.fixture(scope='module')
def assets(tmp_path_factory):
    return hostile.mesh_assets(tmp_path_factory.mktemp('wire_meshes'))


@pytest.fixture(scope='module')
def server(ros_domain, logs):
    srv = ServerProc(logs, hostile.WIRE_NODE)
    srv.wait_ready()
    yield srv
    if srv.alive():
        srv.stop()


@pytest.fixture(scope='module')
def fuzz(server, logs):
    c = hostile.fuzz_client(logs)
    c.wait_ready()
    st = c.send('urdf', text=(embedded_hands_dir() / 'barrett_like.urdf').read_text(), wait=120)
    assert st.get('state') == 0, st
    yield c
    c.close()


@WIRE
@given(spec=hostile.cloud_specs())
def test_hostile_clouds_over_the_wire(fuzz, spec):
    hostile.check_wire_cloud(fuzz, spec)


def test_five_million_points_over_the_wire(fuzz):
    out = fuzz.send('cloud', spec='five_million', wait=120)
    # + the 60 MB's transfer through DDS, which no deadline of the node covers
    assert 'error' not in out and out['latency'] <= 2.0 + hostile.SLACK + 10.0, out
    assert out['status'] == 3 and 'at most 4194304' in out['message'], out


@WIRE
@given(spec=hostile.request_specs())
def test_extreme_requests_over_the_wire(fuzz, spec):
    hostile.check_wire_request(fuzz, spec)


@settings(max_examples=25, derandomize=True, database=None, deadline=None, suppress_health_check=list(HealthCheck))
@given(spec=hostile.urdf_specs())
def test_mutated_urdfs_over_the_wire(fuzz, assets, spec):
    hostile.check_wire_urdf(fuzz, spec, assets)


def test_the_node_still_serves_after_the_fuzz(fuzz, server):
    st = fuzz.send('urdf', text=(embedded_hands_dir() / 'barrett_like.urdf').read_text(), wait=60)
    assert st['state'] == 0, st
    t0 = time.monotonic()
    out = fuzz.send('request', request={'num_grasps': 1, 'num_samples': 8, 'timeout': 30.0, 'verify': True},
                    via='service', wait=60)
    assert out['status'] == 0, (out, time.monotonic() - t0)
    assert server.alive() and 'Traceback' not in server.stderr(), server.stderr()[-3000:]
