"""Every picture the product writes is framed on what it shows: `verify --png`, `plan --png` (the same renderer
without a result), the demo's sheet, the specialize report's grasp and `hand --png`.

The oracle (unimorph_harness.pictures): in each panel the non-background pixels span at least 80 % of the width
or the height and touch no border, and both the hand's and the object's colours show. A camera placed by the
object's size alone (a small gripper and object in a fraction of the picture), a crop that cuts the hand off, or
a view where the palm hides the object fails it. The grasps (test/data): a verified barrett_like grasp of a 6 cm
catalog box, and a two_finger_like gripper closed on a 4.5 cm box (placed, not verified: pictures only).
"""

from __future__ import annotations

import runpy
import subprocess
import sys
from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest
import trimesh

from unimorph_grasp_ros.cli import main
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.morphology.render_hand import FINGER_COLOURS, link_fingers
from unimorph_grasp_ros.physics import GraspCandidate
from unimorph_grasp_ros.physics.framing import ASPECT_RANGE, frame, shoot
from unimorph_grasp_ros.physics.grasps_io import load_grasps
from unimorph_grasp_ros.physics.render_grasp import (
    CAPTION_HEIGHT,
    HAND_RGBA,
    OBJECT_RGBA,
    GraspScene,
    render_grasp,
    view_directions,
)
from unimorph_grasp_ros.physics.render_mapping import LEGEND_HEIGHT, rgba
from unimorph_grasp_ros.specialization.report import render_passing
from unimorph_grasp_ros.synthesis.catalog import scaled_mesh
from unimorph_harness.pictures import colour_pixels, framing_problems, load_rgb, panels

pytestmark = pytest.mark.integration

URDF = embedded_hands_dir() / 'barrett_like.urdf'
REPO = Path(__file__).resolve().parents[1]
DATA = REPO / 'test' / 'data'
GRASPS = DATA / 'render_grasp.json'
OBJECT_ID, OBJECT_SIZE = 'box_04', 0.06
GRIPPER, GRIPPER_GRASP, GRIPPER_OBJECT_SIZE = 'two_finger_like', DATA / 'render_grasp_gripper.json', 0.045


@pytest.fixture(scope='module')
def hand():
    return load_hand(URDF)


@pytest.fixture(scope='module')
def mesh() -> trimesh.Trimesh:
    return scaled_mesh(OBJECT_ID, OBJECT_SIZE)


@pytest.fixture(scope='module')
def grasp(hand) -> GraspCandidate:
    return load_grasps(hand, GRASPS)[0]


def assert_grasp_picture(img: np.ndarray, n_panels: int = 2) -> None:
    for k, panel in enumerate(panels(img, n_panels)):
        assert not framing_problems(panel), f'panel {k}: {framing_problems(panel)}'
        assert colour_pixels(panel, HAND_RGBA[:3]) > 0.005 * panel.shape[0] * panel.shape[1], f'panel {k}: no hand'
        assert colour_pixels(panel, OBJECT_RGBA[:3]) > 0.005 * panel.shape[0] * panel.shape[1], f'panel {k}: no object'


def test_verify_png_is_framed_on_hand_and_object(tmp_path, mesh, capsys):
    mesh.export(tmp_path / 'box.obj')
    rc = main(['verify', '--urdf', str(URDF), '--object', str(tmp_path / 'box.obj'), '--grasps', str(GRASPS),
               '--profile', 'paper', '--png', str(tmp_path / 'png')])
    assert rc == 0 and '1/1 passed' in capsys.readouterr().err
    (png,) = sorted((tmp_path / 'png').glob('*.png'))
    img = load_rgb(png)
    lo, hi = ASPECT_RANGE
    assert lo <= img.shape[1] / 2 / img.shape[0] <= hi  # each panel's aspect chosen from what it shows
    assert_grasp_picture(img)


def test_a_small_gripper_fills_the_picture(tmp_path):
    """plan --png's call (no verification result, the panel size left to the renderer) on a small subject."""
    hand = load_hand(embedded_hands_dir() / f'{GRIPPER}.urdf')
    grasp = load_grasps(hand, GRIPPER_GRASP)[0]
    img = load_rgb(render_grasp(hand, scaled_mesh(OBJECT_ID, GRIPPER_OBJECT_SIZE), grasp, tmp_path / 'g.png'))
    assert img.shape[0] == 400
    assert_grasp_picture(img)


def test_a_size_the_caller_fixes_is_kept_and_filled(tmp_path, hand, mesh, grasp):
    """A small fixed panel size, wider than the subject: kept, and the subject fills its height."""
    img = load_rgb(render_grasp(hand, mesh, grasp, tmp_path / 'g.png', size=(200, 100)))
    assert img.shape == (100, 400, 3)
    assert_grasp_picture(img)


