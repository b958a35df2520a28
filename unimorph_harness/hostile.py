"""Hostile inputs for the node's three boundaries (PointCloud2 messages, requests, URDFs): hypothesis strategies that
draw JSON-able specs, and deterministic builders that turn a spec into the message, request or URDF text.

Specs instead of messages: the library fuzz tests build the message in-process, the over-the-wire fuzz sends the
spec to a client process (`python -m unimorph_harness.load_tools fuzz-client`) that builds the very same message
and sends it over DDS, and the benchmark (benchmarks/fuzz.py) runs the same strategies for ten thousand cases.
"""

from __future__ import annotations

import math
import struct
from pathlib import Path

import numpy as np
from hypothesis import strategies as st
from lxml import etree

# -- PointCloud2 ------------------------------------------------------------------------------------------------------

DATATYPES = list(range(1, 9))  # INT8 .. FLOAT64
SIZES = {1: 1, 2: 1, 3: 2, 4: 2, 5: 4, 6: 4, 7: 4, 8: 8}
CODES = {1: 'i1', 2: 'u1', 3: 'i2', 4: 'u2', 5: 'i4', 6: 'u4', 7: 'f4', 8: 'f8'}
PATTERNS = ('object', 'identical', 'far', 'tiny', 'huge', 'nan_mix', 'line', 'plane', 'few', 'random_bytes')
CORRUPTIONS = ('none', 'width_lies', 'height_lies', 'truncated', 'extended', 'row_step_short', 'point_step_short',
               'bad_datatype', 'no_z', 'count_zero', 'count_two', 'duplicate_x', 'overlap', 'claims_5m')
MAX_DATA = 4 * 1024 * 1024  # bytes a drawn cloud may carry (the explicit 5 M point case is built separately)


@st.composite
def cloud_specs(draw) -> dict:
    """A layout (xyz of one datatype, extra fields, padding, byte order, organised or not), points of a pattern,
    and one corruption of the message's bookkeeping."""
    xyz_type = draw(st.sampled_from(DATATYPES) | st.sampled_from([7, 8]))  # float coordinates: ~half
    extra = draw(st.lists(st.tuples(st.sampled_from(['rgb', 'intensity', 'normal_x', 'ring', '', 'x\u00e9']),
                                    st.sampled_from(DATATYPES), st.integers(1, 3)), max_size=3))
    return {
        'xyz_type': xyz_type, 'extra': extra, 'pad': draw(st.integers(0, 16)), 'row_pad': draw(st.integers(0, 32)),
        'bigendian': draw(st.booleans()), 'height': draw(st.sampled_from([1, 1, 1, 2, 3])),
        'n': draw(st.sampled_from([0, 1, 3, 16, 31, 32, 33, 100, 1000, 5000]) | st.sampled_from([200, 1000, 3000])),
        'pattern': draw(st.sampled_from(PATTERNS) | st.just('object')),  # a plausible object: ~half
        'corruption': draw(st.sampled_from(CORRUPTIONS) | st.just('none')),  # intact layouts: ~half
        'lie': draw(st.integers(-3, 2**32 - 1)), 'shuffle_fields': draw(st.booleans()),
        'seed': draw(st.integers(0, 2**31))}


def pattern_points(pattern: str, n: int, rng: np.random.Generator) -> np.ndarray:
    """(n, 3) points: a 6 cm blob, or the degenerate and out-of-range cases the issue names."""
    blob = rng.normal(size=(n, 3)) * 0.03 + np.array([0.4, -0.1, 0.6])
    if pattern == 'identical':
        return np.tile([[0.1, 0.2, 0.3]], (n, 1))
    if pattern == 'far':
        return blob + 1e6
    if pattern == 'tiny':
        return blob * 1e-9
    if pattern == 'huge':
        return blob * 1e6
    if pattern == 'nan_mix':
        out = blob.copy()
        out[rng.random(n) < 0.5, int(rng.integers(3))] = rng.choice([np.nan, np.inf, -np.inf])
        return out
    if pattern == 'line':
        return np.c_[np.linspace(0, 0.1, n), np.zeros(n), np.zeros(n)]
    if pattern == 'plane':
        return np.c_[rng.random((n, 2)) * 0.1, np.zeros(n)]
    if pattern == 'few':
        return blob[: min(n, 5)]
    return blob


