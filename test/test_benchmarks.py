"""The regression benchmarks: every script answers --help, the committed latest results follow the one schema, and
each benchmark's smoke setting runs and writes a result whose schema and figures hold together.

The soak's smoke run is test/test_soak.py (30 requests through benchmarks/soak.py) and the fuzz properties run in
test/test_fuzz_*.py; here fuzz.py runs only its library boundary, for a few cases. Smoke runs write to tmp paths:
the committed results stay what their full runs measured.
"""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from unimorph_harness.bench import BENCHMARKS
from unimorph_harness.bench import fresh_result as result
from unimorph_harness.bench import run_script as bench

pytestmark = pytest.mark.integration
REPO = Path(__file__).resolve().parents[1]
#: result name -> script under benchmarks/
SCRIPTS = {'node_latency': 'bench_node_latency.py', 'node_action': 'bench_node_action.py',
           'node_startup': 'bench_node_startup.py', 'soak': 'soak.py', 'faults': 'faults.py', 'fuzz': 'fuzz.py',
           'eval_planners': 'eval_planners.py', 'verifier': 'bench_verifier.py', 'synthesis': 'bench_synthesis.py',
           'sampling': 'bench_sampling.py', 'morphology': 'bench_morphology.py', 'scenes': 'bench_scenes.py',
           'single_view': 'bench_single_view.py', 'scale': 'bench_scale.py', 'specialize': 'bench_specialize.py'}
TOOLS = ('figures.py', 'plot_training.py')  # not benchmarks: the figures page, training curves


# -- the scripts ----------------------------------------------------------------------------------------------
def test_the_benchmarks_are_the_regression_set_and_nothing_else():
    assert set(SCRIPTS) == set(BENCHMARKS)
    scripts = {p.name for p in (REPO / 'benchmarks').glob('*.py')}
    assert scripts == set(SCRIPTS.values()) | set(TOOLS)


@pytest.mark.parametrize('script', [*SCRIPTS.values(), *TOOLS])
def test_every_script_answers_help(script):
    out = bench(script, '--help', timeout=120).stdout
    assert out.startswith('usage: ') and '--out' in out or script == 'figures.py'
    name = next((n for n, s in SCRIPTS.items() if s == script), None)
    if name is not None:  # says where its result goes, and how to run it small
        assert f'benchmarks/results/{name}.json' in out and 'smoke' in out, out


# -- integration: smoke runs without a node ---------------------------------------------------------------------
def test_fuzz_library_smoke(tmp_path):
    out = tmp_path / 'fuzz.json'
    bench('fuzz.py', '--boundary', 'library', '--cases', '40', '--seed', '5', '--out', str(out))
    data = result(out, 'fuzz')
    runs = data['boundaries']['library']['5']
    assert runs['run']['command'] == data['command']
    cases = {k: v['cases'] for k, v in runs.items() if isinstance(v, dict) and 'cases' in v}
    assert cases == {'cloud': 20, 'urdf': 10, 'request': 10}  # --cases split by MIX
    for k in cases:
        assert sum(runs[k]['outcomes'].values()) == cases[k] and runs[k]['failures'] == 0, runs[k]


def test_eval_planners_smoke_and_resume(tmp_path):
    out = tmp_path / 'eval.json'
    args = ('run', '--planners', 'optimization', '--seen', 'barrett_like', '--unseen', '--real', '--objects', '1',
            '--samples', '2', '--workers', '1', '--threads', '1', '--out', str(out))
    bench('eval_planners.py', *args)
    data = result(out, 'eval_planners')
    (cell,) = data['cells'].values()
    (row,) = data['summary']
    assert cell['proposed'] == row['proposed'] == 2 and len(cell['paper']) == len(cell['robust']) == 2
    assert row['paper'] == sum(cell['paper']) and 0.0 <= row['paper_rate'] <= 1.0
    assert len(data['runs']) == 1 and data['runs'][0]['cells_run'] == 1
    again = bench('eval_planners.py', *args).stdout  # resumed: the cell is cached, one more run is recorded
    assert '1 cells, 1 cached' in again
    data2 = result(out, 'eval_planners')
    assert data2['cells'] == data['cells'] and [r['cells_run'] for r in data2['runs']] == [1, 0]


def test_verifier_calibration_smoke(tmp_path):
    out = tmp_path / 'verifier.json'
    bench('bench_verifier.py', 'calibration', '--hands', 'barrett_like', '--profiles', 'paper', '--no-vendor',
          '--out', str(out))
    data = result(out, 'verifier')
    part = data['parts']['calibration']
    assert [(r['hand'], r['box_cm']) for r in part['rows']] == [('barrett_like', 4.0), ('barrett_like', 5.0)]
    assert all(0 <= r['paper'] <= r['built'] <= 4 for r in part['rows'])
    assert part['run']['command'] == data['command']
    report = bench('bench_verifier.py', 'report', '--out', str(out)).stdout
    assert '| barrett_like | 4 cm |' in report


