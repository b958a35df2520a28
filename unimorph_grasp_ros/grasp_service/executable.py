"""Planned grasps -> grasps a manipulation stack can execute: pose of pose_link, postures, approach, retreat.

The verifier's controller opens the hand to an outer posture and drives it to an inner one (past the contact
posture the planner found): that pair is what passed the force test, so it is what `pre_grasp_posture` and
`grasp_posture` carry, for the actuated non-mimic joints only (mimic joints follow their masters in the hand's
own mechanism). Unverified grasps carry the planner's pre-grasp and contact postures.
The approach direction is the palm's facing axis at the grasp (palm centre -> grasp centre of the hand model,
synthesis.handinfo), falling back to "palm centre -> object centroid" when the palm faces away; the retreat
is the way back. Both are unit vectors in the grasp's frame.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..planning import PlannedGrasp
from .hands import HandEntry


@dataclass
class Translation:
    direction: np.ndarray  # (3,) unit, grasp frame
    desired_distance: float
    min_distance: float


@dataclass
class ExecutableGrasp:
    """What msg_adapters.moveit turns into the MoveIt-shaped Grasp fields."""

    grasp: PlannedGrasp
    id: str
    pose_link: str
    pose_position: np.ndarray
    pose_quaternion: np.ndarray
    posture_names: list[str]
    pre_grasp_posture: np.ndarray
    grasp_posture: np.ndarray
    posture_time: float
    approach: Translation
    retreat: Translation
    quality: float


def approach_directions(entry: HandEntry, grasps: list[PlannedGrasp], centre: np.ndarray) -> np.ndarray:
    """(B, 3) unit approach directions (see the module docstring; the rule is planning.scene.approach_directions,
    which the approach cone filter applies too)."""
    from ..planning.scene import approach_directions as directions

    return directions(entry.hand, np.stack([g.position for g in grasps]), np.stack([g.quaternion for g in grasps]),
                      np.stack([g.joints for g in grasps]), centre)


def make_executable(entry: HandEntry, grasps: list[PlannedGrasp], centre: np.ndarray, request_id: str,
                    approach_distance: tuple[float, float], retreat_distance: tuple[float, float],
                    verifier=None) -> list[ExecutableGrasp]:
    """Executable versions of `grasps` (best first); `verifier` is the one that checked them (its object set)."""
    if not grasps:
        return []
    hand = entry.hand
    dof = [hand.joint_names.index(n) for n in hand.dof_names]
    joints = np.stack([g.joints for g in grasps])
    if verifier is not None and all(g.verified for g in grasps):
        from ..physics import GraspCandidate

        outer, inner = verifier.commanded_postures([GraspCandidate(g.position, g.quaternion, g.joints)
                                                    for g in grasps])
        posture_time = float(verifier.config.grasp_duration)
    else:
        outer, inner, posture_time = np.stack([g.pre_grasp for g in grasps]), joints, 1.0
    pos, quat = entry.pose_link_poses(np.stack([g.position for g in grasps]),
                                      np.stack([g.quaternion for g in grasps]), joints)
    approach = approach_directions(entry, grasps, centre)
    out = []
    for k, g in enumerate(grasps):
        out.append(ExecutableGrasp(
            grasp=g, id=f'{hand.name}/{request_id}/{k}', pose_link=entry.pose_link,
            pose_position=pos[k], pose_quaternion=quat[k], posture_names=list(hand.dof_names),
            pre_grasp_posture=outer[k, dof], grasp_posture=inner[k, dof], posture_time=posture_time,
            approach=Translation(approach[k], *approach_distance),
            retreat=Translation(-approach[k], *retreat_distance), quality=float(g.score)))
    return out
