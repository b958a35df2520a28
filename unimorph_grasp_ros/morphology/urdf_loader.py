"""Read a hand URDF from a string or a path, validate it, and resolve every mesh URI to an absolute file.

The node receives URDFs as strings on `robot_description`, so loading never assumes a file on disk; meshes
are looked up on a configurable search path (plus the ROS ament index for `package://` URIs).
"""

from __future__ import annotations

import hashlib
import io
import logging
import math
import os
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlparse

import yourdfpy
from lxml import etree

from .errors import MalformedURDFError, MeshNotFoundError, UnsupportedHandError
from .tree import ACTUATED_TYPES

_log = logging.getLogger(__name__)

#: URDF extension element with a hand's canonical mapping (written by morphology/variants.py); stripped on load.
MAPPING_TAG = 'unimorph_mapping'

# Size guards: a robot_description arrives from the network, and everything after parsing (mapping, FK, surface
# sampling, one pybullet world per worker) grows with it. Real descriptions are far below these: a humanoid with two
# hands has ~100 joints and ~300 kB of XML; the hands this project ships have <= 30 joints.
MAX_URDF_BYTES = 8 * 1024 * 1024  # XML text of a whole robot_description
MAX_LINKS = 2000  # links (and so joints) in a whole robot_description
MAX_HAND_JOINTS = 64  # actuated joints of the hand subtree that is loaded and mapped


def parse_xml(text: str) -> etree._Element:
    """The root element of URDF text, refused with MalformedURDFError when it is too large or not XML.

    Entities are not expanded and nothing is fetched (an entity "bomb" or an external DTD is malformed input, not
    work); the XML size and element counts are checked before anything walks the tree."""
    size = len(text.encode()) if len(text) <= MAX_URDF_BYTES else len(text)
    if size > MAX_URDF_BYTES:
        raise MalformedURDFError(f'URDF is {size} bytes; at most {MAX_URDF_BYTES} are accepted')
    parser = etree.XMLParser(remove_comments=True, resolve_entities=False, no_network=True, huge_tree=False)
    try:
        root = etree.fromstring(text.encode(), parser=parser)
    except etree.XMLSyntaxError as exc:
        raise MalformedURDFError(f'URDF is not well-formed XML: {exc}') from exc
    if root is None:
        raise MalformedURDFError('URDF text holds no XML element')
    for tag in ('link', 'joint'):
        n = sum(1 for _ in root.iterchildren(tag))
        if n > MAX_LINKS:
            raise MalformedURDFError(f'URDF has {n} <{tag}> elements; at most {MAX_LINKS} are accepted')
    return root


def check_tree(links: set[str], parent_of: dict[str, str]) -> str:
    """The root link of a link tree given child -> parent, or MalformedURDFError naming the loop or the roots."""
    roots = links - set(parent_of)
    if len(roots) != 1:
        raise MalformedURDFError(f'URDF must form one tree; root candidates: {sorted(roots)[:10]}'
                                 + (f' and {len(roots) - 10} more' if len(roots) > 10 else ''))
    reaches: set[str] = set(roots)
    for ln in links:  # every link must reach the root without a cycle
        path, cur = [], ln
        while cur not in reaches:
            if cur in path:
                raise MalformedURDFError(f'kinematic loop through link {cur!r}')
            path.append(cur)
            cur = parent_of[cur]
        reaches.update(path)
    return next(iter(roots))


def _numbers(el: etree._Element | None, attr: str, what: str, count: int | None = 3) -> list[float]:
    """Finite numbers of an attribute (NaN and inf would poison FK, the optimizer and pybullet alike)."""
    raw = el.get(attr) if el is not None else None
    if raw is None:
        return []
    try:
        values = [float(v) for v in raw.split()]
    except ValueError as exc:
        raise MalformedURDFError(f'{what}: non-numeric {attr}={raw!r}') from exc
    if count is not None and len(values) != count:
        raise MalformedURDFError(f'{what}: {attr} needs {count} numbers, got {raw!r}')
    if not all(math.isfinite(v) for v in values):
        raise MalformedURDFError(f'{what}: {attr}={raw!r} is not finite')
    return values


