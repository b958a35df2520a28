"""The result record every regression benchmark writes (unimorph_harness/bench.py), and the committed latest
results: one file per benchmark, each in the schema, all of them small."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from unimorph_harness.bench import (
    BENCHMARKS,
    HEADER_KEYS,
    MACHINE_KEYS,
    NOT_RECORDED,
    RESULTS,
    Run,
    read_result,
    record_problems,
    write_result,
)

pytestmark = pytest.mark.unit
REPO = Path(__file__).resolve().parents[1]


def test_committed_results_follow_the_schema_and_stay_small():
    files = {p.name for p in RESULTS.iterdir()}
    assert files == {f'{n}.json' for n in BENCHMARKS}, files ^ {f'{n}.json' for n in BENCHMARKS}
    assert sum(p.stat().st_size for p in RESULTS.iterdir()) < 3_000_000
    for name in BENCHMARKS:
        data = json.loads((RESULTS / f'{name}.json').read_text())
        assert record_problems(data, name) == [], (name, record_problems(data, name))


def test_the_record_has_the_header_first_and_refuses_what_does_not_fit(tmp_path):
    run = Run('sampling', argv=[str(REPO / 'benchmarks' / 'bench_sampling.py'), '--repeats', '1'])
    rec = run.record({'rows': [1, 2]})
    assert list(rec)[:len(HEADER_KEYS)] == list(HEADER_KEYS) and rec['rows'] == [1, 2]
    assert rec['command'] == 'python benchmarks/bench_sampling.py --repeats 1'
    assert set(rec['machine']) == set(MACHINE_KEYS) and rec['machine']['logical_cores'] >= 1
    assert rec['date'].endswith('Z') and record_problems(rec, 'sampling') == []
    with pytest.raises(ValueError):
        run.record({'date': 'yesterday'})
    with pytest.raises(ValueError):
        Run('no_such_benchmark')
    path = write_result(tmp_path / 'sampling.json', rec)
    assert read_result(path, 'sampling') == json.loads(json.dumps(rec))
    with pytest.raises(SystemExit):
        read_result(path, 'scenes')  # another benchmark's file is not merged into
    assert read_result(tmp_path / 'missing.json', 'sampling') is None
    assert record_problems({'benchmark': 'sampling', 'schema': 2}, 'sampling') != []




def test_every_committed_result_says_when_and_where_it_was_measured():
    """A date, or the commit that brought a converted result; the machine's fields, each a value or NOT_RECORDED."""
    for name in BENCHMARKS:
        data = json.loads((RESULTS / f'{name}.json').read_text())
        assert data['date'] != NOT_RECORDED or data['source']['committed'], name
        assert set(data['machine']) == set(MACHINE_KEYS), name
