"""Loopback-only DDS settings for processes this project starts (demo, benchmarks, tests).

Nodes started with these variables discover only peers on this machine, on one ROS_DOMAIN_ID, over the
Fast DDS profile in config/fastdds_localhost.xml (UDPv4 on 127.0.0.1 only, built-in transports off), so a demo
or a test run never talks to, or hears, another robot on the network. No rclpy import: the variables must be set
before a ROS process starts.
"""

from __future__ import annotations

import os
import random
from pathlib import Path


def localhost_profile() -> Path:
    """config/fastdds_localhost.xml of the source tree, else of the installed share directory."""
    source = Path(__file__).resolve().parents[1] / 'config' / 'fastdds_localhost.xml'
    if source.is_file():
        return source
    from ament_index_python.packages import get_package_share_directory

    return Path(get_package_share_directory('unimorph_grasp_ros')) / 'config' / 'fastdds_localhost.xml'


def isolated_ros_env(domain_id: int, profile: Path | None = None) -> dict[str, str]:
    """Environment variables that keep DDS on loopback and on one domain."""
    profile = str(profile or localhost_profile())
    return {'ROS_DOMAIN_ID': str(domain_id), 'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST',
            'FASTRTPS_DEFAULT_PROFILES_FILE': profile, 'FASTDDS_DEFAULT_PROFILES_FILE': profile,
            'RMW_IMPLEMENTATION': os.environ.get('RMW_IMPLEMENTATION', 'rmw_fastrtps_cpp')}


def random_domain(low: int, high: int, avoid: str | None = None) -> int:
    """A domain id in [low, high] drawn from the OS (not the seeded `random`), other than `avoid`."""
    while True:
        domain = random.SystemRandom().randint(low, high)
        if str(domain) != avoid:
            return domain


#: 'LOW-HIGH': the ids fresh_domain draws from instead of its own range. A parallel test run gives each of its
#: workers a range of its own, so nodes started by two workers never share a domain.
DOMAINS_ENV = 'UNIMORPH_ROS_DOMAINS'


def fresh_domain(low: int = 110, high: int = 199) -> int:
    """A random domain id in [low, high] (or the range UNIMORPH_ROS_DOMAINS names), not the current ROS_DOMAIN_ID."""
    if span := os.environ.get(DOMAINS_ENV):
        low, high = (int(x) for x in span.split('-'))
    return random_domain(low, high, os.environ.get('ROS_DOMAIN_ID'))


def isolate_dds(low: int = 110, high: int = 199) -> int:
    """Put this process (and every child it starts) on loopback DDS and a fresh random domain; returns the id."""
    domain = fresh_domain(low, high)
    os.environ.update(isolated_ros_env(domain))
    return domain