def _check_numbers(root: etree._Element) -> None:
    """Every number FK, mapping and simulation read is finite and usable: origins, axes, limits, mimic, shapes."""
    for el in root.iter('origin'):
        owner = next((a for a in el.iterancestors() if a.get('name')), None)
        what = f'<origin> in <{owner.tag} name={owner.get("name")!r}>' if owner is not None else '<origin>'
        _numbers(el, 'xyz', what)
        _numbers(el, 'rpy', what)
    for j in root.iterchildren('joint'):
        what = f'joint {j.get("name")!r}'
        axis = _numbers(j.find('axis'), 'xyz', what)
        if axis and j.get('type') in ACTUATED_TYPES and math.hypot(*axis) < 1e-6:
            raise MalformedURDFError(f'{what}: <axis xyz="{j.find("axis").get("xyz")}"> has no direction')
        lim = j.find('limit')
        for attr in ('lower', 'upper', 'effort', 'velocity'):
            _numbers(lim, attr, what, count=1)
        mimic = j.find('mimic')
        if mimic is not None:
            _numbers(mimic, 'multiplier', what, count=1)
            _numbers(mimic, 'offset', what, count=1)
    for tag, attrs in (('box', ('size',)), ('cylinder', ('radius', 'length')), ('sphere', ('radius',)),
                       ('mesh', ('scale',))):
        for el in root.iter(tag):
            for attr in attrs:
                values = _numbers(el, attr, f'<{tag}>', count=3 if attr in ('size', 'scale') else 1)
                if tag != 'mesh' and values and not all(v > 0 for v in values):
                    raise MalformedURDFError(f'<{tag}> {attr}={el.get(attr)!r} must be positive')
                if tag == 'mesh' and values and not all(values):
                    raise MalformedURDFError(f'<mesh> scale={el.get(attr)!r} has a zero factor')


@dataclass
class LoadedURDF:
    """A validated URDF: the model, its XML with absolute mesh paths, and a content hash."""

    model: yourdfpy.URDF
    xml: str  # mesh filenames rewritten to absolute paths: what pybullet and pytorch-kinematics get
    source_xml: str  # as received, for hashing and round trips
    base_dir: Path | None
    search_paths: list[Path] = field(default_factory=list)
    embedded_mapping: dict | None = None  # from a <unimorph_mapping> element, a map_hand override
    warnings: list[str] = field(default_factory=list)  # e.g. visual meshes not found (left out)

    @property
    def name(self) -> str:
        return self.model.robot.name

    @property
    def sha1(self) -> str:
        return hashlib.sha1(self.source_xml.encode()).hexdigest()


def _ament_share_dirs(package: str) -> list[Path]:
    out = []
    for prefix in os.environ.get('AMENT_PREFIX_PATH', '').split(os.pathsep):
        if prefix:
            out.append(Path(prefix) / 'share' / package)
    return out


def resolve_mesh_uri(uri: str, base_dir: Path | None, search_paths: list[Path]) -> Path:
    """Map a URDF mesh filename (package://, file://, relative or absolute) to an existing file."""
    tried: list[Path] = []
    parsed = urlparse(uri)
    if parsed.scheme == 'package':
        package, rel = parsed.netloc, unquote(parsed.path).lstrip('/')
        roots = [p / package for p in search_paths] + list(search_paths) + _ament_share_dirs(package)
        if base_dir is not None:
            roots += [base_dir, base_dir.parent, base_dir / package]
        candidates = [r / rel for r in roots]
    elif parsed.scheme == 'file':
        candidates = [Path(unquote(parsed.path))]
    elif parsed.scheme and len(parsed.scheme) > 1:
        raise MeshNotFoundError(f'mesh URI scheme {parsed.scheme!r} is not supported: {uri}')
    else:
        path = Path(uri)
        if path.is_absolute():
            candidates = [path]
        else:
            roots = ([base_dir] if base_dir is not None else []) + list(search_paths)
            candidates = [r / path for r in roots]
    for c in candidates:
        tried.append(c)
        if c.is_file():
            return c.resolve()
    where = ', '.join(str(t) for t in tried) or 'no search path given'
    raise MeshNotFoundError(f'mesh {uri!r} not found (tried: {where}); add its folder to the mesh search paths')


