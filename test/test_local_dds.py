"""The loopback-only DDS settings every demo, benchmark and test process starts with."""

from __future__ import annotations

import os
import xml.etree.ElementTree as ET

import pytest

from unimorph_grasp_ros.local_dds import isolate_dds, isolated_ros_env, localhost_profile, random_domain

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
    for k in ('ROS_AUTOMATIC_DISCOVERY_RANGE', 'FASTDDS_DEFAULT_PROFILES_FILE', 'FASTRTPS_DEFAULT_PROFILES_FILE'):
        monkeypatch.delenv(k, raising=False)
    domain = isolate_dds(110, 199)
    assert 110 <= domain <= 199 and domain != 150
    assert os.environ['ROS_DOMAIN_ID'] == str(domain)
    assert os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] == 'LOCALHOST'