def test_the_demo_sheet_frames_every_row(tmp_path, hand, mesh, grasp):
    """scripts/demo.py's picture, in the demo's frame (a camera optical frame, y down, the object off the origin):
    a caption above each grasp's row, every panel framed. The second grasp is the same pose with open fingers."""
    render = runpy.run_path(str(REPO / 'scripts' / 'demo.py'))['render']
    shift = np.array([0.45, 0.0, 0.10])

    def record(joints):
        named = dict(zip(hand.joint_names, joints))
        return SimpleNamespace(position=grasp.position + shift, quaternion=grasp.quaternion, score=0.9, verified=True,
                               displacement=0.001, joints_dict=lambda: named)

    path = render(hand, mesh.copy().apply_translation(shift), [record(grasp.joints), record(0 * grasp.joints)],
                  tmp_path / 'demo.png', 'barrett_like on box_04')
    img = load_rgb(path)
    row = img.shape[0] // 2
    for r in range(2):
        caption, picture = img[r * row:r * row + CAPTION_HEIGHT], img[r * row + CAPTION_HEIGHT:(r + 1) * row]
        assert (caption < 128).any(), 'caption missing'
        assert_grasp_picture(picture)


def test_the_report_grasp_is_framed(tmp_path, hand, grasp):
    g = {'position': grasp.position.tolist(), 'quaternion': grasp.quaternion.tolist(),
         'joints': grasp.joints.tolist()}
    cells = {f'specialized|node|{OBJECT_ID}': {'scale': OBJECT_SIZE, 'grasps': [g], 'robust': [True],
                                               'paper': [True]}}
    caption = render_passing(hand, cells, [OBJECT_ID], ('node', 'pure'), tmp_path / 'report_grasp.png')
    assert caption == f'{OBJECT_ID}: node setting, passed robust'
    assert_grasp_picture(load_rgb(tmp_path / 'report_grasp.png'))


@pytest.mark.parametrize('name', ['barrett_like', 'shadow_like'])
def test_hand_png_frames_the_hand_and_shows_every_finger(tmp_path, name, capsys):
    urdf = embedded_hands_dir() / f'{name}.urdf'
    assert main(['hand', str(urdf), '--png', str(tmp_path / 'hand.png')]) == 0
    capsys.readouterr()
    img = load_rgb(tmp_path / 'hand.png')
    views, legend = img[:-LEGEND_HEIGHT], img[-LEGEND_HEIGHT:]
    assert (legend < 128).any(), 'legend missing'
    used = set(link_fingers(load_hand(urdf)).values()) - {'palm', 'wrist'}
    assert used, 'a hand with no fingers'
    for k, panel in enumerate(panels(views, 2)):
        assert not framing_problems(panel), f'panel {k}: {framing_problems(panel)}'
        for finger in used:
            assert colour_pixels(panel, rgba(FINGER_COLOURS[finger])[:3]) > 30, f'panel {k}: {finger} not shown'


def test_a_subject_outside_the_first_probe_is_found_and_framed(mesh):
    """The sphere only seeds the search: a body well outside it (visual meshes larger than their collision boxes)
    is still framed whole, and one that is far smaller than the sphere still fills the picture."""
    hand = load_hand(URDF)
    with GraspScene(hand, mesh) as scene:
        scene.place(GraspCandidate(np.array([0.0, 0.0, 0.5]), np.array([0.0, 0.0, 0.0, 1.0]), hand.zero_joints()))
        for centre, radius in ((np.zeros(3), 0.05), (np.array([0.0, 0.0, 0.25]), 2.0)):
            shot = frame(scene.client, centre, radius, np.array([1.0, 0.3, 0.4]))
            img = shoot(scene.client, shot, 96, 96, supersample=1)
            assert not framing_problems(img), (centre, radius, framing_problems(img))


def test_views_stand_beside_the_approach_on_the_object_side_and_not_below():
    up = np.array([0.0, 0.0, 1.0])
    for approach in (np.array([1.0, 0.0, 0.0]), np.array([0.3, -0.2, 0.9]), np.array([0.0, 0.0, -1.0]),
                     np.array([0.0, 0.0, 1.0])):
        a = approach / np.linalg.norm(approach)
        d1, d2 = view_directions(approach, up)
        for d in (d1, d2):
            assert d @ a <= 1e-9, 'camera on the palm side: the palm hides the object'
            assert d @ a > -0.5, 'camera behind the object: the object hides the hand'
            assert d @ up >= -1e-9, 'camera below the grasp'
        if abs(a @ up) < 0.1:
            assert d1 @ up > 0.4 and d2 @ up > 0.4, 'a side grasp not seen from above'
            assert d1 @ a < -0.2 and d2 @ a < -0.2, 'a side grasp not seen from the object side'
        assert d1 @ d2 < 0.5, 'the two views show the same side'


def test_the_readme_picture_is_committed_small_and_framed():
    """docs/images/grasp.png (`make readme-image`): under 200 kB, two framed views of a hand and an object."""
    path = REPO / 'docs' / 'images' / 'grasp.png'
    assert path.stat().st_size < 200_000
    assert_grasp_picture(load_rgb(path))


def test_the_readme_picture_script_documents_its_options():
    script = REPO / 'scripts' / 'readme_image.py'
    out = subprocess.run([sys.executable, str(script), '--help'], capture_output=True, text=True, timeout=60)
    assert out.returncode == 0 and '--seed' in out.stdout and '--hand' in out.stdout
