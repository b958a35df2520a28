"""Readers for the install metadata (requirement sets, package.xml, the ROS-workspace recipe users read, the code's
imports).

Shared by test_install_deps.py and test_install_workspace.py, so both check the files a user reads, not copies of them.
"""

from __future__ import annotations

import ast
import importlib.metadata as md
import re
import shlex
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from packaging.markers import default_environment
from packaging.requirements import Requirement
from packaging.utils import canonicalize_name
from setuptools import find_packages

from unimorph_harness.paths import REPO

PYTHON_SET = REPO / 'requirements.txt'
ROS_SET = REPO / 'requirements-ros.txt'
PACKAGE_XML = REPO / 'package.xml'
# The pages a user reads the workspace recipe in, in the order they are searched for its heading.
WORKSPACE_DOCS = (REPO / 'docs' / 'getting_started.md', REPO / 'README.md')
WORKSPACE_HEADING = '## In a ROS 2 Jazzy workspace'
# Where the recipe clones the repository inside a workspace.
CLONE_DIR = 'src/unimorph_grasp_ros'


@dataclass(frozen=True)
class Pin:
    """One line of a requirement set, with the notes the trailing comment carries."""

    name: str  # canonical (PEP 503)
    requirement: Requirement
    rosdep: str | None  # "rosdep KEY": the key package.xml declares
    test_only: bool  # "test": tests and lint, not the node
    line: str


def read_requirements(path: Path) -> list[Pin]:
    """Pins of a requirement file; anything but `name==version  # notes` lines and comments is refused (no -r / -c)."""
    pins = []
    for raw in path.read_text().splitlines():
        line = raw.strip()
        if not line or line.startswith('#'):
            continue
        spec, _, comment = line.partition(' #')
        if spec.startswith('-'):
            raise ValueError(f'{path.name}: options are not supported here: {raw!r}')
        req = Requirement(spec.strip())
        notes = [n.strip() for n in comment.split(';')]
        rosdep = next((n.split()[1] for n in notes if n.startswith('rosdep ') and len(n.split()) > 1), None)
        pins.append(Pin(canonicalize_name(req.name), req, rosdep, 'test' in notes, raw))
    return pins


@dataclass(frozen=True)
class PackageDeps:
    """Dependency names of a package.xml by kind (format 3; <depend> counts as build and exec)."""

    name: str
    format: str
    build: frozenset[str]
    exec: frozenset[str]
    test: frozenset[str]


def read_package_xml(path: Path = PACKAGE_XML) -> PackageDeps:
    root = ET.parse(path).getroot()

    def names(*tags: str) -> frozenset[str]:
        return frozenset((e.text or '').strip() for t in tags for e in root.findall(t))

    return PackageDeps(
        name=(root.findtext('name') or '').strip(), format=root.get('format', '1'),
        build=names('build_depend', 'depend'), exec=names('exec_depend', 'depend'), test=names('test_depend'))


def setup_excludes() -> list[str]:
    """The `exclude` of setup.py's find_packages call, read from the file: the packages the install leaves out (the
    tests and this harness)."""
    tree = ast.parse((REPO / 'setup.py').read_text())
    for node in ast.walk(tree):
        if isinstance(node, ast.Call) and getattr(node.func, 'id', None) == 'find_packages':
            return next((ast.literal_eval(k.value) for k in node.keywords if k.arg == 'exclude'), [])
    raise AssertionError('setup.py has no find_packages call')


def own_packages() -> list[str]:
    """Top-level packages that setup.py installs (the same find_packages call), i.e. the node's run-time code."""
    return sorted({p.split('.')[0] for p in find_packages(str(REPO), exclude=setup_excludes())})


def runtime_files() -> list[Path]:
    """Python files that run in a user's install: the installed packages and the launch files."""
    files = [f for pkg in own_packages() for f in sorted((REPO / pkg).rglob('*.py'))]
    return files + sorted((REPO / 'launch').glob('*.py'))


