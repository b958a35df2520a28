"""The project speaks of itself only: no file says how, when or by whom it was made.

Docs, code, tests, benchmarks, scripts and results describe the software as it is. Words about the making of it
(numbered work periods, who owns a module, helpers working beside each other, machines lent for a while, issue
numbers of the tracker the work came from) tell a user nothing and go stale; the history lives in git. Torch
devices, subprocess sessions and helper threads are the software's own words and stay allowed.
"""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

from unimorph_harness.paths import REPO

pytestmark = pytest.mark.unit


#: (pattern, what it is about); case-insensitive, matched per line
MAKING = [
    (r'(?<![a-z])sessions?[\s_-]*#?\d+', 'a numbered work period'),
    (r"\b(this|that|another|other|next|previous|earlier|later|parallel|each|every|one|helper|a new)\s+sessions?\b"
     r"(?![_(=]|\s+(id|group|leader)\b)", 'a work period'),
    (r"\bsession's\b", 'a work period'),
    (r'\bCONTRIBUTING_', 'notes for people editing in parallel'),
    (r'\bhelper[-_ ]?\d+\b', 'a numbered helper'),
    (r'\bhelper sessions?\b|\bsub-?agents?\b', 'helpers that wrote the project'),
    (r'\b(who|which (helper|person|session)) owns\b|\bowned by (a|the|another) (helper|session)', 'module owners'),
    (r'\blent (machine|gpu|device)s?\b|\bborrowed\b|\bdevice machine\b', 'a machine lent for a while'),
    (r'\b(issue|task)\s*#?\d+\b', "a number of the tracker the work came from"),
    (r'\bwork(ing)? periods?\b|\bdiary\b', 'a work period'),
    (r'/work/(main|wt-)|\bworktrees?\b', 'the checkout it was written in'),
]
PATTERNS = [(re.compile(p, re.IGNORECASE), why) for p, why in MAKING]
#: this file lists the words
SKIP = {'test/test_words.py'}


def tracked_text_files() -> list[Path]:
    out = subprocess.run(['git', 'ls-files', '-z'], cwd=REPO, capture_output=True, check=True).stdout
    files = []
    for name in filter(None, out.decode().split('\0')):
        path = REPO / name
        if name in SKIP or not path.is_file() or path.stat().st_size > 5_000_000:
            continue
        head = path.read_bytes()[:4096]
        if b'\0' in head:  # binary (checkpoints, images, arrays)
            continue
        files.append(path)
    return files


def making_words(text: str) -> list[tuple[int, str, str]]:
    """(line number, matched text, what it is about) for each line with words about how the project was made."""
    found = []
    for i, line in enumerate(text.splitlines(), 1):
        for pattern, why in PATTERNS:
            m = pattern.search(line)
            if m:
                found.append((i, m.group(0), why))
                break
    return found


@pytest.mark.parametrize('text, hits', [
    ('measured in session 18 on 2 cores', 1), ('--out results/node_latency_session18.json', 1),
    ('Session 16 (2026-12-22): root variants', 1),
    ('this session\'s machine', 1), ('see docs/CONTRIBUTING_SESSION.md', 1), ('written by helper-4', 1),
    ('on a lent machine', 1), ('targets (issue 12)', 1), ('another session is rewriting it', 1),
    ('Popen(cmd, start_new_session=True)', 0), ('a helper thread builds the field', 0), ('torch device cuda:0', 0),
    ('the node owns its worker pool', 0), ('a ROS session id', 0), ('notes for parallel sessions (read)', 1),
    ('cd /work/wt-base && make', 1),
])
def test_the_oracle_tells_making_from_software(text: str, hits: int) -> None:
    assert len(making_words(text)) == hits, making_words(text)


def test_no_file_speaks_of_how_the_project_was_made() -> None:
    problems = []
    for path in tracked_text_files():
        try:
            text = path.read_text(encoding='utf-8')
        except UnicodeDecodeError:
            continue
        for line, word, why in making_words(text):
            problems.append(f'{path.relative_to(REPO)}:{line}: {word!r} ({why})')
    assert not problems, f'{len(problems)} places speak of how the project was made:\n' + '\n'.join(problems[:200])
