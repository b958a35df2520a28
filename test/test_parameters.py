"""The node's parameter schema (grasp_service.parameters) is the one source: config/params.yaml and the parameter
table of docs/node.md regenerate from it unchanged, Settings() / SceneSettings() defaults equal what it builds from
its defaults, every parameter is described and typed, cross-parameter checks give their reasons, planner options go
to the planners that take them; and the node's serving state without ROS (grasp_service.serving): gating, BUSY,
stopping with a plan running, goal cancel, streaming's choice of cloud."""

from __future__ import annotations

import threading
import time

import pytest
import yaml

from unimorph_grasp_ros.clouds.preprocess import CloudConfig
from unimorph_grasp_ros.grasp_service import GraspService, Settings, Status
from unimorph_grasp_ros.grasp_service import parameters as schema
from unimorph_grasp_ros.grasp_service.scene_input import SceneSettings, scene_settings
from unimorph_grasp_ros.grasp_service.serving import BUSY, Serving

pytestmark = pytest.mark.unit

REPO = __import__('pathlib').Path(__file__).resolve().parents[1]


def test_params_yaml_and_the_docs_table_are_generated_from_the_schema():
    """`make params` would change nothing: both files are what the schema generates."""
    assert (REPO / 'config' / 'params.yaml').read_text() == schema.params_yaml(), 'run make params'
    page = (REPO / 'docs' / 'node.md').read_text()
    assert schema.with_table(page) == page, 'run make params'
    assert schema.main(['--root', str(REPO)]) == 0


def test_params_yaml_holds_every_default_under_its_name():
    data = yaml.safe_load(schema.params_yaml())['/**']['ros__parameters']

    def flat(d, prefix=''):
        for k, v in d.items():
            yield from flat(v, f'{prefix}{k}.') if isinstance(v, dict) else [(prefix + k, v)]
    assert dict(flat(data)) == schema.defaults()


def test_every_parameter_is_described_typed_and_ranged_sensibly():
    assert len(schema.SPECS) == len(schema.PARAMETERS)
    for spec in schema.PARAMETERS:
        assert spec.description and spec.type_name, spec
        if spec.range is not None:
            assert spec.type_name in ('integer', 'double') and spec.range[0] <= spec.default <= spec.range[1], spec
    table = schema.docs_table()
    assert all(f'| `{s.name}` |' in table for s in schema.PARAMETERS)
    assert set(schema.HAND_PARAMETERS) <= set(schema.SPECS) and schema.SPECS['autostart'].default is True


def test_settings_defaults_are_the_schemas():
    values = schema.defaults()
    assert schema.settings(values, cpu_count=1) == Settings()
    assert scene_settings(values) == SceneSettings() == Settings().scene
    assert Settings().cloud == schema.cloud_config(values) and Settings().cloud.voxel_size == 0.002
    assert Settings().num_grasps_range == schema.SPECS['num_grasps'].range
    assert schema.settings(values, cpu_count=6).verifier_workers == 6
    assert schema.settings({**values, 'verifier.workers': 3}, cpu_count=6).verifier_workers == 3


def test_every_fed_field_exists_and_values_reach_it():
    """Each `feeds` names a real field: changing the parameter changes that field of what settings() builds."""
    import dataclasses

    from unimorph_grasp_ros.grasp_service.planners import PlannerOptions

    targets = {'': Settings, 'cloud': CloudConfig, 'scene': SceneSettings, 'planner': PlannerOptions}
    for spec in schema.PARAMETERS:
        if spec.feeds is None:
            continue
        section, _, name = spec.feeds.rpartition('.')
        assert name.split('[')[0] in {f.name for f in dataclasses.fields(targets[section])}, spec
    s = schema.settings({**schema.defaults(), 'crop_box.enabled': True, 'crop_box.min': [0.0, 0.0, 0.0],
                         'voxel_size': 0.004, 'approach.min_distance': 0.02, 'single_view.detect': 'never',
                         'timeout': 9.0}, cpu_count=1)
    assert s.cloud.crop_min == (0.0, 0.0, 0.0) and s.cloud.voxel_size == 0.004 and s.timeout == 9.0
    assert s.approach_distance == (0.1, 0.02) and s.scene.detect == 'never'
    assert schema.settings(schema.defaults(), 1).cloud.crop_min == CloudConfig().crop_min  # disabled: unbounded


