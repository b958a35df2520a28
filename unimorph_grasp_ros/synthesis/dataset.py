"""Grasp dataset on disk: hand URDFs, shards of verified grasps, a manifest; `load_records` reads it back.

Layout of a dataset root (see docs/synthesis.md):
    manifest.json              num_grasps, per_hand, hands, shards, objects per split, generator settings, command
    hands/<hand_id>.urdf       every hand used (hand_id = <urdf name>-<sha1[:10]>), so the set is self-contained
    shards/<hand_id>/<k>.npz   one hand, a few objects; written atomically, so an existing file is a finished shard
Each shard holds one row per verified grasp (RECORD_FIELDS) plus `meta` (JSON: hand, per-object statistics).
"""

from __future__ import annotations

import hashlib
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..morphology import NUM_SLOTS, Hand, load_hand
from .catalog import all_objects, split_of

FORMAT = 'unimorph-grasps'
VERSION = 1
RECORD_FIELDS = {
    'object_id': 'str: object of the set (synthesis.catalog)',
    'object_scale': 'float32: largest extent of the object in m (normalized mesh x scale)',
    't': 'float32 (3,): root-link position in the object frame (m)',
    'rot6d': 'float32 (6,): first two columns of the root-link rotation',
    'angles': 'float32 (24,): canonical joint angles (rad), 0 in inactive slots',
    'mask_bits': 'int64: 24-bit active-slot mask, bit i = slot i',
    'joints': "float32 (J,): the hand's own joints, URDF order, mimic joints filled in",
    'quaternion': 'float32 (4,): root-link rotation x, y, z, w',
    'displacement': 'float32: object displacement after the six forces (m)',
    'quality': 'float32: verifier quality 0..1 (1 - worst displacement / threshold)',
    'penetration': 'float32: hand-object penetration at the start as pybullet reads it (m)',
    'grasp_displacement': 'float32: object motion during the squeeze (m)',
    'rotation_deg': 'float32: object rotation over the test (deg)',
    'contacts': 'int16: hand-object contact points after the squeeze',
    'energy': 'float32: final optimization energy',
    'contact_distance': 'float32: worst required contact distance before the squeeze (m)',
    'sim_seconds': 'float32: simulation time of the check (s)',
    'robust': 'int8: verdict of the robust profile (1 pass, 0 fail, -1 not run)',
}


@dataclass(frozen=True)
class ShardPlan:
    hand_id: str
    index: int
    object_ids: tuple[str, ...]

    @property
    def relpath(self) -> str:
        return f'shards/{self.hand_id}/{self.index:04d}.npz'


def hand_objects(hand: Hand, split: str, count: int) -> list[str]:
    """A hand's own deterministic subset of a split's objects: different hands see different objects, so a few
    dozen objects per hand still cover the whole set."""
    ids = [o.object_id for o in all_objects() if o.split == split]
    ids.sort(key=lambda oid: hashlib.sha1(f'{hand.sha1}/{oid}'.encode()).hexdigest())
    return ids[:count] if count > 0 else ids


