"""The loopback-only DDS settings every demo, benchmark and test process starts with."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET

import pytest

from unimorph_grasp_ros.local_dds import (
    DOMAINS_ENV,
    fresh_domain,
    isolate_dds,
    isolated_ros_env,
    localhost_profile,
    random_domain,
)

pytestmark = pytest.mark.unit


def test_profile_keeps_udp_on_loopback():
    root = ET.parse(localhost_profile()).getroot()
    addresses = [e.text for e in root.iter() if e.tag.endswith('address')]
    assert addresses and set(addresses) == {'127.0.0.1'}
    assert any(e.text == 'false' for e in root.iter() if e.tag.endswith('useBuiltinTransports'))


def test_isolated_env_names_domain_range_and_profile():
    env = isolated_ros_env(42)
    assert env['ROS_DOMAIN_ID'] == '42'
    assert env['ROS_AUTOMATIC_DISCOVERY_RANGE'] == 'LOCALHOST'
    assert env['FASTDDS_DEFAULT_PROFILES_FILE'] == env['FASTRTPS_DEFAULT_PROFILES_FILE'] == str(localhost_profile())


def test_random_domain_avoids_current():
    assert {random_domain(5, 6, avoid='5') for _ in range(20)} == {6}


def test_isolate_dds_sets_this_process(monkeypatch: pytest.MonkeyPatch):
    monkeypatch.setenv('ROS_DOMAIN_ID', '150')
    monkeypatch.delenv(DOMAINS_ENV, raising=False)
    for k in ('ROS_AUTOMATIC_DISCOVERY_RANGE', 'FASTDDS_DEFAULT_PROFILES_FILE', 'FASTRTPS_DEFAULT_PROFILES_FILE'):
        monkeypatch.delenv(k, raising=False)
    domain = isolate_dds(110, 199)
    assert 110 <= domain <= 199 and domain != 150
    assert os.environ['ROS_DOMAIN_ID'] == str(domain)
    assert os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] == 'LOCALHOST'


def test_a_range_in_the_environment_bounds_fresh_domains(monkeypatch: pytest.MonkeyPatch):
    """A parallel test run's workers each draw from their own range (test/conftest.py sets it)."""
    monkeypatch.setenv(DOMAINS_ENV, '120-121')
    monkeypatch.setenv('ROS_DOMAIN_ID', '120')
    assert {fresh_domain() for _ in range(20)} == {121}
    assert {fresh_domain(1, 5) for _ in range(20)} == {121}  # the range beats the caller's default
