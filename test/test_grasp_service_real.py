"""The grasp service core with the real optimization planner and the real pybullet verifier (no DDS): anytime
rounds, timeouts, cancel, a URDF update during a request, hands inside a full robot description."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings, Status
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.morphology.hand_builder import rpy_matrix
from unimorph_grasp_ros.planning import make_planner
from unimorph_harness.arm_description import ARM_JOINTS, FLANGE_TO_HAND_RPY, FLANGE_TO_HAND_XYZ, arm_with_hand

pytestmark = [pytest.mark.integration, pytest.mark.timeout(600)]
OBJECT_CENTER = np.array([0.42, -0.07, 0.55])
SETTINGS = Settings(verifier_workers=2, cloud=CloudConfig(voxel_size=0.0), timeout=120.0)


@pytest.fixture(scope='module')
def cloud() -> np.ndarray:
    from unimorph_grasp_ros.synthesis.catalog import sample_cloud, scaled_mesh

    pts, _ = sample_cloud(scaled_mesh('pb_duck', 0.08), 2048, seed=0)
    return pts.astype(np.float64) + OBJECT_CENTER


@pytest.fixture(scope='module')
def service():
    svc = GraspService(make_planner)
    st = svc.set_description(_text('barrett_like'), HandOptions(), warm=('robust', 2))
    assert st.loaded, st.error
    yield svc
    svc.close()
    assert svc.verifiers.live == 0


def _text(hand: str) -> str:
    return (embedded_hands_dir() / f'{hand}.urdf').read_text()


def _plan(svc: GraspService, feedback=None, settings: Settings = SETTINGS, **request):
    job = svc.begin()
    assert job is not None
    with job:
        return svc.plan(job, GraspRequest(**request), settings, feedback)


def test_rounds_fill_what_a_short_first_round_left(service, cloud):
    """Two candidates per round cannot give three grasps in one round: the search goes on with new seeds."""
    seen = []
    out = _plan(service, seen.append, cloud=cloud, num_grasps=3, num_samples=2, seed=5)
    assert out.status == Status.SUCCESS, out.message
    assert len(out.grasps) == 3 and all(e.grasp.verified for e in out.grasps)
    assert out.rounds >= 2 and out.num_candidates == 2 * out.rounds
    second = next(f for f in seen if f.stage == 'proposing' and f.round == 2)
    assert second.num_verified < 3  # what the first round left short
    assert [f.elapsed for f in seen] == sorted(f.elapsed for f in seen)
    assert f'in {out.rounds} rounds' in out.message


def test_each_request_adds_its_verified_candidates_to_the_hands_pass_counts(service, cloud):
    """What sizes the next request's first part (anytime.first_part_size) is this hand's record so far."""
    before = service.pass_counts('optimization', 'robust')
    out = _plan(service, cloud=cloud, num_grasps=2, num_samples=32, seed=9, planner='optimization')
    assert out.status == Status.SUCCESS, out.message
    assert service.pass_counts('optimization', 'robust') == (before[0] + out.num_checked,
                                                             before[1] + out.num_verified)
    assert out.num_verified >= 2 and out.num_checked >= out.num_verified
    assert service.pass_counts('optimization', 'paper') == (0, 0)


def test_a_tiny_timeout_returns_timeout_at_once(service, cloud):
    out = _plan(service, cloud=cloud, num_grasps=3, num_samples=8, timeout=0.05)
    assert out.status == Status.TIMEOUT and out.grasps == [] and out.message.startswith('timeout: 0 of 3')
    assert out.time_total < 2.0


def test_a_timeout_returns_the_verified_part(service, cloud):
    # 256 robust grasps in 8 s would take 30+ passing checks a second: several times what any 2-core machine does
    # (a pass costs 0.4-1 s of CPU, docs/node.md), so the deadline ends the search whatever the load
    out = _plan(service, cloud=cloud, num_grasps=256, num_samples=8, timeout=8.0)
    assert out.status == Status.TIMEOUT, out.message
    assert len(out.grasps) < 256 and all(e.grasp.verified for e in out.grasps)
    assert out.time_total < 8.0 + 10.0  # the search stops at its next deadline check, a part's verification at most


@pytest.mark.parametrize('stage', ['proposing', 'verifying'])
def test_cancel_returns_promptly_with_what_was_verified(service, cloud, stage):
    job = service.begin()
    cancelled_at: list[float] = []

    def feedback(f):
        if f.stage == stage and not cancelled_at and (stage == 'proposing' or f.num_checked >= 1):
            threading.Timer(0.3, lambda: (cancelled_at.append(time.monotonic()), job.cancel())).start()
            cancelled_at.append(-1.0)  # armed
    with job:
        out = service.plan(job, GraspRequest(cloud=cloud, num_grasps=60, num_samples=16, seed=9), SETTINGS, feedback)
    done = time.monotonic()
    assert out.status == Status.CANCELED, out.message
    assert all(e.grasp.verified for e in out.grasps) and out.message.startswith('canceled:')
    assert done - cancelled_at[1] < 3.0, f'{done - cancelled_at[1]:.2f} s from cancel to result'
    print(f'cancel during {stage}: result {done - cancelled_at[1]:.2f} s after the cancel')


def test_a_urdf_update_during_a_request_does_not_close_its_verifier(service, cloud):
    """The description changes while the request verifies: the request finishes on its verifier; the old hand's
    verifier is closed only afterwards."""
    switched = threading.Event()

    def feedback(f):
        if f.stage == 'verifying' and not switched.is_set():
            switched.set()
            threading.Thread(target=service.set_description, args=(_text('allegro_like'), HandOptions())).start()
    out = _plan(service, feedback, cloud=cloud, num_grasps=2, num_samples=8, seed=3)
    assert switched.is_set()
    assert out.status in (Status.SUCCESS, Status.TIMEOUT), out.message  # not FAILED: the verifier stayed open
    assert out.entry.hand.name == 'barrett_like' and all(e.grasp.verified for e in out.grasps)
    end = time.monotonic() + 60
    while service.entry.hand.name != 'allegro_like' and time.monotonic() < end:
        time.sleep(0.1)
    assert service.entry.hand.name == 'allegro_like'
    assert service.verifiers.live <= 1  # barrett's verifier went when the request gave it back
    assert service.set_description(_text('barrett_like'), HandOptions()).loaded


def _wrist(e) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = Rotation.from_quat(e.grasp.quaternion).as_matrix(), e.grasp.position
    return T


def test_a_full_description_with_hand_root_link(service, cloud):
    """An arm of 6 joints with the Barrett-like hand under its flange: no arm joint anywhere, the flange's pose."""
    st = service.set_description(arm_with_hand('barrett_like'), HandOptions(hand_root_link='palm', pose_link='flange'))
    assert st.loaded, st.error
    assert st.entry.ignored_joints == ARM_JOINTS and st.entry.root_link == 'palm'
    out = _plan(service, cloud=cloud, num_grasps=1, num_samples=8, seed=3)
    assert out.status == Status.SUCCESS, out.message
    T_flange_hand = np.eye(4)
    T_flange_hand[:3, :3], T_flange_hand[:3, 3] = rpy_matrix(FLANGE_TO_HAND_RPY), FLANGE_TO_HAND_XYZ
    for e in out.grasps:
        assert not set(e.posture_names) & set(ARM_JOINTS)
        assert not set(out.entry.hand.joint_names) & set(ARM_JOINTS)
        flange = _wrist(e) @ np.linalg.inv(T_flange_hand)
        assert np.allclose(e.pose_position, flange[:3, 3], atol=1e-9) and e.pose_link == 'flange'
        R = Rotation.from_quat(e.pose_quaternion).as_matrix()
        assert np.allclose(R, flange[:3, :3], atol=1e-9)
    # without hand_root_link the same description is refused with the candidates, and the hand stays
    bad = service.set_description(arm_with_hand('barrett_like'), HandOptions())
    assert not bad.loaded and 'hand_root_link' in bad.error and "'palm'" in bad.error
    assert bad.entry is not None and bad.entry.root_link == 'palm'
    assert service.set_description(_text('barrett_like'), HandOptions()).loaded


