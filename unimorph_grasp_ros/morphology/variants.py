"""Hand variants for the zero-shot study (paper Table 4): remove, scale or replace fingers of any mapped hand.

Each function edits the hand's URDF XML (mesh paths already absolute, so the result loads from a string) and
returns URDF text. The canonical mapping of the source hand is carried into the variant as a
`<unimorph_mapping>` element, because geometry alone can mislead the automatic mapping: without its middle
finger a Shadow hand's ring finger would be read as the middle one (fingers are assigned in order across the
palm). `load_hand` reads that element (so a variant loads with its mapping); other URDF tools ignore it.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable

import numpy as np
from lxml import etree

from .canonical import FINGER_RANGES
from .geometry import link_mesh
from .hand import Hand
from .hand_builder import matrix_rpy, num, vec
from .urdf_loader import MAPPING_TAG, read_embedded_mapping

_PARSER = etree.XMLParser(remove_blank_text=True, remove_comments=True)


# -- XML helpers ------------------------------------------------------------------------------------------------
def _parse(hand: Hand) -> etree._Element:
    root = etree.fromstring(hand.xml.encode(), parser=_PARSER)
    for old in root.findall(MAPPING_TAG):
        root.remove(old)
    return root


def _text(root: etree._Element) -> str:
    return '<?xml version="1.0"?>\n' + etree.tostring(root, pretty_print=True, encoding='unicode')


def _floats(text: str | None, default: str) -> np.ndarray:
    return np.array([float(v) for v in (text or default).split()], dtype=float)


def _children(root: etree._Element) -> dict[str, list[etree._Element]]:
    out: dict[str, list[etree._Element]] = defaultdict(list)
    for j in root.findall('joint'):
        out[j.find('parent').get('link')].append(j)
    return out


def _subtree(root: etree._Element, joint: str) -> tuple[list[etree._Element], list[etree._Element]]:
    """The joint element, every joint below it, and the links they carry (URDF order kept)."""
    joints = {j.get('name'): j for j in root.findall('joint')}
    links = {ln.get('name'): ln for ln in root.findall('link')}
    below = _children(root)
    js, ls, stack = [], [], [joints[joint]]
    while stack:
        j = stack.pop(0)
        js.append(j)
        child = j.find('child').get('link')
        ls.append(links[child])
        stack = below[child] + stack
    return js, ls


def _drop(root: etree._Element, joints: list[etree._Element], links: list[etree._Element]) -> None:
    """Remove elements and whatever refers to them (mimic tags, transmissions, gazebo blocks)."""
    jnames = {j.get('name') for j in joints}
    lnames = {ln.get('name') for ln in links}
    for el in (*joints, *links):
        root.remove(el)
    for j in root.findall('joint'):
        m = j.find('mimic')
        if m is not None and m.get('joint') in jnames:
            j.remove(m)  # its master is gone: the joint becomes independent
    for t in root.findall('transmission'):
        if any(e.get('name') in jnames for e in t.iter('joint')):
            root.remove(t)
    for g in root.findall('gazebo'):
        if g.get('reference') in jnames | lnames:
            root.remove(g)


def _embed_mapping(root: etree._Element, palm: str, wrist: list[str], fingers: dict[str, list[str]]) -> None:
    el = etree.SubElement(root, MAPPING_TAG, palm_link=palm)
    for group, chain in (('wrist', wrist), *fingers.items()):
        if chain:
            g = etree.SubElement(el, 'group', name=group)
            for j in chain:
                etree.SubElement(g, 'joint', name=j)


def _wrist(hand: Hand) -> list[str]:
    return [j for j in hand.mapping.slot_joint[:len(FINGER_RANGES['wrist'])] if j is not None]


def mapping_override(urdf: str) -> dict | None:
    """The mapping a variant carries, as a `map_hand` override (None when the URDF has none)."""
    return read_embedded_mapping(etree.fromstring(urdf.encode(), parser=_PARSER))


def strip_mapping(urdf: str) -> str:
    """The URDF without its `<unimorph_mapping>` element (what other parsers should get, warning-free)."""
    root = etree.fromstring(urdf.encode(), parser=_PARSER)
    for el in root.findall(MAPPING_TAG):
        root.remove(el)
    return _text(root)


def _check_fingers(hand: Hand, fingers: Iterable[str]) -> None:
    unknown = [f for f in fingers if f not in hand.mapping.fingers]
    if unknown:
        raise ValueError(f'hand {hand.name!r} has no finger {unknown} (it has {sorted(hand.mapping.fingers)})')


# -- remove ----------------------------------------------------------------------------------------------------
def remove_fingers(hand: Hand, fingers: Iterable[str]) -> str:
    """Drop whole fingers (their subtree, and a fixed mount that served only them); the others keep their slots."""
    fingers = list(dict.fromkeys(fingers))
    _check_fingers(hand, fingers)
    keep = {f: c for f, c in hand.mapping.fingers.items() if f not in fingers}
    if len(keep) < 2:
        raise ValueError(f'removing {fingers} leaves {len(keep)} finger(s); a hand needs two to grasp')
    root = _parse(hand)
    palm_body = set(hand.tree.body_links(hand.mapping.palm_link))
    for f in fingers:
        base = hand.mapping.fingers[f][0]
        js, ls = _subtree(root, base)
        mount = js[0].find('parent').get('link')
        _drop(root, js, ls)
        _prune_mount(root, mount, protected={hand.mapping.palm_link, hand.tree.root_link}, palm_body=palm_body)
    root.set('name', f'{hand.name}__no_{"_".join(fingers)}')
    _embed_mapping(root, hand.mapping.palm_link, _wrist(hand), keep)
    return _text(root)


def _prune_mount(root: etree._Element, link: str, protected: set[str], palm_body: set[str]) -> None:
    """Remove a chain of fixed links that now ends in nothing (a removed finger's mount)."""
    parents = {j.find('child').get('link'): j for j in root.findall('joint')}
    while link not in protected and link in palm_body and not _children(root)[link]:
        pj = parents.get(link)
        if pj is None or pj.get('type') != 'fixed':
            return
        el = root.find(f"link[@name='{link}']")
        _drop(root, [pj], [el])
        link = pj.find('parent').get('link')


# -- scale -----------------------------------------------------------------------------------------------------
def _scale_xyz(el: etree._Element | None, s: float) -> None:
    if el is not None and el.get('xyz') is not None:
        el.set('xyz', vec(_floats(el.get('xyz'), '0 0 0') * s))


def _scale_geometry(geom: etree._Element, s: float) -> None:
    for shape in geom:
        if shape.tag == 'box':
            shape.set('size', vec(_floats(shape.get('size'), '0 0 0') * s))
        elif shape.tag in ('cylinder', 'sphere', 'capsule'):
            for attr in ('radius', 'length'):
                if shape.get(attr) is not None:
                    shape.set(attr, num(float(shape.get(attr)) * s))
        elif shape.tag == 'mesh':
            scale = np.broadcast_to(_floats(shape.get('scale'), '1 1 1'), (3,))
            shape.set('scale', vec(scale * s))


def _scale_link(link: etree._Element, s: float) -> None:
    for el in (*link.findall('visual'), *link.findall('collision')):
        _scale_xyz(el.find('origin'), s)
        if el.find('geometry') is not None:
            _scale_geometry(el.find('geometry'), s)
    ine = link.find('inertial')
    if ine is not None:  # same density: mass ~ s^3, inertia ~ mass * length^2 ~ s^5
        _scale_xyz(ine.find('origin'), s)
        mass = ine.find('mass')
        if mass is not None:
            mass.set('value', num(float(mass.get('value')) * s ** 3))
        inertia = ine.find('inertia')
        if inertia is not None:
            for k in ('ixx', 'ixy', 'ixz', 'iyy', 'iyz', 'izz'):
                if inertia.get(k) is not None:
                    inertia.set(k, num(float(inertia.get(k)) * s ** 5))


def scale_fingers(hand: Hand, factors: dict[str, float]) -> str:
    """Scale fingers about their base joint: joint origins beyond it, and every link's geometry and inertia."""
    _check_fingers(hand, factors)
    bad = {f: s for f, s in factors.items() if not (np.isfinite(s) and s > 0)}
    if bad:
        raise ValueError(f'scale factors must be positive: {bad}')
    root = _parse(hand)
    for f, s in factors.items():
        js, ls = _subtree(root, hand.mapping.fingers[f][0])
        for j in js[1:]:
            _scale_xyz(j.find('origin'), s)
        for ln in ls:
            _scale_link(ln, s)
    suffix = '_'.join(f'{f}_x{s:g}' for f, s in factors.items())
    root.set('name', f'{hand.name}__{suffix}')
    _embed_mapping(root, hand.mapping.palm_link, _wrist(hand), dict(hand.mapping.fingers))
    return _text(root)


# -- replace ---------------------------------------------------------------------------------------------------
def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v)


