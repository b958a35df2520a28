"""Install metadata agrees with the code: two disjoint requirement sets, and package.xml declares what the code imports.

Why: a ROS workspace installs requirements.txt alone and gets everything else from rosdep, so a ROS wheel in the Python
set would shadow the system's rclpy, and an import that nothing declares breaks the node only on a user's machine.
"""

from __future__ import annotations

import importlib.metadata as md
import importlib.util
import re
import sys
from pathlib import Path

import pytest

from unimorph_harness.install_meta import (
    CLONE_DIR,
    PACKAGE_XML,
    PYTHON_SET,
    REPO,
    ROS_SET,
    closure,
    read_package_xml,
    read_requirements,
    runtime_files,
    third_party_imports,
    top_level_modules,
    workspace_recipe,
    workspace_section,
)

pytestmark = pytest.mark.unit

# Build tools in the ROS set besides the ros-* wheels: a ROS install brings them itself (colcon for the build,
# catkin_pkg for package.xml, empy and lark for rosidl), so the workspace path must not need them from requirements.txt.
ROS_BUILD_TOOLS = {'catkin-pkg', 'empy', 'lark', 'colcon-common-extensions'}
# Declared ROS packages that PyPI has no wheel for: the launch file's; a ROS install has them (tests: ../shared/ros2).
NOT_ON_PYPI = {'launch', 'launch_ros'}
INTERFACES = 'unimorph_grasp_interfaces'


def ros_names(deps: frozenset[str]) -> set[str]:
    """ROS package names among package.xml dependencies (the rest are rosdep keys of Python packages)."""
    return {d for d in deps if not d.startswith('python3-')}


def test_requirement_sets_are_pinned_and_disjoint():
    py, ros = read_requirements(PYTHON_SET), read_requirements(ROS_SET)
    for pin in py + ros:
        assert len(pin.requirement.specifier) == 1 and next(iter(pin.requirement.specifier)).operator == '==', \
            f'not pinned with ==: {pin.line!r}'
    both = {p.name for p in py} & {p.name for p in ros}
    assert not both, f'in both requirement sets: {sorted(both)}'
    ros_in_py = [p.line for p in py if p.name.startswith(('ros-', 'ros2'))]
    assert not ros_in_py, f'requirements.txt is the Python set; move these to requirements-ros.txt: {ros_in_py}'
    stray = [p.line for p in ros if not p.name.startswith('ros-jazzy-') and p.name not in ROS_BUILD_TOOLS]
    assert not stray, f'requirements-ros.txt holds ROS wheels and build tools only; move to requirements.txt: {stray}'


def test_python_set_installs_no_ros_package():
    """What pip installed for requirements.txt (its whole dependency closure) holds no ROS distribution or module."""
    pulled = closure([p.requirement for p in read_requirements(PYTHON_SET)])
    named_ros = sorted(n for n in pulled if n.startswith(('ros-', 'ros2')))
    assert not named_ros, f'requirements.txt pulls in ROS distributions: {named_ros}'
    ros_modules = set().union(*(top_level_modules(d) for d in md.distributions()
                                if canonicalize(d).startswith('ros-'))) | ros_names(read_package_xml().exec)
    assert 'rclpy' in ros_modules  # the check sees the ROS wheels (or the declarations) at all
    shadowing = {n: sorted(top_level_modules(d) & ros_modules) for n, d in pulled.items()}
    shadowing = {n: m for n, m in shadowing.items() if m}
    assert not shadowing, f'requirements.txt pulls in distributions that provide ROS modules: {shadowing}'
    assert {'torch', 'pybullet', 'numpy'} <= set(pulled)


def canonicalize(dist: md.Distribution) -> str:
    return (dist.metadata['Name'] or '').lower().replace('_', '-').replace('.', '-')


