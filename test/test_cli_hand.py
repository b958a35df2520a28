"""`unimorph-grasp hand`: the installed console script prints the mapping and renders it (one run of the script;
the other checks call its `main` in this process, which saves the ~6 s start of a process that imports torch),
and fails clearly."""

from __future__ import annotations

import json
import shutil
import subprocess

import pytest

from unimorph_grasp_ros.cli import main
from unimorph_grasp_ros.morphology import SLOT_NAMES
from unimorph_grasp_ros.physics.render_mapping import LEGEND_HEIGHT
from unimorph_harness.paths import REPO
from unimorph_harness.pictures import framing_problems, load_rgb, panels

pytestmark = pytest.mark.integration


def _cli() -> str:
    installed = REPO / 'install/unimorph_grasp_ros/lib/unimorph_grasp_ros/unimorph-grasp'
    return shutil.which('unimorph-grasp') or str(installed)


def test_hand_json_lists_all_slots(capsys, shared_hand):
    assert main(['hand', str(shared_hand('allegro_hand')), '--json']) == 0
    data = json.loads(capsys.readouterr().out)
    assert data['dof'] == 16
    assert [s['slot'] for s in data['slots']] == SLOT_NAMES
    by_slot = {s['slot']: s for s in data['slots']}
    assert by_slot['THJ5']['joint'] == 'joint_12.0' and by_slot['THJ5']['active']
    assert by_slot['THJ1']['joint'] is None and not by_slot['THJ1']['active']
    assert by_slot['WRJ1']['joint'] is None


def test_hand_table_and_png(tmp_path, shared_hand):
    png = tmp_path / 'hand.png'
    out = subprocess.run([_cli(), 'hand', str(shared_hand('barrett_hand')), '--png', str(png)],
                         capture_output=True, text=True, check=True)
    assert 'FFJ4  finger_1_prox_joint' in out.stdout
    assert png.stat().st_size > 10_000 and png.read_bytes()[:4] == b'\x89PNG'
    for panel in panels(load_rgb(png)[:-LEGEND_HEIGHT], 2):  # a vendor hand's meshes, framed in both views
        assert not framing_problems(panel), framing_problems(panel)


def test_unmappable_hand_exits_nonzero_with_reason(tmp_path, capsys):
    urdf = tmp_path / 'arm.urdf'
    urdf.write_text('<robot name="arm"><link name="a"/><link name="b"/><joint name="j" type="revolute">'
                    '<parent link="a"/><child link="b"/><limit lower="0" upper="1"/></joint></robot>')
    assert main(['hand', str(urdf)]) != 0
    assert 'no branching' in capsys.readouterr().err