def build_cloud(spec: dict):
    """The PointCloud2 a spec describes (deterministic: the same spec gives the same bytes)."""
    from sensor_msgs.msg import PointCloud2, PointField
    from std_msgs.msg import Header

    rng = np.random.default_rng(spec['seed'])
    fields, offset = [], 0
    entries = [('x', spec['xyz_type'], 1), ('y', spec['xyz_type'], 1), ('z', spec['xyz_type'], 1)]
    entries += [tuple(e) for e in spec['extra'] if e[0] not in ('x', 'y', 'z')]
    names = set()
    for name, dt, count in entries:
        if name in names:
            continue
        names.add(name)
        fields.append([name, offset, dt, count])
        offset += SIZES[dt] * count
    point_step = offset + spec['pad']
    if spec['shuffle_fields']:
        fields = [fields[i] for i in rng.permutation(len(fields))]
    h = spec['height']
    pts = pattern_points(spec['pattern'], spec['n'], rng)
    w = len(pts) // h
    pts = pts[: w * h]
    order = '>' if spec['bigendian'] else '<'
    dtype = np.dtype({'names': [f[0] for f in fields],
                      'formats': [np.dtype(order + CODES[f[2]]) if f[3] == 1 else
                                  np.dtype((np.dtype(order + CODES[f[2]]), (f[3],))) for f in fields],
                      'offsets': [f[1] for f in fields], 'itemsize': point_step})
    arr = np.zeros(len(pts), dtype=dtype)
    for i, c in enumerate('xyz'):
        info = np.iinfo(CODES[spec['xyz_type']]) if spec['xyz_type'] < 7 else None
        col = pts[:, i]
        if info is not None:  # integer coordinates: what the datatype can hold (NaN becomes 0)
            col = np.clip(np.nan_to_num(col), info.min, info.max)
        with np.errstate(all='ignore'):
            arr[c] = col
    row_step = w * point_step + spec['row_pad']
    rows = np.zeros((h, row_step), dtype=np.uint8)
    if w:
        rows[:, : w * point_step] = arr.view(np.uint8).reshape(h, w * point_step)
    data = rows.tobytes()
    if spec['pattern'] == 'random_bytes':
        data = rng.bytes(len(data))
    msg = PointCloud2(header=Header(frame_id='fuzz'))
    msg.height, msg.width, msg.point_step, msg.row_step = h, w, point_step, row_step
    msg.is_bigendian, msg.is_dense = spec['bigendian'], False
    corrupt, lie = spec['corruption'], spec['lie']
    u32 = lambda v: int(min(max(v, 0), 2**32 - 1))  # noqa: E731  message fields are uint32
    if corrupt == 'width_lies':
        msg.width = u32(lie)
    elif corrupt == 'height_lies':
        msg.height = u32(lie)
    elif corrupt == 'truncated':
        data = data[: max(0, len(data) - 1 - lie % max(len(data), 1))]
    elif corrupt == 'extended':
        data = data + rng.bytes(lie % 4096)
    elif corrupt == 'row_step_short':
        msg.row_step = u32(row_step - 1 - lie % max(row_step, 1))
    elif corrupt == 'point_step_short':
        msg.point_step = u32(point_step - 1 - lie % max(point_step, 1))
    elif corrupt == 'bad_datatype':
        fields[int(rng.integers(len(fields)))][2] = int(rng.choice([0, 9, 200, 255]))
    elif corrupt == 'no_z':
        fields = [f for f in fields if f[0] != 'z']
    elif corrupt == 'count_zero':
        next(f for f in fields if f[0] == 'x')[3] = 0
    elif corrupt == 'count_two':
        next(f for f in fields if f[0] == 'y')[3] = 2
    elif corrupt == 'duplicate_x':
        fields.append(list(next(f for f in fields if f[0] == 'x')))
    elif corrupt == 'overlap':
        next(f for f in fields if f[0] == 'z')[1] = 1
    elif corrupt == 'claims_5m':
        msg.width, msg.height = 5_000_000, 1
    msg.fields = [PointField(name=f[0], offset=u32(f[1]), datatype=int(f[2]) % 256, count=u32(f[3])) for f in fields]
    msg.data = data[:MAX_DATA]
    return msg


