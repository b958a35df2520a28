"""The shipped diffusion checkpoint: loads offline, looks at the object (the grasps move with the object's size),
and its pure samples (no refinement, the paper's method) pass the verifier for every embedded hand."""

from __future__ import annotations

import numpy as np
import pytest
import torch
import trimesh

from unimorph_grasp_ros.clouds.normals import estimate_normals
from unimorph_grasp_ros.model.checkpoint import DEFAULT_CHECKPOINT, load_model
from unimorph_grasp_ros.model.contact import HandGeometry
from unimorph_grasp_ros.model.network import INPUT_NORMALS, MorphologyBatch
from unimorph_grasp_ros.model.pose import X_DIM, decode
from unimorph_grasp_ros.model.sampling import PoseDenoiser, sample
from unimorph_grasp_ros.model.scheduler import DDIMScheduler
from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.planning.wrist_rotations import uniform_rotations

pytestmark = pytest.mark.integration


@pytest.fixture(scope='module')
def model():
    assert DEFAULT_CHECKPOINT.is_file(), 'the package ships its checkpoint'
    assert DEFAULT_CHECKPOINT.stat().st_size < 20e6
    return load_model()


def _cloud(mesh: trimesh.Trimesh) -> tuple[torch.Tensor, torch.Tensor]:
    p, _ = trimesh.sample.sample_surface(mesh, 1024, seed=0)
    p = p - p.mean(0)
    return torch.as_tensor(p, dtype=torch.float32), torch.as_tensor(estimate_normals(p, orientation=INPUT_NORMALS))


@pytest.mark.parametrize('name', EMBEDDED_HANDS)
def test_swapping_the_object_moves_the_samples_by_centimetres(model, name):
    """Same noise, same wrist rotations, another object: a 10 cm cube and a 5 cm sphere. Version 1 of the model
    moved its samples by <= 2 mm on any swap; measured with the step-6000 weights 4.1-5.0 cm, with the shipped
    root-variant weights 3.2-3.9 cm."""
    torch.set_num_threads(2)
    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    geometry, morph = HandGeometry(hand, model.config.hand_points), MorphologyBatch.from_graph(hand.graph)
    R = torch.as_tensor(uniform_rotations(32, np.random.default_rng(0)), dtype=torch.float32)
    x_T = torch.randn(32, X_DIM, generator=torch.Generator().manual_seed(0))
    out = []
    for mesh in (trimesh.creation.box(extents=(0.1, 0.1, 0.1)), trimesh.creation.icosphere(radius=0.025)):
        scheduler = DDIMScheduler(model.schedule, clip_sample=3.0)
        scheduler.set_timesteps(10)
        x0 = sample(PoseDenoiser(model, geometry, morph, *_cloud(mesh), R), scheduler, x_T.clone()).x0
        out.append(decode(x0, morph.mask, morph.lower, morph.upper)[0])
    shift = (out[0] - out[1]).norm(dim=-1)
    assert shift.mean() > 0.015, f'{name}: the wrist moved {1000 * shift.mean():.1f} mm on average'
    # and in the right direction: the wrist keeps farther from the centre of the larger object
    assert (out[0].norm(dim=-1) > out[1].norm(dim=-1)).float().mean() > 0.8


@pytest.mark.parametrize('name', EMBEDDED_HANDS)
def test_pure_samples_pass_the_verifier(name):
    """The paper's method, no refinement: 32 samples (penetration-guided, docs/evaluation.md) on a held-out box
    sized for the hand; measured with the step-6000 weights 3-7 of 32 pass the paper protocol per hand, with the
    shipped root-variant weights 5-9,
    the test asks for one (the benchmark, not this test, is where the rate is reported)."""
    from unimorph_grasp_ros.physics import GraspCandidate, Verifier, VerifierConfig, make_object
    from unimorph_grasp_ros.planning.diffusion import DiffusionPlanner
    from unimorph_grasp_ros.synthesis.catalog import object_scale, sample_cloud, scaled_mesh, split_of
    from unimorph_grasp_ros.synthesis.handinfo import hand_info

    torch.set_num_threads(2)
    assert split_of('box_04') == 'test'
    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    mesh = scaled_mesh('box_04', object_scale('box_04', hand_info(hand).object_size()))
    cloud = sample_cloud(mesh, 2048, 0)[0].astype(float)
    grasps = DiffusionPlanner(refine_steps=0, guidance=1000.0).propose(hand, cloud, 32, 0)
    with Verifier(hand, make_object(mesh), VerifierConfig.from_profile('paper')) as verifier:
        passed = sum(r.success for r in verifier.verify([GraspCandidate(g.position, g.quaternion, g.joints)
                                                          for g in grasps]))
    assert passed >= 1, f'{name}: no pure sample of 32 held the box'
