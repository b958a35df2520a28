"""`unimorph-grasp plan`: a hand URDF and an object file in, GRASPS.json out that `unimorph-grasp verify` passes."""

from __future__ import annotations

import json

import numpy as np
import pytest

from unimorph_grasp_ros.cli import main
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.synthesis.catalog import object_scale, scaled_mesh
from unimorph_grasp_ros.synthesis.handinfo import hand_info
from unimorph_harness.pictures import framing_problems, load_rgb, panels

pytestmark = pytest.mark.integration

URDF = embedded_hands_dir() / 'barrett_like.urdf'


def test_plan_writes_grasps_that_verify_passes(tmp_path, capsys):
    """The node's request path on a cloud file: the node's result fields on stdout, GRASPS.json that `verify` passes
    on the same cloud (the collision shape the node builds from it), PNGs."""
    hand = load_hand(URDF)
    mesh = scaled_mesh('pb_duck', object_scale('pb_duck', hand_info(hand).object_size()))
    np.save(tmp_path / 'duck.npy', mesh.sample(2048, seed=3) + [0.3, -0.1, 0.5])
    out = tmp_path / 'grasps.json'
    rc = main(['plan', '--urdf', str(URDF), '--object', str(tmp_path / 'duck.npy'), '--planner', 'optimization',
               '--num-samples', '24', '--num-grasps', '2', '--profile', 'paper', '--seed', '3', '--out', str(out),
               '--png', str(tmp_path / 'png')])
    captured = capsys.readouterr()
    assert rc == 0, captured.err
    fields = dict(line.split(': ', 1) for line in captured.out.strip().splitlines())
    assert fields['status'] == 'SUCCESS' and fields['hand_name'] == 'barrett_like' and fields['grasps'] == '2'
    assert 'full cloud' in fields['message'] and int(fields['num_candidates']) >= 2
    data = json.loads(out.read_text())
    assert data['planner'] == 'optimization' and data['status'] == 'SUCCESS' and len(data['grasps']) == 2
    for g in data['grasps']:
        assert g['verified'] and g['verifier_profile'] == 'paper' and set(g['joints']) == set(hand.joint_names)
        assert np.isfinite(g['wrist']['position']).all()
    pngs = sorted((tmp_path / 'png').glob('*.png'))
    assert len(pngs) == len(data['grasps'])
    for png in pngs:  # two views, each framed on the hand and the object
        assert not [framing_problems(p) for p in panels(load_rgb(png), 2) if framing_problems(p)], png.name
    rc = main(['verify', '--urdf', str(URDF), '--object', str(tmp_path / 'duck.npy'), '--grasps', str(out),
               '--profile', 'paper', '--json'])
    lines = [json.loads(s) for s in capsys.readouterr().out.strip().splitlines()]
    assert rc == 0 and len(lines) == len(data['grasps']) and all(d['success'] for d in lines)


def test_a_mesh_object_is_planned_on_its_surface_sample(tmp_path, capsys):
    mesh = scaled_mesh('box_04', 0.06)
    mesh.export(tmp_path / 'box.obj')
    rc = main(['plan', '--urdf', str(URDF), '--object', str(tmp_path / 'box.obj'), '--planner', 'optimization',
               '--num-samples', '16', '--num-grasps', '1', '--no-verify', '--out', str(tmp_path / 'g.json')])
    out = capsys.readouterr().out
    assert rc == 0 and 'status: SUCCESS' in out and 'grasps (unverified)' in out and 'num_points: ' in out


def test_plan_reports_bad_input(tmp_path, capsys):
    assert main(['plan', '--urdf', str(tmp_path / 'none.urdf'), '--object', 'x.obj', '--out',
                 str(tmp_path / 'g.json')]) == 2
    assert 'error' in capsys.readouterr().err
    assert main(['plan', '--urdf', str(URDF), '--object', str(tmp_path / 'missing.obj'), '--out',
                 str(tmp_path / 'g.json'), '--planner', 'optimization']) == 2
    assert 'error' in capsys.readouterr().err
