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
