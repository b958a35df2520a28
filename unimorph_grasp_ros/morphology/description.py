"""A hand inside a full robot description: its subtree, the joints to ignore, rigid offsets to other links.

On a real robot `robot_description` holds the arm and the hand. Everything below the node works on a hand URDF,
so the hand's subtree (below `hand_root_link`) is cut out of the description as its own URDF text: the arm's
joints then cannot leak into FK, simulation or joint names, and the arm's meshes need not be found. The cut
works on the XML alone (lxml), before any mesh is resolved. Links outside the subtree (an arm's flange or tool
frame) can still name the reported grasp pose when fixed joints tie them to the hand root (`rigid_transform`).
"""

from __future__ import annotations

import copy
from dataclasses import dataclass

import numpy as np
from lxml import etree

from .errors import MalformedURDFError, UnsupportedHandError
from .hand_builder import rpy_matrix
from .urdf_loader import check_tree, parse_xml

ACTUATED = ('revolute', 'continuous', 'prismatic')
MAX_WRIST_JOINTS = 2  # the canonical layout's wrist slots (mapping.py)
#: top-level elements kept in a cut-out hand; others (transmission, gazebo, ros2_control) name the arm's joints
KEPT_ELEMENTS = ('link', 'joint', 'material', 'unimorph_mapping')


@dataclass(frozen=True)
class DescriptionJoint:
    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray  # 4x4, parent link -> child link at zero motion
    mimic_of: str | None = None


@dataclass(frozen=True)
class HandRootCandidate:
    """A possible hand_root_link: the hand would have `wrist` as its wrist joints; `same_body` are the links
    rigidly above it (equally valid roots, except that they bring those links into the hand)."""

    link: str
    wrist: tuple[str, ...]
    same_body: tuple[str, ...] = ()

    def describe(self) -> str:
        w = f'{len(self.wrist)} wrist joint{"" if len(self.wrist) == 1 else "s"}'
        w += f' ({", ".join(self.wrist)})' if self.wrist else ''
        same = f', rigidly below {", ".join(repr(x) for x in self.same_body)}' if self.same_body else ''
        return f'{self.link!r}: {w}{same}'


def _origin(el: etree._Element | None) -> np.ndarray:
    T = np.eye(4)
    if el is None:
        return T
    try:
        xyz = [float(v) for v in (el.get('xyz') or '0 0 0').split()]
        rpy = [float(v) for v in (el.get('rpy') or '0 0 0').split()]
    except ValueError as exc:
        raise MalformedURDFError(f'non-numeric <origin>: {etree.tostring(el, encoding="unicode")}') from exc
    if len(xyz) != 3 or len(rpy) != 3:
        raise MalformedURDFError(f'<origin> needs 3 values in xyz and rpy: {etree.tostring(el, encoding="unicode")}')
    if not np.isfinite(xyz + rpy).all():
        raise MalformedURDFError(f'<origin> is not finite: {etree.tostring(el, encoding="unicode")[:200]}')
    T[:3, :3] = rpy_matrix(tuple(rpy))
    T[:3, 3] = xyz
    return T