def five_million_points():
    """A real 5 M point cloud (xyz float32, 60 MB): decoded or refused, it must be answered in bounded time."""
    import msg_adapters as ma

    pts = np.random.default_rng(0).normal(size=(5_000_000, 3)).astype(np.float32) * 0.05
    return ma.xyz_to_pointcloud2(pts, frame_id='fuzz')


# -- requests ----------------------------------------------------------------------------------------------------------

U32 = st.one_of(st.sampled_from([0, 1, 2, 255, 256, 257, 8192, 8193, 2**31 - 1, 2**31, 2**32 - 1]),
                st.integers(0, 2**32 - 1))
TIMEOUTS = st.one_of(st.sampled_from([0.0, -0.0, 1e-300, 0.009, 0.01, 0.5, 2.0, 3600.0, 3600.1, 1e308, -1.0,
                                      math.inf, -math.inf, math.nan]),
                     st.floats(allow_nan=True, allow_infinity=True, width=64))
NAMES = st.one_of(st.sampled_from(['', 'optimization', 'diffusion', 'Optimization', 'optimization ', 'robust',
                                   'paper', '\u0000', 'x' * 10_000, '../../etc/passwd', '\u202eoptimization']),
                  st.text(max_size=40))


@st.composite
def request_specs(draw) -> dict:
    return {'num_grasps': draw(U32), 'num_samples': draw(U32), 'timeout': draw(TIMEOUTS), 'seed': draw(U32),
            'verify': draw(st.booleans()), 'planner': draw(NAMES), 'verifier_profile': draw(NAMES)}


def request_fields(spec: dict) -> dict:
    """A request spec as message field values (rclpy refuses '\\0' in strings: they travel as U+FFFD)."""
    return {k: v.replace('\u0000', '\ufffd') if isinstance(v, str) else v for k, v in spec.items()}


# -- URDFs -------------------------------------------------------------------------------------------------------------

HANDS = ('barrett_like', 'allegro_like', 'shadow_like')
OPS = ('drop_link', 'drop_joint', 'cycle', 'duplicate_name', 'limits', 'origin', 'axis', 'joint_type', 'unicode',
       'mesh', 'many_joints', 'mimic', 'truncate', 'entity', 'geometry', 'deep', 'attribute_garbage')
LIMIT_VALUES = ['0 0', '1 1', '1 -1', 'nan 1', '0 inf', '-1e30 1e30', '0 1e-12', 'a b']
NUMBERS = ['nan', 'inf', '-inf', '1e30', '1e-300', 'x', '', '1 2', '0 0 0 0']
MESHES = ('missing', 'garbage', 'huge_file', 'many_triangles', 'small', 'bad_scheme')


@st.composite
def urdf_specs(draw) -> dict:
    ops = draw(st.lists(st.tuples(st.sampled_from(OPS), st.integers(0, 10**6), st.integers(0, 10**6)), min_size=1,
                        max_size=3))
    return {'hand': draw(st.sampled_from(HANDS)), 'ops': ops}


def mesh_assets(folder: Path) -> dict[str, str]:
    """Mesh files the 'mesh' mutation points at (made once per folder): a valid small STL, a garbage file, a 65 MB
    sparse file (over the byte cap), a 600 k triangle binary STL (under the byte cap, over the triangle cap)."""
    folder.mkdir(parents=True, exist_ok=True)
    paths = {k: folder / f'{k}.stl' for k in ('small', 'garbage', 'huge_file', 'many_triangles')}
    if not paths['small'].is_file():
        _write_stl(paths['small'], _tetrahedra(4))
    if not paths['garbage'].is_file():
        paths['garbage'].write_bytes(b'solid nonsense\n' + bytes(range(256)) * 20)
    if not paths['huge_file'].is_file():
        with open(paths['huge_file'], 'wb') as f:
            f.truncate(65 * 1024 * 1024)
    if not paths['many_triangles'].is_file():
        _write_stl(paths['many_triangles'], _tetrahedra(150_000))
    out = {k: str(p) for k, p in paths.items()}
    out['missing'] = str(folder / 'no_such_mesh.stl')
    out['bad_scheme'] = 'http://example.invalid/hand.stl'
    return out


