"""Test helper: an embedded hand rewritten as a user's hand usually comes, its boxes as mesh files in a folder
beside the URDF, named by paths relative to the URDF file."""

from __future__ import annotations

from pathlib import Path

import trimesh
from lxml import etree

from unimorph_grasp_ros.morphology import embedded_hands_dir


def meshed_hand(folder: Path, name: str = 'barrett_like', mesh_dir: str = 'meshes') -> Path:
    """Write `<folder>/<name>_meshed.urdf` with every <box> replaced by `<mesh filename="meshes/...obj"/>` (the same
    box as an OBJ file in `<folder>/<mesh_dir>`); returns the URDF's path."""
    root = etree.fromstring((embedded_hands_dir() / f'{name}.urdf').read_bytes())
    root.set('name', f'{name}_meshed')
    (folder / mesh_dir).mkdir(parents=True, exist_ok=True)
    for k, box in enumerate(list(root.iter('box'))):
        extents = [float(v) for v in box.get('size').split()]
        rel = f'{mesh_dir}/box_{k:03d}.obj'
        trimesh.creation.box(extents=extents).export(folder / rel)
        geometry = box.getparent()
        geometry.remove(box)
        etree.SubElement(geometry, 'mesh', filename=rel)
    path = folder / f'{name}_meshed.urdf'
    path.write_bytes(etree.tostring(root, xml_declaration=True, encoding='utf-8'))
    return path
