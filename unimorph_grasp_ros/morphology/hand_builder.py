"""Write hand URDFs from a parametric spec: a palm of primitives plus finger chains, optional wrist joints.

Why a builder: the project ships its own hand models (no vendor files) and trains on random morphologies, so
URDFs must be generated, always valid, with physically sane inertials (pybullet rejects bad tensors and gives
links without `<inertial>` 1 kg). Only primitives (box, cylinder, sphere) are used; every link gets the same
shapes as `<visual>` and `<collision>`, and an `<inertial>` computed from them at one density.

Conventions: a link frame sits at its parent joint. By default a link runs along its own +z to the next joint
(`Joint.length`); joint origins can be given explicitly. Each finger ends in a fixed `<finger>_tip` link whose
origin is the fingertip (the far end of the tip sphere), unless `Finger.tip` is False (a gripper's jaw pad, or a
linkage bar: a mimic-driven link of a four-bar mechanism). Joints are revolute or prismatic
(`Joint.type`): grippers slide their jaws.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from lxml import etree

Vec3 = tuple[float, float, float]
ZERO: Vec3 = (0.0, 0.0, 0.0)


@dataclass(frozen=True)
class Shape:
    """A primitive in its link frame. dims: box (x, y, z sizes); cylinder (radius, length along z); sphere (r,)."""

    kind: str
    dims: tuple[float, ...]
    xyz: Vec3 = ZERO
    rpy: Vec3 = ZERO


@dataclass(frozen=True)
class Mimic:
    """q = multiplier * q[joint] + offset (URDF <mimic>): coupled joints such as Barrett's distal links."""

    joint: str
    multiplier: float = 1.0
    offset: float = 0.0


@dataclass(frozen=True)
class Joint:
    """A revolute (or, with type='prismatic', sliding) joint and the link it moves; limits in rad or m.

    xyz/rpy: origin in the parent link frame (None: at the end of the parent link, (0, 0, parent length)).
    length: where the next joint (or the fingertip) sits on this link's +z. radius/section: the automatic link
    shape, a cylinder or square box along the segment to the next joint (a sphere when that segment is empty).
    shapes: explicit geometry instead of the automatic one.
    """

    name: str
    axis: Vec3
    lower: float
    upper: float
    length: float = 0.0
    radius: float = 0.01
    section: str = 'cylinder'
    xyz: Vec3 | None = None
    rpy: Vec3 = ZERO
    link: str | None = None
    shapes: tuple[Shape, ...] | None = None
    mimic: Mimic | None = None
    effort: float = 5.0
    velocity: float = 3.0
    type: str = 'revolute'

    @property
    def link_name(self) -> str:
        return self.link or f'{self.name}_link'


@dataclass(frozen=True)
class Finger:
    """A serial chain mounted on the palm at xyz/rpy (the frame of its first joint, or of its fixed mount)."""

    name: str
    xyz: Vec3
    rpy: Vec3
    joints: tuple[Joint, ...]
    tip_radius: float
    mount: tuple[Shape, ...] | None = None  # fixed link at the base; joints[0].xyz is then relative to it
    tip: bool = True  # False: no fingertip link (a gripper's jaw pad, a linkage bar); tip_radius unused


@dataclass(frozen=True)
class HandSpec:
    """A whole hand. Root link: the palm, or `forearm` when there are wrist joints (the last one moves the palm)."""

    name: str
    palm: tuple[Shape, ...]
    fingers: tuple[Finger, ...]
    wrist: tuple[Joint, ...] = ()
    forearm: tuple[Shape, ...] = ()
    density: float = 1100.0  # kg/m^3: light plastic and aluminium shells, gives phalanx masses of 5-30 g
    palm_link: str = 'palm'
    forearm_link: str = 'forearm'
    comment: str | None = None


