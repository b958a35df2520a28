"""Fixtures several test modules share: shared (vendor) test hands, DDS isolation for process tests, and
the process fixtures of the node tests (log folder, the duck cloud, a robot_description publisher, a client of the
module's own `server` fixture, the ros2 command-line tools).

Tiers (unit, integration, system) and their check: unimorph_harness/tiers.py, loaded by pytest.ini.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from pathlib import Path

import pytest

from unimorph_grasp_ros.local_dds import DOMAINS_ENV, isolated_ros_env, random_domain
from unimorph_harness.node_harness import (
    ClientProc,
    DescriptionPublisher,
    Ros2,
    ServerProc,
    ros2_cli_environment,
    write_duck_cloud,
)
from unimorph_harness.paths import shared_hand_path


def worker_share(low: int, high: int) -> tuple[int, int]:
    """This pytest-xdist worker's own part of [low, high] (all of it without xdist): the domain ids of processes
    that tests in two workers start never meet."""
    worker = os.environ.get('PYTEST_XDIST_WORKER')
    if not worker:
        return low, high
    k, n = int(worker.removeprefix('gw')), int(os.environ['PYTEST_XDIST_WORKER_COUNT'])
    span = (high - low + 1) // n
    return low + k * span, low + (k + 1) * span - 1


def pytest_xdist_auto_num_workers(config: pytest.Config) -> int:
    """`-n auto`: one worker more than the cores, at most 4. Much of the suite waits (DDS discovery, process starts,
    nodes between requests): on 2 cores, 3 workers kept 1.7 cores busy and ended the suite 7 % sooner than 2."""
    return min(4, (os.cpu_count() or 1) + 1)


def pytest_configure(config: pytest.Config) -> None:
    if os.environ.get('PYTEST_XDIST_WORKER'):  # benchmarks and the demo draw theirs in 110-199 (fresh_domain)
        os.environ[DOMAINS_ENV] = '{}-{}'.format(*worker_share(110, 199))


@pytest.fixture(scope='session')
def shared_hand() -> Callable[[str], Path]:
    """URDF path of a shared (vendor) test hand by name; the test is skipped where this machine has none."""
    def path(name: str) -> Path:
        urdf = shared_hand_path(name)
        if urdf is None:
            pytest.skip(f'shared test hand {name!r} not available (UNIMORPH_SHARED_DIR)')
        return urdf
    return path


@pytest.fixture(scope='module')
def ros_domain() -> Iterator[int]:
    """A fresh random ROS_DOMAIN_ID, with loopback-only DDS, for this test module and every process it starts."""
    domain = random_domain(*worker_share(1, 101), avoid=os.environ.get('ROS_DOMAIN_ID'))
    with pytest.MonkeyPatch.context() as mp:
        for k, v in isolated_ros_env(domain).items():
            mp.setenv(k, v)
        yield domain


@pytest.fixture(scope='module')
def logs(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The module's folder for process logs and files handed to processes."""
    return tmp_path_factory.mktemp(request.module.__name__.removeprefix('test_'))


@pytest.fixture(scope='module')
def cloud_file(logs: Path) -> Path:
    """The duck cloud (2048 points) at CLOUD_CENTER in the camera frame, as a file for client processes."""
    return write_duck_cloud(logs / 'duck.npy')


@pytest.fixture(scope='module')
def descriptions(ros_domain: int, logs: Path) -> Iterator[DescriptionPublisher]:
    """One robot_description publisher process for the module."""
    publisher = DescriptionPublisher(logs)
    yield publisher
    publisher.stop()


@pytest.fixture(scope='module')
def client(server: ServerProc, logs: Path) -> Iterator[ClientProc]:
    """A ready JSON-lines client process of the module's `server` (each node module defines that fixture)."""
    c = ClientProc(logs)
    c.wait_ready()
    yield c
    c.close()


@pytest.fixture(scope='module')
def ros2(ros_domain: int, logs: Path) -> Iterator[Ros2]:
    """The real ros2 command-line tools in the module's DDS domain; the module is skipped where they cannot run."""
    additions, why = ros2_cli_environment()
    if additions is None:
        pytest.skip(why)
    tools = Ros2(additions, logs)
    yield tools
    tools.stop_daemon()
