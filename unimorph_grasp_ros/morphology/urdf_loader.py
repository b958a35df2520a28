"""Read a hand URDF from a string or a path, validate it, and resolve every mesh URI to an absolute file.

The node receives URDFs as strings on `robot_description`, so loading never assumes a file on disk; meshes
are looked up on a configurable search path (plus the ROS ament index for `package://` URIs).
"""

from __future__ import annotations

import hashlib
import io
import os
from dataclasses import dataclass, field
from pathlib import Path
from urllib.parse import unquote, urlparse

import yourdfpy
from lxml import etree

from .errors import MalformedURDFError, MeshNotFoundError
from .tree import ACTUATED_TYPES

#: URDF extension element with a hand's canonical mapping (written by morphology/variants.py); stripped on load.
MAPPING_TAG = 'unimorph_mapping'


@dataclass
class LoadedURDF:
    """A validated URDF: the model, its XML with absolute mesh paths, and a content hash."""

    model: yourdfpy.URDF
    xml: str  # mesh filenames rewritten to absolute paths: what pybullet and pytorch-kinematics get
    source_xml: str  # as received, for hashing and round trips
    base_dir: Path | None
    search_paths: list[Path] = field(default_factory=list)
    embedded_mapping: dict | None = None  # from a <unimorph_mapping> element, a map_hand override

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
    roots = linkset - set(children)
    if len(roots) != 1:
        raise MalformedURDFError(f'URDF must form one tree; root candidates: {sorted(roots)}')
    for ln in linkset:  # every link must reach the root without a cycle
        seen, cur = set(), ln
        while cur in children:
            if cur in seen:
                raise MalformedURDFError(f'kinematic loop through link {cur!r}')
            seen.add(cur)
            cur = root.find(f"joint[@name='{children[cur]}']/parent").get('link')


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
    try:
        root = etree.fromstring(text.encode(), parser=etree.XMLParser(remove_comments=True))
    except etree.XMLSyntaxError as exc:
        raise MalformedURDFError(f'URDF is not well-formed XML: {exc}') from exc
    _validate(root)
    embedded = read_embedded_mapping(root)
    for el in root.findall(MAPPING_TAG):  # other parsers warn on unknown tags
        root.remove(el)
    for mesh in root.iter('mesh'):
        fname = mesh.get('filename')
        if not fname:
            raise MalformedURDFError('a <mesh> element has no filename')
        mesh.set('filename', str(resolve_mesh_uri(fname, base_dir, search)))
    xml = etree.tostring(root, encoding='unicode')
    try:
        model = yourdfpy.URDF.load(io.StringIO(xml), build_scene_graph=True, load_meshes=False,
                                   filename_handler=yourdfpy.filename_handler_null)
    except Exception as exc:  # yourdfpy raises assorted errors on bad content
        raise MalformedURDFError(f'URDF could not be parsed: {exc}') from exc
    return LoadedURDF(model=model, xml=xml, source_xml=text, base_dir=base_dir, search_paths=search,
                      embedded_mapping=embedded)
