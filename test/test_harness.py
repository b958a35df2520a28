"""The test harness's own logic (unimorph_harness): reading a client process's answers while it writes them."""

from __future__ import annotations

import pytest

from unimorph_harness.node_harness import follow_lines

pytestmark = pytest.mark.unit


def test_a_line_read_while_it_is_being_written_is_handed_on_whole(tmp_path):
    """The file holds a first line and the start of a long second one; the writer adds the rest only after the
    reader has reached the end of the file (the moment `alive` is asked), then ends."""
    path = tmp_path / 'client.out'
    path.write_text('{"ready": true}\n{"status": 0, "message": "ve')
    calls = []

    def alive() -> bool:
        calls.append(1)
        if len(calls) == 1:
            with open(path, 'a') as f:
                f.write('rified"}\n')
            return True
        return False

    lines: list[str] = []
    follow_lines(path, alive, lines.append, poll=0.0)
    assert lines == ['{"ready": true}\n', '{"status": 0, "message": "verified"}\n']


def test_a_last_line_without_newline_is_handed_on_when_the_writer_has_ended(tmp_path):
    path = tmp_path / 'client.out'
    path.write_text('one\ntwo')
    lines: list[str] = []
    follow_lines(path, lambda: False, lines.append, poll=0.0)
    assert lines == ['one\n', 'two']


def test_test_modules_share_code_through_the_harness_package_only():
    """test/ holds test modules, conftest.py and data; what tests share is imported from unimorph_harness (a package
    on the venv's path), never from a sibling file that works only because pytest put test/ on sys.path."""
    import ast

    from unimorph_harness.paths import REPO

    test_dir = REPO / 'test'
    helpers = sorted(p.name for p in test_dir.glob('*.py')
                     if not p.name.startswith('test_') and p.name != 'conftest.py')
    siblings = {p.stem for p in test_dir.glob('*.py')}
    imports = []
    for path in sorted(test_dir.glob('*.py')):
        for node in ast.walk(ast.parse(path.read_text())):
            names = [a.name for a in node.names] if isinstance(node, ast.Import) else \
                [node.module or ''] if isinstance(node, ast.ImportFrom) and not node.level else []
            imports += [f'{path.name}:{node.lineno} {n}' for n in names if n.split('.')[0] in siblings]
    assert not helpers, f'helper modules in test/ (move them to unimorph_harness/): {helpers}'
    assert not imports, f'imports of sibling modules of test/: {imports}'
