"""`unimorph-grasp verify`: GRASPS.json in, one JSON result per grasp out, PNGs of verified grasps."""

from __future__ import annotations

import json

import numpy as np
import pytest
import trimesh
from PIL import Image

from unimorph_grasp_ros.cli import main
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, make_object
from unimorph_grasp_ros.physics.grasps_io import load_grasps, save_grasps
from unimorph_grasp_ros.physics.render_grasp import OBJECT_RGBA
from unimorph_harness.calibration_grasps import GraspBuilder
from unimorph_harness.pictures import colour_pixels, framing_problems, panels

pytestmark = pytest.mark.integration

URDF = embedded_hands_dir() / 'barrett_like.urdf'


def _setup(tmp_path):
    mesh = trimesh.creation.box(extents=(0.04, 0.04, 0.04))
    mesh.export(tmp_path / 'box.obj')
    np.save(tmp_path / 'box.npy', trimesh.sample.sample_surface(mesh, 3000, seed=0)[0])
    hand = load_hand(URDF)
    builder = GraspBuilder(hand, make_object(mesh))
    good = builder.build(np.array([1.0, 0.0, 0.0]))
    builder.close()
    far = GraspCandidate(good.position + (0.0, 0.0, 0.4), good.quaternion, good.joints)
    save_grasps(hand, [good, far], tmp_path / 'grasps.json')
    return hand, [good, far]


def test_grasps_json_round_trip_and_mimic_joints_optional(tmp_path):
    hand, grasps = _setup(tmp_path)
    back = load_grasps(hand, tmp_path / 'grasps.json')
    for a, b in zip(grasps, back):
        np.testing.assert_allclose(a.joints, b.joints)
        np.testing.assert_allclose(a.position, b.position)
    data = json.loads((tmp_path / 'grasps.json').read_text())
    mimic = [n for n in hand.joint_names if hand.tree.joints[n].is_mimic]
    for n in mimic:
        del data[0]['joints'][n]
    (tmp_path / 'nomimic.json').write_text(json.dumps({'grasps': data}))
    np.testing.assert_allclose(load_grasps(hand, tmp_path / 'nomimic.json')[0].joints, grasps[0].joints)


def test_verify_json_lines_and_png(tmp_path, capsys):
    _setup(tmp_path)
    rc = main(['verify', '--urdf', str(URDF), '--object', str(tmp_path / 'box.obj'), '--grasps',
               str(tmp_path / 'grasps.json'), '--profile', 'paper', '--json', '--png', str(tmp_path / 'png')])
    assert rc == 0
    lines = [json.loads(s) for s in capsys.readouterr().out.strip().splitlines()]
    assert [d['success'] for d in lines] == [True, False]
    assert all('displacement' in d and 'quality' in d for d in lines)
    pngs = sorted((tmp_path / 'png').glob('*.png'))
    assert [p.name for p in pngs] == ['grasp_000.png']
    img = np.asarray(Image.open(pngs[0]).convert('RGB')).astype(int)
    for panel in panels(img, 2):  # two views side by side, each framed on the hand and the object
        assert not framing_problems(panel), framing_problems(panel)
        assert colour_pixels(panel, OBJECT_RGBA[:3]) > 500, 'the object is not in the picture'


def test_verify_point_cloud_object_and_errors(tmp_path, capsys):
    _setup(tmp_path)
    rc = main(['verify', '--urdf', str(URDF), '--object', str(tmp_path / 'box.npy'), '--grasps',
               str(tmp_path / 'grasps.json'), '--profile', 'paper'])
    out, err = capsys.readouterr()
    assert rc == 0 and 'cloud' in err and len(out.strip().splitlines()) == 2
    (tmp_path / 'bad.json').write_text(json.dumps([{'wrist': {'position': [0, 0, 0]}, 'joints': {}}]))
    assert main(['verify', '--urdf', str(URDF), '--object', str(tmp_path / 'box.obj'),
                 '--grasps', str(tmp_path / 'bad.json')]) == 2
    assert 'quaternion' in capsys.readouterr().err
