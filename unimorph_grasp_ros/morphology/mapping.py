"""Automatic canonical mapping (paper Sec. 3.2, Appendix A): URDF tree -> palm -> finger chains -> slots.

Rules: actuated joints before the palm are wrist joints (at most 2); each branch off the palm is a finger;
the thumb is the finger whose base lies farthest from the line through the other fingers' bases; the other
fingers take index, middle, ring, pinky in order across the palm starting next to the thumb. Each chain
fills its slots from the base; excess distal slots are masked. Mimic joints are coupled, never slots, but a
branch made only of mimic joints is still a finger (the second jaw of a gripper driven by one motor: a two-finger
gripper maps to the thumb, which holds the actuated joint, and one finger without slots), unless it is a linkage
bar: a mimic-only branch that reaches less than LINKAGE_REACH of the nearest finger's reach joins that finger
(`CanonicalMapping.linkages`; the inner knuckles of four-bar fingers).
A YAML override (config/hands/*.yaml) pins chains or slots by joint name where the heuristics need help.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from .canonical import FINGER_RANGES, NON_THUMB_FINGERS, NUM_SLOTS, SLOT_NAMES
from .errors import UnsupportedHandError
from .geometry import link_mesh
from .tree import HandTree

LINKAGE_REACH = 0.7  # a mimic-only branch reaching less than this share of its neighbour finger is a linkage bar


@dataclass
class CanonicalMapping:
    """Which of the hand's joints sits in each of the 24 canonical slots."""

    slot_joint: list[str | None]
    palm_link: str
    fingers: dict[str, list[str]] = field(default_factory=dict)  # canonical finger -> actuated chain (mimic incl.)
    source: str = 'auto'  # 'auto' or the override file
    linkages: dict[str, list[str]] = field(default_factory=dict)  # finger -> mimic-only bars that move with it

    @property
    def mask(self) -> np.ndarray:
        return np.array([j is not None for j in self.slot_joint], dtype=bool)

    def slot_of(self, joint: str) -> int | None:
        try:
            return self.slot_joint.index(joint)
        except ValueError:
            return None

    def as_dict(self) -> dict[str, str | None]:
        return dict(zip(SLOT_NAMES, self.slot_joint))


