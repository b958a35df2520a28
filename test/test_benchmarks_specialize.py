"""The specialization benchmark in its smoke setting, as a user runs it: one small `specialize` run of an embedded
hand, the optimizer on its held-out object, one fresh node per weights, and the report. A module of its own: it is
the longest of the node benchmarks' smokes, and a parallel run gives each module to one worker.
"""

from __future__ import annotations

import pytest

from unimorph_harness.bench import fresh_result as result
from unimorph_harness.bench import run_script as bench

pytestmark = pytest.mark.system


def test_specialize_smoke(tmp_path):
    """One small specialize run, the optimizer on its held-out object, one fresh node per weights, the report."""
    out, work = tmp_path / 'specialize.json', tmp_path / 'work'
    common = ('--work', str(work), '--out', str(out))
    bench('bench_specialize.py', *common, 'run', '--hands', 'barrett_like', '--minutes', '5', '--workers', '1',
          '--max-objects', '2', '--candidates', '8', '--grasps-per-object', '4', '--max-steps', '2',
          '--eval-objects', '1', '--eval-samples', '2', timeout=600)
    (hand,) = result(out, 'specialize')['hands']
    assert (hand['hand'], hand['group'], hand['samples_per_object'], len(hand['objects'])) == \
        ('barrett_like', 'seen', 2, 1)
    assert hand['cost']['steps'] == 2 and 0 < hand['cost']['grasps'] <= 8
    assert set(hand['node_robust_per_planner_s']) == {'base', 'specialized', 'optimizer'}
    assert hand['installed'] == bool(hand['use_for'])
    bench('bench_specialize.py', *common, 'latency', '--pairs', '1', '--repeats', '1', timeout=600)
    data = result(out, 'specialize')
    (hand,) = data['hands']
    assert {k: len(v) for k, v in hand['latency']['p50_s'].items()} == {'base': 1, 'specialized': 1}
    assert data['summary']['seen']['latency_vs_base'] > 0
    report = bench('bench_specialize.py', *common, 'report').stdout
    assert report.startswith('| hand |') and '| barrett_like | seen |' in report
