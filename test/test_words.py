"""Docs, code, tests, benchmarks, scripts and results describe the software as it is: a line that dates the work
or names who did it tells a user nothing and goes stale (git keeps the history). The patterns below say what such
lines look like; torch devices, subprocess sessions and helper threads are the software's own words and pass.

The oracle's sample lines are assembled from parts (`_join`), so that this file does not itself hold the lines it
forbids."""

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


def _join(*parts: str) -> str:
    return ''.join(parts)


P, H, M = _join('ses', 'sion'), _join('hel', 'per'), _join('mach', 'ine')


@pytest.mark.parametrize('text, hits', [
    (f'measured in {P} 18 on 2 cores', 1), (f'--out results/node_latency_{P}18.json', 1),
    (f'{P.title()} 16 (2026-12-22): root variants', 1),
    (f"this {P}'s {M}", 1), (_join('see docs/CONTRIBUTING', '_NOTES.md'), 1), (f'written by {H}-4', 1),
    (_join('on a le', f'nt {M}'), 1), (_join('targets (iss', 'ue 12)'), 1), (f'another {P} is rewriting it', 1),
    ('Popen(cmd, start_new_session=True)', 0), (f'a {H} thread builds the field', 0), ('torch device cuda:0', 0),
    ('the node owns its worker pool', 0), (f'a ROS {P} id', 0), (f'notes for parallel {P}s (read)', 1),
    (_join('cd /wo', 'rk/wt-base && make'), 1),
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