def fingertip(hand: Hand, finger: str) -> np.ndarray:
    """Root-frame point of the finger's distal body farthest from its base, at the zero pose."""
    t = hand.tree
    poses = t.link_poses()  # zero configuration
    chain = hand.mapping.fingers[finger]
    base = poses[t.joints[chain[0]].child_link][:3, 3]
    pts = []
    for ln in t.body_links(t.joints[chain[-1]].child_link):
        T = poses[ln]
        mesh = link_mesh(t.model.link_map[ln])
        pts.append(T[:3, 3][None])
        if mesh is not None:
            pts.append(np.asarray(mesh.vertices) @ T[:3, :3].T + T[:3, 3])
    pts = np.concatenate(pts)
    return pts[np.argmax(np.linalg.norm(pts - base, axis=1))]


def finger_frame(hand: Hand, finger: str) -> np.ndarray:
    """Root-frame 4x4 of a finger at the zero pose: origin at its base joint, +z toward the fingertip,
    +y the way its distal joint closes (the side of the larger joint range), x = y cross z."""
    t = hand.tree
    chain = hand.mapping.fingers[finger]
    poses = t.link_poses()  # zero configuration
    tip = fingertip(hand, finger)
    base = t.joints[chain[0]]
    origin = (poses[base.parent_link] @ base.origin)[:3, 3]
    z = _unit(tip - origin)
    last = t.joints[chain[-1]]
    T_last = poses[last.parent_link] @ last.origin
    sign = 1.0 if abs(last.upper) >= abs(last.lower) else -1.0
    closing = sign * np.cross(T_last[:3, :3] @ last.axis, tip - T_last[:3, 3])
    y = closing - (closing @ z) * z
    if np.linalg.norm(y) < 1e-9:  # degenerate (tip on the distal axis): any direction normal to z
        y = np.cross(z, [1.0, 0.0, 0.0]) if abs(z[0]) < 0.9 else np.cross(z, [0.0, 1.0, 0.0])
    y = _unit(y)
    F = np.eye(4)
    F[:3, :3] = np.column_stack((np.cross(y, z), y, z))
    F[:3, 3] = origin
    return F


