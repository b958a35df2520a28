"""Process facts from /proc (Linux), for soak and fault checks: resident memory, threads, open files, descendants.

No psutil: the project pins no such dependency, and /proc says all that a leak check needs.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass
from pathlib import Path

PAGE = os.sysconf('SC_PAGE_SIZE')


@dataclass(frozen=True)
class Sample:
    pid: int
    rss_mb: float
    threads: int
    fds: int
    name: str


def alive(pid: int) -> bool:
    """Running, not a zombie (a zombie is dead; only its parent's wait is missing)."""
    try:
        state = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0]
    except (FileNotFoundError, ProcessLookupError, IndexError):
        return False
    return state != 'Z'


def sample(pid: int) -> Sample | None:
    """RSS (MB), thread count and open file descriptors of `pid`; None when it is gone."""
    try:
        statm = Path(f'/proc/{pid}/statm').read_text().split()
        status = Path(f'/proc/{pid}/status').read_text()
        fds = len(os.listdir(f'/proc/{pid}/fd'))
        name = Path(f'/proc/{pid}/comm').read_text().strip()
    except (FileNotFoundError, ProcessLookupError, PermissionError):
        return None
    threads = next(int(line.split()[1]) for line in status.splitlines() if line.startswith('Threads:'))
    return Sample(pid, int(statm[1]) * PAGE / 2**20, threads, fds, name)


def _children_map() -> dict[int, list[int]]:
    out: dict[int, list[int]] = {}
    for entry in os.listdir('/proc'):
        if not entry.isdigit():
            continue
        try:
            ppid = int(Path(f'/proc/{entry}/stat').read_text().rsplit(')', 1)[1].split()[1])
        except (FileNotFoundError, ProcessLookupError, IndexError, ValueError):
            continue
        out.setdefault(ppid, []).append(int(entry))
    return out


def descendants(pid: int) -> list[int]:
    """Every living process below `pid` (children, their children, ...), zombies excluded."""
    tree, out, stack = _children_map(), [], [pid]
    while stack:
        for child in tree.get(stack.pop(), []):
            if alive(child):
                out.append(child)
            stack.append(child)
    return sorted(out)


def cmdline(pid: int) -> str:
    try:
        return Path(f'/proc/{pid}/cmdline').read_bytes().replace(b'\0', b' ').decode(errors='replace').strip()
    except (FileNotFoundError, ProcessLookupError):
        return ''


def worker_pids(pid: int) -> list[int]:
    """The verifier's pool workers below `pid`: spawned multiprocessing children (`--multiprocessing-fork`), not
    the resource tracker."""
    return [c for c in descendants(pid) if 'multiprocessing' in cmdline(c) and 'resource_tracker' not in cmdline(c)]


def wait_for_workers(pid: int, n: int, wait: float = 120.0) -> list[int]:
    """The verifier worker pids below `pid` once there are exactly `n` (0: once none is left)."""
    end = time.monotonic() + wait
    while time.monotonic() < end:
        pids = worker_pids(pid)
        if len(pids) == n:
            return pids
        time.sleep(0.1)
    raise AssertionError(f'{n} verifier workers expected below {pid}, found {worker_pids(pid)}')


def cpu_seconds(pid: int) -> float:
    """User + system CPU time of `pid` so far (0 when gone): a worker that is simulating has a rising one."""
    try:
        fields = Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()
    except (FileNotFoundError, ProcessLookupError):
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf('SC_CLK_TCK')