# -- geometry and inertia --------------------------------------------------------------------------------------
def rpy_matrix(rpy: Vec3) -> np.ndarray:
    """URDF convention: R = Rz(yaw) @ Ry(pitch) @ Rx(roll)."""
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def matrix_rpy(R: np.ndarray) -> Vec3:
    """Inverse of `rpy_matrix` (pitch in [-pi/2, pi/2]; roll = 0 at the gimbal lock)."""
    sp = -float(np.clip(R[2, 0], -1.0, 1.0))
    if abs(sp) > 1.0 - 1e-12:
        return (0.0, math.copysign(math.pi / 2, sp), math.atan2(-R[0, 1], R[1, 1]))
    return (math.atan2(R[2, 1], R[2, 2]), math.asin(sp), math.atan2(R[1, 0], R[0, 0]))


def z_to(direction: np.ndarray) -> Vec3:
    """rpy of a frame whose +z points along `direction` (roll then pitch, no yaw)."""
    d = np.asarray(direction, dtype=float)
    d = d / np.linalg.norm(d)
    return (-math.asin(float(np.clip(d[1], -1.0, 1.0))), math.atan2(d[0], d[2]), 0.0)


def shape_volume(s: Shape) -> float:
    if s.kind == 'box':
        return s.dims[0] * s.dims[1] * s.dims[2]
    if s.kind == 'cylinder':
        return math.pi * s.dims[0] ** 2 * s.dims[1]
    if s.kind == 'sphere':
        return 4.0 / 3.0 * math.pi * s.dims[0] ** 3
    raise ValueError(f'unknown primitive {s.kind!r} (box, cylinder, sphere)')


def _shape_inertia(s: Shape, mass: float) -> np.ndarray:
    """Inertia tensor about the primitive's centre, in its own frame."""
    if s.kind == 'box':
        x, y, z = s.dims
        d = (y * y + z * z, x * x + z * z, x * x + y * y)
        return np.diag([mass / 12.0 * v for v in d])
    if s.kind == 'cylinder':
        r, h = s.dims
        side = mass * (3 * r * r + h * h) / 12.0
        return np.diag([side, side, mass * r * r / 2.0])
    r = s.dims[0]
    return np.eye(3) * (0.4 * mass * r * r)


def inertial(shapes: tuple[Shape, ...], density: float) -> tuple[float, np.ndarray, np.ndarray]:
    """Mass, centre of mass and inertia tensor about it (link frame) of solid primitives at one density."""
    masses = [density * shape_volume(s) for s in shapes]
    mass = sum(masses)
    com = sum(m * np.asarray(s.xyz, dtype=float) for m, s in zip(masses, shapes)) / mass
    tensor = np.zeros((3, 3))
    for m, s in zip(masses, shapes):
        R = rpy_matrix(s.rpy)
        d = np.asarray(s.xyz, dtype=float) - com
        tensor += R @ _shape_inertia(s, m) @ R.T + m * (d @ d * np.eye(3) - np.outer(d, d))
    return mass, com, tensor


def segment_shapes(end: np.ndarray, radius: float, section: str = 'cylinder', start: float = 0.0,
                   stop: float = 0.0) -> tuple[Shape, ...]:
    """A limb from the link origin to `end`, less `start`/`stop` at its ends: cylinder or square box along the
    segment; a sphere if the segment is empty (a knuckle where two joints meet) or trimmed away."""
    end = np.asarray(end, dtype=float)
    length = float(np.linalg.norm(end))
    if length < 1e-9:
        return (Shape('sphere', (radius,)),)
    d = end / length
    limb = length - start - stop
    centre = tuple(float(v) for v in d * (start + limb / 2.0))
    if limb < 1e-4:
        return (Shape('sphere', (radius,), centre),)
    rpy = z_to(end)
    if section == 'box':
        return (Shape('box', (2 * radius, 2 * radius, limb), centre, rpy),)
    return (Shape('cylinder', (radius, limb), centre, rpy),)


# -- XML ----------------------------------------------------------------------------------------------------------
def num(value: float) -> str:
    """Stable number text: 9 significant digits, no negative zero, float noise (cos(pi/2)) dropped."""
    v = float(value)
    if abs(v) < 1e-12:
        v = 0.0
    text = f'{v:.9g}'
    return '0' if text == '-0' else text


def vec(values) -> str:
    return ' '.join(num(v) for v in values)


_COLOURS = {'palm': '0.25 0.25 0.28 1', 'finger': '0.85 0.85 0.82 1', 'tip': '0.15 0.35 0.75 1'}