def test_pose_link_inside_the_hand_follows_its_joints(service, cloud):
    """pose_link = a finger link: its pose is FK at the grasp's joints (float64), from the returned wrist pose."""
    from unimorph_grasp_ros.morphology.kinematics import HandKinematics

    st = service.set_description(_text('barrett_like'), HandOptions(pose_link='f1_distal'))
    assert st.loaded, st.error
    out = _plan(service, cloud=cloud, num_grasps=2, num_samples=4, seed=3, verify=False)
    assert out.status == Status.SUCCESS, out.message
    hand = out.entry.hand
    import torch
    kin = HandKinematics(hand.xml, hand.tree, dtype=torch.float64)
    for e in out.grasps:
        rel = kin.forward(torch.as_tensor(e.grasp.joints[None]))[0, kin.link_index('f1_distal')].numpy()
        T = _wrist(e) @ rel
        assert np.allclose(e.pose_position, T[:3, 3], atol=1e-9)
        assert e.posture_names == hand.dof_names
    assert service.set_description(_text('barrett_like'), HandOptions()).loaded


def test_auto_plans_with_the_real_planners_and_learns_from_the_verdicts(service, cloud):
    """'auto' gives parts to the optimizer and the diffusion model; their verdicts land in the hand's records."""
    from unimorph_grasp_ros.grasp_service.choice import AUTO

    before = service.planner(AUTO).records(service.entry.hand)  # earlier tests ran 'auto' too: the default
    out = _plan(service, cloud=cloud, num_grasps=3, num_samples=32, seed=21, planner=AUTO)
    assert out.status == Status.SUCCESS, out.message
    assert len(out.grasps) == 3 and all(e.grasp.verified for e in out.grasps)
    after = service.planner(AUTO).records(service.entry.hand)
    assert set(after) == {'diffusion', 'optimization'}
    checked = {n: after[n].passed + after[n].failed - before[n].passed - before[n].failed for n in after}
    assert sum(checked.values()) == out.num_checked
    assert sum(after[n].passed - before[n].passed for n in after) == out.num_verified
    assert '(auto: ' in out.message
    assert service.planner(AUTO).planners['optimization'] is service.planner('optimization')  # one of each


def test_the_service_puts_the_optimizer_first_in_auto(service):
    from unimorph_grasp_ros.grasp_service.choice import AUTO, PREFERRED

    assert next(iter(service.planner(AUTO).planners)) == PREFERRED == 'optimization'