class RobotDescription:
    """The link/joint tree of a robot_description (arm, hand, anything), read from its XML text."""

    def __init__(self, urdf_text: str):
        self.root_element = parse_xml(urdf_text)  # size-guarded, no entity expansion
        if self.root_element.tag != 'robot':
            raise MalformedURDFError(f'root element is <{self.root_element.tag}>, expected <robot>')
        self.name = self.root_element.get('name') or ''
        self.links = [e.get('name') for e in self.root_element.findall('link')]
        self.joints: dict[str, DescriptionJoint] = {}
        for j in self.root_element.findall('joint'):
            parent, child, mimic = j.find('parent'), j.find('child'), j.find('mimic')
            if parent is None or child is None:
                raise MalformedURDFError(f'joint {j.get("name")!r} lacks <parent> or <child>')
            self.joints[j.get('name')] = DescriptionJoint(
                j.get('name'), j.get('type'), parent.get('link'), child.get('link'), _origin(j.find('origin')),
                mimic.get('joint') if mimic is not None else None)
        self.parent_joint = {j.child: j for j in self.joints.values()}
        self.child_joints: dict[str, list[DescriptionJoint]] = {ln: [] for ln in self.links}
        for j in self.joints.values():
            if j.parent in self.child_joints:
                self.child_joints[j.parent].append(j)
        children = [j.child for j in self.joints.values()]
        if len(children) != len(set(children)) or len(self.joints) != len(self.root_element.findall('joint')):
            raise MalformedURDFError('URDF has a link with two parent joints, or two joints with one name')
        unknown = sorted({ln for j in self.joints.values() for ln in (j.parent, j.child)} - set(self.links))
        if unknown:
            raise MalformedURDFError(f'joints refer to unknown links {unknown[:10]}')
        # one tree without loops: the walks below (subtree, rigid bodies, candidates) would not end on a loop
        self.root_link = check_tree(set(self.links), {j.child: j.parent for j in self.joints.values()})

    # -- structure ---------------------------------------------------------------------------------------------
    def subtree_links(self, link: str) -> list[str]:
        """`link` and every link below it, depth first."""
        out, stack = [], [link]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack += [j.child for j in reversed(self.child_joints.get(cur, []))]
        return out

    def actuated_joints(self, links: list[str] | None = None) -> list[str]:
        """Actuated joints (URDF order) whose child is in `links` (all when None)."""
        keep = None if links is None else set(links)
        return [j.name for j in self.joints.values() if j.type in ACTUATED and (keep is None or j.child in keep)]

    def _body(self, link: str) -> list[str]:
        """Links rigidly attached below `link` (fixed joints), `link` first."""
        out, stack = [], [link]
        while stack:
            cur = stack.pop()
            out.append(cur)
            stack += [j.child for j in self.child_joints.get(cur, []) if j.type not in ACTUATED]
        return out

    def _body_top(self, link: str) -> str:
        """The highest link of `link`'s rigid body (walking up through fixed joints)."""
        while link in self.parent_joint and self.parent_joint[link].type not in ACTUATED:
            link = self.parent_joint[link].parent
        return link

    def _branches(self, link: str) -> list[DescriptionJoint]:
        return [j for ln in self._body(link) for j in self.child_joints.get(ln, []) if j.type in ACTUATED]

    def _is_chain(self, joint: DescriptionJoint) -> bool:
        """Actuated joints below `joint` form one unbranched chain (a finger)."""
        cur = joint
        while True:
            nxt = self._branches(cur.child)
            if len(nxt) > 1:
                return False
            if not nxt:
                return True
            cur = nxt[0]

    def _lowest_common(self, links: list[str]) -> str:
        paths = [[ln] + [j.parent for j in self._path_to_root(ln)] for ln in links]
        return next(ln for ln in paths[0] if all(ln in p for p in paths[1:]))

    def hand_root_candidates(self) -> list[HandRootCandidate]:
        """Links that could be the hand's root, each with the wrist joints it would give the hand.

        A palm is a rigid body with two or more unbranched actuated chains (fingers) hanging off it. Its hand may
        start at the palm or up to MAX_WRIST_JOINTS actuated joints above it: wrist joints, or an arm's last
        joints. Only the user knows which, hence the parameter."""
        out: list[HandRootCandidate] = []
        seen: set[str] = set()
        for ln in self.links:
            top = self._body_top(ln)
            if top in seen:
                continue
            seen.add(top)
            branches = self._branches(top)
            if len(branches) < 2 or not all(self._is_chain(b) for b in branches):
                continue
            link, wrist = self._lowest_common([b.parent for b in branches]), []
            while True:
                same = []
                cur = link
                while cur in self.parent_joint and self.parent_joint[cur].type not in ACTUATED:
                    cur = self.parent_joint[cur].parent
                    same.append(cur)
                out.append(HandRootCandidate(link, tuple(wrist), tuple(same)))
                if cur not in self.parent_joint or len(wrist) == MAX_WRIST_JOINTS:
                    break
                j = self.parent_joint[cur]
                if len(self._branches(j.parent)) > 1:  # the body above branches: not a wrist of this hand
                    break
                wrist.insert(0, j.name)
                link = j.parent
        return out

    def describe_candidates(self) -> str:
        cands = self.hand_root_candidates()
        if not cands:
            return 'none (no link has two or more unbranched finger chains below it)'
        return '; '.join(c.describe() for c in cands)

    # -- the hand's subtree ---------------------------------------------------------------------------------------
    def check_link(self, link: str, what: str) -> None:
        if link not in self.child_joints:
            raise UnsupportedHandError(f'{what} {link!r} is not a link of robot {self.name!r}; hand root candidates: '
                                       f'{self.describe_candidates()}')

    def subtree_urdf(self, root: str) -> str:
        """URDF text of the subtree below `root` (the whole description when `root` is its root link)."""
        self.check_link(root, 'hand_root_link')
        if root == self.root_link:
            return etree.tostring(self.root_element, encoding='unicode')
        keep = set(self.subtree_links(root))
        out = etree.Element('robot', {k: v for k, v in self.root_element.attrib.items()})
        for el in self.root_element:
            if not isinstance(el.tag, str) or el.tag not in KEPT_ELEMENTS:
                continue
            if el.tag == 'link' and el.get('name') not in keep:
                continue
            if el.tag == 'joint':
                j = self.joints[el.get('name')]
                if j.child not in keep or j.parent not in keep:
                    continue
                if j.mimic_of is not None and self.joints.get(j.mimic_of) and self.joints[j.mimic_of].child not in keep:
                    raise UnsupportedHandError(f'hand joint {j.name!r} mimics {j.mimic_of!r}, which lies outside the '
                                               f'hand below {root!r}')
            out.append(copy.deepcopy(el))  # append would move it out of the description
        return etree.tostring(out, encoding='unicode')

    def ignored_joints(self, root: str) -> list[str]:
        """Actuated joints outside the hand below `root` (the arm): never planned, simulated or reported."""
        keep = set(self.subtree_links(root))
        return [n for n in self.actuated_joints() if self.joints[n].child not in keep]

    # -- rigid offsets ----------------------------------------------------------------------------------------
    def _path_to_root(self, link: str) -> list[DescriptionJoint]:
        path = []
        while link in self.parent_joint:
            j = self.parent_joint[link]
            path.append(j)
            link = j.parent
        return path

    def rigid_transform(self, from_link: str, to_link: str) -> np.ndarray:
        """4x4 pose of `to_link` in `from_link`'s frame when only fixed joints lie between them (either may be
        above the other, or both below a common ancestor); UnsupportedHandError naming the moving joints otherwise."""
        self.check_link(from_link, 'link')
        self.check_link(to_link, 'link')
        up_from, up_to = self._path_to_root(from_link), self._path_to_root(to_link)
        ancestors_from = [from_link] + [j.parent for j in up_from]
        ancestors_to = [to_link] + [j.parent for j in up_to]
        common = next(ln for ln in ancestors_from if ln in ancestors_to)
        path_from = up_from[:ancestors_from.index(common)]  # from_link up to common
        path_to = up_to[:ancestors_to.index(common)]
        moving = [j.name for j in path_from + path_to if j.type != 'fixed']
        if moving:
            raise UnsupportedHandError(f'link {to_link!r} is not rigidly attached to {from_link!r}: joint(s) '
                                       f'{moving} move between them (only the hand\'s joints are planned)')

        def down(path: list[DescriptionJoint]) -> np.ndarray:  # pose of the path's bottom link in `common`
            T = np.eye(4)
            for j in reversed(path):
                T = T @ j.origin
            return T
        return np.linalg.inv(down(path_from)) @ down(path_to)