def _geometry(parent: etree._Element, s: Shape) -> None:
    g = etree.SubElement(parent, 'geometry')
    if s.kind == 'box':
        etree.SubElement(g, 'box', size=vec(s.dims))
    elif s.kind == 'cylinder':
        etree.SubElement(g, 'cylinder', radius=num(s.dims[0]), length=num(s.dims[1]))
    elif s.kind == 'sphere':
        etree.SubElement(g, 'sphere', radius=num(s.dims[0]))
    else:
        raise ValueError(f'unknown primitive {s.kind!r}')


def add_link(robot: etree._Element, name: str, shapes: tuple[Shape, ...], density: float,
             colour: str = 'finger') -> etree._Element:
    """<link> with an <inertial> from `shapes` and each shape as <visual> and <collision>."""
    if not shapes:
        raise ValueError(f'link {name!r} needs at least one shape (pybullet gives empty links 1 kg)')
    link = etree.SubElement(robot, 'link', name=name)
    mass, com, tensor = inertial(shapes, density)
    ine = etree.SubElement(link, 'inertial')
    etree.SubElement(ine, 'origin', xyz=vec(com), rpy='0 0 0')
    etree.SubElement(ine, 'mass', value=num(mass))
    etree.SubElement(ine, 'inertia', ixx=num(tensor[0, 0]), ixy=num(tensor[0, 1]), ixz=num(tensor[0, 2]),
                     iyy=num(tensor[1, 1]), iyz=num(tensor[1, 2]), izz=num(tensor[2, 2]))
    for s in shapes:
        vis = etree.SubElement(link, 'visual')
        etree.SubElement(vis, 'origin', xyz=vec(s.xyz), rpy=vec(s.rpy))
        _geometry(vis, s)
        mat = etree.SubElement(vis, 'material', name=f'unimorph_{colour}')
        etree.SubElement(mat, 'color', rgba=_COLOURS[colour])
    for s in shapes:
        col = etree.SubElement(link, 'collision')
        etree.SubElement(col, 'origin', xyz=vec(s.xyz), rpy=vec(s.rpy))
        _geometry(col, s)
    return link


def add_joint(robot: etree._Element, name: str, jtype: str, parent: str, child: str, xyz, rpy,
              spec: Joint | None = None) -> etree._Element:
    j = etree.SubElement(robot, 'joint', name=name, type=jtype)
    etree.SubElement(j, 'parent', link=parent)
    etree.SubElement(j, 'child', link=child)
    etree.SubElement(j, 'origin', xyz=vec(xyz), rpy=vec(rpy))
    if spec is not None:
        axis = np.asarray(spec.axis, dtype=float)
        etree.SubElement(j, 'axis', xyz=vec(axis / np.linalg.norm(axis)))
        etree.SubElement(j, 'limit', lower=num(spec.lower), upper=num(spec.upper), effort=num(spec.effort),
                         velocity=num(spec.velocity))
        if spec.mimic is not None:
            etree.SubElement(j, 'mimic', joint=spec.mimic.joint, multiplier=num(spec.mimic.multiplier),
                             offset=num(spec.mimic.offset))
    return j


# -- chains -------------------------------------------------------------------------------------------------------
def _check_joint(j: Joint) -> None:
    if j.type not in ('revolute', 'prismatic'):
        raise ValueError(f'joint {j.name!r}: type {j.type!r} (revolute or prismatic)')
    if not j.lower < j.upper:
        raise ValueError(f'joint {j.name!r}: lower limit {j.lower} must be below upper {j.upper}')
    if np.linalg.norm(j.axis) < 1e-9:
        raise ValueError(f'joint {j.name!r} has a zero axis')


def _origin(j: Joint, prev_length: float) -> tuple[Vec3, Vec3]:
    return (j.xyz if j.xyz is not None else (0.0, 0.0, prev_length)), j.rpy


