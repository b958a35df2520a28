"""The diffusion planner reproduces its recorded proposals bit for bit (unimorph_harness/diffusion_reference.py made
them with the shipped checkpoint before the sampling code was split into schedule, sampling loop and planner): the same
wrist poses, joints, pre-grasps, scores and metrics for every embedded hand, object, setting and seed, and the same
paper-profile verdicts for the node's and the paper's settings.

Bit-identical, not approximately equal: the refactor only moved code, it must not reorder a floating-point operation.
Floats of this kind depend on torch's version and the CPU kernels it dispatches to, so the test runs where those match
the recording and otherwise skips, naming the command that records a new reference."""

from __future__ import annotations

import json

import numpy as np
import pytest
import torch

from unimorph_harness.diffusion_reference import (
    OPTIONS,
    PATH,
    SAMPLES,
    arrays,
    case_names,
    cloud_for,
    environment,
    propose,
    seed_of,
    verdicts,
)

pytestmark = pytest.mark.integration

REFERENCE = np.load(PATH)
RECORDED = json.loads(str(REFERENCE['environment']))


@pytest.fixture(scope='module', autouse=True)
def one_thread():
    if RECORDED != environment():
        pytest.skip(f'reference recorded with {RECORDED}, this is {environment()}: '
                    'python -m unimorph_harness.diffusion_reference records one here')
    before = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(before)


def test_the_reference_covers_every_case():
    assert {k.rsplit('/', 1)[0] for k in REFERENCE.files if k != 'environment'} == set(case_names())
    assert PATH.stat().st_size < 300e3


@pytest.mark.parametrize('name', case_names())
def test_proposals_are_the_recorded_ones(name):
    grasps, hand, mesh = propose(name)
    got = arrays(grasps)
    for key, value in got.items():
        ref = REFERENCE[f'{name}/{key}']
        assert value.shape == ref.shape and np.array_equal(value, ref), \
            f'{name} {key}: max difference {np.abs(value - ref).max() if value.shape == ref.shape else "shape"}'
    if f'{name}/verdict' in REFERENCE.files:
        assert np.array_equal(verdicts(hand, mesh, grasps), REFERENCE[f'{name}/verdict'])


def test_ddpm_sampling_is_the_recorded_ancestral_sampling():
    """The planner's 'ddpm' sampler (DDPM's posterior in closed form) on the steps of the recorded DDIM eta = 1
    case: the same proposals to float32 rounding (measured 2e-6 rad, 5e-8 m), not bit for bit (other arithmetic)."""
    from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
    from unimorph_grasp_ros.planning.diffusion import DiffusionPlanner

    name = 'allegro_like/box_04/ancestral'
    kwargs = {k: v for k, v in OPTIONS['ancestral'][0].items() if k != 'eta'}
    hand = load_hand(embedded_hands_dir() / 'allegro_like.urdf')
    cloud, _ = cloud_for(hand, 'box_04')
    got = arrays(DiffusionPlanner(sampler='ddpm', **kwargs).propose(hand, cloud, SAMPLES, seed_of(name)))
    for key, value in got.items():
        assert np.allclose(value, REFERENCE[f'{name}/{key}'], rtol=0, atol=1e-5), key
