"""Every name the docs give a reader resolves: files, tests, scripts and their options, make targets, CLI
subcommands and their options, the node's `ros2 run` / `ros2 launch` names.

A doc that names something that was renamed or removed sends a user to a dead end; this test finds those names in
README.md and docs/*.md and checks each against the repository itself (the file tree, the Makefile, the CLI's
argparse parser, setup.py's executables, the launch file's arguments). It reads sources statically and builds only
the CLI's parser, so it needs neither ROS nor a simulation.
"""

from __future__ import annotations

import argparse
import re
import shlex
import subprocess
from collections.abc import Iterator
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import pytest

pytestmark = pytest.mark.unit

REPO = Path(__file__).resolve().parents[1]
PACKAGE = 'unimorph_grasp_ros'

#: top-level folders whose paths the docs name as parts of this repository
TOP = ('docs', 'test', 'benchmarks', 'scripts', 'config', 'launch', PACKAGE, 'unimorph_harness', 'msg_adapters',
       'unimorph_grasp_interfaces', 'data', 'resource', r'\.ci')
PATH = re.compile(r'(?<![\w./~$-])(?:' + '|'.join(TOP) + r')/[\w./<>*{}:-]*'
                  r'|(?<![\w./-])(?:README\.md|Makefile|package\.xml|setup\.py|setup\.cfg|requirements(?:-ros)?\.txt'
                  r'|ruff\.toml)(?![\w.-])')
#: a path written right after one of these options is something the command writes, not a file of the repository
OUTPUT_OPTIONS = ('--out', '--export', '--png', '--bundle', '-o', '--results')
FENCE = re.compile(r'^```([^\n]*)\n(.*?)^```', re.S | re.M)
INLINE = re.compile(r'`([^`\n]+)`')
LINK = re.compile(r'\]\(([^)\s]+)\)')
FILE_SUFFIXES = {'py', 'json', 'jsonl', 'yaml', 'md', 'png', 'pt', 'sh', 'txt', 'npz', 'xml', 'urdf'}
DOTTED = re.compile(r'(?<![\w.])(?:' + PACKAGE + r'|msg_adapters|unimorph_harness)(?:\.\w+)+')


@dataclass(frozen=True)
class Problem:
    """One name in a doc that does not resolve."""
    doc: str
    name: str
    why: str

    def __str__(self) -> str:
        return f'{self.doc}: {self.name!r}: {self.why}'


def doc_files(root: Path = REPO) -> list[Path]:
    return [root / 'README.md', *sorted((root / 'docs').glob('*.md'))]


# -- where names are written: code spans and command lines ------------------------------------------------------------

def code_spans(text: str) -> Iterator[str]:
    """Shell-like text of a page: each logical line of a shell (or unlabelled) fenced block, comments dropped, and
    each inline code span outside fences."""
    for lang, body in FENCE.findall(text):
        if lang.strip() not in ('', 'bash', 'sh', 'shell', 'console'):
            continue
        for line in body.replace('\\\n', ' ').splitlines():
            yield re.sub(r'(^|\s)#.*', '', line)
    yield from INLINE.findall(FENCE.sub('', text))


def commands(span: str) -> Iterator[list[str]]:
    """The simple commands of a span (split at && || ; | and $( ), as token lists."""
    for part in re.split(r'&&|\|\||;|\||\$\(|\)', span):
        try:
            tokens = shlex.split(part, comments=False)
        except ValueError:
            tokens = part.split()
        if tokens:
            yield tokens


def long_options(tokens: list[str]) -> list[str]:
    return [t.split('=', 1)[0] for t in tokens if re.fullmatch(r'--[a-z][\w-]*(=.*)?', t)]


# -- what names resolve against -------------------------------------------------------------------------------------

@cache
def make_targets(root: Path = REPO) -> frozenset[str]:
    text = (root / 'Makefile').read_text()
    return frozenset(re.findall(r'^([\w.-]+)\s*:(?!=)', text, re.M))


@cache
def cli_options() -> dict[str, frozenset[str]]:
    """`unimorph-grasp` subcommand -> its option strings, from the CLI's own parser."""
    from unimorph_grasp_ros.cli import build_parser

    parser = build_parser()
    sub = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction))
    return {name: frozenset(p._option_string_actions) for name, p in sub.choices.items()}