def _validate(root: etree._Element) -> None:
    if root.tag != 'robot':
        raise MalformedURDFError(f'root element is <{root.tag}>, expected <robot>')
    links = [e.get('name') for e in root.findall('link')]
    if not links:
        raise MalformedURDFError('URDF has no <link> elements')
    if len(set(links)) != len(links):
        raise MalformedURDFError('URDF has duplicate link names')
    linkset = set(links)
    children: dict[str, str] = {}
    joint_names = set()
    for j in root.findall('joint'):
        name, jtype = j.get('name'), j.get('type')
        if not name:
            raise MalformedURDFError('a <joint> has no name')
        if name in joint_names:
            raise MalformedURDFError(f'duplicate joint name {name!r}')
        joint_names.add(name)
        parent, child = j.find('parent'), j.find('child')
        if parent is None or child is None:
            raise MalformedURDFError(f'joint {name!r} lacks <parent> or <child>')
        p, c = parent.get('link'), child.get('link')
        for ln in (p, c):
            if ln not in linkset:
                raise MalformedURDFError(f'joint {name!r} refers to unknown link {ln!r}')
        if c in children:
            raise MalformedURDFError(f'link {c!r} has two parent joints ({children[c]!r}, {name!r})')
        children[c] = name
        if jtype not in (*ACTUATED_TYPES, 'fixed', 'floating', 'planar'):
            raise MalformedURDFError(f'joint {name!r} has unknown type {jtype!r}')
        if jtype in ('floating', 'planar'):  # a free body inside the hand: FK and the simulation have no such joint
            raise UnsupportedHandError(f'joint {name!r} is {jtype}: a hand may hold revolute, continuous, prismatic '
                                       'and fixed joints (set hand_root_link below a floating base)')
        if jtype in ('revolute', 'prismatic'):
            lim = j.find('limit')
            if lim is None or lim.get('lower') is None or lim.get('upper') is None:
                raise MalformedURDFError(f'joint {name!r} ({jtype}) needs <limit lower= upper=>')
            try:
                lo, hi = float(lim.get('lower')), float(lim.get('upper'))
            except ValueError as exc:
                raise MalformedURDFError(f'joint {name!r} has non-numeric limits') from exc
            if not lo <= hi:
                raise MalformedURDFError(f'joint {name!r} has lower limit {lo} > upper {hi}')
    parents = {j.find('child').get('link'): j.find('parent').get('link') for j in root.findall('joint')}
    check_tree(linkset, parents)
    actuated = {j.get('name') for j in root.findall('joint') if j.get('type') in ACTUATED_TYPES}
    if len(actuated) > MAX_HAND_JOINTS:
        raise MalformedURDFError(f'the hand has {len(actuated)} actuated joints; at most {MAX_HAND_JOINTS} are '
                                 'accepted (for a whole robot, set hand_root_link to the hand\'s root link)')
    for j in root.findall('joint'):
        mimic = j.find('mimic')
        if mimic is not None and mimic.get('joint') == j.get('name'):
            raise MalformedURDFError(f'joint {j.get("name")!r} mimics itself')
        if mimic is not None and mimic.get('joint') not in actuated:
            raise MalformedURDFError(f'joint {j.get("name")!r} mimics {mimic.get("joint")!r}, which is not an '
                                     'actuated joint of the hand')
    _check_numbers(root)


def read_embedded_mapping(root: etree._Element) -> dict | None:
    """The `<unimorph_mapping palm_link=..><group name=..><joint name=../>..` element as a map_hand override."""
    el = root.find(MAPPING_TAG)
    if el is None:
        return None
    groups = {g.get('name'): [j.get('name') for j in g.findall('joint')] for g in el.findall('group')}
    return {'palm_link': el.get('palm_link'), 'wrist': groups.pop('wrist', []), 'fingers': groups,
            '_source': f'<{MAPPING_TAG}> of {root.get("name")}'}


def load_urdf(source: str | os.PathLike, mesh_search_paths: list[str | os.PathLike] | None = None) -> LoadedURDF:
    """Load a URDF from XML text or a file path; raise MalformedURDFError / MeshNotFoundError with the reason."""
    search = [Path(p) for p in (mesh_search_paths or [])]
    base_dir: Path | None = None
    text = str(source)
    if not text.lstrip().startswith('<'):
        path = Path(text)
        if not path.is_file():
            raise MalformedURDFError(f'URDF path {text!r} does not exist (and the text is not XML)')
        base_dir = path.resolve().parent
        text = path.read_text()
    root = parse_xml(text)
    _validate(root)
    embedded = read_embedded_mapping(root)
    for el in root.findall(MAPPING_TAG):  # other parsers warn on unknown tags
        root.remove(el)
    warnings: list[str] = []
    for mesh in list(root.iter('mesh')):
        fname = mesh.get('filename')
        if not fname:
            raise MalformedURDFError('a <mesh> element has no filename')
        try:
            mesh.set('filename', str(resolve_mesh_uri(fname, base_dir, search)))
        except MeshNotFoundError as exc:
            visual = next((a for a in mesh.iterancestors() if a.tag in ('visual', 'collision')), None)
            if visual is None or visual.tag != 'visual':
                raise  # collision geometry is what the planner and the verifier use: it must be there
            # a missing visual only costs pictures: drop it, say so
            link = visual.getparent()
            link.remove(visual)
            warnings.append(f'link {link.get("name")!r}: visual mesh left out: {exc}')
    xml = etree.tostring(root, encoding='unicode')
    try:
        model = yourdfpy.URDF.load(io.StringIO(xml), build_scene_graph=True, load_meshes=False,
                                   filename_handler=yourdfpy.filename_handler_null)
    except Exception as exc:  # yourdfpy raises assorted errors on bad content
        raise MalformedURDFError(f'URDF could not be parsed: {exc}') from exc
    for w in warnings:
        _log.warning(w)
    return LoadedURDF(model=model, xml=xml, source_xml=text, base_dir=base_dir, search_paths=search,
                      embedded_mapping=embedded, warnings=warnings)
