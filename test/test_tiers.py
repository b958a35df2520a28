"""The tier check (unimorph_harness/tiers.py): a module with no tier or two fails its collection, a test with a tier
of its own besides its module's stops the run, a misspelt tier is refused, `-m <tier>` selects exactly that tier's
modules, and the heaviest tier runs first. Each case runs a small pytest session in this process on modules written
for it."""

from __future__ import annotations

import pytest

from unimorph_harness.tiers import TIERS, tier_problem

pytestmark = pytest.mark.unit

PLUGIN = ('-p', 'unimorph_harness.tiers', '--strict-markers', '-p', 'no:cacheprovider')
BODY = '\n\ndef test_one():\n    assert True\n'


@pytest.fixture(autouse=True)
def only_the_tier_plugin(monkeypatch: pytest.MonkeyPatch) -> None:
    """The small sessions load no installed pytest plugins (hypothesis, coverage, ...): the check alone, and fast."""
    monkeypatch.setenv('PYTEST_DISABLE_PLUGIN_AUTOLOAD', '1')


def session(pytester: pytest.Pytester, *args: str, **modules: str) -> pytest.RunResult:
    pytester.makepyfile(**{name: 'import pytest\n' + text + BODY for name, text in modules.items()})
    return pytester.runpytest_inprocess(*PLUGIN, *args)


@pytest.mark.parametrize('marks, problem', [
    (pytest.mark.unit, ''), ([pytest.mark.system, pytest.mark.timeout(5)], ''), ([], 'names no test tier'),
    (pytest.mark.timeout(5), 'names no test tier'),
    ([pytest.mark.unit, pytest.mark.integration], 'names 2 test tiers (unit, integration)'),
])
def test_a_module_must_name_exactly_one_tier(marks, problem):
    assert tier_problem(marks) == problem


def test_the_three_tiers_are_registered():
    assert list(TIERS) == ['unit', 'integration', 'system']


def test_a_module_without_a_tier_fails_its_collection(pytester):
    result = session(pytester, test_plain='', test_ok='pytestmark = pytest.mark.unit')
    assert result.ret == pytest.ExitCode.INTERRUPTED
    result.stdout.fnmatch_lines(['*ERROR collecting test_plain.py*', '*test_plain.py names no test tier*'])
    assert 'ERROR collecting test_ok.py' not in result.stdout.str()


def test_a_module_with_two_tiers_fails_its_collection(pytester):
    result = session(pytester, test_two='pytestmark = [pytest.mark.unit, pytest.mark.system]')
    assert result.ret == pytest.ExitCode.INTERRUPTED
    result.stdout.fnmatch_lines(['*test_two.py names 2 test tiers (unit, system)*'])


def test_a_test_with_another_tier_than_its_module_stops_the_run(pytester):
    pytester.makepyfile(test_mixed='import pytest\npytestmark = pytest.mark.unit\n\n\n'
                                   '@pytest.mark.system\ndef test_heavy():\n    pass\n')
    result = pytester.runpytest_inprocess(*PLUGIN)
    assert result.ret == pytest.ExitCode.USAGE_ERROR
    result.stderr.fnmatch_lines(['*more than one tier*', '*test_mixed.py::test_heavy (system, unit)*'])


def test_a_misspelt_tier_is_refused(pytester):
    result = session(pytester, test_typo='pytestmark = pytest.mark.unti')
    assert result.ret == pytest.ExitCode.INTERRUPTED
    result.stdout.fnmatch_lines(["*'unti' not found in `markers` configuration option*"])


def test_a_tier_selects_exactly_its_modules(pytester):
    modules = {f'test_{tier}_module': f'pytestmark = pytest.mark.{tier}' for tier in TIERS}
    result = session(pytester, '-m', 'unit', '-v', **modules)
    assert result.ret == pytest.ExitCode.OK
    result.assert_outcomes(passed=1, deselected=2)
    result.stdout.fnmatch_lines(['*test_unit_module.py::test_one PASSED*'])


def test_the_heaviest_tier_runs_first_and_modules_stay_whole(pytester):
    modules = {'test_a_unit': 'pytestmark = pytest.mark.unit', 'test_b_system': 'pytestmark = pytest.mark.system',
               'test_c_integration': 'pytestmark = pytest.mark.integration'}
    pytester.makepyfile(**{name: 'import pytest\n' + text + BODY + BODY.replace('one', 'two')
                           for name, text in modules.items()})
    result = pytester.runpytest_inprocess(*PLUGIN, '--collect-only', '-q')
    assert result.ret == pytest.ExitCode.OK
    ids = [line for line in result.stdout.lines if '::' in line]
    assert [i.split('::')[0] for i in ids] == ['test_b_system.py'] * 2 + ['test_c_integration.py'] * 2 + \
        ['test_a_unit.py'] * 2
    assert [i.split('::')[1] for i in ids] == ['test_one', 'test_two'] * 3


def test_within_a_tier_the_longest_modules_run_first(pytester, monkeypatch):
    import unimorph_harness.tiers as tiers

    monkeypatch.setattr(tiers, 'module_seconds', lambda: {'test_b_short.py': 1.0, 'test_c_long.py': 90.0})
    modules = {name: 'pytestmark = pytest.mark.system' for name in ('test_a_unknown', 'test_b_short', 'test_c_long')}
    pytester.makepyfile(**{name: 'import pytest\n' + text + BODY for name, text in modules.items()})
    result = pytester.runpytest_inprocess(*PLUGIN, '--collect-only', '-q')
    assert [line.split('::')[0] for line in result.stdout.lines if '::' in line] == \
        ['test_c_long.py', 'test_b_short.py', 'test_a_unknown.py']
