"""What every benchmark shares: the one record a result file is, hand paths, the latency requests' clouds, and
running a script as a user does (verifiers kept for a whole run: unimorph_grasp_ros.evaluation.Verifiers).

A result file is one JSON object: `{"benchmark": name, "schema": SCHEMA, "command": ..., "date": ..., "machine":
{...}, ...the benchmark's own data}`, written by `Run.record` and `write_result`. The machine is what a figure needs
beside it to be compared at all (timings compare only within one machine): CPU model, logical cores, OS, Python,
torch, and the load averages when the run started. A value a converted older result did not record is
NOT_RECORDED, never a guess.

    from unimorph_harness.bench import Run, write_result
    run = Run('node_latency')                 # command, date and machine, taken at the start
    ...
    write_result(args.out, run.record({'rows': rows}))
"""

from __future__ import annotations

import json
import os
import platform
import shlex
import sys
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / 'benchmarks' / 'results'
SHARED_HANDS = Path(os.environ.get('UNIMORPH_SHARED_DIR', REPO.parent / 'shared')) / 'hands'
SCHEMA = 1
NOT_RECORDED = 'not recorded'
#: the regression benchmarks, by the name of their result file (benchmarks/results/<name>.json)
BENCHMARKS = ('node_latency', 'node_action', 'node_startup', 'soak', 'faults', 'fuzz', 'eval_planners', 'verifier',
              'synthesis', 'sampling', 'morphology', 'scenes', 'single_view', 'scale', 'specialize')
MACHINE_KEYS = ('cpu', 'logical_cores', 'os', 'python', 'torch', 'load_average')
HEADER_KEYS = ('benchmark', 'schema', 'command', 'date', 'machine')


def cpu_model() -> str:
    """The CPU's model name (/proc/cpuinfo on Linux), else what platform reports."""
    try:
        for line in Path('/proc/cpuinfo').read_text().splitlines():
            if line.startswith('model name'):
                return line.split(':', 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def torch_version() -> str:
    """The installed torch's version, read from its metadata (no torch import: a benchmark's --help stays fast)."""
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version('torch')
    except PackageNotFoundError:
        return 'not installed'


def machine() -> dict:
    """The machine as a result file records it; the load averages (1, 5, 15 min) are those of now."""
    return {'cpu': cpu_model(), 'logical_cores': os.cpu_count(), 'os': platform.platform(),
            'python': platform.python_version(), 'torch': torch_version(),
            'load_average': [round(x, 2) for x in os.getloadavg()]}


def command_line(argv: list[str] | None = None) -> str:
    """How this process was started, as a user would type it from the repository root."""
    argv = list(sys.argv if argv is None else argv)
    script = Path(argv[0]).resolve() if argv and argv[0] not in ('-c', '-m', '') else None
    if script is not None and script.is_file():
        try:
            argv[0] = str(script.relative_to(REPO))
        except ValueError:
            argv[0] = str(script)
    return shlex.join(['python', *argv])


class Run:
    """One benchmark run: its command, date (UTC, ISO 8601) and machine, taken when it starts (the load averages
    of the start are what say whether the machine was idle)."""

    def __init__(self, name: str, argv: list[str] | None = None):
        if name not in BENCHMARKS:
            raise ValueError(f'unknown benchmark {name!r} (one of {", ".join(BENCHMARKS)})')
        self.name = name
        self.command = command_line(argv)
        self.date = time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime())
        self.machine = machine()

    def header(self) -> dict:
        """command, date and machine: also what a part of a merged result (fuzz seeds, verifier parts) keeps."""
        return {'command': self.command, 'date': self.date, 'machine': self.machine}

    def record(self, data: dict) -> dict:
        """The result file's object: the header, then `data` (which may not reuse a header key)."""
        clash = set(HEADER_KEYS) & set(data)
        if clash:
            raise ValueError(f'data reuses header keys: {sorted(clash)}')
        return {'benchmark': self.name, 'schema': SCHEMA, **self.header(), **data}


def result_path(name: str) -> Path:
    return RESULTS / f'{name}.json'