def _add_chain(robot: etree._Element, finger: Finger, palm: str, density: float) -> None:
    parent, prev_length = palm, 0.0
    if finger.mount is not None:
        mount = f'{finger.name}_mount'
        add_link(robot, mount, finger.mount, density, colour='palm')
        add_joint(robot, f'{finger.name}_mount_joint', 'fixed', palm, mount, finger.xyz, finger.rpy)
        parent = mount
    joints = finger.joints
    if finger.tip and 2 * finger.tip_radius > joints[-1].length:
        raise ValueError(f'{finger.name}: tip radius {finger.tip_radius} needs a distal link of at least twice '
                         f'its length ({joints[-1].length})')
    # where each link's limb ends: the next joint, or for the distal link the start of the tip sphere
    ends = [np.asarray(nxt.xyz if nxt.xyz is not None else (0.0, 0.0, j.length), dtype=float)
            for j, nxt in zip(joints[:-1], joints[1:])]
    ends.append(np.array([0.0, 0.0, max(joints[-1].length - (finger.tip_radius if finger.tip else 0.0), 0.0)]))
    # radius of the knuckle sphere a zero-length link carries (0 for links with a limb or explicit shapes)
    knuckle = [j.radius if j.shapes is None and np.linalg.norm(e) < 1e-9 else 0.0 for j, e in zip(joints, ends)]
    for k, j in enumerate(joints):
        _check_joint(j)
        if k > 0:
            xyz, rpy = _origin(j, prev_length)
        elif finger.mount is not None:
            xyz, rpy = (j.xyz or ZERO), j.rpy
        elif j.xyz is None and not any(j.rpy):
            xyz, rpy = finger.xyz, finger.rpy
        else:
            raise ValueError(f'{finger.name}: its first joint sits at the finger base; give xyz/rpy on the Finger')
        if j.shapes is not None:
            shapes = j.shapes
        else:  # limbs next to a knuckle sphere start/stop outside it, so they never touch at rest
            shapes = segment_shapes(ends[k], j.radius, j.section, start=knuckle[k - 1] if k > 0 else 0.0,
                                    stop=knuckle[k + 1] if k + 1 < len(joints) else 0.0)
        add_link(robot, j.link_name, shapes, density)
        add_joint(robot, j.name, j.type, parent, j.link_name, xyz, rpy, j)
        parent, prev_length = j.link_name, j.length
    if not finger.tip:
        return
    tip = f'{finger.name}_tip'
    add_link(robot, tip, (Shape('sphere', (finger.tip_radius,), (0.0, 0.0, -finger.tip_radius)),), density,
             colour='tip')
    add_joint(robot, f'{finger.name}_tip_joint', 'fixed', parent, tip, (0.0, 0.0, joints[-1].length), ZERO)


def build_urdf(spec: HandSpec) -> str:
    """URDF text of `spec`; deterministic, so committed hand files can be regenerated byte for byte."""
    if not spec.fingers:
        raise ValueError(f'hand {spec.name!r} has no fingers')
    robot = etree.Element('robot', name=spec.name)
    if spec.comment:
        robot.append(etree.Comment(f' {spec.comment} '))
    if spec.wrist:
        if not spec.forearm:
            raise ValueError('a hand with wrist joints needs forearm shapes for its root link')
        add_link(robot, spec.forearm_link, spec.forearm, spec.density, colour='palm')
        parent, prev_length = spec.forearm_link, 0.0
        for k, j in enumerate(spec.wrist):
            _check_joint(j)
            last = k == len(spec.wrist) - 1
            child = spec.palm_link if last else j.link_name
            if last:
                shapes = spec.palm
            else:
                nxt = spec.wrist[k + 1]
                end = np.asarray(nxt.xyz if nxt.xyz is not None else (0.0, 0.0, j.length), dtype=float)
                shapes = j.shapes or segment_shapes(end, j.radius, j.section)
            add_link(robot, child, shapes, spec.density, colour='palm')
            xyz, rpy = _origin(j, prev_length)
            add_joint(robot, j.name, 'revolute', parent, child, xyz, rpy, j)
            parent, prev_length = child, j.length
    else:
        add_link(robot, spec.palm_link, spec.palm, spec.density, colour='palm')
    for finger in spec.fingers:
        _add_chain(robot, finger, spec.palm_link, spec.density)
    # no encoding in the declaration: lxml (pytorch-kinematics) refuses str input that declares one
    return '<?xml version="1.0"?>\n' + etree.tostring(robot, pretty_print=True, encoding='unicode')
