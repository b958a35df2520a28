"""Hostile input at the library boundary, fuzzed with hypothesis (fixed seed, bounded examples; benchmarks/fuzz.py
is the large run): PointCloud2 messages of random layouts and lying sizes through decoding, preprocessing and the
verifier's collision shape; mutated URDFs (missing links, cycles, zero or inverted limits, NaN origins, 200 joints,
huge meshes, unicode names, entity tricks) through the node's hand loading; extreme requests through the grasp
service. Every case ends in a result or one of the node's own errors, within a bounded time, and nothing else."""

from __future__ import annotations

import time

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.grasp_service import HandOptions
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_harness import hostile

pytestmark = [pytest.mark.integration, pytest.mark.timeout(600)]
FUZZ = settings(max_examples=150, derandomize=True, database=None, deadline=None,
                suppress_health_check=list(HealthCheck))
CASE_S = 5.0  # per-case bound at the library boundary (measured: < 1 s apart from first imports)


@pytest.fixture(scope='module')
def assets(tmp_path_factory):
    return hostile.mesh_assets(tmp_path_factory.mktemp('meshes'))


def _timed(fn, *args):
    t0 = time.monotonic()
    out = fn(*args)
    dt = time.monotonic() - t0
    assert dt < CASE_S, f'{dt:.1f} s for one case'
    return out


@FUZZ
@given(hostile.cloud_specs())
def test_hostile_clouds_decode_or_are_refused(spec):
    assert _timed(hostile.check_cloud, spec) in ('ok', 'format', 'invalid', 'no_shape')


def test_five_million_points_are_refused_before_decoding():
    import msg_adapters as ma
    from msg_adapters.pointcloud2 import CloudFormatError

    msg = hostile.five_million_points()
    t0 = time.monotonic()
    with pytest.raises(CloudFormatError, match='cloud has 5000000 points .* at most 4194304'):
        ma.pointcloud2_to_xyz(msg)
    assert time.monotonic() - t0 < 0.1


def test_a_cloud_at_the_point_cap_is_decoded_and_preprocessed_in_bounded_time():
    import msg_adapters as ma
    from msg_adapters.pointcloud2 import MAX_POINTS
    from unimorph_grasp_ros.clouds.preprocess import preprocess

    pts = np.random.default_rng(1).normal(size=(MAX_POINTS, 3)).astype(np.float32) * 0.05
    t0 = time.monotonic()
    xyz = ma.pointcloud2_to_xyz(ma.xyz_to_pointcloud2(pts))
    out = preprocess(xyz, CloudConfig(voxel_size=0.002, max_points=2048))
    assert len(out.points) == 2048 and time.monotonic() - t0 < 20.0


@pytest.mark.parametrize('pattern, why', [('identical', 'spans 0 m'), ('far', 'coordinates reach'),
                                          ('tiny', 'spans'), ('huge', 'coordinates reach')])
def test_implausible_clouds_say_why(pattern, why):
    from unimorph_grasp_ros.clouds.preprocess import InvalidCloudError, preprocess

    pts = hostile.pattern_points(pattern, 500, np.random.default_rng(0))
    with pytest.raises(InvalidCloudError, match=why):
        preprocess(pts, CloudConfig())


def test_farthest_point_sampling_is_bounded_for_large_budgets():
    from unimorph_grasp_ros.clouds.preprocess import FPS_MAX_POINTS, preprocess

    pts = np.random.default_rng(2).normal(size=(400_000, 3)) * 0.05
    t0 = time.monotonic()
    out = preprocess(pts, CloudConfig(max_points=200_000))
    assert len(out.points) == 200_000 > FPS_MAX_POINTS and time.monotonic() - t0 < 10.0


@FUZZ
@given(spec=hostile.urdf_specs())
def test_mutated_urdfs_load_or_are_refused_with_a_hand_error(spec, assets):
    assert _timed(hostile.check_urdf, spec, assets)