def test_every_runtime_import_is_declared():
    """Each third-party module the node's code imports comes from package.xml (a ROS package) or a pin of the Python
    set; a pin with a rosdep key is declared in package.xml under that key, so rosdep installs it on a ROS machine."""
    deps = read_package_xml()
    ros_declared = ros_names(deps.exec)
    pins = {p.name: p for p in read_requirements(PYTHON_SET) if not p.test_only}
    providers = md.packages_distributions()
    missing, undeclared_keys = [], []
    for mod, sites in sorted(third_party_imports(runtime_files()).items()):
        if mod in ros_declared:
            continue
        dists = {d.lower().replace('_', '-').replace('.', '-') for d in providers.get(mod, [])}
        pinned = sorted(dists & set(pins))
        if not pinned:
            where = f'{mod!r} (imported at {", ".join(sites[:3])}) is provided by no declared dependency: '
            if any(d.startswith('ros-') for d in dists):
                missing.append(where + f'it is a ROS package: add <exec_depend>{mod}</exec_depend> to package.xml')
            else:
                missing.append(where + f'add <exec_depend>{mod}</exec_depend> to package.xml if it is a ROS package, '
                               f'else pin its distribution {sorted(dists) or "(not installed)"} in requirements.txt')
            continue
        for name in pinned:
            key = pins[name].rosdep
            if key and key not in deps.exec:
                undeclared_keys.append(f'{mod!r} ({name}): add <exec_depend>{key}</exec_depend> to package.xml')
    assert not missing, 'undeclared imports:\n' + '\n'.join(missing)
    assert not undeclared_keys, 'rosdep keys missing in package.xml:\n' + '\n'.join(undeclared_keys)


def test_optional_imports_are_only_optional():
    """Imports guarded by `except ImportError` (moveit_msgs: not on PyPI) are the only undeclared ones allowed, and they
    must stay guarded: listed here so a new one is a decision, not an accident."""
    optional = third_party_imports(runtime_files(), optional=True)
    assert set(optional) <= {'moveit_msgs'}, f'new optional imports, decide whether to declare them: {optional}'


def test_rosdep_keys_match_package_xml():
    """Every rosdep key noted in requirements.txt is declared in package.xml and vice versa (run vs test kinds)."""
    deps = read_package_xml()
    pins = read_requirements(PYTHON_SET)
    run_keys = {p.rosdep for p in pins if p.rosdep and not p.test_only}
    test_keys = {p.rosdep for p in pins if p.rosdep and p.test_only}
    declared_run = {d for d in deps.exec if d.startswith('python3-')}
    declared_test = {d for d in deps.test if d.startswith('python3-')}
    assert run_keys == declared_run, (f'in requirements.txt, not package.xml: {sorted(run_keys - declared_run)}; '
                                      f'in package.xml without a pin: {sorted(declared_run - run_keys)}')
    assert test_keys == declared_test, (f'test keys: requirements.txt {sorted(test_keys)}, '
                                        f'package.xml {sorted(declared_test)}')


def names_word(text: str, name: str) -> bool:
    """`name` stands in `text` as a name of its own, not inside a longer one ('torch' is not named by
    'pytorch-kinematics')."""
    return re.search(rf'(?<![\w-]){re.escape(name)}(?![\w-])', text, re.IGNORECASE) is not None


@pytest.mark.parametrize('text, named', [('torch, pybullet', True), ('`torch==2.13.0`', True),
                                         ('pytorch-kinematics', False), ('torchvision', False)])
def test_a_dependency_is_named_only_as_a_word_of_its_own(text, named):
    assert names_word(text, 'torch') is named


def test_pip_only_dependencies_are_named_in_the_workspace_recipe():
    """Run-time pins without a rosdep key come from pip alone: the workspace section names each one, as a name of its
    own, so a user with ROS knows what pip puts into the venv (the recipe's pip step installs requirements.txt:
    test_workspace_recipe_names_both_packages_and_only_the_python_set)."""
    section = workspace_section()
    pip_only = [p.requirement.name for p in read_requirements(PYTHON_SET) if not p.rosdep and not p.test_only]
    assert {'torch', 'pybullet', 'pytorch-kinematics', 'yourdfpy', 'trimesh'} <= set(pip_only)
    unnamed = [n for n in pip_only if not names_word(section, n)]
    assert not unnamed, f'pip-only dependencies the workspace section does not name: {unnamed}'