@pytest.mark.parametrize('changes, reason', [
    ({'planner': 'magic'}, "unknown planner 'magic'"),
    ({'verifier.profile': 'lenient'}, "unknown verifier profile 'lenient'"),
    ({'crop_box.min': [0.0, 0.0, 2.0]}, 'crop_box.min [0.0, 0.0, 2.0] exceeds crop_box.max'),
    ({'crop_box.max': [1.0, 1.0]}, 'need 3 values'),
    ({'retreat.min_distance': 0.5}, 'retreat.min_distance exceeds retreat.desired_distance'),
    ({'single_view.completion': 'hull'}, 'single_view.completion must be one of'),
    ({'support_plane.coef': [0.0, 0.0, 0.0, 1.0]}, ''),  # a nonzero d with no normal: the scene's own check
])
def test_cross_parameter_checks_say_why(changes, reason):
    problem = schema.change_problem(schema.defaults(), changes)
    assert problem and reason in problem, problem


def test_hand_changes_are_checked_against_the_hand_in_service():
    seen = []
    assert schema.change_problem(schema.defaults(), {'pose_link': 'flange'},
                                 lambda o: seen.append(o) or 'no link flange') == 'no link flange'
    assert seen[0].pose_link == 'flange'
    assert schema.change_problem(schema.defaults(), {'timeout': 5.0}, lambda o: 'never asked') == ''


def test_planner_options_go_to_the_planners_that_take_them():
    from unimorph_grasp_ros.grasp_service.planners import PlannerOptions

    values = schema.defaults()
    assert schema.planner_options(values) == PlannerOptions()  # the CLI's defaults are the node's
    assert schema.planner_options(values).keywords('optimization') == {'steps': 75}
    assert schema.planner_options(values).keywords('diffusion') == {'device': 'cpu'}  # '': the shipped checkpoint
    assert schema.planner_options({**values, 'checkpoint': '/x.pt'}).keywords('diffusion')['checkpoint'] == '/x.pt'


def test_descriptors_carry_type_range_and_read_only():
    from rcl_interfaces.msg import ParameterType

    from msg_adapters.parameters import descriptor

    d = descriptor(schema.SPECS['num_samples'])
    assert d.type == ParameterType.PARAMETER_INTEGER and (d.integer_range[0].from_value,
                                                          d.integer_range[0].to_value) == (1, 8192)
    d = descriptor(schema.SPECS['timeout'])
    assert d.type == ParameterType.PARAMETER_DOUBLE and d.floating_point_range[0].to_value == 3600.0
    assert descriptor(schema.SPECS['mesh_search_paths']).type == ParameterType.PARAMETER_STRING_ARRAY
    assert descriptor(schema.SPECS['cloud_topic']).read_only and descriptor(schema.SPECS['autostart']).read_only


# -- serving (no ROS) ---------------------------------------------------------------------------------------------

@pytest.fixture
def serving():
    values = schema.defaults()
    s = Serving(GraspService(lambda name: None), lambda: values, '/unimorph_grasp')
    s.values = values
    yield s
    s.close(1.0)


def test_an_inactive_node_refuses_with_the_reason(serving):
    job, status, why = serving.begin()
    assert job is None and status == Status.FAILED
    assert why == 'node inactive: activate it (ros2 lifecycle set /unimorph_grasp activate)' == serving.refusal()
    serving.activate()
    job, _, _ = serving.begin()
    assert job is not None and serving.refusal() == BUSY
    assert serving.begin()[:2] == (None, Status.BUSY)
    job.end()
    assert serving.refusal() == ''


def test_stop_cancels_the_running_plan_and_waits_for_it(serving):
    serving.activate()
    job, _, _ = serving.begin()
    ended = threading.Event()

    def run() -> None:  # a plan that returns once it sees its cancel
        with serving.tracked(b'goal', job):
            while not job.cancelled:
                time.sleep(0.01)
        ended.set()
    threading.Thread(target=run, daemon=True).start()
    assert serving.stop(5.0) and ended.is_set() and not serving.active and not serving.service.busy


def test_a_goal_cancel_reaches_its_job(serving):
    serving.activate()
    job, _, _ = serving.begin()
    with serving.tracked(b'g1', job):
        serving.cancel(b'other')
        assert not job.cancelled
        serving.cancel(b'g1')
        assert job.cancelled
    serving.cancel(b'g1')  # after it ended: nothing to cancel, no error


def test_streaming_takes_each_new_cloud_once(serving, monkeypatch):
    serving.activate()
    serving.values['streaming.enabled'] = True
    serving.put_cloud('cloud 1')
    assert serving.streaming_cloud() is None  # no hand in service
    monkeypatch.setattr(GraspService, 'entry', property(lambda self: 'a hand'))
    assert serving.streaming_cloud() == 'cloud 1' and serving.streaming_cloud() is None
    serving.put_cloud('cloud 2')
    serving.values['streaming.max_age'] = 0.0
    assert serving.streaming_cloud() is None  # too old
    serving.values['streaming.max_age'] = 5.0
    serving.values['streaming.enabled'] = False
    assert serving.streaming_cloud() is None and serving.latest_cloud() == 'cloud 2'
