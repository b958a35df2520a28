"""`unimorph-grasp plan`: a hand URDF and an object file in, GRASPS.json out that `unimorph-grasp verify` passes."""

from __future__ import annotations

import json

import numpy as np

from unimorph_grasp_ros.cli import main
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.synthesis.catalog import object_scale, scaled_mesh
from unimorph_grasp_ros.synthesis.handinfo import hand_info

URDF = embedded_hands_dir() / 'barrett_like.urdf'


def test_plan_writes_grasps_that_verify_passes(tmp_path, capsys):
    hand = load_hand(URDF)
    mesh = scaled_mesh('pb_duck', object_scale('pb_duck', hand_info(hand).object_size()))
    mesh.export(tmp_path / 'duck.obj')
    out = tmp_path / 'grasps.json'
    rc = main(['plan', '--urdf', str(URDF), '--object', str(tmp_path / 'duck.obj'), '--planner', 'optimization',
               '--num-samples', '24', '--num-grasps', '2', '--profile', 'paper', '--seed', '3', '--out', str(out),
               '--png', str(tmp_path / 'png')])
    err = capsys.readouterr().err
    assert rc == 0, err
    assert '[plan]' in err and 'candidates' in err  # progress on stderr
    data = json.loads(out.read_text())
    assert data['planner'] == 'optimization' and 1 <= len(data['grasps']) <= 2
    for g in data['grasps']:
        assert g['verified'] and g['verifier_profile'] == 'paper' and set(g['joints']) == set(hand.joint_names)
        assert np.isfinite(g['wrist']['position']).all()
    assert len(list((tmp_path / 'png').glob('*.png'))) == len(data['grasps'])
    rc = main(['verify', '--urdf', str(URDF), '--object', str(tmp_path / 'duck.obj'), '--grasps', str(out),
               '--profile', 'paper', '--json'])
    lines = [json.loads(s) for s in capsys.readouterr().out.strip().splitlines()]
    assert rc == 0 and len(lines) == len(data['grasps']) and all(d['success'] for d in lines)


def test_plan_reports_bad_input(tmp_path, capsys):
    assert main(['plan', '--urdf', str(tmp_path / 'none.urdf'), '--object', 'x.obj', '--out',
                 str(tmp_path / 'g.json')]) == 2
    assert 'error' in capsys.readouterr().err
    assert main(['plan', '--urdf', str(URDF), '--object', str(tmp_path / 'missing.obj'), '--out',
                 str(tmp_path / 'g.json'), '--planner', 'optimization']) == 2
    assert 'error' in capsys.readouterr().err
