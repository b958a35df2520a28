"""Dataset engine: object set and splits, shards + manifest, resume skips finished shards, loader shapes and masks."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest
import torch

from unimorph_grasp_ros.cli import main as cli_main
from unimorph_grasp_ros.morphology import NUM_SLOTS, load_hand
from unimorph_grasp_ros.morphology.rotations import matrix_to_quaternion
from unimorph_grasp_ros.synthesis import catalog as O
from unimorph_grasp_ros.synthesis import generate as gen
from unimorph_grasp_ros.synthesis.dataset import load_records, plan_shards, unpack_mask
from unimorph_grasp_ros.synthesis.engine import EngineConfig, ObjectResult, _records
from unimorph_grasp_ros.synthesis.optimizer import Candidates

pytestmark = pytest.mark.integration


def test_object_set_and_fixed_splits():
    objs = O.all_objects()
    ids = [o.object_id for o in objs]
    assert len(ids) == len(set(ids)) and not set(ids) & O.EXCLUDED
    by_split = {s: [o for o in objs if o.split == s] for s in O.SPLITS}
    assert len(by_split['train']) >= 800 and len(by_split['val']) >= 80 and len(by_split['test']) >= 80
    # the split is a pure function of the id (pinned values: changing the rule would leak test objects)
    assert {i: O.split_of(i) for i in ('ru_000', 'ru_003', 'ru_005', 'ru_008', 'ru_015')} == \
        {'ru_000': 'train', 'ru_003': 'val', 'ru_005': 'val', 'ru_008': 'test', 'ru_015': 'test'}
    assert {s: sum(O.split_of(i) == s for i in ids) for s in O.SPLITS} == {'train': 914, 'val': 110, 'test': 125}
    for oid in ('ru_000', 'pb_duck', 'box_00', 'cyl_01', 'sph_02', 'cap_03'):
        m = O.normalized_mesh(oid)
        assert m.is_watertight
        assert max(m.extents) == pytest.approx(1.0) and np.allclose(m.bounds.mean(0), 0.0, atol=1e-9)
    a = O.sample_cloud(O.scaled_mesh('ru_000', 0.1), 256, seed=3)
    b = O.sample_cloud(O.scaled_mesh('ru_000', 0.1), 256, seed=3)
    np.testing.assert_array_equal(a[0], b[0])
    assert a[0].shape == (256, 3) and np.allclose(np.linalg.norm(a[1], axis=1), 1.0, atol=1e-5)
    assert O.scaled_mesh('ru_000', 0.1).extents.max() == pytest.approx(0.1)


def _fake_synthesize(hand, object_id, seed, cfg=None, info=None, workers=1):
    """Stands in for optimization + simulation: n random in-limit grasps with plausible metrics."""
    rng = np.random.default_rng([int(hand.sha1[:8], 16), sum(map(ord, object_id))])
    n = 3 if object_id[-1] in '02468' else 0  # some objects yield nothing, as real ones do
    R = torch.linalg.qr(torch.as_tensor(rng.normal(size=(n, 3, 3))))[0]
    R = R * torch.sign(torch.linalg.det(R))[:, None, None]
    joints = hand.expand_mimic(rng.uniform(hand.lower, hand.upper, size=(n, len(hand.joint_names))))
    cands = Candidates(rng.normal(size=(n, 3)) * 0.1, R.numpy(), matrix_to_quaternion(R).numpy(), joints,
                       rng.random(n), {}, rng.random(n) * 0.01, np.zeros(n), np.zeros(n))
    results = [SimpleNamespace(displacement=0.01, quality=0.5, penetration=0.001, grasp_displacement=0.002,
                               rotation_deg=3.0, contacts=5, seconds=0.1) for _ in range(n)]
    return ObjectResult(object_id, 0.1, 16, 8, 6, n, 0.5, 0.5, _records(hand, object_id, 0.1, cands, results))


@pytest.fixture()
def fake_engine(monkeypatch):
    monkeypatch.setattr(gen, 'synthesize_object', _fake_synthesize)


def _run(root, sources, **kw):
    cfg = gen.RunConfig(root, objects_per_hand=4, shard_size=2, workers=1, engine=EngineConfig(candidates=16))
    return gen.generate(cfg, sources, progress=False, **kw)


def test_generate_writes_shards_manifest_and_resume_skips_finished(tmp_path, fake_engine):
    sources = gen.resolve_hands(['allegro_like', 'random:3'])
    out = _run(tmp_path, sources, command='first')
    shards = sorted((tmp_path / 'shards').glob('*/*.npz'))
    assert len(shards) == 4  # 2 hands x 4 objects / 2 per shard
    manifest = json.loads((tmp_path / 'manifest.json').read_text())
    assert manifest['num_grasps'] == sum(manifest['per_hand'].values()) == out['manifest']['num_grasps'] > 0
    assert len(load_records(tmp_path, split=None)['t']) == manifest['num_grasps']
    for h in manifest['hands'].values():
        assert load_hand((tmp_path / h['urdf']).read_text()).sha1 == h['sha1']
    # resume: nothing to do; then one shard removed -> only that one is made again
    stamps = {p: p.stat().st_mtime_ns for p in shards}
    again = _run(tmp_path, sources)
    assert sum(r['shards'] for r in again['run'].values()) == 0
    shards[1].unlink()
    again = _run(tmp_path, sources, command='second')
    assert sum(r['shards'] for r in again['run'].values()) == 1 and shards[1].is_file()
    assert all(p.stat().st_mtime_ns == stamps[p] for p in shards if p != shards[1])
    cmds = json.loads((tmp_path / 'manifest.json').read_text())['commands']
    assert [c['command'] for c in cmds] == ['first', 'second']
    # resuming from the dataset's own hand copies plans the same shards
    hands = [load_hand(s.urdf) for s in gen.dataset_hands(tmp_path)]
    assert plan_shards(hands, 'train', 4, 2) == plan_shards([load_hand(s.urdf) for s in sources], 'train', 4, 2)
    # other settings on the same folder are refused; growing it (more hands, more objects) keeps every shard
    with pytest.raises(ValueError, match='shard_size'):
        gen.generate(gen.RunConfig(tmp_path, objects_per_hand=4, shard_size=4, workers=1,
                                   engine=EngineConfig(candidates=16)), sources, progress=False)
    with pytest.raises(ValueError, match='start with the hands'):
        _run(tmp_path, sources[1:])
    grown = _run(tmp_path, sources + gen.resolve_hands(['random:4']))
    assert sum(r['shards'] for r in grown['run'].values()) == 2
    assert all(p.stat().st_mtime_ns == stamps[p] for p in shards if p != shards[1])


def test_records_carry_each_hands_mask_and_zero_inactive_slots(tmp_path, fake_engine):
    sources = gen.resolve_hands(['shadow_like', 'random:3'])
    _run(tmp_path, sources)
    rec = load_records(tmp_path, split='train')
    assert len(rec['t']) > 0 and len(rec['hand_ids']) == 2
    assert rec['angles'].shape[1:] == (NUM_SLOTS,) and rec['angles'].dtype == np.float32
    masks = unpack_mask(rec['mask_bits'])
    for k, hand_id in enumerate(rec['hand_ids']):
        hand = load_hand((tmp_path / 'hands' / f'{hand_id}.urdf').read_text())
        mine = rec['hand_index'] == k
        assert mine.any() and (masks[mine] == hand.mapping.mask).all()
        assert np.all(rec['angles'][mine][:, ~hand.mapping.mask] == 0)  # inactive slots carry 0
    bits = np.array([0b101, (1 << 24) - 1])
    assert unpack_mask(bits)[0, :3].tolist() == [True, False, True] and unpack_mask(bits)[1].all()


def test_cli_dry_run(tmp_path, capsys):
    assert cli_main(['synthesize', '--hands', 'barrett_like', '--objects-per-hand', '3', '--shard-size', '2',
                     '--out', str(tmp_path / 'ds'), '--dry-run']) == 0
    assert '2 shards planned, 2 to do, 3 (hand, object) jobs' in capsys.readouterr().out
    assert cli_main(['synthesize', '--hands', 'no_such_hand', '--out', str(tmp_path / 'x')]) == 2


def test_synthesize_and_train_a_urdf_whose_meshes_are_relative_to_it(tmp_path, monkeypatch):
    """The usual user hand: a URDF file naming its meshes by paths relative to itself, given as a relative path
    from another working folder; synthesis (workers and all) and training find the meshes as `plan --urdf` does."""
    from unimorph_grasp_ros.training.data import training_set
    from unimorph_harness.mesh_hands import meshed_hand
    urdf = meshed_hand(tmp_path / 'hand')
    assert 'filename="meshes/' in urdf.read_text()
    monkeypatch.chdir(tmp_path)
    out = tmp_path / 'ds'
    assert cli_main(['synthesize', '--hands', 'hand/' + urdf.name, '--objects-per-hand', '2', '--grasps-per-object',
                     '2', '--candidates', '8', '--steps', '30', '--shard-size', '1', '--workers', '2',
                     '--out', str(out), '--no-progress']) == 0
    manifest = json.loads((out / 'manifest.json').read_text())
    assert manifest['num_grasps'] > 0 and len(manifest['shards']) == 2
    (info,) = manifest['hands'].values()
    assert info['mesh_paths'][0] == str(urdf.parent)
    monkeypatch.chdir(tmp_path.parent)  # the dataset's copy of the URDF still finds the meshes
    data = training_set(out)
    assert len(data) == manifest['num_grasps'] and data.hands[0].sha1 == load_hand(urdf).sha1
    assert cli_main(['synthesize', '--resume', '--out', str(out), '--workers', '1', '--no-progress']) == 0


def test_synthesize_plans_a_real_hand_whose_meshes_sit_beside_its_urdf(tmp_path, monkeypatch, capsys, shared_hand):
    """A vendor hand folder as users have them (URDF + meshes/ with relative paths), from another folder."""

    urdf = shared_hand('allegro_hand')
    monkeypatch.chdir(tmp_path)
    assert cli_main(['synthesize', '--hands', str(urdf), '--objects-per-hand', '2', '--shard-size', '2',
                     '--out', str(tmp_path / 'ds'), '--dry-run']) == 0
    assert '1 shards planned, 1 to do, 2 (hand, object) jobs' in capsys.readouterr().out
