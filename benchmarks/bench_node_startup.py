"""Seconds from starting the installed node to its 'ready:' line: what `ros2 run unimorph_grasp_ros server`, a
launch file and every test that starts a node wait for.

`--preload torch._dynamo` imports that module first, which is what the node paid before its optimizer's Adam was
written out (the first torch.optim optimizer of a process imports torch._dynamo): an A/B on the same machine, in
alternating order. `--breakdown` adds one run under `python -X importtime` and lists the slowest top-level imports.

    python benchmarks/bench_node_startup.py --repeats 5 --preload '' torch._dynamo   # ~2 min
    python benchmarks/bench_node_startup.py --repeats 1 --out /tmp/node_startup.json  # smoke: one start
Results: benchmarks/results/node_startup.json.
"""

from __future__ import annotations

import argparse
import os
import re
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from unimorph_harness.bench import Run, result_path, write_result


def command(preload: str, importtime: bool = False) -> list[str]:
    from unimorph_harness.node_harness import server_executable

    exe = str(server_executable())
    flags = ['-X', 'importtime'] if importtime else []
    if not preload:
        return [sys.executable, *flags, exe]
    code = (f'import {preload}, runpy, sys; sys.argv = [{exe!r}]; '
            f'runpy.run_path({exe!r}, run_name="__main__")')
    return [sys.executable, *flags, '-c', code]


def time_to_ready(cmd: list[str], env: dict[str, str], log: Path, timeout: float = 120.0) -> float:
    """Start the node, wait for 'ready:' on stderr, stop it with SIGINT; seconds from exec to the line."""
    with open(log, 'w') as err:
        t0 = time.monotonic()
        p = subprocess.Popen(cmd + ['--ros-args', '-p', 'verifier.workers:=2'], stdout=subprocess.DEVNULL,
                             stderr=err, env=env)
        try:
            while time.monotonic() - t0 < timeout:
                if 'ready:' in log.read_text():
                    return time.monotonic() - t0
                if p.poll() is not None:
                    raise RuntimeError(f'node exited with {p.returncode}: {log.read_text()[-2000:]}')
                time.sleep(0.02)
            raise TimeoutError(f'no ready line in {timeout} s')
        finally:
            p.send_signal(signal.SIGINT)
            try:
                p.wait(20)
            except subprocess.TimeoutExpired:
                p.kill()


def slowest_imports(log: Path, top: int = 8) -> list[tuple[str, float]]:
    """Top-level imports (no indentation in -X importtime's tree) by cumulative seconds."""
    rows = []
    for line in log.read_text().splitlines():
        m = re.match(r'import time:\s+\d+ \|\s+(\d+) \| (\S.*)$', line)
        if m:
            rows.append((m.group(2), int(m.group(1)) / 1e6))
    return sorted(rows, key=lambda r: -r[1])[:top]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--repeats', type=int, default=5)
    ap.add_argument('--preload', nargs='+', default=[''], help="modules imported first ('' = none): A/B rows")
    ap.add_argument('--breakdown', action='store_true', help='one more run under -X importtime')
    ap.add_argument('--out', default=str(result_path('node_startup')))
    args = ap.parse_args()
    run = Run('node_startup')
    from unimorph_grasp_ros.local_dds import fresh_domain, isolated_ros_env

    env = {**os.environ, **isolated_ros_env(fresh_domain())}
    seconds: dict[str, list[float]] = {p: [] for p in args.preload}
    with tempfile.TemporaryDirectory() as tmp:
        log = Path(tmp) / 'server.err'
        for i in range(args.repeats):
            for preload in args.preload if i % 2 == 0 else reversed(args.preload):
                seconds[preload].append(time_to_ready(command(preload), env, log))
                print(f'run {i + 1}/{args.repeats} preload={preload or "-"}: {seconds[preload][-1]:.2f} s',
                      file=sys.stderr)
        result = {'repeats': args.repeats, 'seconds': seconds,
                  'median': {p: statistics.median(s) for p, s in seconds.items()}}
        if args.breakdown:
            time_to_ready(command('', importtime=True), env, log)
            result['slowest_imports'] = slowest_imports(log)
    print('| preload | median (s) | min / max (s) |\n|---|---|---|')
    for p, s in seconds.items():
        print(f'| {p or "(none)"} | {statistics.median(s):.2f} | {min(s):.2f} / {max(s):.2f} |')
    for name, sec in result.get('slowest_imports', []):
        print(f'import {name}: {sec:.2f} s')
    write_result(args.out, run.record(result))


if __name__ == '__main__':
    main()