@cache
def executables(root: Path = REPO) -> frozenset[str]:
    """What `ros2 run unimorph_grasp_ros NAME` can start: setup.py's console scripts."""
    return frozenset(re.findall(r"'([\w-]+)\s*=\s*[\w.]+:\w+'", (root / 'setup.py').read_text()))


@cache
def node_parameters(root: Path = REPO) -> frozenset[str]:
    """The node's parameter names, from their one schema."""
    text = (root / PACKAGE / 'grasp_service' / 'parameters.py').read_text()
    return frozenset(re.findall(r"^\s*P\('([\w.]+)'", text, re.M))


def launch_arguments(path: Path) -> frozenset[str]:
    return frozenset(re.findall(r"DeclareLaunchArgument\(\s*'(\w+)'", path.read_text()))


@cache
def package_relative(root: Path = REPO) -> re.Pattern:
    """Names the docs write relative to the package (`planning.scene.filter_grasps`): its modules first."""
    names = sorted(p.stem for p in (root / PACKAGE).iterdir()
                   if p.stem != '__init__' and (p.suffix == '.py' or (p / '__init__.py').is_file()))
    return re.compile(r'`((?:' + '|'.join(names) + r')(?:\.\w+)+)')


def module_file(dotted: str, root: Path = REPO) -> Path | None:
    base = root.joinpath(*dotted.split('.'))
    for path in (base.with_suffix('.py'), base / '__init__.py'):
        if path.is_file():
            return path
    return None


def source_with_imports(path: Path, root: Path = REPO) -> str:
    """A script's text and that of the repository modules it imports (where its options may be declared)."""
    text = path.read_text(errors='replace')
    parts = [text]
    for name in set(re.findall(r'^\s*(?:from\s+([\w.]+)\s+import|import\s+([\w.]+))', text, re.M)):
        dotted = name[0] or name[1]
        found = module_file(dotted, root)
        if found is not None:
            parts.append(found.read_text(errors='replace'))
        for sub in re.findall(rf'^\s*from\s+{re.escape(dotted)}\s+import\s+([\w, ]+)', text, re.M):
            for item in sub.split(','):
                found = module_file(f'{dotted}.{item.strip()}', root)
                if found is not None:
                    parts.append(found.read_text(errors='replace'))
    return '\n'.join(parts)


def defines(path: Path, name: str) -> bool:
    """Whether module `path` defines or imports `name` at any indentation (classes' members included)."""
    text = path.read_text(errors='replace')
    return bool(re.search(rf'^\s*(?:(?:async\s+)?def|class)\s+{name}\b|^\s*{name}\s*[:=]|\bimport\b.*\b{name}\b'
                          rf'|^\s*from\s+\S+\s+import\s+\(?[^)]*\b{name}\b', text, re.M))


# -- the checks -----------------------------------------------------------------------------------------------------

def path_problem(name: str, root: Path = REPO) -> str:
    name = name.rstrip('.,:;')
    target, _, test_name = name.partition('::')
    if not (root / target).exists() and not is_interface(target, root):
        return 'no such file or folder'
    if test_name:
        if not (root / target).is_file() or not defines(root / target, test_name.split('[')[0].split('::')[0]):
            return f'{target} has no {test_name}'
    return ''


def is_interface(name: str, root: Path = REPO) -> bool:
    """A ROS interface type written as its name (`unimorph_grasp_interfaces/action/PlanGrasps`): its file exists."""
    kind = name.split('/')[-2] if name.count('/') >= 2 else ''
    return kind in ('msg', 'srv', 'action') and (root / f'{name}.{kind}').is_file()


def is_pattern(name: str) -> bool:
    """Paths written as patterns (placeholders, globs, elisions) name a family of files, not one."""
    return any(c in name for c in '<>*{}') or '...' in name


def output_paths(text: str) -> set[str]:
    """Paths the page's commands write (after an output option)."""
    found = set()
    for span in code_spans(text):
        for tokens in commands(span):
            for option, value in zip(tokens, tokens[1:]):
                if option in OUTPUT_OPTIONS:
                    found.add(value)
    return found