def _tetrahedra(n: int) -> np.ndarray:
    """(4n, 3, 3) triangles of n small tetrahedra in a row (a closed, valid mesh)."""
    base = np.array([[0, 0, 0], [0.01, 0, 0], [0, 0.01, 0], [0, 0, 0.01]], dtype=np.float32)
    faces = np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]])
    shift = np.zeros((n, 1, 3), dtype=np.float32)
    shift[:, 0, 0] = np.arange(n) * 1e-4
    verts = base[None] + shift  # (n, 4, 3)
    return verts[:, faces].reshape(-1, 3, 3)


def _write_stl(path: Path, tris: np.ndarray) -> None:
    rec = np.zeros(len(tris), dtype=[('n', '<f4', 3), ('v', '<f4', (3, 3)), ('a', '<u2')])
    rec['v'] = tris
    with open(path, 'wb') as f:
        f.write(b'\0' * 80 + struct.pack('<I', len(tris)))
        f.write(rec.tobytes())


def build_urdf(spec: dict, assets: dict[str, str]) -> str:
    """The mutated URDF text a spec describes (deterministic)."""
    from unimorph_grasp_ros.morphology import embedded_hands_dir

    text = (embedded_hands_dir() / f'{spec["hand"]}.urdf').read_text()
    root = etree.fromstring(text.encode())
    tail = ''  # text-level mutations applied after serialising
    for op, a, b in spec['ops']:
        links, joints = root.findall('link'), root.findall('joint')
        link, joint = links[a % len(links)], joints[a % len(joints)] if joints else None
        if op == 'drop_link':
            root.remove(link)
        elif op == 'drop_joint' and joint is not None:
            root.remove(joint)
        elif op == 'cycle' and joint is not None:
            joint.find('child').set('link', root.findall('link')[0].get('name'))  # child = the root link
        elif op == 'duplicate_name':
            other = (links + joints)[b % (len(links) + len(joints))]
            other.set('name', link.get('name') if other.tag == 'link' else joints[0].get('name'))
        elif op == 'limits' and joint is not None:
            lim = joint.find('limit')
            if lim is not None:
                lo, hi = LIMIT_VALUES[b % len(LIMIT_VALUES)].split()
                lim.set('lower', lo)
                lim.set('upper', hi)
        elif op == 'origin':
            origins = list(root.iter('origin'))
            if origins:
                o = origins[b % len(origins)]
                o.set('xyz' if a % 2 else 'rpy', ' '.join([NUMBERS[b % len(NUMBERS)]] + ['0', '0'])
                      if b % 3 else NUMBERS[b % len(NUMBERS)])
        elif op == 'axis' and joint is not None:
            ax = joint.find('axis')
            if ax is not None:
                ax.set('xyz', ['0 0 0', 'nan 0 1', '1e-300 0 0', '1', 'inf inf inf'][b % 5])
        elif op == 'joint_type' and joint is not None:
            joint.set('type', ['floating', 'planar', 'fixed', 'continuous', 'prismatic', 'weld', ''][b % 7])
        elif op == 'unicode':
            name = ['\u00e4\u2713\u202e', '\u6307', '\U0001f590', ' ', 'a' * 5000][b % 5] + link.get('name')
            old = link.get('name')
            link.set('name', name)
            if b % 2:  # consistently renamed (valid) or not (dangling references)
                for j in root.iter('parent', 'child'):
                    if j.get('link') == old:
                        j.set('link', name)
        elif op == 'mesh':
            geoms = list(root.iter('geometry'))
            if geoms:
                g = geoms[b % len(geoms)]
                for c in list(g):
                    g.remove(c)
                etree.SubElement(g, 'mesh', filename=assets[MESHES[a % len(MESHES)]])
        elif op == 'many_joints':
            palm = links[0].get('name')
            for k in range(200 + b % 50):
                etree.SubElement(root, 'link', name=f'extra_{k}')
                j = etree.SubElement(root, 'joint', name=f'extra_j{k}', type='revolute')
                etree.SubElement(j, 'parent', link=palm if k % 2 == 0 else f'extra_{k - 1}')
                etree.SubElement(j, 'child', link=f'extra_{k}')
                etree.SubElement(j, 'origin', xyz=f'{0.001 * k} 0 0', rpy='0 0 0')
                etree.SubElement(j, 'axis', xyz='0 0 1')
                etree.SubElement(j, 'limit', lower='0', upper='1', effort='1', velocity='1')
        elif op == 'mimic' and joint is not None:
            target = ['no_such_joint', joint.get('name'), joints[b % len(joints)].get('name')][b % 3]
            m = joint.find('mimic') if joint.find('mimic') is not None else etree.SubElement(joint, 'mimic')
            m.set('joint', target)
            m.set('multiplier', ['1', 'nan', '0', '-1e30'][a % 4])
        elif op == 'geometry':
            for el in root.iter('box', 'cylinder', 'sphere'):
                if el.tag == 'box':
                    el.set('size', ['0 0 0', '-1 1 1', 'nan 1 1', '1e6 1e6 1e6', '1 1'][b % 5])
                else:
                    el.set('radius', ['0', '-0.1', 'nan', '1e6'][b % 4])
                break
        elif op == 'attribute_garbage':
            els = list(root.iter())
            el = els[b % len(els)]
            if el.attrib:
                key = sorted(el.attrib)[a % len(el.attrib)]
                el.set(key, ['', '"', '&amp;', 'x' * 100_000, '-0', '1e999'][a % 6])
        elif op == 'truncate':
            tail = f'truncate:{b}'
        elif op == 'entity':
            tail = ['entity_bomb', 'external_entity', 'doctype'][b % 3]
        elif op == 'deep':
            el = root
            for _ in range(300 + b % 10_000):
                el = etree.SubElement(el, 'nest')
    out = etree.tostring(root, encoding='unicode')
    if tail.startswith('truncate:'):
        out = out[: int(tail.split(':')[1]) % max(len(out), 1)]
    elif tail == 'entity_bomb':
        ents = '<!ENTITY a0 "aaaaaaaaaa">' + ''.join(f'<!ENTITY a{i} "{f"&a{i - 1};" * 10}">'
                                                       for i in range(1, 12))
        out = f'<?xml version="1.0"?><!DOCTYPE robot [{ents}]>' + out.replace('name="', 'name="&a11;', 1)
    elif tail == 'external_entity':
        out = ('<?xml version="1.0"?><!DOCTYPE robot [<!ENTITY x SYSTEM "file:///etc/hostname">]>'
               + out.replace('name="', 'name="&x;', 1))
    elif tail == 'doctype':
        out = '<?xml version="1.0"?><!DOCTYPE robot SYSTEM "http://example.invalid/urdf.dtd">' + out
    return out