@pytest.mark.parametrize('op, error', [
    ('many_joints', 'actuated joints; at most 64'), ('entity', 'XML'), ('cycle', 'tree|loop|two parent'),
])
def test_named_urdf_attacks_are_refused_clearly(op, error, assets):
    from unimorph_grasp_ros.grasp_service.hands import load_entry
    from unimorph_grasp_ros.morphology import HandModelError

    with pytest.raises(HandModelError, match=error):
        load_entry(hostile.build_urdf({'hand': 'barrett_like', 'ops': [(op, 1, 0)]}, assets), HandOptions())


def test_an_external_entity_is_not_read(assets):
    from unimorph_grasp_ros.grasp_service.hands import load_entry
    from unimorph_grasp_ros.morphology import HandModelError

    text = hostile.build_urdf({'hand': 'barrett_like', 'ops': [('entity', 0, 1)]}, assets)
    assert 'SYSTEM "file:///etc/hostname"' in text
    try:
        entry = load_entry(text, HandOptions())
    except HandModelError:
        return
    hostname = open('/etc/hostname').read().strip()
    assert hostname not in entry.hand.name


@pytest.mark.parametrize('mesh, error', [('huge_file', 'bytes; at most'), ('many_triangles', 'triangles; at most'),
                                         ('garbage', 'could not be read|holds no triangles'),
                                         ('missing', 'not found')])
def test_mesh_guards(mesh, error, assets):
    from unimorph_grasp_ros.grasp_service.hands import load_entry
    from unimorph_grasp_ros.morphology import HandModelError

    text = (embedded_hands_dir() / 'barrett_like.urdf').read_text().replace(
        '<box size="0.09 0.125 0.06"/>', f'<mesh filename="{assets[mesh]}"/>')
    with pytest.raises(HandModelError, match=error):
        load_entry(text, HandOptions())


def test_a_too_large_description_is_refused_before_parsing():
    from unimorph_grasp_ros.grasp_service.hands import load_entry
    from unimorph_grasp_ros.morphology import MalformedURDFError
    from unimorph_grasp_ros.morphology.urdf_loader import MAX_URDF_BYTES

    text = '<robot name="big">' + '<!--' + 'x' * MAX_URDF_BYTES + '-->' + '<link name="a"/></robot>'
    t0 = time.monotonic()
    with pytest.raises(MalformedURDFError, match='bytes; at most'):
        load_entry(text, HandOptions())
    assert time.monotonic() - t0 < 1.0


def test_a_loop_below_the_hand_root_of_a_full_description_is_refused():
    """A loop that the one-root check misses (the root reaches part of the tree, a loop hangs off nowhere) would
    make the subtree walk endless."""
    from unimorph_grasp_ros.morphology import MalformedURDFError
    from unimorph_grasp_ros.morphology.description import RobotDescription

    def j(n, p, c):
        return f'<joint name="{n}" type="fixed"><parent link="{p}"/><child link="{c}"/></joint>'
    text = ('<robot name="r"><link name="base"/><link name="a"/><link name="b"/>'
            + j('j1', 'base', 'a') + j('j2', 'a', 'b') + j('j3', 'b', 'a') + '</robot>')
    with pytest.raises(MalformedURDFError, match='two parent'):
        RobotDescription(text)
    text = '<robot name="r"><link name="base"/><link name="a"/><link name="b"/>' + j('j2', 'a', 'b') + \
        j('j3', 'b', 'a') + '</robot>'
    with pytest.raises(MalformedURDFError, match='loop|one tree'):
        RobotDescription(text)


# -- requests ----------------------------------------------------------------------------------------------------------

@pytest.fixture(scope='module')
def service():
    svc = hostile.instant_service()
    yield svc
    svc.close()


@FUZZ
@given(spec=hostile.request_specs())
def test_extreme_requests_get_a_status_in_bounded_time(service, spec):
    assert _timed(hostile.check_request, service, spec) in ('SUCCESS', 'TIMEOUT', 'INVALID_REQUEST')
