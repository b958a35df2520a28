"""The planning package: planners by name, and one pre-grasp rule shared with the verifier's controller."""

from __future__ import annotations

import numpy as np
import pytest
import trimesh
from scipy.spatial.transform import Rotation

from unimorph_grasp_ros.morphology import EMBEDDED_HANDS, embedded_hands_dir, load_hand
from unimorph_grasp_ros.physics import GraspCandidate, VerifierConfig, make_object
from unimorph_grasp_ros.physics.parts_builder import build_parts
from unimorph_grasp_ros.physics.task_builder import make_tasks
from unimorph_grasp_ros.planning import available_planners, make_planner, planner_class
from unimorph_grasp_ros.planning.pregrasp import object_in_root_frames, pre_grasp


def test_planners_by_name():
    assert 'optimization' in available_planners()
    assert planner_class('optimization').name == 'optimization'
    assert make_planner('optimization', steps=3).config.steps == 3
    with pytest.raises(ValueError, match='optimization'):  # the message lists what exists
        planner_class('no_such_planner')


@pytest.mark.parametrize('name', EMBEDDED_HANDS)
def test_pre_grasp_is_the_verifiers_outer_pose(name):
    """What a planner returns as the approach posture is what the verifier's controller opens the hand to."""
    hand = load_hand(embedded_hands_dir() / f'{name}.urdf')
    obj = make_object(trimesh.creation.box(extents=(0.05, 0.04, 0.03)))
    rng = np.random.default_rng(0)
    q = hand.expand_mimic(rng.uniform(hand.lower, hand.upper, size=(4, len(hand.joint_names))))
    R = Rotation.random(4, random_state=1).as_matrix()
    position = rng.normal(scale=0.05, size=(4, 3))
    cfg = VerifierConfig.paper()
    tasks = make_tasks(hand, build_parts(hand, cfg), obj,
                       [GraspCandidate(p, Rotation.from_matrix(r).as_quat(), j) for p, r, j in zip(position, R, q)],
                       cfg)
    pre = pre_grasp(hand, q, object_in_root_frames(position, R, obj.com))
    np.testing.assert_allclose(pre, np.stack([t.q_outer for t in tasks]), atol=1e-9)
    assert np.all(pre >= hand.lower - 1e-9) and np.all(pre <= hand.upper + 1e-9)