def command_problems(tokens: list[str], root: Path = REPO) -> Iterator[tuple[str, str]]:
    """(name, why) for each name in one command that does not resolve."""
    for i, word in enumerate(tokens):
        rest = tokens[i + 1:]
        if word == 'unimorph-grasp' or (word == '-m' and rest[:1] == [f'{PACKAGE}.cli']):
            if word == '-m':
                rest = rest[1:]
            if not rest or rest[0].startswith('-'):
                continue
            sub, options = rest[0], cli_options()
            if sub not in options:
                yield f'unimorph-grasp {sub}', f'no such subcommand (have: {", ".join(sorted(options))})'
                continue
            for opt in long_options(rest[1:]):
                if opt not in options[sub]:
                    yield f'unimorph-grasp {sub} {opt}', 'the subcommand has no such option'
            return
        if word == 'make' and i == 0:
            for target in rest:
                if target.startswith('-') or '=' in target:
                    continue
                if target not in make_targets(root):
                    yield f'make {target}', 'no such make target'
            return
        if word == 'ros2' and rest[:2] in (['run', PACKAGE], ['launch', PACKAGE]) and len(rest) > 2:
            verb, what = rest[0], rest[2]
            if verb == 'run' and what not in executables(root):
                yield f'ros2 run {PACKAGE} {what}', 'setup.py installs no such executable'
            if verb == 'run':
                yield from parameter_problems(rest[3:], root)
            if verb == 'launch':
                launch = root / 'launch' / what
                if not launch.is_file():
                    yield f'ros2 launch {PACKAGE} {what}', 'no such launch file in launch/'
                    return
                for arg in rest[3:]:
                    name = arg.split(':=', 1)[0]
                    if ':=' in arg and name not in launch_arguments(launch):
                        yield f'ros2 launch {PACKAGE} {what} {name}:=', 'the launch file declares no such argument'
            return
        if word in ('python', 'python3', 'bash', 'sh') and rest:
            if rest[0] == '-m' and len(rest) > 1:
                module = rest[1]
                if module == f'{PACKAGE}.cli':
                    continue
                if module.split('.')[0] in (PACKAGE, 'unimorph_harness', 'msg_adapters'):
                    found = module_file(module, root)  # a missing module is reported as a dotted name
                    if found is not None:
                        yield from script_option_problems(found, f'python -m {module}', rest[2:], root)
                return
            script = rest[0]
            if re.fullmatch(r'[\w./-]+\.(py|sh)', script) and (root / script).is_file():
                yield from script_option_problems(root / script, script, rest[1:], root)  # a missing one: a path
            return


def parameter_problems(args: list[str], root: Path = REPO) -> Iterator[tuple[str, str]]:
    """`-p NAME:=VALUE` of a node's command line: NAME is one of the node's parameters."""
    for flag, value in zip(args, args[1:]):
        name = value.split(':=', 1)[0]
        if flag == '-p' and ':=' in value and name not in node_parameters(root):
            yield f'-p {name}:=', 'the node has no such parameter'


def script_option_problems(path: Path, name: str, args: list[str], root: Path) -> Iterator[tuple[str, str]]:
    source = source_with_imports(path, root)
    for opt in long_options(args):
        if not re.search(rf"""['"]{re.escape(opt)}['"=]|(?<![\w-]){re.escape(opt)}(?:\||\))""", source):
            yield f'{name} {opt}', 'the script declares no such option'


def dotted_problem(name: str, root: Path = REPO) -> str:
    """A fully qualified module or attribute (`unimorph_grasp_ros.planning.scene`, `...choice.PREFERRED`)."""
    parts = name.rstrip('.').split('.')
    for cut in range(len(parts), 0, -1):
        found = module_file('.'.join(parts[:cut]), root)
        if found is not None:
            rest = parts[cut:]
            if rest and not defines(found, rest[0]):
                return f'{".".join(parts[:cut])} defines no {rest[0]}'
            return ''
    return 'no such module'