def _inline_materials(donor_root: etree._Element, links: list[etree._Element], prefix: str) -> None:
    """Named references to the donor's top-level materials become inline definitions under new names."""
    defs = {m.get('name'): m for m in donor_root.findall('material')}
    for ln in links:
        for mat in ln.iter('material'):
            name = mat.get('name')
            if len(mat) == 0 and name in defs:
                for child in defs[name]:
                    mat.append(etree.fromstring(etree.tostring(child)))
            if name:
                mat.set('name', f'{prefix}{name}')


def replace_finger(hand: Hand, finger: str, donor_hand: Hand, donor_finger: str) -> str:
    """Graft `donor_finger` of `donor_hand` onto `hand` where `finger` was mounted.

    The donor chain keeps its size; it is turned so that its finger frame (base, pointing, closing side; see
    `finger_frame`) matches the replaced finger's, so it points and closes the way the original did.
    Grafted joints and links are renamed `<finger>__<donor name>__<original name>`.
    """
    _check_fingers(hand, [finger])
    _check_fingers(donor_hand, [donor_finger])
    donor_chain = donor_hand.mapping.fingers[donor_finger]
    dofs = [j for j in donor_chain if not donor_hand.tree.joints[j].is_mimic]
    if len(dofs) > len(FINGER_RANGES[finger]):
        raise ValueError(f'{donor_hand.name} {donor_finger} has {len(dofs)} independent joints; the {finger} slots '
                         f'hold {len(FINGER_RANGES[finger])}')
    # where the graft goes and how it is turned
    t_base = hand.tree.joints[hand.mapping.fingers[finger][0]]
    d_base = donor_hand.tree.joints[donor_chain[0]]
    F_t = finger_frame(hand, finger)
    T_root_pt = hand.tree.link_poses()[t_base.parent_link]
    F_d = finger_frame(donor_hand, donor_finger)
    T_root_pd = donor_hand.tree.link_poses()[d_base.parent_link]
    origin = np.linalg.inv(T_root_pt) @ F_t @ np.linalg.inv(F_d) @ T_root_pd @ d_base.origin

    root = _parse(hand)
    js, ls = _subtree(root, t_base.name)
    _drop(root, js, ls)
    donor_root = etree.fromstring(donor_hand.xml.encode(), parser=_PARSER)
    d_js, d_ls = _subtree(donor_root, d_base.name)
    taken = {e.get('name') for e in (*root.findall('joint'), *root.findall('link'))}
    prefix = f'{finger}__{donor_hand.name}__'
    rename: dict[str, str] = {}
    for el in (*d_js, *d_ls):
        new, k = f'{prefix}{el.get("name")}', 1
        while new in taken:
            new, k = f'{prefix}{el.get("name")}_{k}', k + 1
        taken.add(new)
        rename[(el.tag, el.get('name'))] = new
    _inline_materials(donor_root, d_ls, prefix)
    for ln in d_ls:
        ln.set('name', rename[('link', ln.get('name'))])
        root.append(ln)
    for j in d_js:
        j.set('name', rename[('joint', j.get('name'))])
        for tag in ('parent', 'child'):
            el = j.find(tag)
            el.set('link', rename.get(('link', el.get('link')), el.get('link')))
        m = j.find('mimic')
        if m is not None:
            if ('joint', m.get('joint')) in rename:
                m.set('joint', rename[('joint', m.get('joint'))])
            else:
                j.remove(m)  # master outside the grafted finger
        root.append(j)
    graft = d_js[0]
    graft.find('parent').set('link', t_base.parent_link)
    o = graft.find('origin')
    if o is None:
        o = etree.SubElement(graft, 'origin')
    o.set('xyz', vec(origin[:3, 3]))
    o.set('rpy', vec(matrix_rpy(origin[:3, :3])))
    fingers = dict(hand.mapping.fingers)
    fingers[finger] = [rename[('joint', j)] for j in donor_chain]
    root.set('name', f'{hand.name}__{finger}_from_{donor_hand.name}_{donor_finger}')
    _embed_mapping(root, hand.mapping.palm_link, _wrist(hand), fingers)
    return _text(root)


__all__ = ['MAPPING_TAG', 'finger_frame', 'fingertip', 'mapping_override', 'remove_fingers',
           'replace_finger', 'scale_fingers', 'strip_mapping']