# -- properties (what every case must satisfy; the tests and benchmarks/fuzz.py run them) --------------------------

def check_cloud(spec: dict, build_shape: bool = True) -> str:
    """Decode + preprocess (+ the verifier's collision shape) a hostile cloud: each ends in a result or in the
    node's own errors (INVALID_CLOUD; a clear ValueError for a cloud without volume), nothing else.
    Returns the outcome's name."""
    import msg_adapters as ma
    from msg_adapters.pointcloud2 import CloudFormatError
    from unimorph_grasp_ros.clouds.preprocess import CloudConfig, InvalidCloudError, preprocess

    msg = build_cloud(spec)
    try:
        xyz = ma.pointcloud2_to_xyz(msg)
    except CloudFormatError:
        return 'format'
    assert xyz.dtype == np.float64 and xyz.ndim == 2 and xyz.shape[1] == 3 and np.isfinite(xyz).all()
    try:
        pts = preprocess(xyz, CloudConfig(voxel_size=0.002 if spec['seed'] % 2 else 0.0, max_points=512),
                         seed=spec['seed']).points
    except InvalidCloudError:
        return 'invalid'
    assert np.isfinite(pts).all() and 32 <= len(pts) <= 512
    if not build_shape:
        return 'ok'
    from unimorph_grasp_ros.grasp_service.context import make_object as _make_object
    try:
        _make_object(pts)
    except ValueError as exc:
        assert 'no collision shape for the verifier' in str(exc), exc
        return 'no_shape'
    return 'ok'


