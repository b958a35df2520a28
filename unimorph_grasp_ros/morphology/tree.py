"""Kinematic tree of a hand: actuated joints, mimic couplings, rigid bodies (links fused by fixed joints).

Everything downstream (mapping, features, FK) works on this view rather than on raw URDF elements.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import yourdfpy

ACTUATED_TYPES = ('revolute', 'continuous', 'prismatic')


@dataclass
class JointInfo:
    """One actuated joint (revolute, continuous or prismatic)."""

    name: str
    type: str
    parent_link: str
    child_link: str
    origin: np.ndarray  # 4x4, parent link -> joint frame
    axis: np.ndarray  # unit 3-vector in the joint frame
    lower: float
    upper: float
    mimic_of: str | None = None
    mimic_multiplier: float = 1.0
    mimic_offset: float = 0.0
    parent_joint: str | None = None  # nearest actuated ancestor (mimic joints included)
    children: list[str] = field(default_factory=list)

    @property
    def is_mimic(self) -> bool:
        return self.mimic_of is not None


class HandTree:
    """The actuated structure of a URDF, with helpers to walk it across fixed joints."""

    def __init__(self, model: yourdfpy.URDF):
        robot = model.robot
        self.model = model
        self.root_link: str = model.base_link
        self.link_parent_joint: dict[str, yourdfpy.Joint] = {j.child: j for j in robot.joints}
        self.link_child_joints: dict[str, list[yourdfpy.Joint]] = {ln.name: [] for ln in robot.links}
        for j in robot.joints:
            self.link_child_joints[j.parent].append(j)
        self.joints: dict[str, JointInfo] = {}
        for j in robot.joints:  # URDF order
            if j.type not in ACTUATED_TYPES:
                continue
            if j.type == 'continuous':
                lo, hi = -np.pi, np.pi
            else:
                lo, hi = float(j.limit.lower), float(j.limit.upper)
            axis = np.asarray(j.axis if j.axis is not None else (1.0, 0.0, 0.0), dtype=float)
            axis = axis / max(np.linalg.norm(axis), 1e-12)
            info = JointInfo(j.name, j.type, j.parent, j.child, np.asarray(j.origin, dtype=float), axis, lo, hi)
            if j.mimic is not None:
                info.mimic_of = j.mimic.joint
                info.mimic_multiplier = float(j.mimic.multiplier if j.mimic.multiplier is not None else 1.0)
                info.mimic_offset = float(j.mimic.offset if j.mimic.offset is not None else 0.0)
            self.joints[j.name] = info
        for info in self.joints.values():
            info.parent_joint = self._actuated_ancestor(info.parent_link)
            if info.parent_joint is not None:
                self.joints[info.parent_joint].children.append(info.name)
        # A mimic chain must end at an independent joint.
        for info in self.joints.values():
            if info.is_mimic and info.mimic_of not in self.joints:
                from .errors import MalformedURDFError
                raise MalformedURDFError(f'joint {info.name!r} mimics unknown joint {info.mimic_of!r}')

    # -- structure -----------------------------------------------------------------------------------
    @property
    def joint_names(self) -> list[str]:
        """All actuated joints in URDF order, mimic joints included (what a JointState carries)."""
        return list(self.joints)

    @property
    def dof_names(self) -> list[str]:
        """Independent actuated joints in URDF order (mimic joints excluded)."""
        return [n for n, j in self.joints.items() if not j.is_mimic]

    def _actuated_ancestor(self, link: str) -> str | None:
        cur = link
        while cur in self.link_parent_joint:
            j = self.link_parent_joint[cur]
            if j.type in ACTUATED_TYPES:
                return j.name
            cur = j.parent
        return None

    def body_links(self, link: str) -> list[str]:
        """The link and every link rigidly attached below it through fixed joints (one rigid body)."""
        out, stack = [], [link]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack += [j.child for j in self.link_child_joints[cur] if j.type not in ACTUATED_TYPES]
        return out

    def branches(self, link: str) -> list[str]:
        """Actuated joints that hang directly off the rigid body of `link` (walking through fixed joints)."""
        out = []
        for ln in self.body_links(link):
            out += [j.name for j in self.link_child_joints[ln] if j.type in ACTUATED_TYPES]
        return out

    def subtree_joints(self, joint: str) -> list[str]:
        """`joint` and all actuated joints below it, depth first."""
        out, stack = [], [joint]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack += reversed(self.joints[cur].children)
        return out

    def independent(self, name: str) -> str:
        """The independent joint that drives `name` (itself unless mimic)."""
        seen = set()
        while self.joints[name].is_mimic:
            if name in seen:
                from .errors import MalformedURDFError
                raise MalformedURDFError(f'mimic loop through joint {name!r}')
            seen.add(name)
            name = self.joints[name].mimic_of
        return name
