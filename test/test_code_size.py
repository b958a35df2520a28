"""Functions stay readable: none in planning/, model/ or grasp_service/ is longer than 60 lines (decorators and
docstring included), so each says one thing."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

pytestmark = pytest.mark.unit

PACKAGE = Path(__file__).resolve().parents[1] / 'unimorph_grasp_ros'
MAX_LINES = 60


@pytest.mark.parametrize('room', ['planning', 'model', 'grasp_service'])
def test_no_function_is_longer_than_60_lines(room):
    long = []
    for path in sorted((PACKAGE / room).rglob('*.py')):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                start = min([d.lineno for d in node.decorator_list] + [node.lineno])
                if node.end_lineno - start + 1 > MAX_LINES:
                    long.append(f'{path.relative_to(PACKAGE)}:{node.lineno} {node.name} '
                                f'({node.end_lineno - start + 1} lines)')
    assert not long, long
