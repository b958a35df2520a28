"""Round trips of the message adapters over every PointCloud2 layout a driver may send, and grasp messages.

The decoder is checked two ways: against our own encoder (property round trips over random layouts) and against
an independent per-point `struct.pack` encoding, so a symmetric bug in encode and decode cannot pass.
"""

from __future__ import annotations

import math
import struct

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import Header
from visualization_msgs.msg import Marker

import msg_adapters as ma
from unimorph_grasp_interfaces.srv import GenerateGrasps
from unimorph_grasp_ros.planning import PlannedGrasp

pytestmark = pytest.mark.unit

R = GenerateGrasps.Response
STRUCT = {PointField.INT8: 'b', PointField.UINT8: 'B', PointField.INT16: 'h', PointField.UINT16: 'H',
          PointField.INT32: 'i', PointField.UINT32: 'I', PointField.FLOAT32: 'f', PointField.FLOAT64: 'd'}
SIZE = {k: struct.calcsize(v) for k, v in STRUCT.items()}
EXTRA_FIELDS = ['rgb', 'intensity', 'normal_x', 'normal_y', 'normal_z', 'ring', 'curvature']
PROPS = settings(max_examples=60, deadline=None, database=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def layouts(draw):
    """Random field set and layout: datatypes, order, gaps between fields, tail padding, endianness."""
    names = ['x', 'y', 'z'] + draw(st.lists(st.sampled_from(EXTRA_FIELDS), unique=True, max_size=4))
    names = draw(st.permutations(names))
    fields, offset = [], 0
    for name in names:
        dt = draw(st.sampled_from(sorted(STRUCT)))
        offset += draw(st.integers(0, 5))  # padding gap (unaligned offsets are legal in PointCloud2)
        fields.append((name, offset, dt))
        offset += SIZE[dt]
    point_step = offset + draw(st.integers(0, 12))
    return fields, point_step, draw(st.booleans())


def _value(draw, dt: int, allow_nonfinite: bool):
    if dt in (PointField.FLOAT32, PointField.FLOAT64):
        width = 32 if dt == PointField.FLOAT32 else 64
        v = draw(st.floats(width=width, allow_nan=False, allow_infinity=False, min_value=-1e6, max_value=1e6))
        if allow_nonfinite and draw(st.integers(0, 9)) == 0:
            v = draw(st.sampled_from([math.nan, math.inf, -math.inf]))
        return v
    bits = SIZE[dt] * 8
    signed = dt in (PointField.INT8, PointField.INT16, PointField.INT32)
    lo, hi = (-(2 ** (bits - 1)), 2 ** (bits - 1) - 1) if signed else (0, 2**bits - 1)
    return draw(st.integers(lo, hi))


@st.composite
def clouds(draw):
    """(fields, point_step, big_endian, height, width, row_pad, values[point][field])."""
    fields, point_step, big = draw(layouts())
    height = draw(st.integers(1, 3))
    width = draw(st.integers(0, 6))
    row_pad = draw(st.integers(0, 9))
    values = [[_value(draw, dt, name in 'xyz') for name, _, dt in fields] for _ in range(height * width)]
    return fields, point_step, big, height, width, row_pad, values


def struct_encode(fields, point_step, big, height, width, row_pad, values) -> PointCloud2:
    """Independent encoder: pack each point's fields with `struct` at their offsets."""
    order = '>' if big else '<'
    row_step = width * point_step + row_pad
    data = bytearray(height * row_step)
    for i, vals in enumerate(values):
        r, c = divmod(i, width)
        base = r * row_step + c * point_step
        for (_name, off, dt), v in zip(fields, vals):
            struct.pack_into(order + STRUCT[dt], data, base + off, v)
    msg = PointCloud2(header=Header(frame_id='cam'), height=height, width=width, is_bigendian=big,
                      point_step=point_step, row_step=row_step, is_dense=False)
    msg.fields = [PointField(name=n, offset=o, datatype=d, count=1) for n, o, d in fields]
    msg.data = bytes(data)
    return msg


def _expected(fields, values, name, dt_code):
    j = [f[0] for f in fields].index(name)
    t = np.dtype(ma.DATATYPES[dt_code])
    return np.array([v[j] for v in values], dtype=t) if values else np.zeros(0, dtype=t)


@PROPS
@given(clouds())
def test_decode_matches_independent_struct_encoding(cloud):
    fields, point_step, big, height, width, row_pad, values = cloud
    msg = struct_encode(*cloud)
    pts = ma.read_points(msg)
    assert pts.shape == (height, width)
    flat = pts.reshape(-1)
    for name, _off, dt in fields:
        np.testing.assert_array_equal(flat[name], _expected(fields, values, name, dt))
    xyz = ma.pointcloud2_to_xyz(msg)
    ref = np.stack([_expected(fields, values, c, [f for f in fields if f[0] == c][0][2]).astype(np.float64)
                    for c in 'xyz'], axis=1) if values else np.zeros((0, 3))
    ref = ref[np.isfinite(ref).all(axis=1)]
    np.testing.assert_array_equal(xyz, ref)
    assert np.isfinite(xyz).all()


@PROPS
@given(clouds())
def test_encode_decode_round_trip_preserves_layout_and_values(cloud):
    fields, point_step, big, height, width, row_pad, _values = cloud
    original = ma.read_points(struct_encode(*cloud))
    msg = ma.array_to_pointcloud2(original, frame_id='cam', is_bigendian=big,
                                  row_step=width * point_step + row_pad)
    assert (msg.height, msg.width, msg.point_step, msg.is_bigendian) == (height, width, point_step, big)
    assert [(f.name, f.offset, f.datatype, f.count) for f in msg.fields] == [(n, o, d, 1) for n, o, d in fields]
    # byte-identical to the independent encoding (padding is zero in both)
    assert bytes(msg.data) == bytes(struct_encode(*cloud).data)
    back = ma.read_points(msg)
    for name, _off, _dt in fields:
        np.testing.assert_array_equal(back[name], original[name])


@PROPS
@given(st.integers(0, 300), st.sampled_from([PointField.FLOAT32, PointField.FLOAT64]), st.integers(0, 2**31))
def test_xyz_round_trip_drops_nonfinite(n, datatype, seed):
    rng = np.random.default_rng(seed)
    xyz = rng.normal(size=(n, 3))
    bad = rng.random(n) < 0.2
    xyz[bad, rng.integers(0, 3, bad.sum())] = rng.choice([np.nan, np.inf, -np.inf], bad.sum())
    msg = ma.xyz_to_pointcloud2(xyz, frame_id='camera', datatype=datatype)
    assert msg.header.frame_id == 'camera' and msg.is_dense == (not bad.any())
    back = ma.pointcloud2_to_xyz(msg)
    t = np.float32 if datatype == PointField.FLOAT32 else np.float64
    np.testing.assert_array_equal(back, xyz[~bad].astype(t).astype(np.float64))
    assert ma.pointcloud2_to_xyz(msg, skip_nonfinite=False).shape == (n, 3)


def test_organised_cloud_with_missing_depth_and_rgb():
    """An RGB-D driver layout: x y z pad rgb, 32-byte points, 640-wide rows, NaN where depth is missing."""
    h, w = 4, 5
    dtype = np.dtype({'names': ['x', 'y', 'z', 'rgb'], 'formats': ['<f4'] * 3 + ['<u4'],
                      'offsets': [0, 4, 8, 16], 'itemsize': 32})
    arr = np.zeros((h, w), dtype=dtype)
    grid = np.arange(h * w, dtype=np.float32).reshape(h, w)
    arr['x'], arr['y'], arr['z'], arr['rgb'] = grid, -grid, 1.0, 0xFF8800
    arr['z'][1, 2] = np.nan
    arr['x'][3, 0] = np.inf
    msg = ma.array_to_pointcloud2(arr, frame_id='camera_color_optical_frame', row_step=w * 32 + 64)
    xyz = ma.pointcloud2_to_xyz(msg)
    assert xyz.shape == (h * w - 2, 3)
    keep = np.ones(h * w, bool)
    keep[[1 * w + 2, 3 * w + 0]] = False
    np.testing.assert_array_equal(xyz[:, 0], grid.reshape(-1)[keep])


def test_multi_count_fields_are_read_and_ignored_for_xyz():
    dtype = np.dtype([('x', '<f8'), ('y', '<f8'), ('z', '<f8'), ('hist', '<f4', (3,))])
    arr = np.zeros(7, dtype=dtype)
    arr['x'] = np.arange(7)
    arr['hist'] = np.arange(21, dtype=np.float32).reshape(7, 3)
    msg = ma.array_to_pointcloud2(arr)
    assert [f.count for f in msg.fields] == [1, 1, 1, 3]
    back = ma.read_points(msg).reshape(-1)
    np.testing.assert_array_equal(back['hist'], arr['hist'])
    np.testing.assert_array_equal(ma.pointcloud2_to_xyz(msg)[:, 0], np.arange(7))


@pytest.mark.parametrize('mutate, match', [
    (lambda m: setattr(m, 'point_step', 8), 'exceeds point_step'),
    (lambda m: setattr(m, 'row_step', m.row_step - 1), 'row_step'),
    (lambda m: setattr(m, 'data', bytes(m.data)[:-1]), 'bytes'),
    (lambda m: setattr(m.fields[2], 'datatype', 42), 'datatype'),
    (lambda m: setattr(m.fields[2], 'name', 'w'), r"\['z'\]"),
    (lambda m: m.fields.append(PointField(name='x', offset=0, datatype=7, count=1)), 'twice'),
])
def test_malformed_layouts_raise_cloud_format_error(mutate, match):
    msg = ma.xyz_to_pointcloud2(np.ones((4, 3)))
    mutate(msg)
    with pytest.raises(ma.CloudFormatError, match=match):
        ma.pointcloud2_to_xyz(msg)


def test_unset_versus_empty_cloud():
    assert ma.is_unset(PointCloud2())
    empty = ma.empty_cloud(frame_id='cam')
    assert not ma.is_unset(empty) and ma.num_points(empty) == 0
    assert ma.pointcloud2_to_xyz(empty).shape == (0, 3)


# -- grasps ---------------------------------------------------------------------------------------------------

finite = st.floats(min_value=-10, max_value=10, allow_nan=False)


@st.composite
def planned_grasps(draw, n_joints: int = 4):
    q = np.array(draw(st.lists(finite, min_size=4, max_size=4)))
    if np.linalg.norm(q) < 1e-3:
        q = np.array([0.0, 0.0, 0.0, 1.0])
    joints = np.array(draw(st.lists(finite, min_size=n_joints, max_size=n_joints)))
    return PlannedGrasp(position=np.array(draw(st.lists(finite, min_size=3, max_size=3))), quaternion=q,
                        joints=joints, pre_grasp=joints - 0.1, score=draw(finite), verified=draw(st.booleans()),
                        displacement=draw(st.floats(0, 0.02)), verifier_profile=draw(st.sampled_from(['', 'robust'])))


@PROPS
@given(planned_grasps())
def test_grasp_message_round_trip(g):
    names = ['j_a', 'j_b', 'j_c', 'j_d']
    header = Header(frame_id='table')
    msg = ma.to_grasp(g, names, header, wrist_link='palm')
    assert msg.header.frame_id == msg.joint_state.header.frame_id == 'table'
    rec = ma.from_grasp(msg)
    assert rec.joint_names == names and rec.wrist_link == 'palm' and rec.frame_id == 'table'
    np.testing.assert_allclose(rec.position, g.position, rtol=0, atol=0)
    qn = g.quaternion / np.linalg.norm(g.quaternion)
    np.testing.assert_allclose(rec.quaternion, qn, atol=1e-12)
    assert abs(np.linalg.norm(rec.quaternion) - 1) < 1e-12
    np.testing.assert_array_equal(rec.joints, g.joints)
    np.testing.assert_array_equal(rec.pre_grasp, g.pre_grasp)
    assert (rec.score, rec.verified, rec.verifier_profile) == (g.score, g.verified, g.verifier_profile)
    assert rec.joints_dict() == dict(zip(names, g.joints.tolist()))
    js = rec.to_json()
    assert js['wrist']['position'] == g.position.tolist() and list(js['joints']) == names


def test_pose_array_and_joint_state():
    gs = [PlannedGrasp(np.array([i, 0.0, 0.0]), np.array([0, 0, 0, 2.0]), np.zeros(2), np.zeros(2)) for i in range(3)]
    pa = ma.to_pose_array(gs, Header(frame_id='f'))
    assert pa.header.frame_id == 'f' and [p.position.x for p in pa.poses] == [0, 1, 2]
    assert pa.poses[0].orientation.w == 1.0
    with pytest.raises(ValueError):
        ma.to_joint_state(['a'], [1.0, 2.0])
    with pytest.raises(ValueError):
        ma.to_pose([0, 0, 0], [0, 0, 0, 0])
    with pytest.raises(ValueError):
        ma.to_pose([0, 0, 0], [np.nan, 0, 0, 1])


def test_score_colours_best_green_worst_red():
    t = ma.normalised_scores([0.1, 0.5, 0.3])
    np.testing.assert_allclose(t, [0.0, 1.0, 0.5])
    assert ma.normalised_scores([2.0, 2.0]).tolist() == [1.0, 1.0]
    best, worst = ma.score_colour(1.0), ma.score_colour(0.0)
    assert best.g == 1.0 and best.r == 0.0 and worst.r == 1.0 and worst.g == 0.0


URDF_BOXES = """<robot name="two_box">
  <link name="base"><visual><geometry><box size="0.1 0.2 0.3"/></geometry></visual></link>
  <link name="f1"><visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.01" length="0.1"/></geometry>
  </visual></link>
  <link name="f2"><visual><geometry><sphere radius="0.02"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="f1"/><origin xyz="0 0 0.15"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="f1"/><child link="f2"/><origin xyz="0 0 0.1"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="1.5" effort="1" velocity="1"/></joint>
</robot>"""


class _UrdfHand:
    """Only what to_marker_array reads (a Hand's urdf.model and kinematics), from a tiny three-link URDF."""

    def __init__(self):
        from types import SimpleNamespace

        from unimorph_grasp_ros.morphology.kinematics import HandKinematics
        from unimorph_grasp_ros.morphology.tree import HandTree
        from unimorph_grasp_ros.morphology.urdf_loader import load_urdf

        urdf = load_urdf(URDF_BOXES)
        self.urdf = SimpleNamespace(model=urdf.model)
        self.kinematics = HandKinematics(urdf.xml, HandTree(urdf.model))


def test_markers_place_link_shapes_at_each_grasp():
    hand = _UrdfHand()
    g0 = PlannedGrasp(np.array([1.0, 2.0, 3.0]), np.array([0, 0, 0, 1.0]), np.zeros(2), np.zeros(2), score=0.2)
    # 90 deg about z, second joint bent
    g1 = PlannedGrasp(np.array([0.0, 0.0, 1.0]), np.array([0, 0, math.sin(math.pi / 4), math.cos(math.pi / 4)]),
                      np.array([0.0, 0.5]), np.zeros(2), score=0.9)
    ma_ = ma.to_marker_array(hand, [g0, g1], Header(frame_id='world'))
    first, rest = ma_.markers[0], ma_.markers[1:]
    assert first.action == Marker.DELETEALL
    assert len(rest) == 6 and len({(m.ns, m.id) for m in rest}) == 6
    assert all(m.header.frame_id == 'world' for m in rest)
    box0 = rest[0]
    assert box0.type == Marker.CUBE and (box0.scale.x, box0.scale.y, box0.scale.z) == (0.1, 0.2, 0.3)
    assert (box0.pose.position.x, box0.pose.position.y, box0.pose.position.z) == pytest.approx((1, 2, 3))
    cyl0 = rest[1]
    assert cyl0.type == Marker.CYLINDER and cyl0.pose.position.z == pytest.approx(3 + 0.15 + 0.05)
    sph1 = rest[5]  # grasp 1: f2 at base + R_z(90)(0, 0, 0.25)
    assert sph1.type == Marker.SPHERE and sph1.scale.x == pytest.approx(0.04)
    assert sph1.pose.position.z == pytest.approx(1.0 + 0.25)
    assert rest[3].color.g == 1.0 and rest[0].color.r == 1.0  # best (g1) green, worst red
    empty = ma.to_marker_array(hand, [], Header(frame_id='world'))
    assert [m.action for m in empty.markers] == [Marker.DELETEALL]


# -- status -----------------------------------------------------------------------------------------------------

def test_status_names_cover_every_code_of_the_interfaces():
    from unimorph_grasp_interfaces.action import PlanGrasps

    assert ma.status_name(R.BUSY) == 'BUSY' and ma.STATUS_CODES['TIMEOUT'] == R.TIMEOUT
    res = PlanGrasps.Result
    codes = {n: getattr(res, n) for n in dir(res) if n.isupper() and isinstance(getattr(res, n), int)}
    assert ma.STATUS_CODES == codes
    assert ma.status_name(42) == 'UNKNOWN(42)'
