"""Hand -> sim/parts.HandParts: static bodies for the held part, one multibody per finger chain.

With the wrist held, the palm is fixed, and fingers hanging off a fixed body are dynamically independent of one
another; simulating each chain as its own fixed-base multibody is exact and ~3x cheaper per step in pybullet than
one 24-joint tree (joint-motor rows cost grows with the tree size). Held joints above the fingers (Shadow WRJ1/WRJ2)
are applied once per grasp through forward kinematics: those links become static bodies.

The URDFs given to pybullet are rewritten: visuals dropped (not needed to simulate), `<dynamics>` dropped (pybullet's
handling of URDF damping made Shadow's fingers diverge), and every link's inertial replaced by a light one computed
from its collision shapes (pybullet rejects some vendor tensors and gives links without `<inertial>` 1 kg).
Collision meshes are replaced by their per-group convex hulls thinned to `hand_hull_vertices` vertices (pybullet
collides each group as its hull anyway; fewer vertices make contact queries cheaper; None keeps the URDF's meshes).
"""

from __future__ import annotations

import copy
import hashlib
from pathlib import Path

import numpy as np
import trimesh
from lxml import etree

from ..morphology.closing import multi_finger_joints
from ..morphology.geometry import link_meshes
from ..morphology.hand import Hand
from .shapes.hulls import limit_vertices
from .sim.config import VerifierConfig
from .sim.obj_io import read_obj_groups
from .sim.parts import BASE_LINK, ChainPart, HandParts, StaticPart


def _light_inertial(link, cfg: VerifierConfig, sliding: bool = False) -> etree._Element:
    """Mass from collision volume x hand density (clipped), inertia of the collision bounding box. A link that a
    prismatic joint slides (`sliding`) weighs at least `prismatic_min_mass`: its mass plays the part the armature
    inertia plays for a revolute finger, and a 13 g jaw squeezes with under 1 N (measured)."""
    meshes = link_meshes(link)
    if meshes:
        lo = np.min([m.bounds[0] for m in meshes], axis=0)
        hi = np.max([m.bounds[1] for m in meshes], axis=0)
        volume = sum(float(m.convex_hull.volume) for m in meshes)
    else:
        lo, hi, volume = -np.full(3, 0.005), np.full(3, 0.005), 0.0
    mass = float(np.clip(cfg.hand_density * volume, cfg.hand_link_min_mass, cfg.hand_link_max_mass))
    if sliding:
        mass = max(mass, cfg.prismatic_min_mass)
    ext = np.maximum(hi - lo, 1e-3)
    inertia = mass / 12.0 * np.array([ext[1] ** 2 + ext[2] ** 2, ext[0] ** 2 + ext[2] ** 2, ext[0] ** 2 + ext[1] ** 2])
    inertia = np.maximum(inertia, cfg.hand_link_min_inertia)
    c = 0.5 * (lo + hi)
    el = etree.Element('inertial')
    etree.SubElement(el, 'origin', xyz=f'{c[0]:.9g} {c[1]:.9g} {c[2]:.9g}', rpy='0 0 0')
    etree.SubElement(el, 'mass', value=f'{mass:.9g}')
    etree.SubElement(el, 'inertia', ixx=f'{inertia[0]:.9g}', iyy=f'{inertia[1]:.9g}', izz=f'{inertia[2]:.9g}',
                     ixy='0', ixz='0', iyz='0')
    return el


def _slides(tree, link: str) -> bool:
    """Whether `link`'s own parent joint is prismatic (a gripper jaw)."""
    joint = tree.link_parent_joint.get(link)
    return joint is not None and joint.type == 'prismatic'


def _identity_inertial(mass: float = 0.01) -> etree._Element:
    """Inertial at the link frame: pybullet's base frame is the root's inertial frame, so this keeps them equal."""
    el = etree.Element('inertial')
    etree.SubElement(el, 'origin', xyz='0 0 0', rpy='0 0 0')
    etree.SubElement(el, 'mass', value=f'{mass}')
    etree.SubElement(el, 'inertia', ixx='1e-6', iyy='1e-6', izz='1e-6', ixy='0', ixz='0', iyz='0')
    return el


def _mesh_groups(filename: str, scale: np.ndarray) -> list[np.ndarray]:
    if Path(filename).suffix.lower() == '.obj':
        groups = read_obj_groups(filename)
    else:
        groups = [np.asarray(trimesh.load(filename, force='mesh', process=False).vertices, dtype=float)]
    return [g * scale for g in groups]


