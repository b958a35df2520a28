"""Specialization to one hand: a small real run (synthesis, fine-tuning, evaluation, report) makes a checkpoint the
lookup finds for that hand only; refused files fall back to the base weights; a run interrupted after synthesis
resumes at fine-tuning; `plan` picks a hand's specialized weights by itself."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch
import trimesh

from unimorph_grasp_ros.cli import main as cli_main
from unimorph_grasp_ros.grasp_service.hands import description_sha1 as node_key
from unimorph_grasp_ros.model.checkpoint import DEFAULT_CHECKPOINT
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.specialization import registry
from unimorph_grasp_ros.specialization.config import EvalSettings, FinetuneSettings, SpecializeConfig, SynthesisSettings
from unimorph_grasp_ros.specialization.pipeline import Specialization
from unimorph_harness.mesh_hands import meshed_hand

pytestmark = pytest.mark.system

TINY = dict(minutes=5.0, workers=1, threads=2,
            synthesis=SynthesisSettings(max_objects=2, grasps_per_object=4, candidates=8, steps=30, shard_size=1),
            finetune=FinetuneSettings(max_steps=3, objects_per_batch=2, grasps_per_object=4, warmup=1, replay=0.5,
                                      replay_hands=2, cloud_points=1024),
            evaluation=EvalSettings(objects=1, samples=2))
OTHER_HAND = (embedded_hands_dir() / 'allegro_like.urdf').read_text()


@pytest.fixture(scope='module')
def small_run(tmp_path_factory):
    """One small specialization of a meshed hand (meshes relative to its URDF), its checkpoint folder."""
    tmp = tmp_path_factory.mktemp('specialize')
    urdf = meshed_hand(tmp / 'hand')
    run = Specialization(urdf, tmp / 'run', SpecializeConfig(**TINY), tmp / 'checkpoints', progress=False)
    return urdf, run, run.run()


def test_a_small_run_makes_a_checkpoint_the_lookup_finds_for_its_hand_only(small_run, tmp_path):
    urdf, run, stages = small_run
    assert list(stages) == ['check', 'synthesize', 'finetune', 'evaluate', 'report']
    sha1 = node_key(urdf.read_text())  # the node's key for this description is the checkpoint's identity
    assert stages['check']['sha1'] == run.sha1 == sha1
    meta = json.loads((run.out / 'specialized.json').read_text())
    assert meta['hand_sha1'] == sha1 and meta['finetune']['steps'] == 3
    assert meta['data']['grasps'] > 0 and 0 < meta['data']['pass_rate'] <= 1 and 0 < meta['data']['yield'] <= 1
    assert set(meta['evaluation']['rows']) == {f'{w}|{s}' for w in ('base', 'specialized') for s in ('pure', 'node')}
    assert meta['use_for'] == [s for s, won in meta['evaluation']['wins'].items() if won]
    assert (run.out / 'report.png').stat().st_size > 10_000
    # installed into the run's folder exactly where it won; the file itself says the same as the JSON
    installed = registry.checkpoint_path(run.checkpoint_dir, sha1)
    assert installed.is_file() == bool(meta['use_for'])
    ck = torch.load(run.out / 'specialized.pt', weights_only=True)
    assert ck['meta']['specialized']['hand_sha1'] == sha1 and ck['meta']['training_frame']['own_spread'] == 0.0
    # a folder with the file: found for this hand (as a checkpoint, and in each setting it won), not for another
    folder = tmp_path / 'folder'
    registry.install(run.out / 'specialized.pt', folder)
    base = registry.base_identity()
    found, message = registry.find_for_hand(folder, sha1, base, setting=None)
    assert found == registry.checkpoint_path(folder, sha1) and 'specialized weights' in message
    for setting in ('pure', 'node'):
        found, message = registry.find_for_hand(folder, sha1, base, setting)
        assert (found is not None) == (setting in meta['use_for']), message
    found, message = registry.find_for_hand(folder, node_key(OTHER_HAND), base, setting=None)
    assert found is None and 'no specialized checkpoint' in message
    assert registry.weights_for_hand(folder, node_key(OTHER_HAND))[0] == DEFAULT_CHECKPOINT


def _specialized_file(path: Path, hand_sha1: str, **changes) -> Path:
    """The shipped weights with a specialization record (a sound file for `hand_sha1`), `changes` applied."""
    ck = torch.load(DEFAULT_CHECKPOINT, weights_only=True)
    ck['meta'] = dict(ck['meta']) | {'specialized': {'format': registry.FORMAT, 'format_version': 1,
                                                     'hand_sha1': hand_sha1, 'use_for': ['pure', 'node']}}
    if 'version' in changes:
        ck['model_config'] = dict(ck['model_config']) | {'version': changes['version']}
    if 'use_for' in changes:
        ck['meta']['specialized']['use_for'] = changes['use_for']
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save(ck, path)
    return path


def test_corrupt_other_hand_and_other_version_files_are_refused_with_a_message(tmp_path):
    sha1 = node_key((embedded_hands_dir() / 'barrett_like.urdf').read_text())
    base = registry.base_identity()
    folder = tmp_path / 'ckpts'
    sound = _specialized_file(registry.checkpoint_path(folder, sha1), sha1)
    assert registry.find_for_hand(folder, sha1, base)[0] == sound
    cases = {
        'cannot be read': lambda p: p.write_bytes(b'\x80\x02 not a checkpoint' * 50),
        'truncated': lambda p: p.write_bytes(sound_bytes[: len(sound_bytes) // 2]),
        'another hand': lambda p: _specialized_file(p, node_key(OTHER_HAND)),
        'model version 3': lambda p: _specialized_file(p, sha1, version=3),
        'lost the held-out evaluation in the node setting': lambda p: _specialized_file(p, sha1, use_for=['pure']),
        'not a specialized checkpoint': lambda p: p.write_bytes(DEFAULT_CHECKPOINT.read_bytes()),
    }
    sound_bytes = sound.read_bytes()
    for why, make in cases.items():
        make(sound)
        found, message = registry.find_for_hand(folder, sha1, base)
        assert found is None and 'refused' in message and 'base weights' in message, (why, message)
        if why != 'truncated':
            assert why in message, message
        path, message2 = registry.weights_for_hand(folder, sha1)
        assert path == DEFAULT_CHECKPOINT and message2 == message
    assert registry.find_for_hand(tmp_path / 'absent', sha1, base)[0] is None


def test_plan_uses_the_hands_specialized_weights_by_itself(tmp_path, capsys):
    urdf = embedded_hands_dir() / 'barrett_like.urdf'
    sha1 = node_key(urdf.read_text())
    folder = tmp_path / 'ckpts'
    box = tmp_path / 'box.obj'
    trimesh.creation.box(extents=(0.05, 0.05, 0.08)).export(box)
    args = ['plan', '--urdf', str(urdf), '--object', str(box), '--planner', 'diffusion', '--no-verify',
            '--num-samples', '4', '--num-grasps', '2', '--checkpoint-dir', str(folder),
            '--out', str(tmp_path / 'g.json')]
    assert cli_main(args) == 0
    assert 'no specialized checkpoint' in capsys.readouterr().err
    _specialized_file(registry.checkpoint_path(folder, sha1), sha1)
    assert cli_main(args) == 0
    assert f'specialized weights for this hand: {registry.checkpoint_path(folder, sha1)}' in capsys.readouterr().err
    registry.checkpoint_path(folder, sha1).write_bytes(b'garbage')
    assert cli_main(args) == 0
    assert 'refused: it cannot be read' in capsys.readouterr().err


def test_interrupted_after_synthesis_it_resumes_at_finetuning(tmp_path, capsys):
    urdf = meshed_hand(tmp_path / 'hand')
    out = tmp_path / 'run'
    args = ['specialize', '--urdf', str(urdf), '--out', str(out), '--checkpoint-dir', str(tmp_path / 'ckpts'),
            '--minutes', '5', '--workers', '1', '--threads', '2', '--max-objects', '2', '--candidates', '8',
            '--grasps-per-object', '4', '--max-steps', '2', '--replay', '0', '--eval-objects', '1',
            '--eval-samples', '2', '--no-progress']
    assert cli_main(args + ['--stop-after', 'synthesize']) == 0
    assert 'stopped after synthesize' in capsys.readouterr().out
    state = json.loads((out / 'state.json').read_text())
    assert list(state['stages']) == ['check', 'synthesize'] and state['stages']['synthesize']['grasps'] > 0
    shards = {p: p.stat().st_mtime_ns for p in (out / 'data' / 'shards').rglob('*.npz')}
    commands = json.loads((out / 'data' / 'manifest.json').read_text())['commands']
    # a Ctrl-C as fine-tuning starts: the state still records synthesis as done
    run = Specialization(urdf, out, progress=False)

    def interrupt(stage):
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        run.run(on_stage=interrupt)
    started = []
    Specialization(urdf, out, progress=False).run(stop_after='finetune', on_stage=started.append)
    assert started == ['finetune']
    assert cli_main(args) == 0  # and the command finishes the rest
    captured = capsys.readouterr()
    assert 'synthesize: done earlier, kept' in captured.err and 'finetune: done earlier, kept' in captured.err
    assert {p: p.stat().st_mtime_ns for p in (out / 'data' / 'shards').rglob('*.npz')} == shards
    assert json.loads((out / 'data' / 'manifest.json').read_text())['commands'] == commands
    assert json.loads((out / 'state.json').read_text())['stages']['finetune']['steps'] == 2
    assert 'report:' in captured.out and (out / 'report.png').is_file()


def test_another_hand_in_a_run_folder_is_refused(tmp_path, capsys):
    urdf = meshed_hand(tmp_path / 'hand')
    out = tmp_path / 'run'
    assert cli_main(['specialize', '--urdf', str(urdf), '--out', str(out), '--stop-after', 'check',
                     '--no-progress', '--checkpoint-dir', str(tmp_path / 'c')]) == 0
    other = tmp_path / 'other.urdf'
    other.write_text(OTHER_HAND)
    assert cli_main(['specialize', '--urdf', str(other), '--out', str(out), '--no-progress']) == 2
    assert 'another hand' in capsys.readouterr().err


def test_the_service_plans_a_hand_on_its_own_weights_and_every_other_hand_on_the_base(tmp_path):
    """The request path (node and CLI) with a checkpoint folder: the hand's own weights serve 'diffusion' and
    'auto' (which gives them the first part and starts from what they measured); another hand, and the same hand
    once its file is corrupt, get the base weights; each result says which."""
    from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings
    from unimorph_grasp_ros.grasp_service.planners import PlannerOptions
    from unimorph_grasp_ros.grasp_service.weights import SpecializedWeights

    barrett, allegro = ((embedded_hands_dir() / f'{h}.urdf').read_text() for h in ('barrett_like', 'allegro_like'))
    sha1, folder = node_key(barrett), tmp_path / 'ckpts'
    path = _specialized_file(registry.checkpoint_path(folder, sha1), sha1)
    ck = torch.load(path, weights_only=True)
    ck['meta']['specialized']['evaluation'] = {'rows': {'specialized|node': {'proposed': 100, 'paper': 80,
                                                                             'robust': 60}}}
    torch.save(ck, path)
    options = PlannerOptions()
    svc = GraspService(options.factory(), weights=SpecializedWeights(folder, options.specialized))
    cloud = trimesh.creation.box(extents=(0.05, 0.05, 0.08)).sample(1024) + [0.3, 0.0, 0.5]

    def plan(planner: str):
        job = svc.begin()
        with job:
            return svc.plan(job, GraspRequest(cloud=cloud, planner=planner, verify=False, num_grasps=2,
                                              num_samples=4, seed=1), Settings())
    try:
        st = svc.set_description(barrett, HandOptions())
        assert st.loaded and st.weights == f'specialized weights for this hand: {path}'
        weights = svc.hand_weights()
        assert weights.path == str(path) and weights.measured == {'paper': (100, 80), 'robust': (100, 60)}
        out = plan('diffusion')
        assert out.status.name == 'SUCCESS' and f'(weights: specialized weights for this hand: {path})' in out.message
        own, base = svc._planners.get('diffusion', weights.path), svc.planner('diffusion')
        assert own is not base and str(own.checkpoint) == str(path)
        assert plan('auto').status.name == 'SUCCESS'
        auto = svc._planners.get('auto', weights.path)
        assert list(auto.planners) == ['diffusion', 'optimization'] and auto.planners['diffusion'] is own
        assert auto.records(st.entry.hand)['diffusion'].passed == 60  # started from its measured verdicts
        assert svc.pass_counts('auto', 'robust') == (100, 60)  # the first part is sized from that rate
        assert list(svc.planner('auto').planners)[0] == 'optimization'  # the base auto is untouched
        st = svc.set_description(allegro, HandOptions())
        assert 'no specialized checkpoint' in st.weights and svc.hand_weights().path is None
        assert 'base weights' in plan('diffusion').message
        path.write_bytes(b'garbage')  # sent again, the hand is looked up again: the file is refused
        st = svc.set_description(barrett, HandOptions())
        assert 'refused: it cannot be read' in st.weights and svc.hand_weights().path is None
        out = plan('diffusion')
        assert out.status.name == 'SUCCESS' and 'refused' in out.message
        assert np.isfinite(out.grasps[0].grasp.joints).all()
    finally:
        svc.close()




def test_the_node_started_with_the_folder_plans_that_hand_on_its_own_weights(small_run, ros_domain, tmp_path):
    """The small run's checkpoint in a folder the node is started with (`checkpoint_dir`): requests for that hand
    run on it, another hand's on the base weights, and each result says which. The tiny run's held-out evaluation
    (one object, two samples) is noise either way, so its record is set to say it won in the node's setting."""
    from unimorph_harness.node_harness import ClientProc, DescriptionPublisher, ServerProc

    urdf, run, _ = small_run
    folder = tmp_path / 'ckpts'
    ck = torch.load(run.out / 'specialized.pt', weights_only=True)
    ck['meta']['specialized']['use_for'] = ['node']
    torch.save(ck, tmp_path / 'won.pt')
    installed = registry.install(tmp_path / 'won.pt', folder)
    assert installed == registry.checkpoint_path(folder, node_key(urdf.read_text()))
    server = ServerProc(tmp_path, {'checkpoint_dir': str(folder), 'mesh_search_paths': [str(urdf.parent)],
                                   'planner': 'diffusion', 'verifier.workers': 1})
    client, descriptions = ClientProc(tmp_path), DescriptionPublisher(tmp_path)
    cloud = tmp_path / 'box.npy'
    np.save(cloud, trimesh.creation.box(extents=(0.05, 0.05, 0.08)).sample(1024) + [0.3, 0.0, 0.5])
    try:
        server.wait_ready()
        client.wait_ready()
        answers = {}
        for hand in (urdf, embedded_hands_dir() / 'allegro_like.urdf'):
            seen = client.send('status_count')['n']
            st = client.send('wait_hand', state='loaded', sha1=descriptions.publish(hand), after=seen, wait=120)
            assert st.get('state') == 'loaded', st
            answers[hand.stem] = client.send('call', cloud=str(cloud), request={'num_grasps': 2, 'num_samples': 4,
                                                                                'verify': False, 'seed': 1})
        own, other = answers[urdf.stem], answers['allegro_like']
        assert own['status'] == 0 and own['hand_name'] == 'barrett_like_meshed', own
        assert f'(weights: specialized weights for this hand: {installed})' in own['message']
        assert other['status'] == 0 and other['hand_name'] == 'allegro_like', other
        assert 'no specialized checkpoint' in other['message'] and 'base weights' in other['message']
        assert f'specialized weights for this hand: {installed}' in server.stderr()  # the hand's log line says so
    finally:
        client.close()
        descriptions.stop()
        server.stop()