def problems_in(text: str, doc: str = 'doc', root: Path = REPO, base: Path | None = None) -> list[Problem]:
    """Every name in one page that does not resolve; `base` is the page's folder (for relative links)."""
    found: list[Problem] = []
    outputs = output_paths(text)
    for m in PATH.finditer(text):
        name = m.group(0).rstrip('.,:;')
        if is_pattern(name) or name in outputs or name.rstrip('/') in outputs:
            continue
        why = path_problem(name, root)
        if why:
            found.append(Problem(doc, name, why))
    for target in LINK.findall(text):
        if re.match(r'[a-z]+:', target) or target.startswith('#') or PATH.fullmatch(target.split('#')[0]):
            continue  # a web address, an anchor, or a repository path the path check reads
        path = ((base or root) / target.split('#')[0]).resolve()
        if not path.exists():
            found.append(Problem(doc, target, 'the link leads nowhere'))
    for m in DOTTED.finditer(text):
        why = dotted_problem(m.group(0), root)
        if why:
            found.append(Problem(doc, m.group(0), why))
    for m in package_relative(root).finditer(text):
        if m.group(1).rsplit('.', 1)[1] in FILE_SUFFIXES:  # a file name (`server.py`), read as a path
            continue
        why = dotted_problem(f'{PACKAGE}.{m.group(1)}', root)
        if why:
            found.append(Problem(doc, m.group(1), why))
    for span in code_spans(text):
        for tokens in commands(span):
            found += [Problem(doc, name, why) for name, why in command_problems(tokens, root)]
            if tokens[0].endswith('/server'):  # the installed executable run by its path
                found += [Problem(doc, name, why) for name, why in parameter_problems(tokens[1:], root)]
    launch_args = set().union(*(launch_arguments(p) for p in (root / 'launch').glob('*.py')))
    for span in INLINE.findall(FENCE.sub('', text)):
        for setting in re.findall(r'(?:^|\s)(?:-p\s+)?([a-z][\w.]*):=', span):
            if setting not in node_parameters(root) | launch_args and not span.lstrip().startswith('ros2 launch'):
                found.append(Problem(doc, f'{setting}:=', 'neither a node parameter nor a launch argument'))
    return sorted(set(found), key=str)


GOOD_PAGE = """
See `docs/node.md` and docs/architecture.md;
the test `test/test_docs_references.py::test_the_docs_name_only_what_exists`;
[the node](node.md), [its parameters](node.md#parameters); `unimorph_grasp_ros.deadline.Deadline`; `autostart:=false`;
`planning.scene.filter_grasps`, `server.py`, `grasp_service.anytime`.

```bash
make test   # the whole suite
unimorph-grasp plan --urdf hand.urdf --object mug.obj --out data/mine/grasps.json
ros2 run unimorph_grasp_ros server --ros-args -p planner:=optimization -p anytime.part_size:=8
ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py autostart:=false cloud_topic:=/camera/points
ros2 action send_goal /unimorph_grasp/plan_grasps unimorph_grasp_interfaces/action/PlanGrasps "{num_grasps: 5}"
python -m unimorph_grasp_ros.cli train --data data/grasps_v1 --steps 10
```
"""

#: (a page, the one name in it that must be reported)
BAD_NAMES = [
    ('docs/no_such_page.md is named in prose', 'docs/no_such_page.md'),
    ('`test/test_docs_references.py::test_nothing_like_this`', 'test/test_docs_references.py::test_nothing_like_this'),
    ('[gone](gone.md)', 'gone.md'),
    ('`make no-such-target`', 'make no-such-target'),
    ('```bash\nunimorph-grasp plan --urdf h.urdf --no-such-option 3\n```', 'unimorph-grasp plan --no-such-option'),
    ('`unimorph-grasp no-such-command --x`', 'unimorph-grasp no-such-command'),
    ('`ros2 run unimorph_grasp_ros no_such_server`', 'ros2 run unimorph_grasp_ros no_such_server'),
    ('`ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py no_such_argument:=1`',
     'ros2 launch unimorph_grasp_ros unimorph_grasp.launch.py no_such_argument:='),
    ('```bash\nnice -n 10 python benchmarks/no_such_bench.py --repeats 3\n```', 'benchmarks/no_such_bench.py'),
    ('`python scripts/demo.py --no-such-flag`', 'scripts/demo.py --no-such-flag'),
    ('`python -m unimorph_grasp_ros.no_such_module`', 'unimorph_grasp_ros.no_such_module'),
    ('`unimorph_grasp_interfaces/action/NoSuchAction`', 'unimorph_grasp_interfaces/action/NoSuchAction'),
    ('```bash\nros2 run unimorph_grasp_ros server --ros-args -p no_such_parameter:=1\n```', '-p no_such_parameter:='),
    ('(`no_such.parameter:=false` fixes it)', 'no_such.parameter:='),
    ('`unimorph_grasp_ros.deadline.NoSuchThing`', 'unimorph_grasp_ros.deadline.NoSuchThing'),
    ('`planning.scene.no_such_filter`', 'planning.scene.no_such_filter'),
]