class _MeshStore:
    """Simplified collision meshes by content, written next to the URDFs when a World loads them."""

    def __init__(self, cap: int | None):
        self.cap = cap
        self.meshes: dict[str, tuple[np.ndarray, ...]] = {}

    def simplify(self, link: etree._Element) -> None:
        if self.cap is None:
            return
        for mesh in link.iterfind('collision/geometry/mesh'):
            scale = np.broadcast_to(np.asarray([float(x) for x in (mesh.get('scale') or '1 1 1').split()]), (3,))
            hulls = tuple(limit_vertices(g, self.cap) for g in _mesh_groups(mesh.get('filename'), scale))
            key = hashlib.sha1(b''.join(h.tobytes() for h in hulls)).hexdigest()[:16]
            name = f'hull_{key}.obj'
            self.meshes[name] = hulls
            mesh.set('filename', name)
            mesh.attrib.pop('scale', None)


def _sim_link(el: etree._Element, inertial: etree._Element, store: _MeshStore) -> etree._Element:
    out = copy.deepcopy(el)
    for child in list(out):
        if child.tag in ('visual', 'inertial'):
            out.remove(child)
    out.insert(0, inertial)
    store.simplify(out)
    return out


def _sim_joint(el: etree._Element) -> etree._Element:
    out = copy.deepcopy(el)
    for child in list(out):
        if child.tag in ('dynamics', 'mimic', 'safety_controller', 'calibration'):
            out.remove(child)
    return out


def _urdf(name: str, elements: list[etree._Element]) -> str:
    robot = etree.Element('robot', name=name)
    for e in elements:
        robot.append(e)
    return etree.tostring(robot, encoding='unicode')


def build_parts(hand: Hand, cfg: VerifierConfig) -> HandParts:
    """Partition the hand's links into static bodies and finger chains and write their URDFs."""
    tree = hand.tree
    root = etree.fromstring(hand.xml.encode())
    link_el = {e.get('name'): e for e in root.findall('link')}
    joint_el = {e.get('name'): e for e in root.findall('joint')}
    held = multi_finger_joints(hand)
    store = _MeshStore(cfg.hand_hull_vertices)
    model_links = tree.model.link_map

    def subtree_links_and_joints(joint: str) -> tuple[list[str], list[str]]:
        links, joints, stack = [], [joint], [tree.joints[joint].child_link]
        while stack:
            ln = stack.pop()
            links.append(ln)
            for j in tree.link_child_joints[ln]:
                joints.append(j.name)
                stack.append(j.child)
        return links, joints

    chains = []
    dynamic_links: set[str] = set()
    for name, info in tree.joints.items():
        if name in held or (info.parent_joint is not None and info.parent_joint not in held):
            continue
        links, joints = subtree_links_and_joints(name)
        dynamic_links.update(links)
        elems = [_sim_link(etree.Element('link', name=BASE_LINK), _identity_inertial(), store)]
        elems += [_sim_link(link_el[ln], _light_inertial(model_links[ln], cfg, _slides(tree, ln)), store)
                  for ln in links]
        for j in joints:
            je = _sim_joint(joint_el[j])
            if j == name:
                je.find('parent').set('link', BASE_LINK)
            elems.append(je)
        actuated = tuple(j for j in tree.joint_names if j in joints)
        chains.append(ChainPart(name, info.parent_link, _urdf(f'chain_{name}', elems), actuated))

    statics = []
    body_roots = [tree.root_link] + [tree.joints[j].child_link for j in tree.joint_names if j in held]
    for body in body_roots:
        links = tree.body_links(body)
        if not any(link_meshes(model_links[ln]) for ln in links):
            continue  # nothing to collide with
        elems = [_sim_link(link_el[body], _identity_inertial(), store)]
        elems += [_sim_link(link_el[ln], _light_inertial(model_links[ln], cfg), store) for ln in links[1:]]
        elems += [_sim_joint(joint_el[tree.link_parent_joint[ln].name]) for ln in links[1:]]
        statics.append(StaticPart(body, _urdf(f'static_{body}', elems)))

    forces = []
    for n in tree.joint_names:
        limit = tree.model.joint_map[n].limit
        effort = float(limit.effort) if (limit is not None and limit.effort is not None) else 0.0
        forces.append(effort if (cfg.use_urdf_effort and effort > 0) else cfg.joint_max_force)
    return HandParts(tuple(statics), tuple(chains), tuple(tree.joint_names), tuple(forces), frozenset(held),
                     tuple(store.meshes.items()))