def test_the_venv_holds_the_pinned_versions():
    """What the tests run with is what the requirement sets say: each pin of the Python set is installed at its
    version, and so is each of the ROS set where the venv holds the ROS wheels (no system ROS); a pin edited
    without re-running scripts/setup.sh, or a package upgraded by hand, fails here."""
    mode_file = Path(sys.prefix) / '.setup_mode'
    wheels = not mode_file.is_file() or mode_file.read_text().strip() == 'ros-wheels'
    sets = [PYTHON_SET, ROS_SET] if wheels else [PYTHON_SET]
    wrong = []
    for path in sets:
        for pin in read_requirements(path):
            try:
                version = md.version(pin.requirement.name)
            except md.PackageNotFoundError:
                wrong.append(f'{path.name}: {pin.line.split("#")[0].strip()} is not installed')
                continue
            if not pin.requirement.specifier.contains(version, prereleases=True):
                wrong.append(f'{path.name}: {pin.requirement} but {version} is installed')
    assert not wrong, 'run scripts/setup.sh (make setup):\n' + '\n'.join(wrong)


def test_package_xml_is_format_3_with_the_interfaces_as_build_and_exec_dependency():
    catkin_pkg = pytest.importorskip('catkin_pkg.package', reason='catkin_pkg (ROS set or python3-catkin-pkg) absent')
    pkg = catkin_pkg.parse_package(str(PACKAGE_XML))  # the parser rosdep and colcon use: raises on an invalid file
    assert pkg.package_format == 3
    assert pkg.name == 'unimorph_grasp_ros'
    assert pkg.get_build_type() == 'ament_python'
    deps = read_package_xml()
    assert INTERFACES in deps.build and INTERFACES in deps.exec
    assert {'rclpy', 'launch', 'launch_ros', 'ament_index_python', 'rcl_interfaces'} <= deps.exec


def test_declared_ros_packages_exist_here():
    """Each ROS package that package.xml names resolves in this environment (ament index or importable), so a typo
    cannot hide; the launch file's packages are not on PyPI and may be absent without a ROS install."""
    from ament_index_python.packages import get_packages_with_prefixes

    index = get_packages_with_prefixes()
    deps = read_package_xml()
    unknown = sorted(n for n in ros_names(deps.exec | deps.build) - NOT_ON_PYPI
                     if n not in index and importlib.util.find_spec(n) is None)
    assert not unknown, f'package.xml names ROS packages that this environment does not have: {unknown}'


def test_workspace_recipe_names_both_packages_and_only_the_python_set():
    """rosdep and colcon do not descend into a package's subfolders: the recipe names both package paths, and its pip
    step installs requirements.txt alone into a venv that sees the system's ROS."""
    recipe = workspace_recipe()
    both = [CLONE_DIR, f'{CLONE_DIR}/{INTERFACES}']
    rosdep = next(c for c in recipe if c[:2] == ['rosdep', 'install'])
    assert '--from-paths' in rosdep and '--ignore-src' in rosdep and set(both) <= set(rosdep)
    colcon = next(c for c in recipe if 'colcon' in c and 'build' in c)
    assert '--paths' in colcon and colcon[colcon.index('--paths') + 1:] == both
    venv = next(c for c in recipe if c[1:3] == ['-m', 'venv'])
    assert '--system-site-packages' in venv
    pips = [c for c in recipe if c[:1] == ['pip'] or c[1:3] == ['-m', 'pip']]
    assert len(pips) == 1 and pips[0][-2:] == ['-r', f'{CLONE_DIR}/requirements.txt'], pips
    assert not any('requirements-ros' in w for c in recipe for w in c)

    finder = pytest.importorskip('catkin_pkg.packages', reason='catkin_pkg absent')
    found = {p.name for path in both for p in finder.find_packages(str(REPO / path.removeprefix(CLONE_DIR + '/'))
                                                                    if path != CLONE_DIR else str(REPO)).values()}
    assert found == {'unimorph_grasp_ros', INTERFACES}
    from_root = {p.name for p in finder.find_packages(str(REPO)).values()}
    assert INTERFACES not in from_root  # why the second path is needed