def write_result(path: str | Path, record: dict, indent: int | None = 1) -> Path:
    """The result file, replaced atomically (tmp + rename): a file that exists is whole. `indent` None: one line
    (results with thousands of small arrays, whose indented form is several times larger)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    tmp.write_text(json.dumps(record, indent=indent, default=str) + '\n')
    os.replace(tmp, path)
    return path


def read_result(path: str | Path, name: str) -> dict | None:
    """An earlier result of benchmark `name` to merge into (resumed runs, parts), or None when there is none; a
    file of another benchmark or schema is refused rather than silently merged."""
    path = Path(path)
    if not path.is_file():
        return None
    data = json.loads(path.read_text())
    problems = record_problems(data, name)
    if problems:
        raise SystemExit(f'{path} is not a {name} result of schema {SCHEMA}: {"; ".join(problems)}')
    return data


def record_problems(data, name: str) -> list[str]:
    """What is wrong with `data` as a result of benchmark `name` (empty: nothing)."""
    if not isinstance(data, dict):
        return [f'not a JSON object but {type(data).__name__}']
    problems = [f'no {k!r}' for k in HEADER_KEYS if k not in data]
    if data.get('benchmark', name) != name:
        problems.append(f'benchmark is {data["benchmark"]!r}')
    if data.get('schema', SCHEMA) != SCHEMA:
        problems.append(f'schema is {data["schema"]!r}')
    for key in ('command', 'date'):
        if key in data and not (isinstance(data[key], str) and data[key]):
            problems.append(f'{key} is not a non-empty string')
    m = data.get('machine')
    if 'machine' in data:
        if not isinstance(m, dict):
            problems.append('machine is not an object')
        else:
            problems += [f'machine has no {k!r}' for k in MACHINE_KEYS if k not in m]
    if len(data) <= len(HEADER_KEYS):
        problems.append('no data beside the header')
    return problems


def run_script(script: str, *args: str, timeout: float = 240):
    """`python benchmarks/<script> args` from the repository root, as a user runs it; fails with its output."""
    import subprocess

    proc = subprocess.run([sys.executable, str(REPO / 'benchmarks' / script), *args], cwd=REPO, capture_output=True,
                          text=True, timeout=timeout)
    if proc.returncode != 0:
        raise AssertionError(f'{script} {" ".join(args)}: exit {proc.returncode}\n{proc.stdout[-3000:]}\n'
                             f'{proc.stderr[-3000:]}')
    return proc


def fresh_result(path: str | Path, name: str) -> dict:
    """A result a run has just written: the schema holds and the header is this run's (no field unrecorded)."""
    data = json.loads(Path(path).read_text())
    problems = record_problems(data, name)
    assert not problems, problems
    assert data['date'] != NOT_RECORDED and data['command'].startswith('python '), data['command']
    assert NOT_RECORDED not in data['machine'].values(), data['machine']
    assert data['machine']['logical_cores'] >= 1 and len(data['machine']['load_average']) == 3
    return data


# -- hands and clouds of the measurements ------------------------------------------------------------------------
def embedded_hands() -> tuple[str, ...]:
    from unimorph_grasp_ros.morphology import EMBEDDED_HANDS

    return EMBEDDED_HANDS


def hand_path(name: str) -> Path | None:
    """URDF of an embedded hand, else of a shared (vendor, test-only) hand, else `name` itself when it is a URDF
    file; None when none exists here."""
    from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir

    if name.endswith('.urdf') and Path(name).is_file():
        return Path(name).resolve()
    if name in EMBEDDED_HANDS:
        return embedded_hands_dir() / f'{name}.urdf'
    shared = SHARED_HANDS / name / f'{name}.urdf'
    return shared if shared.is_file() else None


def request_cloud(object_id: str, seed: int, points: int = 2048):
    """The cloud of the node's latency requests: `points` points (float64, (N, 3)) sampled from the catalogue
    object's mesh scaled to 8 cm, seeded."""
    import numpy as np

    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    return sample_cloud(scaled_mesh(object_id, 0.08), points, seed=seed)[0].astype(np.float64)


def latency_requests(repeats: int, points: int = 2048) -> tuple[list[str], list]:
    """The objects and clouds of `repeats` latency requests (request i: the i-th test-split object, cycling, its
    cloud seeded i), shared by the latency benchmarks so their rows compare."""
    from unimorph_grasp_ros.synthesis.catalog import objects_in_split

    test_objects = [o.object_id for o in objects_in_split('test')]
    objects = [test_objects[i % len(test_objects)] for i in range(repeats)]
    return objects, [request_cloud(o, i, points) for i, o in enumerate(objects)]


def table_cell(value, spec: str) -> str:
    """A report table cell: `value` formatted with `spec`, '-' when there is none."""
    return '-' if value is None else format(value, spec)


def option_value(text: str) -> int | float | str:
    """A planner option's value as written in a spec ('name:key=value,...'): int, else float, else the string (a
    checkpoint path)."""
    for cast in (int, float):
        try:
            return cast(text)
        except ValueError:
            pass
    return text