def check_urdf(spec: dict, assets: dict[str, str]) -> str:
    """Load a mutated URDF as the node does: a hand whose numbers are all finite, or a HandModelError (the node's
    clear rejection) and nothing else. Returns 'loaded' or the error's type name."""
    from unimorph_grasp_ros.grasp_service.hands import HandOptions, load_entry
    from unimorph_grasp_ros.morphology import HandModelError

    text = build_urdf(spec, assets)
    try:
        entry = load_entry(text, HandOptions())
    except HandModelError as exc:
        assert str(exc), 'an error without a message'
        assert 'hostname' not in str(exc) or '/etc/hostname' in str(exc)  # no external entity was read
        return type(exc).__name__
    hand = entry.hand
    assert np.isfinite(hand.lower).all() and np.isfinite(hand.upper).all() and (hand.lower <= hand.upper).all()
    assert np.isfinite(hand.surface.points).all() and np.isfinite(hand.surface.normals).all()
    return 'loaded'


# -- the request property, with stand-ins for planner and verifier (they isolate the request rules and the loop) ---

class InstantPlanner:
    """num_samples candidates at once, each a zero pose of the hand."""

    def __init__(self, joints: int):
        self.joints = joints

    def propose(self, hand, cloud, num_samples, seed, deadline=None):
        from unimorph_grasp_ros.planning import PlannedGrasp

        return [PlannedGrasp(np.zeros(3), np.array([0, 0, 0, 1.0]), np.zeros(self.joints), np.zeros(self.joints),
                             score=-float(i)) for i in range(num_samples)]


class _Verdict:
    def __init__(self, index: int, success: bool, checked: bool = True):
        self.index, self.success, self.checked = index, success, checked
        self.displacement, self.quality = 0.001, 0.5


class InstantVerifier:
    """Every other candidate passes, at once."""

    class config:  # noqa: N801  (the attributes the core reads)
        profile = 'robust'
        grasp_duration = 1.0

    def __init__(self, joints: int):
        self.joints = joints

    def verify(self, candidates, stop_after=None, deadline=None, on_result=None):
        out, passed = [], 0
        for i in range(len(candidates)):
            if stop_after is not None and passed >= stop_after:
                out.append(_Verdict(i, False, checked=False))
                continue
            v = _Verdict(i, i % 2 == 0)
            passed += v.success
            out.append(v)
            if on_result:
                on_result(v)
        return out

    def commanded_postures(self, candidates):
        return np.zeros((len(candidates), self.joints)), np.zeros((len(candidates), self.joints))

    def set_object(self, obj):
        pass

    def close(self):
        pass


def instant_service():
    """A GraspService on barrett_like with the stand-in planner and verifier."""
    from unimorph_grasp_ros.grasp_service import GraspService, HandOptions
    from unimorph_grasp_ros.grasp_service.hands import load_entry
    from unimorph_grasp_ros.morphology import embedded_hands_dir

    text = (embedded_hands_dir() / 'barrett_like.urdf').read_text()
    joints = len(load_entry(text, HandOptions()).hand.joint_names)
    svc = GraspService(lambda name: InstantPlanner(joints), lambda hand, profile, workers: InstantVerifier(joints))
    assert svc.set_description(text, HandOptions()).loaded
    return svc


def request_is_invalid(spec: dict) -> bool:
    """What the node must answer INVALID_REQUEST: a non-finite or negative timeout, an unknown planner or profile."""
    from unimorph_grasp_ros.grasp_service.core import verifier_profiles
    from unimorph_grasp_ros.planning import available_planners

    fields = request_fields(spec)
    t = spec['timeout']
    return (not math.isfinite(t) or t < 0 or (fields['planner'] or 'optimization') not in available_planners()
            or (fields['verifier_profile'] or 'robust') not in verifier_profiles())


def check_request(service, spec: dict) -> str:
    """One extreme request through the grasp service: INVALID_REQUEST exactly when it is invalid, else SUCCESS
    or TIMEOUT with at most 256 grasps. Returns the status name."""
    from unimorph_grasp_ros.clouds.preprocess import CloudConfig
    from unimorph_grasp_ros.grasp_service import GraspRequest, Settings, Status

    cloud = np.random.default_rng(0).normal(size=(256, 3)) * 0.03
    job = service.begin()
    with job:
        out = service.plan(job, GraspRequest(cloud=cloud, **request_fields(spec)),
                           Settings(cloud=CloudConfig(voxel_size=0.0)))
    if request_is_invalid(spec):
        assert out.status == Status.INVALID_REQUEST and out.message.startswith('invalid request: '), out.message
    else:
        assert out.status in (Status.SUCCESS, Status.TIMEOUT), out.message
        assert len(out.grasps) <= 256
    return out.status.name


