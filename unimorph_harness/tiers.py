"""The test tiers, as a pytest plugin (pytest.ini loads it): the markers, and a collection error for a test module
that does not name exactly one tier, so `make check` (the unit tier) never silently skips or runs a module.

unit: logic only (numpy/torch on small inputs, parsing, messages, schemas): no pybullet world, no subprocess, no DDS,
no checkpoint load that takes seconds. integration: pybullet, the model and training, CLI commands in process,
planners, the grasp service in process. system: rclpy nodes and DDS between processes, the ros2 command-line tools,
install and venv builds, soak, wire fuzz, Ray, torchrun. A module that would mix takes the heavier tier or is split.
"""

from __future__ import annotations

from collections.abc import Iterable

import pytest

TIERS = {
    'unit': 'logic only: small numpy/torch inputs, parsing, messages, schemas (make check)',
    'integration': 'pybullet, the model and training, CLI commands and the grasp service in process, planners',
    'system': 'ROS nodes and DDS between processes, ros2 tools, install and venv builds, soak, wire fuzz, Ray, '
              'torchrun',
}


def pytest_configure(config: pytest.Config) -> None:
    for name, what in TIERS.items():
        config.addinivalue_line('markers', f'{name}: {what}')


def mark_names(marks: object) -> list[str]:
    """Names of a `pytestmark` value: one mark (decorator) or a list of them."""
    items: Iterable = marks if isinstance(marks, list | tuple) else [marks]
    return [getattr(m, 'name', '') for m in items]


def tier_problem(marks: object) -> str:
    """Why a module's `pytestmark` names no tier or several ('' when it names exactly one)."""
    tiers = [n for n in mark_names(marks) if n in TIERS]
    if len(tiers) == 1:
        return ''
    if not tiers:
        return 'names no test tier'
    return f'names {len(tiers)} test tiers ({", ".join(tiers)})'


@pytest.hookimpl(wrapper=True)
def pytest_make_collect_report(collector: pytest.Collector):
    report = yield
    if isinstance(collector, pytest.Module) and report.passed:
        problem = tier_problem(getattr(collector.obj, 'pytestmark', []))
        if problem:
            report.outcome = 'failed'
            report.longrepr = (f'{collector.path.name} {problem}: set `pytestmark = pytest.mark.<tier>` with one of '
                               f'{", ".join(TIERS)} (docs in unimorph_harness/tiers.py)')
    return report


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """A test marked with a tier of its own besides its module's: the module mixes tiers and must be split."""
    mixed = [f'{item.nodeid} ({", ".join(sorted(tiers))})' for item in items
             if len(tiers := {m.name for m in item.iter_markers() if m.name in TIERS}) != 1]
    if mixed:
        raise pytest.UsageError('tests with more than one tier (split the module by tier):\n' + '\n'.join(mixed))
    # heaviest tier first, and within a tier the longest modules first (module_seconds.json: a serial run's seconds
    # per module; a module not listed counts as short). A stable sort: modules stay whole and their tests in order.
    # On parallel workers the long modules start at once and the short ones fill the end, so no worker finishes
    # long after the rest
    order, seconds = list(TIERS)[::-1], module_seconds()
    items.sort(key=lambda item: (order.index(next(m.name for m in item.iter_markers() if m.name in TIERS)),
                                 -seconds.get(item.path.name, 0.0)))


def module_seconds() -> dict[str, float]:
    """Seconds per test module file name from a serial run (refresh: sum a --junitxml run's times per module)."""
    import json
    from pathlib import Path

    path = Path(__file__).with_name('module_seconds.json')
    return json.loads(path.read_text()) if path.is_file() else {}
