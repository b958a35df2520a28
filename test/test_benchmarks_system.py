"""The regression benchmarks that start the installed node, in their smoke settings (one start, one request, two
goals, one fault): each runs as a user runs it and writes a result whose schema and figures hold together. The soak's
smoke run is test/test_soak.py, the specialization benchmark's test/test_benchmarks_specialize.py. Smoke runs write to
tmp paths: the committed results stay what full runs measured.
"""

from __future__ import annotations

import pytest

from unimorph_harness.bench import fresh_result as result
from unimorph_harness.bench import run_script as bench

pytestmark = pytest.mark.system


def test_node_startup_smoke(tmp_path):
    out = tmp_path / 'node_startup.json'
    bench('bench_node_startup.py', '--repeats', '1', '--out', str(out))
    data = result(out, 'node_startup')
    (seconds,) = data['seconds']['']
    assert 0.0 < seconds < 120.0 and data['median'][''] == seconds


def test_node_latency_smoke(tmp_path):
    out = tmp_path / 'node_latency.json'
    bench('bench_node_latency.py', '--hands', 'barrett_like', '--planners', 'optimization', '--repeats', '1',
          '--num-grasps', '1', '--num-samples', '16', '--timeout', '120', '--out', str(out), timeout=300)
    data = result(out, 'node_latency')
    (row,) = data['rows']
    (req,) = row['requests']
    assert (row['planner'], row['hand'], row['complete']) == ('optimization', 'barrett_like', '1/1'), req
    assert row['p50'] == pytest.approx(req['seconds'])
    # the node's own clock inside the client's; proposing the next part may overlap verification, so each stage
    # (not their sum) is within the node's total
    assert 0.0 < req['node_total'] <= req['seconds']
    assert all(0.0 <= req[k] <= req['node_total'] for k in ('sampling', 'verification', 'preprocess')), req


def test_node_action_smoke(tmp_path):
    out = tmp_path / 'node_action.json'
    bench('bench_node_action.py', '--goals', '2', '--cancel-after', '0.5', '3', '--out', str(out), timeout=300)
    rows = result(out, 'node_action')['rows']
    assert [r['goal'] for r in rows] == [0, 1]
    for r in rows:  # 200 grasps are never found in 3 s: every goal ends cancelled, soon after the cancel
        assert r['status'] == 'CANCELED' and r['grasps'] <= 200 and 0.0 < r['cancel_to_result_s'] < 30.0, r


def test_faults_smoke(tmp_path):
    out = tmp_path / 'faults.json'
    bench('faults.py', '--runs', '1', '-k', 'sigint', '--out', str(out), timeout=400)
    data = result(out, 'faults')
    assert (data['runs'], data['failed_runs'], data['selected']) == (1, 0, 'sigint')
    assert set(data['faults']) == {'sigint'} and data['faults']['sigint']['exit_code']['max'] == 0.0
    assert data['faults']['sigint']['tree_gone_seconds']['max'] < 20.0  # test_node_faults.STOP_S