# -- over the wire: the client process and the properties of its answers -------------------------------------------

WIRE_NODE = {'verifier.workers': 2, 'timeout': 3.0, 'num_samples': 4, 'num_grasps': 1, 'max_points': 1024}
SLACK = 2.0  # s: every answer within its deadline + SLACK
WAIT_LIMIT = 4.0  # s: requests with a longer deadline go as goals and are cancelled after CANCEL_AFTER
CANCEL_AFTER = 1.0
HAND_ERRORS = ('MalformedURDFError', 'MeshNotFoundError', 'MeshTooLargeError', 'UnsupportedHandError')


def fuzz_client(log_dir: Path):
    """The fuzz client process (unimorph_harness.load_tools fuzz-client), speaking ClientProc's JSON-lines
    protocol."""
    import queue
    import sys

    from unimorph_harness.node_harness import ClientProc, Proc

    class FuzzClientProc(ClientProc):
        def __init__(self):
            Proc.__init__(self, [sys.executable, '-m', 'unimorph_harness.load_tools', 'fuzz-client'], log_dir,
                          'fuzz_client', stdin=True)
            self._out.close()
            self.p.stdout = None
            self._lines = queue.Queue()
            self._reader = None
    return FuzzClientProc()


def _answered(out: dict, deadline: float) -> float:
    """The answer came in time and is not an internal failure; returns the time over the deadline (s)."""
    assert 'error' not in out and not out.get('lost'), out
    assert out['latency'] <= deadline + SLACK, f'{out["latency"]:.2f} s > {deadline} + {SLACK} s: {out}'
    if out['status'] == 7:
        assert not out['message'].startswith('planning failed'), out['message']
    return out['latency'] - deadline


def check_wire_cloud(client, spec) -> tuple[int, float]:
    """(status, seconds over the deadline) of a hostile cloud in a 2 s request."""
    out = client.send('cloud', spec=spec, wait=30)
    over = _answered(out, 2.0)
    assert out['status'] in (0, 3, 5, 7), out
    return out['status'], over


def effective_timeout(t: float, default: float = WIRE_NODE['timeout']) -> float | None:
    """The deadline the node gives a request with `timeout` (None: invalid, answered at once)."""
    if not math.isfinite(t) or t < 0:
        return None
    return min(max(t or default, 0.01), 3600.0)


def check_wire_request(client, spec) -> tuple[int, float]:
    """(status, seconds over the deadline, or after the cancel) of an extreme request."""
    eff = effective_timeout(spec['timeout'])
    if eff is not None and eff > WAIT_LIMIT:
        out = client.send('request', request=spec, via='action', cancel_after=CANCEL_AFTER, wait=60)
        assert 'error' not in out and not out.get('lost'), out
        if out['status'] == 7:
            assert not out['message'].startswith('planning failed'), out['message']
        if out.get('after_cancel') is None:  # answered before the cancel: within the cancel time then
            assert out['latency'] <= CANCEL_AFTER + SLACK, out
            return out['status'], 0.0
        assert out['after_cancel'] <= SLACK, out
        return out['status'], out['after_cancel']
    out = client.send('request', request=spec, via='service', wait=60)
    over = _answered(out, eff or 0.0)
    assert out['status'] in (0, 5, 7, 8), out
    assert (out['status'] == 8) == request_is_invalid(spec), out
    return out['status'], over


def check_wire_urdf(client, spec, assets) -> tuple[str, float]:
    """(outcome, seconds) of a mutated URDF published on robot_description: a hand status within 10 s."""
    out = client.send('urdf', text=build_urdf(spec, assets), wait=30)
    assert 'state' in out and not out.get('lost'), out  # (a rejection's reason is in out['error'])
    assert out['latency'] <= 10.0, out
    assert out['state'] == 0 or out['error_type'] in HAND_ERRORS, out
    return ('loaded' if out['state'] == 0 else out['error_type']), out['latency']
