"""The current-figures page (docs/figures.md) and README's figures block are what `python benchmarks/figures.py`
makes of the committed results: regenerated in memory here, so a result changed without the page fails."""

from __future__ import annotations

import json
import runpy
import shutil
from pathlib import Path

import pytest

pytestmark = pytest.mark.unit
REPO = Path(__file__).resolve().parents[1]
FIGURES = runpy.run_path(str(REPO / 'benchmarks' / 'figures.py'))  # its functions; nothing runs (no __main__)
PAGE, README = REPO / 'docs' / 'figures.md', REPO / 'README.md'


def test_the_committed_page_is_what_the_results_give():
    want = FIGURES['page'](FIGURES['load']())
    assert PAGE.read_text() == want, 'docs/figures.md is out of date: python benchmarks/figures.py'


def test_the_readme_block_is_what_the_results_give():
    text = README.read_text()
    want = FIGURES['readme_with'](text, FIGURES['headline'](FIGURES['load']()))
    if want is None:
        pytest.skip('README.md has no figures block (<!-- figures:begin --> ... <!-- figures:end -->)')
    assert text == want, "README.md's figures block is out of date: python benchmarks/figures.py"


def test_every_benchmark_has_a_section_with_its_command_machine_and_date():
    from unimorph_harness.bench import BENCHMARKS

    text = PAGE.read_text()
    sections = text.split('\n## ')[1:]
    assert [s.splitlines()[0] for s in sections] == [FIGURES['SECTIONS'][n][0] for n in BENCHMARKS]
    for name, section in zip(BENCHMARKS, sections):
        for what in ('Command:', 'Machine:', 'Date:', f'benchmarks/results/{name}.json'):
            assert what in section, f'{name}: no {what!r} in its section'
    assert 'compare only within one machine' in text


def test_a_changed_result_changes_the_page(tmp_path):
    results = tmp_path / 'results'
    shutil.copytree(REPO / 'benchmarks' / 'results', results)
    path = results / 'node_latency.json'
    data = json.loads(path.read_text())
    data['rows'][0]['p50'] = 123.456
    path.write_text(json.dumps(data))
    new = FIGURES['page'](FIGURES['load'](results))
    assert new != PAGE.read_text() and '| 123.46 |' in new


def test_the_readme_is_left_alone_without_markers_and_only_the_block_is_rewritten(tmp_path):
    page = tmp_path / 'figures.md'
    plain = tmp_path / 'plain.md'
    plain.write_text('# A readme\nno markers here\n')
    assert FIGURES['main'](['--page', str(page), '--readme', str(plain)]) == 0
    assert plain.read_text() == '# A readme\nno markers here\n' and page.read_text() == PAGE.read_text()
    marked = tmp_path / 'marked.md'
    marked.write_text('before\n<!-- figures:begin -->\nstale\n<!-- figures:end -->\nafter\n')
    assert FIGURES['main'](['--check', '--page', str(page), '--readme', str(marked)]) == 1  # stale block
    assert FIGURES['main'](['--page', str(page), '--readme', str(marked)]) == 0
    text = marked.read_text()
    assert text.startswith('before\n<!-- figures:begin -->\n') and text.endswith('<!-- figures:end -->\nafter\n')
    assert 'stale' not in text and 'docs/figures.md' in text
    assert FIGURES['main'](['--check', '--page', str(page), '--readme', str(marked)]) == 0


def test_the_page_needs_nothing_but_the_standard_library():
    """`make figures` runs with the system's python3, no venv: figures.py imports only the standard library."""
    import ast
    import sys

    tree = ast.parse((REPO / 'benchmarks' / 'figures.py').read_text())
    names = {a.name.split('.')[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    names |= {n.module.split('.')[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert names and names <= set(sys.stdlib_module_names) | {'__future__'}, names - set(sys.stdlib_module_names)