def _joint_positions(tree: HandTree, poses: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """Joint-frame origins of every actuated joint, root frame, for link `poses` (HandTree.link_poses)."""
    return {name: (poses[j.parent_link] @ j.origin)[:3, 3] for name, j in tree.joints.items()}


def _tip_position(tree: HandTree, poses: dict[str, np.ndarray], chain: list[str]) -> np.ndarray:
    last = tree.joints[chain[-1]].child_link
    return poses[tree.body_links(last)[-1]][:3, 3]


def _find_palm(tree: HandTree) -> tuple[str, list[str], list[str]]:
    """Walk from the root while the structure is a single chain; the first branching body is the palm."""
    wrist: list[str] = []
    link = tree.root_link
    while True:
        branches = tree.branches(link)
        if not branches:
            if not wrist:
                raise UnsupportedHandError('URDF has no actuated joints: nothing to map')
            raise UnsupportedHandError(
                f'no branching: the {len(wrist)} actuated joints form a single chain, so no palm with fingers '
                'was found (one finger, or a gripper with one moving jaw); give the chains in a YAML override')
        if len(branches) >= 2:
            return link, wrist, branches
        wrist.append(branches[0])
        link = tree.joints[branches[0]].child_link


def _chain(tree: HandTree, base: str) -> list[str]:
    chain = [base]
    while True:
        nxt = tree.branches(tree.joints[chain[-1]].child_link)
        if not nxt:
            return chain
        if len(nxt) > 1:
            raise UnsupportedHandError(
                f'finger starting at joint {base!r} branches again below {chain[-1]!r} ({nxt}); '
                'pin its chain in a YAML override')
        chain.append(nxt[0])


def _dofs(tree: HandTree, chain: list[str]) -> list[str]:
    return [j for j in chain if not tree.joints[j].is_mimic]


def _line_distance(p: np.ndarray, pts: np.ndarray) -> float:
    """Distance of p from the principal line through pts (or from the point, if only one)."""
    c = pts.mean(0)
    if len(pts) < 2:
        return float(np.linalg.norm(p - c))
    d = np.linalg.svd(pts - c)[2][0]
    r = p - c
    return float(np.linalg.norm(r - d * (r @ d)))


def _closing_vector(tree: HandTree, chain: list[str]) -> np.ndarray:
    """Unit displacement of the fingertip when the chain's flexion joints move toward their larger-range limit.

    Fingers curl toward the palm in parallel; an opposed thumb curls toward the fingers, so its vector points the
    other way. Near-symmetric joints (abduction, |lower + upper| small) are left at rest: their side is arbitrary.
    """
    base = tree.zero_configuration()
    tip0 = _tip_position(tree, tree.link_poses(base), chain)
    closed = dict(base)
    for name in _dofs(tree, chain):
        j = tree.joints[name]
        if abs(j.upper + j.lower) < 0.2 * (j.upper - j.lower):
            continue
        closed[name] = 0.5 * (j.upper if abs(j.upper) >= abs(j.lower) else j.lower)
    v = _tip_position(tree, tree.link_poses(closed), chain) - tip0
    n = np.linalg.norm(v)
    return v / n if n > 1e-9 else v


def _pick_thumb(tree: HandTree, chains: list[list[str]], bases: np.ndarray, tips: np.ndarray) -> int:
    n = len(chains)
    if n == 2:  # two fingers: the one with more independent joints; a tie goes to the one listed last
        return max(range(n), key=lambda i: (len(_dofs(tree, chains[i])), i))
    # (a) the thumb stands apart from the row the other fingers' bases and mid-chains form;
    # (b) it closes against the fingers: its closing vector opposes theirs.
    feats = (bases + tips) / 2.0
    apart = np.array([_line_distance(bases[k], np.delete(bases, k, 0))
                      + _line_distance(feats[k], np.delete(feats, k, 0)) for k in range(n)])
    apart = apart / max(apart.max(), 1e-12)
    c = np.array([_closing_vector(tree, ch) for ch in chains])
    cos = c @ c.T
    oppose = np.array([-np.delete(cos[k], k).mean() for k in range(n)])
    return int(np.argmax(apart + oppose))


def _order_fingers(others: list[int], bases: np.ndarray, tips: np.ndarray, thumb_base: np.ndarray) -> list[int]:
    """Order the non-thumb fingers across the palm, index first: the end of the row on the thumb's side.
    Positions are taken across the fingers' pointing direction, so a low metacarpal base (Shadow LFJ5) or a low
    thumb does not tilt the row. When the thumb sits mid-row (Barrett-like), URDF order decides."""
    if len(others) < 2:
        return others
    u = (tips[others] - bases[others]).mean(0)
    u = u / max(np.linalg.norm(u), 1e-12)
    across = np.eye(3) - np.outer(u, u)
    pts = bases[others] @ across
    thumb_base = thumb_base @ across
    c = pts.mean(0)
    d = np.linalg.svd(pts - c)[2][0]
    proj = (pts - c) @ d
    order = list(np.argsort(proj, kind='stable'))
    half = (proj.max() - proj.min()) / 2
    side = float((thumb_base - c) @ d)
    if abs(side) < 0.1 * half:  # no side: keep URDF order of the row ends
        if others[order[0]] > others[order[-1]]:
            order = order[::-1]
    elif side > 0:
        order = order[::-1]
    return [others[i] for i in order]


def _assign_fingers(tree: HandTree, chains: list[list[str]]) -> dict[str, list[str]]:
    poses = tree.link_poses()  # zero configuration
    pos = _joint_positions(tree, poses)
    bases = np.array([pos[c[0]] for c in chains])
    tips = np.array([_tip_position(tree, poses, c) for c in chains])
    n = len(chains)
    if n > 5:
        raise UnsupportedHandError(f'{n} fingers found; the canonical layout has at most 5 (thumb + 4)')
    thumb = _pick_thumb(tree, chains, bases, tips)
    others = _order_fingers([i for i in range(n) if i != thumb], bases, tips, bases[thumb])
    out = {'thumb': chains[thumb]}
    names = list(NON_THUMB_FINGERS[:len(others)])
    # a five-joint finger at the far end of the row is a pinky with a metacarpal joint (LF has 5 slots)
    if others and len(_dofs(tree, chains[others[-1]])) == len(FINGER_RANGES['pinky']):
        names[-1] = 'pinky'
    for name, idx in zip(names, others):
        out[name] = chains[idx]
    return out


def _fill_slots(tree: HandTree, wrist: list[str], fingers: dict[str, list[str]]) -> list[str | None]:
    slots: list[str | None] = [None] * NUM_SLOTS
    groups = {'wrist': _dofs(tree, wrist), **{f: _dofs(tree, c) for f, c in fingers.items()}}
    for group, dofs in groups.items():
        rng = FINGER_RANGES[group]
        if len(dofs) > len(rng):
            raise UnsupportedHandError(
                f'{group} has {len(dofs)} independent joints ({dofs}) but the canonical layout has {len(rng)} '
                'slots for it; use a YAML override that drops or regroups joints')
        for slot, joint in zip(rng, dofs):
            slots[slot] = joint
    return slots


def map_hand(tree: HandTree, override: dict | None = None) -> CanonicalMapping:
    """Map a hand onto the canonical slots, automatically or as an override dictionary says."""
    if override:
        return _apply_override(tree, override)
    palm, wrist, bases = _find_palm(tree)
    if len(wrist) > 2:
        raise UnsupportedHandError(
            f'{len(wrist)} actuated joints before the palm ({wrist}); the canonical layout has 2 wrist slots. '
            'Publish the hand without its arm, or pin the mapping in a YAML override')
    chains = [_chain(tree, b) for b in bases]
    if not any(_dofs(tree, c) for c in chains):
        raise UnsupportedHandError(f'no finger below palm {palm!r} has an independent joint (every joint is mimic)')
    chains, bars = _split_linkages(tree, chains)
    if len(chains) < 2:
        raise UnsupportedHandError(f'only {len(chains)} finger below palm {palm!r}')
    fingers = _assign_fingers(tree, chains)
    linkages: dict[str, list[str]] = {}
    for bar, owner in bars:
        name = next(f for f, c in fingers.items() if c == owner)
        linkages.setdefault(name, []).extend(bar)
    return CanonicalMapping(_fill_slots(tree, wrist, fingers), palm, fingers, linkages=linkages)


def _reach(tree: HandTree, poses: dict[str, np.ndarray], chain: list[str]) -> float:
    """How far the chain's geometry extends from its base joint (m, zero configuration)."""
    base = _joint_positions(tree, poses)[chain[0]]
    far = 0.0
    for name in chain:
        for ln in tree.body_links(tree.joints[name].child_link):
            mesh = link_mesh(tree.model.link_map[ln])
            pts = poses[ln][:3, 3][None] if mesh is None else \
                np.asarray(mesh.bounds, dtype=float) @ poses[ln][:3, :3].T + poses[ln][:3, 3]
            far = max(far, float(np.linalg.norm(pts - base, axis=1).max()))
    return far


Chains = list[list[str]]


def _split_linkages(tree: HandTree, chains: Chains) -> tuple[Chains, list[tuple[list[str], list[str]]]]:
    """(fingers, [(bar, owning finger)]): a mimic-only chain is a linkage bar of the finger whose base is nearest,
    when that finger reaches farther than the bar by 1 / LINKAGE_REACH."""
    poses = tree.link_poses()
    pos = _joint_positions(tree, poses)
    reach = [_reach(tree, poses, c) for c in chains]
    bars: list[tuple[int, int]] = []
    for i, c in enumerate(chains):
        if _dofs(tree, c):
            continue
        others = [k for k in range(len(chains)) if k != i]
        if not others:
            continue
        k = min(others, key=lambda k: float(np.linalg.norm(pos[chains[k][0]] - pos[c[0]])))
        if reach[i] < LINKAGE_REACH * reach[k]:
            bars.append((i, k))
    barset = {i for i, _ in bars}
    owners = {i: k for i, k in bars}
    for i in list(owners):  # a bar next to another bar belongs to that bar's finger
        seen = {i}
        while owners[i] in barset and owners[i] not in seen:
            seen.add(owners[i])
            owners[i] = owners[owners[i]]
    fingers = [c for i, c in enumerate(chains) if i not in barset]
    return fingers, [(chains[i], chains[k]) for i, k in owners.items() if k not in barset]


def _apply_override(tree: HandTree, override: dict) -> CanonicalMapping:
    src = str(override.get('_source', 'override'))
    known = set(tree.joints)
    slots: list[str | None] = [None] * NUM_SLOTS
    fingers: dict[str, list[str]] = {}
    if 'fingers' in override or 'wrist' in override:
        for group in ('wrist', 'thumb', *NON_THUMB_FINGERS):
            chain = list(override.get('fingers', {}).get(group, [])) if group != 'wrist' else list(
                override.get('wrist', []))
            bad = [j for j in chain if j not in known]
            if bad:
                raise UnsupportedHandError(f'override {src}: unknown joints {bad} for {group}')
            if chain and group != 'wrist':
                fingers[group] = chain
        slots = _fill_slots(tree, list(override.get('wrist', [])), fingers)
    for slot, joint in (override.get('slots') or {}).items():
        if slot not in SLOT_NAMES:
            raise UnsupportedHandError(f'override {src}: unknown slot {slot!r} (valid: {SLOT_NAMES})')
        if joint is not None and (joint not in known or tree.joints[joint].is_mimic):
            raise UnsupportedHandError(f'override {src}: {joint!r} is not an independent actuated joint')
        slots[SLOT_NAMES.index(slot)] = joint
    used = [j for j in slots if j is not None]
    if len(set(used)) != len(used):
        raise UnsupportedHandError(f'override {src}: a joint is placed in two slots')
    if not fingers:  # derive chains from slots so that variants and rendering still know fingers
        fingers = {f: [slots[i] for i in r if slots[i]] for f, r in FINGER_RANGES.items()
                   if f != 'wrist' and any(slots[i] for i in r)}
    palm = override.get('palm_link') or _find_palm_safe(tree)
    return CanonicalMapping(slots, palm, fingers, source=src)


def _find_palm_safe(tree: HandTree) -> str:
    try:
        return _find_palm(tree)[0]
    except UnsupportedHandError:
        return tree.root_link


def load_override(path: str | Path) -> dict:
    """Read a mapping override YAML: keys `fingers` ({thumb: [..], index: [..]}), `wrist`, `slots`, `palm_link`."""
    path = Path(path)
    data = yaml.safe_load(path.read_text()) or {}
    if not isinstance(data, dict):
        raise UnsupportedHandError(f'override {path}: expected a mapping at the top level')
    data['_source'] = str(path)
    return data


def find_override(hand_name: str, search_dirs: list[str | Path]) -> dict | None:
    """The override file `<dir>/<hand_name>.yaml` from the first directory that has one."""
    for d in search_dirs:
        p = Path(d) / f'{hand_name}.yaml'
        if p.is_file():
            return load_override(p)
    return None
