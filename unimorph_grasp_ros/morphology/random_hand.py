"""Random hand morphologies for training diversity: 2-5 fingers (one opposed thumb), 2-4 joints each, 0-2 wrist joints.

Palm size, finger placement and splay, link lengths and radii, joint axes (tilted a little), the presence of an
abduction joint and joint limits all vary. Layout follows the project's palm frame (+z toward the fingers,
-y the palm normal, +x the thumb side) so that flexion closes toward the palm and the thumb opposes the
fingers. Deterministic per seed. A draw is kept only if the automatic mapping reads it as drawn (thumb and
finger order); the rare draw that it would misread is replaced by the next one from the same generator.

`coupled_hand` draws from the same family with coupled distal joints (URDF mimic), as Barrett's, Shadow's and
human fingers have them: without it barrett_like was the only training hand whose distal joints have no slot.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from .errors import HandModelError
from .hand_builder import Finger, HandSpec, Joint, Mimic, Shape, build_urdf
from .mapping import map_hand
from .tree import HandTree
from .urdf_loader import load_urdf

FINGER_NAMES = ('index', 'middle', 'ring', 'pinky')
MAX_DRAWS = 50
COUPLED_STREAM = 1  # coupled hands draw from their own generator stream: coupled_hand(s) is not random_hand(s) coupled
COUPLED_SHARE = 0.7  # chance that a finger's last flexion joint follows the one before it
PHALANX = ((0.035, 0.06), (0.022, 0.04), (0.018, 0.032), (0.016, 0.026))  # metres, before scaling


def _tilted(rng: np.random.Generator, axis, max_tilt: float) -> tuple[float, float, float]:
    """`axis` turned by a random small angle about a random perpendicular direction."""
    a = np.asarray(axis, dtype=float)
    perp = np.cross(a, rng.normal(size=3))
    perp /= np.linalg.norm(perp)
    angle = rng.uniform(-max_tilt, max_tilt)
    v = a * np.cos(angle) + perp * np.sin(angle)
    return tuple(float(c) for c in np.round(v / np.linalg.norm(v), 6))


def _flexion(rng: np.random.Generator, name: str, axis, length: float, radius: float, section: str,
             xyz=None, rpy=(0.0, 0.0, 0.0)) -> Joint:
    return Joint(name, axis, float(rng.uniform(-0.35, 0.0)), float(rng.uniform(1.2, 1.9)), length=length,
                 radius=radius, section=section, xyz=xyz, rpy=rpy, link=f'{name}_link')


def _lengths(rng: np.random.Generator, n: int, scale: float) -> list[float]:
    """Proximal to distal phalanx lengths: proximal longest, as in real hands."""
    return [float(rng.uniform(lo, hi) * scale) for lo, hi in PHALANX[:n]]


def _finger(rng: np.random.Generator, name: str, n_joints: int, x: float, radius: float, top: float,
            splay: float, scale: float, section: str) -> Finger:
    """A finger standing on the palm top at `x`; an abduction joint, if any, comes first."""
    abduction = n_joints >= 3 and rng.random() < 0.6
    n_flex = n_joints - int(abduction)
    lengths = _lengths(rng, n_flex, scale)
    joints: list[Joint] = []
    z = top + float(rng.uniform(0.0, 0.004))
    if abduction:
        lim = float(rng.uniform(0.2, 0.6))
        knuckle = float(rng.choice([0.0, rng.uniform(0.008, 0.018)]))
        z += max(radius - knuckle, 0.0)  # a proximal phalanx flexed 90 deg clears the palm
        joints.append(Joint(f'{name}_j0', _tilted(rng, (0.0, 1.0, 0.0), 0.1), -lim, lim, length=knuckle,
                            radius=radius, section=section, link=f'{name}_j0_link'))
    for k, length in enumerate(lengths):
        r = radius * 0.93 ** k
        joints.append(_flexion(rng, f'{name}_j{k + 1}', _tilted(rng, (1.0, 0.0, 0.0), 0.15), length, r, section))
    tip = min(joints[-1].radius, 0.4 * lengths[-1])  # the tip sphere stays clear of the middle link
    return Finger(name, (x, 0.0, z), (0.0, splay, 0.0), tuple(joints), tip_radius=tip)


def _thumb(rng: np.random.Generator, n_joints: int, width: float, length: float, thickness: float,
           scale: float, section: str, centred: bool) -> Finger:
    """Thumb low on the palm front, pointing up and out, flexing toward the palm and fingers: at the +x edge,
    or nearer the middle (`centred`, three-finger hands, where it opposes both fingers)."""
    radius = float(rng.uniform(0.008, 0.012))
    x = width / 2 * float(rng.uniform(0.5, 0.8)) if centred else width / 2 - float(rng.uniform(0.0, 0.012))
    # in front of the palm face by its own radius: the thumb sweeps across the palm without entering it
    xyz = (x, -thickness / 2 - radius - float(rng.uniform(0.0015, 0.004)), length * float(rng.uniform(0.2, 0.45)))
    rpy = (0.0, float(rng.uniform(0.5, 1.1)), 0.0)  # +z of the thumb frame points up and out
    roll = n_joints >= 3 and rng.random() < 0.5
    joints: list[Joint] = []
    if roll:  # opposition: turns the plane the thumb flexes in
        lim = float(rng.uniform(0.5, 1.05))
        joints.append(Joint('thumb_j0', _tilted(rng, (0.0, 0.0, -1.0), 0.1), -lim, lim, radius=radius,
                            section=section, link='thumb_j0_link'))
    lengths = _lengths(rng, n_joints - int(roll), scale)
    for k, ln in enumerate(lengths):
        # any blend of "toward the palm front" (x) and "inward across the palm" (-y) closes onto the fingers
        phi = float(rng.uniform(0.0, np.pi / 2))
        axis = _tilted(rng, (np.cos(phi), -np.sin(phi), 0.0), 0.1)
        joints.append(_flexion(rng, f'thumb_j{k + 1}', axis, ln, radius * 0.95 ** k, section))
    tip = min(joints[-1].radius, 0.4 * lengths[-1])  # the tip sphere stays clear of the middle link
    return Finger('thumb', xyz, rpy, tuple(joints), tip_radius=tip)


def _wrist(rng: np.random.Generator) -> tuple[tuple[Joint, ...], tuple[Shape, ...]]:
    n = int(rng.integers(0, 3))
    if n == 0:
        return (), ()
    r, h = float(rng.uniform(0.02, 0.035)), float(rng.uniform(0.03, 0.08))
    forearm = (Shape('cylinder', (r, h), (0.0, 0.0, h / 2)),)
    kinds = [('dev', (0.0, 1.0, 0.0)), ('flex', (1.0, 0.0, 0.0))]
    if n == 1:
        kinds = [kinds[int(rng.integers(0, 2))]]
    joints = []
    gap = float(rng.uniform(0.02, 0.035))
    for k, (kind, axis) in enumerate(kinds):
        xyz = (0.0, 0.0, h + float(rng.uniform(0.005, 0.015))) if k == 0 else (0.0, 0.0, gap)
        shapes = (Shape('cylinder', (0.012, 0.04), (0.0, 0.0, gap / 2), (0.0, np.pi / 2, 0.0)),)
        joints.append(Joint(f'wrist_{kind}', axis, float(rng.uniform(-0.7, -0.2)), float(rng.uniform(0.15, 0.5)),
                            length=gap, xyz=xyz, link=f'wrist_{kind}_link', shapes=shapes, effort=20.0))
    return tuple(joints), forearm


def _row(rng: np.random.Generator, radii: list[float], width: float) -> tuple[list[float], float]:
    """x of each finger base, index first (+x, the thumb side), and the palm width that holds them.

    Neighbours keep 3-8 mm between their surfaces; with more fingers the palm widens if it must. Two fingers
    stand close together in the middle, nearer to each other than to the thumb that opposes both.
    """
    if len(radii) == 1:
        return [0.0], width
    gaps = [radii[i] + radii[i + 1] + float(rng.uniform(0.003, 0.008)) for i in range(len(radii) - 1)]
    span = sum(gaps)
    if len(radii) > 2:
        room = width - 2 * 0.003 - radii[0] - radii[-1]
        if room > span:  # spread the fingers over the palm
            gaps = [g * room / span for g in gaps]
            span = room
        width = max(width, span + radii[0] + radii[-1] + 2 * 0.003)
    xs = [span / 2 - sum(gaps[:i]) for i in range(len(radii))]
    return [float(x) for x in xs], width


def _draw(rng: np.random.Generator, name: str) -> tuple[HandSpec, dict[str, list[str]]]:
    width, length = float(rng.uniform(0.06, 0.11)), float(rng.uniform(0.07, 0.12))
    thickness = float(rng.uniform(0.018, 0.035))
    scale = float(rng.uniform(0.8, 1.25))
    section = 'box' if rng.random() < 0.4 else 'cylinder'
    n = int(rng.integers(1, 5))  # fingers besides the thumb
    if n == 1:  # two-finger hand: the mapping takes the chain with more joints as the thumb
        counts = [int(rng.integers(2, 4))]
        thumb_joints = int(rng.integers(counts[0] + 1, 5))
    else:
        counts = [int(rng.integers(2, 5)) for _ in range(n)]
        thumb_joints = int(rng.integers(2, 5))
    radii = [float(rng.uniform(0.007, 0.012)) for _ in range(n)]
    xs, width = _row(rng, radii, width)
    fingers = []
    max_splay = float(rng.uniform(0.0, 0.15))
    for name_, k, x, r in zip(FINGER_NAMES, counts, xs, radii):
        fingers.append(_finger(rng, name_, k, x, r, length, max_splay * x / (width / 2), scale, section))
    thumb = _thumb(rng, thumb_joints, width, length, thickness, scale, section, centred=n == 2)
    wrist, forearm = _wrist(rng)
    palm = (Shape('box', (width, thickness, length), (0.0, 0.0, length / 2)),)
    spec = HandSpec(name, palm, (*fingers, thumb), wrist=wrist, forearm=forearm,
                    comment='random morphology from unimorph_grasp_ros.morphology.random_hand')
    expected = {'thumb': [j.name for j in thumb.joints], **{f.name: [j.name for j in f.joints] for f in fingers}}
    return spec, expected


def _couple(rng: np.random.Generator, finger: Finger) -> Finger:
    """The finger with its last flexion joint following the one before (q = m q_prev, m in 0.3-1.0) with
    probability COUPLED_SHARE; the follower's limits are the leader's scaled, so the coupling never clips."""
    flex = [j for j in finger.joints if not j.name.endswith('_j0')]  # j0: abduction or thumb roll
    if len(flex) < 2 or rng.random() >= COUPLED_SHARE:
        return finger
    lead, last = flex[-2], flex[-1]
    m = float(rng.uniform(0.3, 1.0))
    follower = dataclasses.replace(last, lower=m * lead.lower, upper=m * lead.upper, mimic=Mimic(lead.name, m))
    return dataclasses.replace(finger, joints=(*finger.joints[:-1], follower))


def _draw_coupled(rng: np.random.Generator, name: str) -> tuple[HandSpec, dict[str, list[str]]]:
    spec, expected = _draw(rng, name)
    fingers = tuple(_couple(rng, f) for f in spec.fingers)
    return dataclasses.replace(spec, fingers=fingers, comment=spec.comment + ' (coupled_hand)'), expected


def _maps_as_drawn(urdf: str, expected: dict[str, list[str]]) -> bool:
    try:
        mapping = map_hand(HandTree(load_urdf(urdf).model))
    except HandModelError:
        return False
    return mapping.fingers == expected


def random_hand_with_fingers(seed: int, coupled: bool = False) -> tuple[str, dict[str, list[str]]]:
    """URDF text of a random hand and its finger chains by canonical finger name (how it will map)."""
    rng = np.random.default_rng([seed, COUPLED_STREAM] if coupled else seed)
    draw, name = (_draw_coupled, f'coupled_hand_{seed}') if coupled else (_draw, f'random_hand_{seed}')
    for _ in range(MAX_DRAWS):
        spec, expected = draw(rng, name)
        urdf = build_urdf(spec)
        if _maps_as_drawn(urdf, expected):
            return urdf, expected
    raise RuntimeError(f'no mappable random hand in {MAX_DRAWS} draws for seed {seed}')


def random_hand(seed: int) -> str:
    """URDF text of a random, valid, automatically mappable hand; the same seed gives the same text."""
    return random_hand_with_fingers(seed)[0]


def coupled_hand(seed: int) -> str:
    """URDF text of a random hand with coupled distal joints (see the module docstring); deterministic per seed."""
    return random_hand_with_fingers(seed, coupled=True)[0]
