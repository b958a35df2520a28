"""Faults at the grasp service core, without DDS: a planner whose checkpoint is missing or corrupt is out of service
with its reason while the others serve; a huge round is proposed in bounded chunks with the deadline checked
between them; a cloud no collision shape can be built from fails with a message that says so. Stand-in planners
isolate the core's logic; the checkpoint loader and the collision shapes are the real ones."""

from __future__ import annotations

import time

import numpy as np
import pytest

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.deadline import Deadline
from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings, Status
from unimorph_grasp_ros.grasp_service.anytime import MAX_PROPOSAL_BATCH, search
from unimorph_grasp_ros.model.checkpoint import CheckpointError, load_model
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.planning import PlannedGrasp

pytestmark = pytest.mark.integration

SETTINGS = Settings(cloud=CloudConfig(voxel_size=0.0), timeout=10.0)


class CountingPlanner:
    """Returns `num_samples` fixed candidates and records each call."""

    def __init__(self, seconds: float = 0.0):
        self.calls: list[tuple[int, int]] = []
        self.seconds = seconds

    def propose(self, hand, cloud, num_samples, seed, deadline=None):
        self.calls.append((num_samples, seed))
        time.sleep(self.seconds)
        j = len(hand.joint_names) if hand is not None else 4
        return [PlannedGrasp(np.zeros(3), np.array([0, 0, 0, 1.0]), np.zeros(j), np.zeros(j), score=0.0)
                for _ in range(num_samples)]


def _cloud() -> np.ndarray:
    return np.random.default_rng(0).normal(size=(256, 3)) * 0.03


def _service(factory) -> GraspService:
    svc = GraspService(factory)
    st = svc.set_description((embedded_hands_dir() / 'barrett_like.urdf').read_text(), HandOptions())
    assert st.loaded, st.error
    return svc


def _plan(svc, **kw):
    job = svc.begin()
    with job:
        return svc.plan(job, GraspRequest(cloud=_cloud(), verify=False, **kw), SETTINGS)


def test_the_real_loader_names_missing_and_corrupt_checkpoints(tmp_path):
    with pytest.raises(FileNotFoundError, match='no diffusion checkpoint at .*optimization planner'):
        load_model(tmp_path / 'missing.pt')
    garbage = tmp_path / 'garbage.pt'
    garbage.write_bytes(np.random.default_rng(1).bytes(4096))
    with pytest.raises(CheckpointError, match='cannot read diffusion checkpoint'):
        load_model(garbage)


@pytest.mark.parametrize('broken', ['missing', 'garbage'])
def test_a_planner_without_its_checkpoint_is_unavailable_and_the_others_serve(tmp_path, broken):
    path = tmp_path / 'model.pt'
    if broken == 'garbage':
        path.write_bytes(b'not a torch file' * 64)
    good = CountingPlanner()

    def factory(name):
        if name == 'diffusion':
            return load_model(path)  # what the diffusion planner's constructor does first
        return good
    svc = _service(factory)
    assert 'checkpoint' in svc.planner_problem('diffusion')
    out = _plan(svc, planner='diffusion', num_grasps=1)
    assert out.status == Status.FAILED and out.message.startswith("planner 'diffusion' unavailable: ")
    assert str(path) in out.message and 'other planners: optimization' in out.message
    ok = _plan(svc, planner='optimization', num_grasps=1)
    assert ok.status == Status.SUCCESS, ok.message
    svc.close()


def test_other_planner_errors_are_not_taken_for_a_missing_checkpoint():
    def factory(name):
        raise RuntimeError('a bug')
    svc = _service(factory)
    with pytest.raises(RuntimeError, match='a bug'):
        svc.planner_problem('optimization')
    svc.close()


def _one_round(planner, num_samples: int, seed: int, deadline=None, part_size: int = 0):
    return search(planner, None, None, num_samples, num_samples, seed, deadline=deadline, max_rounds=1,
                  part_size=part_size)


def test_a_huge_round_is_proposed_in_bounded_chunks():
    planner = CountingPlanner()
    out = _one_round(planner, 1000, seed=7)
    assert len(out.grasps) == 1000 and out.rounds == 1
    assert [n for n, _ in planner.calls] == [256, 256, 256, 232] and MAX_PROPOSAL_BATCH == 256
    assert planner.calls[0][1] == 7 and len({s for _, s in planner.calls}) == 4
    small = CountingPlanner()
    _one_round(small, 64, seed=3)
    assert small.calls == [(64, 3)]  # a round of up to 256 is one call with the round's seed
    parts = CountingPlanner()
    _one_round(parts, 64, seed=3, part_size=16)
    assert [n for n, _ in parts.calls] == [16] * 4 and parts.calls[0][1] == 3  # parts: the same seeds as chunks
    big = CountingPlanner()
    _one_round(big, 1000, seed=3, part_size=10_000)
    assert [n for n, _ in big.calls] == [256, 256, 256, 232]  # parts never exceed the batch bound


def test_the_deadline_stops_between_chunks():
    planner = CountingPlanner(seconds=0.2)
    t0 = time.monotonic()
    out = _one_round(planner, 8192, seed=1, deadline=Deadline.after(0.3))
    assert len(planner.calls) == 2 and len(out.grasps) == 512 and time.monotonic() - t0 < 1.0


@pytest.mark.parametrize('points', [
    np.c_[np.linspace(0, 0.1, 300), np.zeros(300), np.zeros(300)],  # a line
    np.c_[np.random.default_rng(2).random((300, 2)) * 0.1, np.zeros(300)],  # a plane
])
def test_a_cloud_without_volume_says_why_verification_cannot_run(points):
    from unimorph_grasp_ros.grasp_service.context import make_object as _make_object

    with pytest.raises(ValueError, match=r'no collision shape for the verifier .* \(300 points, bounding box'):
        _make_object(points)