def _guarded_imports(tree: ast.AST) -> set[int]:
    """ids of import nodes inside a `try:` whose handlers catch ImportError: optional dependencies."""
    guarded: set[int] = set()
    for node in ast.walk(tree):
        if not isinstance(node, ast.Try):
            continue
        caught = set()
        for h in node.handlers:
            types = h.type.elts if isinstance(h.type, ast.Tuple) else [h.type]
            caught |= {t.id for t in types if isinstance(t, ast.Name)}
        if caught & {'ImportError', 'ModuleNotFoundError'}:
            guarded |= {id(n) for stmt in node.body for n in ast.walk(stmt)
                        if isinstance(n, ast.Import | ast.ImportFrom)}
    return guarded


def third_party_imports(files: list[Path], optional: bool = False) -> dict[str, list[str]]:
    """Top-level module -> 'file:line' sites, for absolute imports of neither the stdlib nor this repository.

    Required imports by default; `optional=True` gives those guarded by `except ImportError` instead."""
    own = set(own_packages())
    sites: dict[str, list[str]] = {}
    for f in files:
        tree = ast.parse(f.read_text(), str(f))
        guarded = _guarded_imports(tree)
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                mods = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                mods = [node.module]
            else:
                continue
            if (id(node) in guarded) != optional:
                continue
            for mod in mods:
                top = mod.split('.')[0]
                if top in sys.stdlib_module_names or top in own or top == '__future__':
                    continue
                sites.setdefault(top, []).append(f'{f.relative_to(REPO)}:{node.lineno}')
    return sites


def workspace_doc() -> Path:
    """The page that holds the ROS-workspace recipe (its heading): the getting-started page, else the README."""
    for path in WORKSPACE_DOCS:
        if path.is_file() and WORKSPACE_HEADING in path.read_text():
            return path
    raise AssertionError(f'no page of {[str(p.relative_to(REPO)) for p in WORKSPACE_DOCS]} has {WORKSPACE_HEADING!r}')


def workspace_section() -> str:
    """The text of the workspace section, to the next heading of its level."""
    text = workspace_doc().read_text()
    start = text.index(WORKSPACE_HEADING)
    end = text.find('\n## ', start + 1)
    return text[start:end if end > 0 else None]


def workspace_recipe() -> list[list[str]]:
    """Commands of the workspace recipe (the section's first bash block), split at `&&`, comments dropped."""
    block = re.search(r'```bash\n(.*?)```', workspace_section(), re.S)
    assert block, f'no bash block in the section {WORKSPACE_HEADING!r} of {workspace_doc()}'
    commands = []
    for line in block.group(1).splitlines():
        words = shlex.split(line, comments=True)
        while words:
            cut = words.index('&&') if '&&' in words else len(words)
            commands.append(words[:cut])
            words = words[cut + 1:]
    return commands


def closure(roots: list[Requirement]) -> dict[str, md.Distribution]:
    """Installed distributions that `roots` pull in (markers and extras evaluated): what pip installed for them."""
    env = default_environment()
    seen: dict[str, md.Distribution] = {}
    done: set[tuple[str, frozenset[str]]] = set()
    todo = [r for r in roots if r.marker is None or r.marker.evaluate({**env, 'extra': ''})]
    while todo:
        req = todo.pop()
        name = canonicalize_name(req.name)
        if (name, frozenset(req.extras)) in done:
            continue
        done.add((name, frozenset(req.extras)))
        if name not in seen:
            try:
                seen[name] = md.distribution(req.name)
            except md.PackageNotFoundError:
                raise AssertionError(f'{req.name} is not installed: run scripts/setup.sh') from None
        for sub in seen[name].requires or []:
            sub_req = Requirement(sub)
            if sub_req.marker is None or any(sub_req.marker.evaluate({**env, 'extra': e}) for e in {'', *req.extras}):
                todo.append(sub_req)
    return seen


def top_level_modules(dist: md.Distribution) -> set[str]:
    """Importable top-level names a distribution installs (from its RECORD / files list)."""
    mods = set()
    for f in dist.files or []:
        parts = f.parts
        if not parts or parts[0].endswith(('.dist-info', '.egg-info', '.data')) or parts[0] in ('..', '__pycache__'):
            continue
        if len(parts) > 1:
            mods.add(parts[0])
        elif parts[0].endswith(('.py', '.so')):
            mods.add(parts[0].split('.')[0])
    return mods
