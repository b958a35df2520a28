"""The hand in service: a robot_description (a bare hand or a whole robot) -> the hand's subtree, loaded and
mapped once, plus where grasp poses are reported (`pose_link`).

Options come from node parameters: `hand_root_link` selects the hand's subtree (empty = the description's root,
as for a bare hand), `pose_link` the link whose pose a grasp reports (empty = the hand root; a hand link moves
with the grasp's joints; a link outside the hand, like the arm's flange, must be rigidly attached to the hand
root). Arm joints never reach the hand model: they are listed in `ignored_joints` and nothing else.
"""

from __future__ import annotations

import hashlib
import json
import time
from dataclasses import dataclass, field
from functools import cached_property
from pathlib import Path

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from ..morphology import Hand, UnsupportedHandError, load_hand, load_override
from ..morphology.description import RobotDescription
from ..morphology.mapping import find_override


@dataclass(frozen=True)
class HandOptions:
    hand_root_link: str = ''
    pose_link: str = ''
    override_file: str = ''  # mapping override YAML; empty: <override_dirs>/<robot name>.yaml if present
    override_dirs: tuple[str, ...] = ()
    mesh_search_paths: tuple[str, ...] = ()

    def key(self) -> str:
        return json.dumps([self.hand_root_link, self.pose_link, self.override_file, list(self.override_dirs),
                           list(self.mesh_search_paths)])


@dataclass
class HandEntry:
    """A hand in service and how to report its grasps."""

    hand: Hand
    description_sha1: str  # of the robot_description text as received
    root_link: str  # the hand's root inside the description
    ignored_joints: list[str]  # actuated joints of the description outside the hand
    pose_link: str
    pose_offset: np.ndarray | None  # 4x4 root -> pose_link when rigid; None when pose_link moves with the hand
    seconds: float = 0.0
    options: HandOptions = field(default_factory=HandOptions)

    @cached_property
    def _kinematics64(self):
        """Float64 FK of the hand for a pose_link inside it (the shared FK is float32, for planners)."""
        from ..morphology.kinematics import HandKinematics

        return HandKinematics(self.hand.xml, self.hand.tree, dtype=torch.float64)

    def pose_link_poses(self, positions: np.ndarray, quaternions: np.ndarray,
                        joints: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(B, 3) positions and (B, 4) x y z w quaternions of pose_link for grasps whose root link is at
        (positions, quaternions) with `joints` (B, J, URDF order), all in the grasps' frame."""
        positions, quaternions = np.asarray(positions, float).reshape(-1, 3), np.asarray(quaternions, float)
        W = np.tile(np.eye(4), (len(positions), 1, 1))
        W[:, :3, :3] = Rotation.from_quat(quaternions.reshape(-1, 4)).as_matrix()
        W[:, :3, 3] = positions
        if self.pose_offset is not None:
            T = W @ self.pose_offset
        else:
            kin = self._kinematics64
            with torch.no_grad():
                rel = kin.forward(torch.as_tensor(np.asarray(joints, float).reshape(len(W), -1)))
            T = W @ rel[:, kin.link_index(self.pose_link)].numpy()
        return T[:, :3, 3], Rotation.from_matrix(T[:, :3, :3]).as_quat()


def description_sha1(urdf_text: str) -> str:
    return hashlib.sha1(urdf_text.encode()).hexdigest()


def _override(options: HandOptions, robot_name: str) -> dict | None:
    if options.override_file:
        return load_override(options.override_file)
    return find_override(robot_name, [Path(d) for d in options.override_dirs]) if options.override_dirs else None


def resolve_pose_link(description: RobotDescription, root: str, hand: Hand | None, pose_link: str) -> np.ndarray | None:
    """Offset root -> pose_link (identity for the root), None for a link of the hand (it moves with the joints);
    UnsupportedHandError for a link that does not exist or is tied to the hand through moving joints."""
    if not pose_link or pose_link == root:
        return np.eye(4)
    hand_links = set(description.subtree_links(root))
    if pose_link in hand_links:
        if hand is not None and pose_link not in hand.kinematics.link_names:
            raise UnsupportedHandError(f'pose_link {pose_link!r} is not a link of the hand model')
        return None
    return description.rigid_transform(root, pose_link)


def load_entry(urdf_text: str, options: HandOptions) -> HandEntry:
    """Cut the hand out of the description, load and map it, build FK and surface samples, resolve pose_link.
    Raises HandModelError subclasses with a message that names what to change."""
    t0 = time.monotonic()
    description = RobotDescription(urdf_text)
    root = options.hand_root_link or description.root_link
    description.check_link(root, 'hand_root_link')
    hand_text = description.subtree_urdf(root)
    try:
        hand = load_hand(hand_text, list(options.mesh_search_paths), _override(options, description.name))
    except UnsupportedHandError as exc:
        if options.hand_root_link:
            raise
        raise UnsupportedHandError(f'{exc}. If robot_description holds an arm and a hand, set parameter '
                                   f'hand_root_link to the hand\'s root link; candidates: '
                                   f'{description.describe_candidates()}') from exc
    hand.kinematics, hand.surface  # noqa: B018  build FK and surface samples now, not on the first request
    offset = resolve_pose_link(description, root, hand, options.pose_link)
    return HandEntry(hand, description_sha1(urdf_text), root, description.ignored_joints(root),
                     options.pose_link or root, offset, time.monotonic() - t0, options)


def check_options(urdf_text: str | None, options: HandOptions) -> str:
    """Why `options` cannot work with the current description ('' if they can or there is none yet): what the
    node's parameter callback refuses a change with."""
    if urdf_text is None:
        return ''
    try:
        description = RobotDescription(urdf_text)
        root = options.hand_root_link or description.root_link
        description.check_link(root, 'hand_root_link')
        if options.pose_link:
            description.check_link(options.pose_link, 'pose_link')
            resolve_pose_link(description, root, None, options.pose_link)
    except Exception as exc:  # noqa: BLE001  the reason is the answer
        return str(exc)
    if options.override_file and not Path(options.override_file).is_file():
        return f'hand_override_file {options.override_file!r} does not exist'
    return ''