def test_the_oracle_passes_names_that_exist() -> None:
    assert problems_in(GOOD_PAGE, base=REPO / 'docs') == []


@pytest.mark.parametrize('page, name', BAD_NAMES)
def test_the_oracle_reports_a_name_that_does_not_exist(page: str, name: str) -> None:
    assert [p.name for p in problems_in(page, base=REPO / 'docs')] == [name]


def test_the_docs_name_only_what_exists() -> None:
    problems = []
    for page in doc_files():
        problems += problems_in(page.read_text(), str(page.relative_to(REPO)), base=page.parent)
    assert not problems, f'{len(problems)} names in the docs do not resolve:\n' + '\n'.join(map(str, problems))


# -- sections of the docs that code and docs cite by title ----------------------------------------------------------

SECTION = re.compile(r'docs/([a-z_]+\.md)[,:]?\s*\(?\s*"([^"]+)"')


def section_titles(page: str) -> list[str]:
    """What a citation may name in a page: its headings and the bold leads of its paragraphs and items."""
    return [line.lower() for line in page.splitlines() if line.startswith('#') or '**' in line]


def section_problems(text: str, where: str, root: Path = REPO) -> list[Problem]:
    """Each `docs/PAGE.md "Title"` in `text` whose page has no heading or bold lead starting with that title."""
    found = []
    flat = re.sub(r'\n\s*(#:?|//)?\s*', ' ', text)  # citations wrap across comment and docstring lines
    for m in SECTION.finditer(flat):
        page = root / 'docs' / m.group(1)
        title = ' '.join(m.group(2).split()).lower()
        if not page.is_file():
            found.append(Problem(where, m.group(0), 'no such page'))
        elif not any(title[:40] in line for line in section_titles(page.read_text())):
            found.append(Problem(where, m.group(0), f'docs/{m.group(1)} has no such section'))
    return found


def test_the_oracle_tells_cited_sections_that_exist() -> None:
    text = ('# see docs/node.md "Lifecycle" and docs/planners.md "auto"\n'
            '# and docs/node.md "Planner per\n#: hand" and docs/no_such.md "Anything"')
    assert [p.name for p in section_problems(text, 'x.py')] == ['docs/node.md "Planner per hand"',
                                                                 'docs/no_such.md "Anything"']


def test_code_and_docs_cite_sections_that_exist() -> None:
    listed = subprocess.run(['git', 'ls-files', '--cached', '--others', '--exclude-standard'], cwd=REPO,
                            capture_output=True, text=True, check=True).stdout.split('\n')
    problems = []
    for name in sorted(set(filter(None, listed))):
        path = REPO / name
        if path.suffix in ('.py', '.md', '.yaml', '.sh') and path.is_file() and path != Path(__file__).resolve():
            problems += section_problems(path.read_text(errors='replace'), name)
    assert not problems, f'{len(problems)} citations of doc sections lead nowhere:\n' + '\n'.join(map(str, problems))


def unlinked_pages(readme: str, pages: list[str]) -> list[str]:
    """The pages (docs/NAME.md) that `readme` does not link."""
    linked = {target.split('#')[0] for target in LINK.findall(readme)}
    return [page for page in pages if page not in linked]


def test_the_oracle_finds_an_unlinked_page() -> None:
    assert unlinked_pages('[a](docs/a.md), [b](docs/b.md#part)', ['docs/a.md', 'docs/b.md', 'docs/c.md']) == \
        ['docs/c.md']


def test_the_readme_links_every_reference_page() -> None:
    pages = [f'docs/{p.name}' for p in sorted((REPO / 'docs').glob('*.md'))]
    assert unlinked_pages((REPO / 'README.md').read_text(), pages) == []
