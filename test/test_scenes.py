"""Real scenes without DDS: the support plane and the approach cone (request rules, the planner-independent filter,
the verifier's plane body, the grasp service end to end), single-view clouds from the simulated camera (normals
toward the sensor, the single-view test), normal fields, and mesh files as exporters write them."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

import msg_adapters as ma
from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.clouds.viewpoint import (
    contradicted_fraction,
    mirror_completion,
    mirror_frame,
    orient_toward,
    shadow_completion,
    single_view_fraction,
)
from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings, Status
from unimorph_grasp_ros.grasp_service.request import InvalidRequest
from unimorph_grasp_ros.grasp_service.scene_input import (
    SceneRequest,
    SceneSettings,
    is_optical_frame,
    resolve_scene,
    scene_cloud,
    split_normals,
    view_of,
)
from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
from unimorph_grasp_ros.physics.camera import render_table_scene
from unimorph_grasp_ros.planning import PlannedGrasp, make_planner
from unimorph_grasp_ros.planning.scene import (
    Scene,
    SupportPlane,
    approach_cone,
    approach_directions,
    filter_grasps,
    hand_points,
    propose_in_scene,
)

pytestmark = [pytest.mark.integration, pytest.mark.timeout(600)]


@pytest.fixture(scope='module')
def view():
    """A 6 cm x 10 cm can on a table seen from 55 cm, 40 degrees above the table, camera optical frame."""
    return render_table_scene(trimesh.creation.cylinder(radius=0.03, height=0.10, sections=48), distance=0.55)


def _grasp(hand, position, rotation, q) -> PlannedGrasp:
    return PlannedGrasp(np.asarray(position, float), Rotation.from_matrix(rotation).as_quat(), q, q.copy())


# -- request rules --------------------------------------------------------------------------------------------------
def test_plane_and_cone_parsing():
    assert SupportPlane.from_coefficients([0, 0, 0, 0]) is None
    p = SupportPlane.from_coefficients([0, 0, 2, -0.2])
    np.testing.assert_allclose(p.normal, [0, 0, 1])
    assert p.offset == pytest.approx(-0.1) and p.signed_distance(np.array([0, 0, 0.3])) == pytest.approx(0.2)
    with pytest.raises(ValueError, match='no normal'):
        SupportPlane.from_coefficients([0, 0, 0, 1])
    with pytest.raises(ValueError, match='finite'):
        SupportPlane.from_coefficients([0, 0, np.nan, 1])
    assert approach_cone([0, 0, 0], 0.0) is None and approach_cone([0, 0, -1], np.pi) is None
    with pytest.raises(ValueError, match='non-zero approach axis'):
        approach_cone([0, 0, 0], 0.5)


def test_scene_sources_request_then_table_then_parameter():
    s = SceneSettings(support_plane=(0, 0, 1, 0.5))
    assert resolve_scene(SceneRequest(), SceneSettings()).empty
    assert resolve_scene(SceneRequest(), s).plane_source == 'parameter'
    assert resolve_scene(SceneRequest(), s, table_plane=(0, 1, 0, 0)).plane_source == 'table'
    req = resolve_scene(SceneRequest(support_plane=(1, 0, 0, 0)), s, table_plane=(0, 1, 0, 0))
    assert req.plane_source == 'request' and np.allclose(req.support_plane.normal, [1, 0, 0])
    assert resolve_scene(SceneRequest(), SceneSettings(plane_from_table=False), table_plane=(0, 1, 0, 0)).empty
    cone = resolve_scene(SceneRequest(approach_axis=(0, 0, -2), approach_half_angle=0.4), s).approach
    assert cone.half_angle == 0.4 and np.allclose(cone.axis, [0, 0, -1])
    with pytest.raises(InvalidRequest, match='approach'):
        resolve_scene(SceneRequest(approach_half_angle=0.4), SceneSettings())
    with pytest.raises(InvalidRequest, match='standoff'):
        resolve_scene(SceneRequest(approach_standoff=-1.0), SceneSettings())


# -- the filter -------------------------------------------------------------------------------------------------------
def test_filter_drops_hands_below_the_plane_and_outside_the_cone():
    hand = load_hand(embedded_hands_dir() / 'parallel_jaw_like.urdf')
    q = hand.joints_from_dict({'left_jaw_joint': 0.03})
    cloud = trimesh.creation.box(extents=(0.05, 0.05, 0.05)).sample(400) + [0, 0, 0.025]
    down = np.diag([1.0, -1.0, -1.0])  # palm above the object, jaws pointing down (-z)
    top = _grasp(hand, [0, 0, 0.16], down, q)
    low = _grasp(hand, [0, 0, 0.06], down, q)  # jaws reach 4 cm below z = 0
    side = _grasp(hand, [0.14, 0, 0.07], Rotation.from_euler('y', -np.pi / 2).as_matrix(), q)
    plane = SupportPlane.from_coefficients([0, 0, 1, 0])
    kept, report = filter_grasps(hand, [top, low, side], Scene(support_plane=plane), cloud)
    assert kept == [top, side] and report.below_plane == 1 and 'below the support plane' in report.reasons[1]
    cone = approach_cone([0, 0, -1], np.radians(30))
    kept, report = filter_grasps(hand, [top, side], Scene(approach=cone), cloud)
    assert kept == [top] and report.outside_cone == 1
    axis = approach_directions(hand, np.stack([top.position]), np.stack([top.quaternion]), q[None], cloud.mean(0))
    np.testing.assert_allclose(axis[0], [0, 0, -1], atol=0.03)  # the palm's facing axis from its surface sample
    # without a scene nothing is dropped, and the planner is called exactly as before
    assert filter_grasps(hand, [top, low, side], Scene(), cloud)[0] == [top, low, side]

    class OldPlanner:  # a planner written before the scene keywords
        def propose(self, hand, cloud, num_samples, seed, deadline=None):
            return ['old']

    assert propose_in_scene(OldPlanner(), hand, cloud, 1, 0, None, Scene(support_plane=plane, approach=cone)) == ['old']


def test_standoff_needs_a_free_approach():
    """A grasp that comes up from below the table top's height at a slant: its grasp pose clears the table, the
    pose backed off along the approach does not."""
    hand = load_hand(embedded_hands_dir() / 'parallel_jaw_like.urdf')
    q = hand.joints_from_dict({'left_jaw_joint': 0.03})
    cloud = trimesh.creation.box(extents=(0.05, 0.05, 0.05)).sample(400) + [0, 0, 0.025]
    d = np.array([-1.0, 0.0, 0.6]) / np.linalg.norm([-1.0, 0.0, 0.6])  # the jaws (local +z) point along d
    R = np.column_stack([np.cross([0.0, 1.0, 0.0], d), [0.0, 1.0, 0.0], d])
    slant = _grasp(hand, [0.13, 0, 0.0] - 0.02 * d + [0, 0, 0.09], R, q)
    plane = SupportPlane.from_coefficients([0, 0, 1, 0])
    assert filter_grasps(hand, [slant], Scene(support_plane=plane), cloud)[0] == [slant]
    assert filter_grasps(hand, [slant], Scene(support_plane=plane, standoff=0.01), cloud)[0] == [slant]
    assert filter_grasps(hand, [slant], Scene(standoff=0.1), cloud)[0] == [slant]  # free without the table
    kept, report = filter_grasps(hand, [slant], Scene(support_plane=plane, standoff=0.1), cloud)
    assert kept == [] and report.standoff == 1


# -- the verifier's plane ---------------------------------------------------------------------------------------------
def test_verifier_refuses_a_hand_that_starts_below_the_plane():
    hand = load_hand(embedded_hands_dir() / 'parallel_jaw_like.urdf')
    obj = make_object(trimesh.creation.box(extents=(0.04, 0.05, 0.05)), mass=0.1)
    q = hand.joints_from_dict({'left_jaw_joint': 0.018})
    grasp = GraspCandidate(np.array([0, 0, -0.075]), np.array([0, 0, 0, 1.0]), q)  # jaws around the box
    with Verifier(hand, obj, VerifierConfig.paper()) as v:
        free = v.verify([grasp])[0]
        v.set_object(obj.on_plane([0, 0, 1, 0.02]))  # a table 2 cm below the box's centre: inside the jaws
        blocked = v.verify([grasp])[0]
        v.set_object(obj.on_plane([0, 0, 1, 0.2]))  # far below: no effect
        far = v.verify([grasp])[0]
    assert free.success and far.success and far.displacement == pytest.approx(free.displacement, abs=1e-6)
    assert blocked.status == 'penetrating' and 'below the support plane' in blocked.reason
    assert obj.on_plane([0, 0, 1, 0.02]).key != obj.key


def test_a_grasp_must_also_hold_each_alternative_shape():
    """Verifier alternatives (a single view's lean guess of its back): a grasp passes only if it also holds them,
    and the verdict says which shape it failed on; perturbed re-runs are counted apart from them."""
    hand = load_hand(embedded_hands_dir() / 'parallel_jaw_like.urdf')
    obj = make_object(trimesh.creation.box(extents=(0.04, 0.05, 0.05)), mass=0.1)
    thin = make_object(trimesh.creation.box(extents=(0.015, 0.05, 0.05)), mass=0.1, name='thin box')
    q = hand.joints_from_dict({'left_jaw_joint': 0.018})
    grasp = GraspCandidate(np.array([0, 0, -0.075]), np.array([0, 0, 0, 1.0]), q)  # jaws around the box
    for workers in (1, 2):
        with Verifier(hand, obj, VerifierConfig.robust(), workers=workers) as v:
            alone = v.verify([grasp])[0]
            v.set_object(obj, (obj,))
            same = v.verify([grasp])[0]
            v.set_object(obj, (thin,))
            lean = v.verify([grasp])[0]
        assert alone.success and same.success and len(same.runs) == len(alone.runs) + 1
        assert len(same.perturbation_success) == len(alone.perturbation_success) == 4
        assert not lean.success and lean.status == 'failed' and lean.reason.startswith('on the thin box:')
        assert lean.runs[-1].shape == 'thin box' and all(lean.perturbation_success)


def test_mirror_shadow_gives_the_verifier_a_lean_guess_too(box_view):
    seen, scene = box_view.object_points, Scene(SupportPlane.from_coefficients(box_view.table_plane))
    both = scene_cloud(seen, None, seen, scene, SceneSettings())
    mirror = scene_cloud(seen, None, seen, scene, SceneSettings(completion='mirror'))
    np.testing.assert_array_equal(both.lean_points, mirror.object_points)
    assert len(both.lean_points) < len(both.object_points)
    assert scene_cloud(seen, None, seen, scene, SceneSettings(lean_check=False)).lean_points is None
    assert mirror.lean_points is None


# -- single views -----------------------------------------------------------------------------------------------------
def test_camera_view_is_a_single_view_with_normals_toward_the_sensor(view):
    obj = view.object_points
    assert len(obj) > 500 and (~view.object_mask).sum() > len(obj)
    assert single_view_fraction(obj, np.zeros(3)) > 0.9
    assert single_view_fraction(view.mesh.sample(3000), np.zeros(3)) < 0.7  # all round: the back is hidden
    heights = view.points[~view.object_mask] @ view.table_plane[:3] + view.table_plane[3]
    assert np.abs(heights).max() < 0.01  # the table pixels lie on the reported plane (noise included)
    seen = scene_cloud(obj, None, obj, Scene(), SceneSettings(completion='mirror'))
    assert seen.single_view and seen.normals == 'viewpoint' and seen.completed > 0
    n = seen.planner_cloud[:len(obj), 3:]
    assert (np.einsum('ij,ij->i', n, -obj) > 0).mean() == 1.0  # every normal faces the camera at the origin
    mesh_dist = np.abs(trimesh.proximity.signed_distance(view.mesh, seen.object_points[len(obj)::7]))
    assert np.median(mesh_dist) < 0.012  # the mirrored back lies near the true surface


def test_full_clouds_keep_the_old_path():
    pts = trimesh.creation.icosphere(radius=0.04).sample(2000) + [0.3, 0.1, 0.6]
    seen = scene_cloud(pts, None, pts, Scene(), SceneSettings())
    assert not seen.single_view and seen.planner_cloud is pts and seen.object_points is pts


SHAPES = {'sphere': lambda: trimesh.creation.icosphere(radius=0.032),
          'box': lambda: trimesh.creation.box(extents=(0.05, 0.04, 0.07)),
          'cylinder': lambda: trimesh.creation.cylinder(radius=0.03, height=0.08, sections=48)}


def origins(points: np.ndarray) -> dict[str, np.ndarray]:
    """Where a full cloud's frame origin sits in everyday set-ups: an object model's base (on it, or a few mm
    below: "origin at the base"), a bounding-box corner, 2 cm outside (a table frame under the object)."""
    lo, hi = points.min(0), points.max(0)
    mid = 0.5 * (lo[:2] + hi[:2])
    return {**{f'base {mm} mm below': np.array([*mid, lo[2] - mm / 1000]) for mm in (0, 5, 10)},
            'corner': lo.copy(), '2 cm outside': np.array([*mid, lo[2] - 0.02]), 'centre': points.mean(0)}


@pytest.mark.parametrize('shape', SHAPES)
def test_full_clouds_with_their_origin_at_the_base_or_a_corner_are_full(shape):
    pts = SHAPES[shape]().sample(2048)
    for where, origin in origins(pts).items():
        seen = scene_cloud(pts - origin, None, pts - origin, Scene(), SceneSettings())
        assert not seen.single_view and seen.completed == 0, (where, seen.view)
        assert seen.view.startswith('full cloud') and ('closer than' in seen.view or 'bounding box' in seen.view), \
            (where, seen.view)


def test_a_sensor_is_trusted_in_its_optical_frame_or_where_the_request_puts_it(view):
    """A camera's own cloud stays a single view whatever gates untrusted origins; a request's viewpoint or an
    optical frame is trusted even close by (a wrist camera 6 cm away), a plain frame's origin there is not."""
    obj = view.object_points
    near = obj - obj.mean(0) + [0.0, 0.0, 0.06 + np.ptp(obj[:, 2]) / 2]  # the object 6 cm in front of the sensor
    assert view_of(obj, SceneSettings()).single  # the rendered camera cloud, in its optical frame or not
    assert not view_of(near, SceneSettings()).single and 'closer than' in view_of(near, SceneSettings()).reason
    trusted = view_of(near, SceneSettings(), frame_id='wrist_camera_color_optical_frame')
    assert trusted.single and "camera frame 'wrist_camera_color_optical_frame'" in trusted.reason
    shifted = near + [0.0, 0.0, 0.5]  # the sensor at (0, 0, 0.5) in this frame: the request says so
    assert view_of(shifted, SceneSettings(), viewpoint=(0.0, 0.0, 0.5)).single
    assert not view_of(shifted, SceneSettings(min_range=0.6)).single
    assert is_optical_frame('/head_camera_depth_optical_frame') and is_optical_frame('cam_optical')
    assert not is_optical_frame('object') and not is_optical_frame('camera_link')


def test_single_view_detection_can_be_forced_either_way(view):
    obj = view.object_points
    never = scene_cloud(obj, None, obj, Scene(), SceneSettings(detect='never'))
    assert not never.single_view and never.completed == 0 and never.view == 'full cloud (single_view.detect never)'
    ball = trimesh.creation.icosphere(radius=0.03).sample(2048)
    forced = scene_cloud(ball, None, ball, Scene(), SceneSettings(), detect='always')  # the request's choice
    assert forced.single_view and forced.completed > 0 and forced.view == 'single view (single_view.detect always)'
    assert scene_cloud(obj, None, obj, Scene(), SceneSettings(detect='never'), detect='auto').single_view
    with pytest.raises(ValueError, match='single-view detection'):
        view_of(obj, SceneSettings(), detect='sometimes')
    with pytest.raises(InvalidRequest, match='single_view must be one of'):
        from unimorph_grasp_ros.grasp_service.request import resolve

        resolve(GraspRequest(single_view='sometimes', planner='optimization'), Settings(), ['optimization'],
                ('robust',))


def test_normal_fields_are_read_and_used(view):
    obj = view.object_points
    normals = orient_toward(obj, -obj, np.zeros(3))  # any unit normals: the node must take these
    arr = np.zeros(len(obj), dtype=[(c, np.float32) for c in ('x', 'y', 'z', 'normal_x', 'normal_y', 'normal_z')])
    for i, c in enumerate('xyz'):
        arr[c], arr[f'normal_{c}'] = obj[:, i], normals[:, i]
    arr['normal_x'][0] = np.nan  # an invalid normal is filled from a neighbour
    decoded = ma.pointcloud2_to_points(ma.array_to_pointcloud2(arr))
    assert decoded.shape == (len(obj), 6)
    xyz, nrm = split_normals(decoded)
    np.testing.assert_allclose(nrm[1:], normals[1:], atol=1e-5)
    assert np.isfinite(nrm).all()
    seen = scene_cloud(xyz, nrm, xyz, Scene(), SceneSettings(completion='none'))
    assert seen.normals == 'fields'
    np.testing.assert_allclose(seen.planner_cloud[1:, 3:], normals[1:], atol=1e-5)
    assert ma.pointcloud2_to_points(ma.xyz_to_pointcloud2(obj)).shape == (len(obj), 3)


def test_mirror_completion_of_a_can_seen_from_the_side():
    can = trimesh.creation.cylinder(radius=0.03, height=0.1)
    can.apply_translation([0, 0, 0.5])  # 50 cm in front of a camera at the origin looking along +z
    pts = can.sample(4000)
    front = pts[(pts[:, 2] < 0.5) & (np.abs(pts[:, 2] - 0.5) < 0.03)]
    full, _ = mirror_completion(front, -np.tile([0, 0, 1.0], (len(front), 1)), np.zeros(3))
    assert full[:, 2].max() > 0.52  # the back is there
    assert np.median(np.abs(trimesh.proximity.signed_distance(can, full[len(front):][::5]))) < 0.006


def test_upright_mirror_where_the_view_allows_it(view, box_view):
    """With a table the back's symmetry plane can stand upright (exact for a can); 'auto' takes it only where the
    camera would have seen few of its points, and keeps the view mirror for a box seen corner-on (its horizontal
    extent across the view is deeper than the box). Measured: can 1.0 mm median error upright vs 8.5 mm view."""
    vp = np.zeros(3)
    errors = {}
    for name, scene in (('can', view), ('box', box_view)):
        seen, plane = scene.object_points, scene.table_plane
        normals = orient_toward(seen, np.tile([0, 0, -1.0], (len(seen), 1)), vp)
        for choice in ('view', 'upright'):
            frame = mirror_frame(seen, vp, plane, choice)
            assert frame.kind == choice
            back = mirror_completion(seen, normals, vp, plane, frame)[0][len(seen):]
            errors[name, choice] = np.median(np.abs(trimesh.proximity.signed_distance(scene.mesh, back[::5])))
            errors[name, choice, 'ruled out'] = contradicted_fraction(seen, back, vp)
    assert errors['can', 'upright'] < 0.002 < 0.005 < errors['can', 'view']
    assert errors['can', 'upright', 'ruled out'] < 0.01 and errors['box', 'upright', 'ruled out'] > 0.05
    assert mirror_frame(view.object_points, vp, view.table_plane).kind == 'upright'
    assert mirror_frame(box_view.object_points, vp, box_view.table_plane).kind == 'view'
    assert mirror_frame(view.object_points, vp).kind == 'view'  # no table, no upright
    with pytest.raises(ValueError, match='mirror frame'):
        mirror_frame(view.object_points, vp, view.table_plane, 'sideways')
    # the view rules out what lies in front of the seen surface, never the seen surface itself
    seen = view.object_points
    assert contradicted_fraction(seen, seen, vp) == 0.0 and contradicted_fraction(seen, 0.95 * seen, vp) == 1.0
    # the grasp service reports which guess it used
    got = scene_cloud(seen, None, seen, Scene(SupportPlane.from_coefficients(view.table_plane)), SceneSettings())
    assert got.mirror_frame == 'upright'


@pytest.fixture(scope='module')
def box_view():
    """A 6 x 4 x 8 cm box on a table seen from 50 cm, 45 degrees above the table, turned so three faces show."""
    return render_table_scene(trimesh.creation.box(extents=[0.06, 0.04, 0.08]), distance=0.5,
                              elevation=np.radians(45), azimuth=0.4, seed=3)


def test_shadow_completion_fills_the_hidden_half_of_a_box_and_stops_at_the_table(box_view):
    from scipy.spatial import cKDTree

    seen, plane = box_view.object_points, box_view.table_plane
    shadow = shadow_completion(seen, np.zeros(3), plane)
    assert len(shadow.volume) > len(seen) and 0.002 < shadow.pitch < 0.01
    # every point of the true box's faces turned away from the camera has a completed point within a cell
    pts, face = box_view.mesh.sample(4000, return_index=True)
    hidden = np.einsum('ij,ij->i', box_view.mesh.face_normals[face], pts) > 0
    assert hidden.sum() > 1000
    gap = cKDTree(np.vstack([seen, shadow.volume])).query(pts[hidden])[0]
    assert np.percentile(gap, 99) < shadow.pitch and gap.max() < 1.5 * shadow.pitch
    # and so has the box's inside: the shadow is a volume, not a second shell
    np.random.seed(0)  # trimesh's volume sampling draws from numpy's global generator
    gap = cKDTree(np.vstack([seen, shadow.volume])).query(trimesh.sample.volume_mesh(box_view.mesh, 2000))[0]
    assert gap.max() < shadow.pitch
    # nothing below the support plane; without a plane the rays go on to the depth cap, under the table
    assert (shadow.volume @ plane[:3] + plane[3]).min() > -1e-9
    assert (shadow_completion(seen, np.zeros(3)).volume @ plane[:3] + plane[3]).min() < -0.02
    # the far surface faces away from the sensor, and lies at most the cap behind the seen points
    assert (np.einsum('ij,ij->i', shadow.back_normals, shadow.back) > 0).all()
    assert np.linalg.norm(shadow.back, axis=1).max() < np.linalg.norm(seen, axis=1).max() + 0.08
    # a shallower cap, a shallower shadow
    assert len(shadow_completion(seen, np.zeros(3), plane, depth_scale=0.3).volume) < len(shadow.volume)
    again = shadow_completion(seen, np.zeros(3), plane)
    assert np.array_equal(again.volume, shadow.volume) and np.array_equal(again.back, shadow.back)


def test_shadow_bounded_at_the_mirrors_back_covers_the_box_and_ends_at_one_depth(box_view):
    """bound='back': every ray ends at one depth along the view (the mirror's guess of the back: nearest depth +
    the smaller extent across the view), so a shadow cast by a tall object's top does not reach far behind it."""
    from scipy.spatial import cKDTree

    seen, plane = box_view.object_points, box_view.table_plane
    ray = shadow_completion(seen, np.zeros(3), plane)
    back = shadow_completion(seen, np.zeros(3), plane, bound='back')
    v = seen.mean(0) / np.linalg.norm(seen.mean(0))
    depth = seen @ v
    # the smaller extent across the view, as the mirror measures it
    across = seen - np.outer(depth, v)
    across -= across.mean(0)
    narrow = np.ptp(across @ np.linalg.svd(across, full_matrices=False)[2][:2].T, axis=0).min()
    limit = np.percentile(depth, 2.0) + narrow
    assert (back.volume @ v).max() <= limit + 1e-6 < (ray.volume @ v).max()
    assert len(back.volume) < len(ray.volume) and (back.volume @ plane[:3] + plane[3]).min() > -1e-9
    # seen obliquely the box is deeper than it is narrow: 1.0 leaves its far corner out (17 % of its inside,
    # measured), 1.5 covers it as the ray-bounded shadow does
    np.random.seed(0)  # trimesh's volume sampling draws from numpy's global generator
    inside = trimesh.sample.volume_mesh(box_view.mesh, 2000)
    gap = cKDTree(np.vstack([seen, back.volume])).query(inside)[0]
    assert 0.05 < (gap > back.pitch).mean() < 0.3
    deeper = shadow_completion(seen, np.zeros(3), plane, depth_scale=1.5, bound='back')
    gap = cKDTree(np.vstack([seen, deeper.volume])).query(inside)[0]
    assert np.percentile(gap, 99) < deeper.pitch and gap.max() < 1.5 * deeper.pitch
    with pytest.raises(ValueError, match='bound'):
        shadow_completion(seen, np.zeros(3), plane, bound='far')


def test_scene_settings_defaults_match_the_node_parameters():
    from unimorph_grasp_ros.grasp_service.parameters import PARAMETERS
    from unimorph_grasp_ros.grasp_service.scene_input import COMPLETION_MODES, scene_problem, scene_settings

    values = {p.name: p.default for p in PARAMETERS}
    assert scene_settings(values) == SceneSettings() and scene_problem(values) == ''
    assert SceneSettings().completion == 'mirror_shadow' and set(COMPLETION_MODES) >= {'mirror', 'none', 'shadow'}
    assert 'single_view.completion must be one of' in scene_problem({**values, 'single_view.completion': 'hull'})
    assert 'single_view.shadow_bound must be one of' in scene_problem({**values, 'single_view.shadow_bound': 'x'})
    assert 'single_view.mirror_frame must be one of' in scene_problem({**values, 'single_view.mirror_frame': 'x'})


def test_completion_modes_of_a_single_view(box_view):
    seen, plane = box_view.object_points, Scene(SupportPlane.from_coefficients(box_view.table_plane))
    by_mode = {mode: scene_cloud(seen, None, seen, plane, SceneSettings(completion=mode))
               for mode in ('none', 'mirror', 'shadow', 'mirror_shadow')}
    assert by_mode['none'].completed == 0 and len(by_mode['none'].object_points) == len(seen)
    for mode, out in by_mode.items():
        assert out.single_view and out.planner_cloud.shape[1] == 6 and out.object_points.shape[1] == 3
        assert out.completion == (mode if mode != 'none' else 'none')
        np.testing.assert_array_equal(out.object_points[:len(seen)], seen)  # the seen points come first
    mirror, shadow, both = by_mode['mirror'], by_mode['shadow'], by_mode['mirror_shadow']
    # plan on the mirror, check collisions against the mirror and the shadow
    np.testing.assert_array_equal(both.planner_cloud, mirror.planner_cloud)
    assert len(both.object_points) == len(mirror.object_points) + len(shadow.object_points) - len(seen)
    # the shadow mode plans on the seen surface and the shadow's far side (normals away from the camera)
    back = shadow.planner_cloud[len(seen):]
    assert len(back) > 0 and (np.einsum('ij,ij->i', back[:, 3:], back[:, :3]) > 0).all()


# -- end to end through the grasp service --------------------------------------------------------------------------
@pytest.fixture(scope='module')
def service():
    svc = GraspService(make_planner)
    yield svc
    svc.close()


def _plan(svc, hand: str, settings: Settings, **request):
    st = svc.set_description((embedded_hands_dir() / f'{hand}.urdf').read_text(), HandOptions())
    assert st.loaded, st.error
    job = svc.begin()
    with job:
        return svc.plan(job, GraspRequest(**request), settings)


def test_table_scene_through_the_service(service, view):
    """The camera's whole view (table included): table removal finds the plane, it becomes the support plane, and
    no returned grasp has a hand collision point below it; with a cone every approach lies inside it."""
    # the defaults (mirror_shadow, shadow bounded at the guessed back): with the shadow's rays running a cap length
    # behind every seen point (bound 'ray'), the top-down jaws had to close through the can's shadow and none of
    # 3232 candidates passed (docs/scenes.md)
    settings = Settings(verifier_workers=2, timeout=240.0, cloud=CloudConfig(remove_table=True, voxel_size=0.003))
    cone_axis = -view.table_plane[:3]  # straight down onto the table
    out = _plan(service, 'parallel_jaw_like', settings, cloud=view.points, num_grasps=2, num_samples=32, seed=3,
                approach_axis=tuple(cone_axis), approach_half_angle=np.radians(50))
    assert out.status == Status.SUCCESS, out.message
    assert 'support plane from the table' in out.message and 'single view' in out.message
    hand = out.entry.hand
    plane = SupportPlane.from_coefficients(view.table_plane)
    g = [e.grasp for e in out.grasps]
    pts = hand_points(hand, np.stack([x.position for x in g]), np.stack([x.quaternion for x in g]),
                      np.stack([x.joints for x in g]))
    assert plane.signed_distance(pts).min() >= -plane.tolerance
    cone = approach_cone(cone_axis, np.radians(50))
    assert cone.contains(np.stack([e.approach.direction for e in out.grasps])).all()


def test_box_obj_with_unshared_vertices_and_a_two_part_obj_load_like_merged_ones(tmp_path):
    box = trimesh.creation.box(extents=(0.05, 0.04, 0.03))
    tri = box.triangles.reshape(-1, 3)
    lines = [f'v {x} {y} {z}' for x, y, z in tri] + [f'f {3 * k + 1} {3 * k + 2} {3 * k + 3}' for k in range(12)]
    (tmp_path / 'box.obj').write_text('\n'.join(lines) + '\n')
    a = trimesh.creation.box(extents=(0.04, 0.04, 0.04))
    b = trimesh.creation.box(extents=(0.02, 0.02, 0.06))
    b.apply_translation([0.03, 0.0, 0.0])
    lines, base = [], 1
    for k, m in enumerate((a, b)):
        lines += [f'o part{k}'] + [f'v {x} {y} {z}' for x, y, z in m.vertices]
        lines += [f'f {i + base} {j + base} {k2 + base}' for i, j, k2 in m.faces]
        base += len(m.vertices)
    (tmp_path / 'two.obj').write_text('\n'.join(lines) + '\n')
    (tmp_path / 'box.dae').write_bytes(trimesh.exchange.dae.export_collada(box))
    split, merged = make_object(tmp_path / 'box.obj'), make_object(box)
    assert len(split.hulls) == 1 and split.volume == pytest.approx(merged.volume, rel=1e-6)
    dae = make_object(tmp_path / 'box.dae')
    assert dae.volume == pytest.approx(merged.volume, rel=1e-5)
    two = make_object(tmp_path / 'two.obj')
    assert len(two.hulls) == 2 and two.volume == pytest.approx(a.volume + b.volume, rel=0.02)
    hand = load_hand(embedded_hands_dir() / 'parallel_jaw_like.urdf')
    q = hand.joints_from_dict({'left_jaw_joint': 0.026})
    grasp = GraspCandidate(np.array([0, 0, -0.075]), np.array([0, 0, 0, 1.0]), q)  # jaws across the 5 cm side
    with Verifier(hand, merged, VerifierConfig.paper()) as v:
        ref = v.verify([grasp])[0]
        v.set_object(split)
        got = v.verify([grasp])[0]
    assert ref.success and got.success and got.displacement == pytest.approx(ref.displacement, abs=1e-4)


def test_missing_visual_mesh_only_warns(tmp_path):
    text = (embedded_hands_dir() / 'parallel_jaw_like.urdf').read_text()
    text = text.replace('<visual>', '<visual><!-- --><geometry><mesh filename="package://nowhere/pad.dae"/></geometry>'
                        '</visual><visual>', 1)
    from unimorph_grasp_ros.morphology.urdf_loader import load_urdf
    assert any('visual mesh left out' in w for w in load_urdf(text).warnings)
    assert load_hand(text).dof_names == ['left_jaw_joint']  # the hand loads (the same as without that visual)
    bad = (embedded_hands_dir() / 'parallel_jaw_like.urdf').read_text().replace(
        '<collision>', '<collision><geometry><mesh filename="package://nowhere/pad.stl"/></geometry></collision>'
        '<collision>', 1)
    from unimorph_grasp_ros.morphology import MeshNotFoundError
    with pytest.raises(MeshNotFoundError):
        load_hand(bad)