def plan_shards(hands: list[Hand], split: str, objects_per_hand: int, shard_size: int) -> list[ShardPlan]:
    """All shards of a run; the same arguments always give the same plan (resume relies on it). Ordered shard
    index first, so every hand grows together and a run cut short still covers all hands."""
    out = []
    for hand in hands:
        ids = hand_objects(hand, split, objects_per_hand)
        for k in range(0, len(ids), shard_size):
            out.append(ShardPlan(hand.hand_id, k // shard_size, tuple(ids[k:k + shard_size])))
    order = {h.hand_id: i for i, h in enumerate(hands)}
    return sorted(out, key=lambda p: (p.index, order[p.hand_id]))


def write_hand(root: Path, hand: Hand, source: str, mesh_paths: tuple[str, ...] | list[str] = ()) -> None:
    """Keep the hand's URDF (its original text), where it came from and the folders its meshes are found in
    (a URDF file's own folder: relative mesh paths) next to the shards."""
    d = Path(root) / 'hands'
    d.mkdir(parents=True, exist_ok=True)
    path = d / f'{hand.hand_id}.urdf'
    if not path.is_file():
        _atomic_write_text(path, hand.urdf.source_xml)  # the text the sha1 is of
        info = {'source': source, 'name': hand.name, 'sha1': hand.sha1}
        if mesh_paths:
            info['mesh_paths'] = [str(p) for p in mesh_paths]
        _atomic_write_text(d / f'{hand.hand_id}.json', json.dumps(info, indent=1))


def hand_mesh_paths(root: Path, hand_id: str) -> tuple[str, ...]:
    """The mesh folders recorded for a dataset's hand (none for hands without mesh files)."""
    path = Path(root) / 'hands' / f'{hand_id}.json'
    return tuple(json.loads(path.read_text()).get('mesh_paths', ())) if path.is_file() else ()


def load_dataset_hand(root: Path, hand_id: str, mesh_paths: tuple[str, ...] | list[str] = ()) -> Hand:
    """A dataset's hand from its own URDF copy, meshes looked up in its recorded folders, then `mesh_paths`."""
    return load_hand((Path(root) / 'hands' / f'{hand_id}.urdf').read_text(),
                     mesh_search_paths=[*hand_mesh_paths(root, hand_id), *mesh_paths])


def write_shard(root: Path, plan: ShardPlan, hand: Hand, results: list) -> Path:
    """Concatenate the jobs' records into one compressed shard, written atomically (tmp file + rename)."""
    path = Path(root) / plan.relpath
    path.parent.mkdir(parents=True, exist_ok=True)
    cols: dict[str, list[np.ndarray]] = {}
    for r in results:
        for k, v in r.records.items():
            cols.setdefault(k, []).append(v)
    arrays = {k: np.concatenate(v) for k, v in cols.items()}
    if 'object_id' in arrays:  # a fixed-width text column (empty jobs contribute '<U1')
        arrays['object_id'] = arrays['object_id'].astype('<U24')
    meta = {'hand_id': hand.hand_id, 'hand_name': hand.name, 'hand_sha1': hand.sha1,
            'joint_names': hand.joint_names, 'num_grasps': int(len(arrays.get('t', ()))),
            'objects': [{'object_id': r.object_id, 'scale': r.scale, 'candidates': r.candidates,
                         'plausible': r.plausible, 'checked': r.checked, 'verified': r.verified,
                         'seconds_optimize': round(r.seconds_optimize, 3),
                         'seconds_verify': round(r.seconds_verify, 3)} for r in results]}
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')  # never matches shards/*/*.npz
    with open(tmp, 'wb') as f:
        np.savez_compressed(f, meta=np.array(json.dumps(meta)), **arrays)
    os.replace(tmp, path)
    return path


def shard_meta(path: Path) -> dict:
    with np.load(path, allow_pickle=False) as z:
        return json.loads(str(z['meta']))


def update_manifest(root: Path, extra: dict | None = None) -> dict:
    """Rebuild manifest.json from the shards present (cheap: only their metadata is read)."""
    root = Path(root)
    old = json.loads((root / 'manifest.json').read_text()) if (root / 'manifest.json').is_file() else {}
    shards, per_hand, objects = [], {}, set()
    for path in sorted((root / 'shards').glob('*/[0-9]*.npz')):
        meta = shard_meta(path)
        n = meta['num_grasps']
        per_hand[meta['hand_id']] = per_hand.get(meta['hand_id'], 0) + n
        objects.update(o['object_id'] for o in meta['objects'] if o['verified'] > 0)
        shards.append({'file': str(path.relative_to(root)), 'hand_id': meta['hand_id'], 'num_grasps': n,
                       'candidates': sum(o['candidates'] for o in meta['objects']),
                       'objects': len(meta['objects'])})
    hands = {}
    for p in sorted((root / 'hands').glob('*.json')):
        info = json.loads(p.read_text())
        hands[p.stem] = {**info, 'urdf': f'hands/{p.stem}.urdf'}
    manifest = {**old, **(extra or {})}
    manifest.update({
        'format': FORMAT, 'version': VERSION, 'updated': time.strftime('%Y-%m-%dT%H:%M:%SZ', time.gmtime()),
        'num_grasps': int(sum(per_hand.values())), 'per_hand': dict(sorted(per_hand.items())),
        'num_hands': len(per_hand), 'num_objects_with_grasps': len(objects),
        'objects_with_grasps_by_split': {s: sum(split_of(o) == s for o in objects) for s in ('train', 'val', 'test')},
        'hands': hands, 'shards': shards, 'fields': RECORD_FIELDS,
    })
    _atomic_write_text(root / 'manifest.json', json.dumps(manifest, indent=1))
    return manifest


def _atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(f'.{path.name}.{os.getpid()}.tmp')
    tmp.write_text(text)
    os.replace(tmp, path)


# -- loading --------------------------------------------------------------------------------------------------

def load_records(root: str | os.PathLike, split: str | None = 'train', hands: list[str] | None = None,
                 remap: bool = True, mesh_paths: tuple[str, ...] | list[str] = ()) -> dict:
    """All records of a dataset as numpy arrays (joints left out: their width differs per hand), plus
    `hand_index` into the returned `hand_ids`. `split` filters by object split (None keeps all). With `remap`,
    canonical angles and masks are recomputed from each grasp's own joints with the current canonical mapping,
    so a dataset stays valid when the mapping rules improve after it was made. `mesh_paths`: more mesh folders for
    hands whose recorded ones moved."""
    root = Path(root)
    manifest = json.loads((root / 'manifest.json').read_text())
    hand_ids = sorted(manifest['per_hand']) if hands is None else list(hands)
    cols: dict[str, list[np.ndarray]] = {}
    hands_loaded: dict[str, Hand] = {}
    for entry in manifest['shards']:
        if entry['hand_id'] not in hand_ids or entry['num_grasps'] == 0:
            continue
        with np.load(root / entry['file'], allow_pickle=False) as z:
            keep = np.ones(entry['num_grasps'], dtype=bool) if split is None else \
                np.array([split_of(o) == split for o in z['object_id']], dtype=bool)
            for k in z.files:
                if k not in ('meta', 'joints'):
                    cols.setdefault(k, []).append(z[k][keep])
            if remap:
                hid = entry['hand_id']
                if hid not in hands_loaded:  # once per call: more hands than load_hand's cache holds
                    hands_loaded[hid] = load_dataset_hand(root, hid, mesh_paths)
                hand = hands_loaded[hid]
                cols['angles'][-1] = np.asarray(hand.joints_to_canonical(z['joints'][keep]), dtype=np.float32)
                bits = int(sum(1 << i for i, m in enumerate(hand.mapping.mask) if m))
                cols['mask_bits'][-1] = np.full(int(keep.sum()), bits, dtype=np.int64)
            cols.setdefault('hand_index', []).append(np.full(int(keep.sum()), hand_ids.index(entry['hand_id'])))
    out = {k: np.concatenate(v) for k, v in cols.items()}
    out['hand_ids'] = hand_ids
    return out


def unpack_mask(bits: np.ndarray) -> np.ndarray:
    """(N,) 24-bit integers -> (N, 24) bool."""
    return (np.asarray(bits, dtype=np.int64)[:, None] >> np.arange(NUM_SLOTS)) & 1 == 1