def test_synthesis_smoke(tmp_path):
    out = tmp_path / 'synthesis.json'
    bench('bench_synthesis.py', '--out', str(out), 'run', '--hands', 'barrett_like', '--objects', '1',
          '--candidates', '8', '--grasps-per-object', '4', '--steps', '20', '--workers', '1')
    (row,) = result(out, 'synthesis')['parts']['run']['rows']
    assert row['objects'] == 1 and row['candidates'] == 8
    assert 0 <= row['verified'] <= row['checked'] <= row['candidates'] and 0.0 <= row['yield'] <= 1.0


def test_sampling_smoke(tmp_path):
    out = tmp_path / 'sampling.json'
    bench('bench_sampling.py', '--hands', 'barrett_like', '--batches', '4', '--threads', '1', '--settings', 'pure',
          '--repeats', '1', '--out', str(out))
    (row,) = result(out, 'sampling')['rows']
    assert (row['setting'], row['hand'], row['batch'], row['ddim_steps']) == ('pure', 'barrett_like', 4, 20)
    assert row['grasps_per_s'] == pytest.approx(4 / row['seconds']) and 0 <= row['contact_inputs_s'] <= row['seconds']


def test_morphology_smoke(tmp_path):
    out = tmp_path / 'morphology.json'
    bench('bench_morphology.py', '--hands', 'barrett_like', '--batch', '16', '--out', str(out))
    data = result(out, 'morphology')
    (row,) = data['rows']
    from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand

    hand = load_hand(embedded_hands_dir() / 'barrett_like.urdf')
    assert data['batch'] == 16 and row['file'] == 'barrett_like.urdf'
    assert (row['dof'], row['surface_points']) == (len(hand.dof_names), len(hand.surface.points))
    assert all(row[k] > 0 for k in ('load_ms', 'map_ms', 'graph_ms', 'fk_per_s', 'fk_surface_grad_per_s'))


def test_scenes_smoke(tmp_path):
    out = tmp_path / 'scenes.json'
    bench('bench_scenes.py', '--hands', 'parallel_jaw_like', '--objects', '1', '--grasps', '1', '--samples', '4',
          '--rounds', '1', '--timeout', '30', '--workers', '1', '--skip-gripper', '--out', str(out))
    data = result(out, 'scenes')
    (row,) = data['rows']
    assert (row['hand'], row['object']) == ('parallel_jaw_like', 'ru_008') and data['scenes_run']['date']
    for view in ('single', 'full'):
        assert 0 <= row[view]['true_success'] <= row[view]['returned'] <= 1
    assert data['summary']['all']['single']['cases'] == 1


def test_single_view_smoke(tmp_path):
    out = tmp_path / 'single_view.json'
    bench('bench_single_view.py', '--hands', 'barrett_like', '--objects', '1', '--out', str(out))
    summary = result(out, 'single_view')['summary']
    assert summary['camera view']['cases'] >= 1 and summary['full cloud']['cases'] >= 1
    for kind in ('camera view', 'full cloud'):  # the claim: every camera view single, every full cloud full
        assert summary[kind]['right'] == summary[kind]['cases'], summary[kind]


def test_scale_train_smoke(tmp_path):
    out = tmp_path / 'scale.json'
    bench('bench_scale.py', 'train', '--configs', '1x1', '--steps', '1', '--warm', '0', '--out', str(out))
    (row,) = result(out, 'scale')['parts']['train']['rows']
    assert (row['ranks'], row['threads_per_rank'], row['steps']) == (1, 1, 1)
    # one step: the samples of the step are the global batch, at the step rate
    assert row['global_batch'] > 0
    assert row['samples_per_s'] == pytest.approx(row['global_batch'] * row['steps_per_s'], rel=1e-3)
    assert '| 1 rank | 1 |' in bench('bench_scale.py', 'report', '--out', str(out)).stdout


def test_plot_training_keeps_every_probe_row_and_averages_the_loss(tmp_path):
    history = [{'step': i, 'total': float(i), 'recon': 1.0} for i in range(1, 11)]
    history[4]['probe/t5_pos_mm'] = 7.0
    (tmp_path / 'history.json').write_text(json.dumps(history))
    bench('plot_training.py', str(tmp_path / 'history.json'), '--every', '4', '--png', str(tmp_path / 'c.png'),
          '--out', str(tmp_path / 'c.json'))
    rec = json.loads((tmp_path / 'c.json').read_text())
    assert [r['step'] for r in rec['loss']] == [4, 8, 10] and rec['loss'][0]['total'] == 2.5
    assert rec['probe'] == [history[4]] and (tmp_path / 'c.png').stat().st_size > 1000


def test_specialize_takes_a_random_hand_by_its_result_label(tmp_path):
    """`latency --hands random_hand_1001` names the hand as `report` prints it; both spellings are one hand."""
    import importlib.util

    spec = importlib.util.spec_from_file_location('bench_specialize', REPO / 'benchmarks' / 'bench_specialize.py')
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    assert mod.resolve('random_hand_7', tmp_path) == mod.resolve('unseen:7', tmp_path)
    assert mod.resolve('unseen:7', tmp_path)[:2] == ('random_hand_7', 'unseen')
    with pytest.raises(SystemExit, match='unknown hand'):
        mod.resolve('random_hand_x', tmp_path)
