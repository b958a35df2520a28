"""The node's parameter schema: the one source of every parameter's name, type, range, default and description.

The node declares its parameters from `PARAMETERS`; `config/params.yaml` and the parameter table of docs/node.md
are generated from it (`make params`; a test fails when they differ); `Settings()`, `SceneSettings()` and the
node's per-request `settings(values)` take their defaults and values from it (`Spec.feeds` names the field);
`problem(values)` holds the checks across parameters that ranges cannot express. ROS-free: msg_adapters.parameters
turns a `Spec` into a ParameterDescriptor.
"""

from __future__ import annotations

import argparse
import os
import re
import sys
import textwrap
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..clouds.preprocess import CloudConfig
from ..planning import available_planners
from .choice import AUTO
from .planners import PlannerOptions

Values = Mapping[str, Any]


@dataclass(frozen=True)
class Spec:
    """One node parameter. `feeds`: the field its value sets, 'name' of Settings, 'cloud.name' of CloudConfig,
    'scene.name' of SceneSettings, 'planner.name' of PlannerOptions (how planners are built), 'name[i]' element i of
    a tuple field (None: read by the node itself)."""

    name: str
    default: Any
    description: str
    range: tuple[float, float] | None = None
    read_only: bool = False
    feeds: str | None = None

    @property
    def type_name(self) -> str:
        """bool, integer, double, string, or their *_array (the ROS parameter types)."""
        value = self.default[0] if isinstance(self.default, list) else self.default
        base = {bool: 'bool', int: 'integer', float: 'double', str: 'string'}[type(value)]
        return base + '_array' if isinstance(self.default, list) else base


P = Spec
PARAMETERS: list[Spec] = [
    P('autostart', True, 'go through configure and activate at start, so `ros2 run` serves at once; false: wait '
      'unconfigured for `ros2 lifecycle set` or a lifecycle manager (the managed launch: `autostart:=false`)',
      read_only=True),
    P('robot_description_topic', 'robot_description', 'URDF topic (std_msgs/String, transient local)',
      read_only=True, feeds='description_topic'),
    P('cloud_topic', 'object_cloud', 'object point cloud topic (sensor_msgs/PointCloud2)', read_only=True,
      feeds='cloud_topic'),
    P('planner', 'auto', 'default planner name: `auto` (each part of the search to the planner that has verified '
      'best on this hand so far; docs/planners.md), `optimization` (the '
      'baseline: no learned weights) or `diffusion` (the shipped UniMorphGrasp checkpoint: 10 DDIM steps, each '
      'sample refined 50 steps; a hand whose palm faces outside the training hands\' spread is planned re-rooted, '
      'docs/decisions.md)', feeds='planner'),
    P('num_grasps', 5, 'grasps returned when a request says 0 (range: what a request may ask for)', (1, 256),
      feeds='num_grasps'),
    P('num_samples', 64, 'candidates proposed per round when a request says 0', (1, 8192), feeds='num_samples'),
    P('verify', True, 'streaming mode: verify grasps in pybullet (requests carry their own flag)'),
    P('timeout', 60.0, 'seconds allowed per request when it says 0 (preprocessing + planning + verification)',
      (0.01, 3600.0), feeds='timeout'),
    P('seed', 0, 'random seed when a request says 0', (0, 2**31 - 1), feeds='seed'),
    P('anytime.max_rounds', 0, 'proposal rounds per request at most (0 = until num_grasps passed or the deadline)',
      (0, 100_000), feeds='max_rounds'),
    P('anytime.part_size', 16, 'candidates per part of a round, each verified as it comes (0 = the whole round at '
      'once); chosen in docs/decisions.md', (0, 8192), feeds='part_size'),
    P('anytime.prefetch', True, 'propose the next part while the verifier checks the current one (one part ahead, '
      'cancelled when not needed)', feeds='prefetch'),
    P('anytime.adaptive_first_part', True, 'size each round\'s first part to the candidates the hand needed so far '
      '(its pass rate over earlier requests), in whole parts, at most two (docs/decisions.md)',
      feeds='adaptive_first_part'),
    P('optimization.steps', 75, 'Adam steps per round of the optimization planner: 75 halves the time to 5 robust '
      'grasps against the library\'s 150 for barrett_like and allegro_like (docs/decisions.md)', (1, 2000),
      read_only=True, feeds='planner.optimization_steps'),
    P('device', 'cpu', 'torch device for learned planners ("cpu", "cuda"): `diffusion` runs its network there, FK '
      'and ranking stay on the CPU; without CUDA, "cuda" fails configure with that reason', read_only=True,
      feeds='planner.device'),
    P('checkpoint', '', 'model checkpoint for learned planners (empty = the one the package ships)',
      read_only=True, feeds='planner.checkpoint'),
    P('checkpoint_dir', '', 'folder of hands\' own diffusion weights (`unimorph-grasp specialize`), found by the hash '
      'of robot_description: a hand with a sound file there is planned on it (auto gives it the first part), every '
      'other hand on `checkpoint`; a bad file is refused with its reason in the log and results (empty = '
      '$UNIMORPH_SPECIALIZED_DIR or ~/.local/share/unimorph_grasp_ros/specialized; "none" = look nowhere)',
      read_only=True),
    P('verifier.profile', 'robust', 'pybullet check: "robust" (node default) or "paper" (reference protocol)',
      feeds='verifier_profile'),
    P('verifier.workers', 0, 'verification processes (0 = one per CPU core)', (0, 256), feeds='verifier_workers'),
    P('crop_box.enabled', False, 'keep only points inside [crop_box.min, crop_box.max] (cloud frame)'),
    P('crop_box.min', [-1.0, -1.0, -1.0], 'crop box lower corner x, y, z [m] in the cloud frame',
      feeds='cloud.crop_min'),
    P('crop_box.max', [1.0, 1.0, 1.0], 'crop box upper corner x, y, z [m] in the cloud frame',
      feeds='cloud.crop_max'),
    P('remove_table', False, 'remove the dominant plane (support surface) and what lies behind it',
      feeds='cloud.remove_table'),
    P('table_distance', 0.01, 'plane inlier distance for table removal [m]', (0.0005, 0.1),
      feeds='cloud.table_distance'),
    P('voxel_size', 0.002, 'voxel grid downsampling cell [m] (0 = off)', (0.0, 0.1), feeds='cloud.voxel_size'),
    P('max_points', 2048, 'point budget after downsampling (farthest-point sampling)', (32, 1_000_000),
      feeds='cloud.max_points'),
    P('min_points', 32, 'fewer usable points than this is INVALID_CLOUD', (3, 100_000), feeds='cloud.min_points'),
    P('streaming.enabled', False, 'plan on every new cloud and publish on ~/grasps'),
    P('streaming.max_rate', 1.0, 'streaming plans per second at most (stale clouds are dropped)', (0.01, 30.0),
      read_only=True),
    P('streaming.max_age', 5.0, 'streaming skips clouds received longer ago than this [s]', (0.01, 3600.0)),
    P('hand_wait', 5.0, 'seconds a request with no hand in service waits for a URDF on robot_description before '
      'NO_HAND (one being loaded is waited for up to the request\'s timeout; action feedback stage `waiting for '
      'hand`)', (0.0, 600.0), feeds='hand_wait'),
    P('hand_root_link', '', 'root link of the hand inside robot_description (empty = the URDF root: a bare hand); '
      'arm joints above it are ignored'),
    P('pose_link', '', 'link whose pose grasp_pose reports (empty = the hand root; any link rigidly attached to it, '
      'e.g. the arm flange, or a hand link)'),
    P('hand_override_file', '', 'mapping override YAML (empty = config/hands/<robot name>.yaml if present)'),
    P('mesh_search_paths', [''], 'folders searched for package:// and relative mesh URIs (empty entries are '
      'ignored)'),
    P('approach.desired_distance', 0.10, 'approach distance before the grasp pose [m]', (0.0, 2.0),
      feeds='approach_distance[0]'),
    P('approach.min_distance', 0.05, 'least approach distance that still counts [m]', (0.0, 2.0),
      feeds='approach_distance[1]'),
    P('retreat.desired_distance', 0.10, 'retreat distance after closing [m]', (0.0, 2.0),
      feeds='retreat_distance[0]'),
    P('retreat.min_distance', 0.05, 'least retreat distance that still counts [m]', (0.0, 2.0),
      feeds='retreat_distance[1]'),
    P('markers.max_grasps', 10, 'grasps drawn on ~/markers', (0, 256)),
    P('markers.alpha', 0.6, 'marker opacity', (0.0, 1.0)),
    P('support_plane.coef', [0.0, 0.0, 0.0, 0.0], 'default support plane a b c d (cloud frame, normal toward free '
      'space; all zero = none); requests may give their own', feeds='scene.support_plane'),
    P('support_plane.from_table', True, 'the plane `remove_table` found becomes the support plane',
      feeds='scene.plane_from_table'),
    P('support_plane.tolerance', 0.005, 'how far hand collision points may reach below the support plane [m]',
      (0.0, 0.1), feeds='scene.plane_tolerance'),
    P('approach_cone.axis', [0.0, 0.0, 0.0], 'default approach cone axis (hand toward object, cloud frame)',
      feeds='scene.approach_axis'),
    P('approach_cone.half_angle', 0.0, 'default approach cone half angle [rad] (0 = any direction)', (0.0, 3.1416),
      feeds='scene.approach_half_angle'),
    P('approach_cone.standoff', 0.0, 'free travel required along the approach before the grasp [m] (0 = not '
      'checked)', (0.0, 1.0), feeds='scene.approach_standoff'),
    P('single_view.detect', 'auto', 'is a cloud one sensor\'s view? `auto`: only where a sensor could be (a camera '
      'optical frame, the request\'s viewpoint, or a frame origin outside the cloud\'s bounding box and farther '
      'than `single_view.min_range` from it) and the cloud looks like one view from there; `always`; `never` (a '
      'full cloud). The request\'s `single_view` field overrides it (docs/scenes.md)', feeds='scene.detect'),
    P('single_view.min_range', 0.1, 'a frame origin closer than this to any cloud point is not a sensor [m] (depth '
      'cameras see from 0.07-0.5 m)', (0.0, 5.0), feeds='scene.min_range'),
    P('single_view.completion', 'mirror_shadow', 'hidden side of a single-view cloud: `mirror_shadow` (planners: '
      'mirrored in; verifier: mirrored in + occluded volume), `mirror`, `shadow` or `none` (docs/scenes.md)',
      feeds='scene.completion'),
    P('single_view.shadow_depth', 1.0, 'depth of the occluded volume: with `shadow_bound` `back`, x the cloud\'s '
      'smaller extent across the view beyond its nearest depth; with `ray`, x its larger extent behind each seen '
      'point (it also ends at the support plane)', (0.05, 10.0), feeds='scene.shadow_depth'),
    P('single_view.shadow_bound', 'back', 'where the occluded volume\'s rays end: `ray` (the depth cap behind each '
      'seen point) or `back` (all at one depth, the mirror\'s guessed back: nearest depth + `shadow_depth` x the '
      'smaller extent across the view; docs/scenes.md)', feeds='scene.shadow_bound'),
    P('single_view.mirror_frame', 'auto', 'where the hidden back is guessed: `view` (mirror perpendicular to the '
      'viewing direction), `upright` (perpendicular to the support plane and the view\'s horizontal direction: '
      'exact for cans and bottles), `auto` (upright unless the camera\'s view rules out its back; docs/scenes.md)',
      feeds='scene.mirror_frame'),
    P('single_view.lean_check', True, 'with `mirror_shadow`, a verified grasp must also hold the mirror completion '
      'alone (the union with the occluded volume gives fingers more to hold than is there; docs/scenes.md)',
      feeds='scene.lean_check'),
]
SPECS: dict[str, Spec] = {p.name: p for p in PARAMETERS}
HAND_PARAMETERS = ('hand_root_link', 'pose_link', 'hand_override_file', 'mesh_search_paths')  # reload the hand


def defaults() -> dict[str, Any]:
    """Every parameter's default, by name (lists copied)."""
    return {p.name: list(p.default) if isinstance(p.default, list) else p.default for p in PARAMETERS}


def fields(values: Values, section: str = '') -> dict[str, Any]:
    """The field values that `values` give one dataclass: '' Settings, 'cloud' CloudConfig, 'scene' SceneSettings
    (lists become tuples; 'name[i]' specs assemble a tuple)."""
    out: dict[str, Any] = {}
    parts: dict[str, dict[int, Any]] = {}
    for spec in PARAMETERS:
        if spec.feeds is None or spec.feeds.rpartition('.')[0] != section:
            continue
        value = values[spec.name]
        value = tuple(value) if isinstance(value, (list, tuple)) else value
        name = spec.feeds.rpartition('.')[2]
        element = re.fullmatch(r'(\w+)\[(\d+)\]', name)
        if element:
            parts.setdefault(element[1], {})[int(element[2])] = value
        else:
            out[name] = value
    out.update({name: tuple(p[i] for i in sorted(p)) for name, p in parts.items()})
    return out


def setting_defaults(section: str = '') -> dict[str, Any]:
    """Defaults of the Settings (''), CloudConfig ('cloud') or SceneSettings ('scene') fields the schema feeds."""
    return fields(defaults(), section)


def cloud_config(values: Values) -> CloudConfig:
    """Cloud preprocessing; the crop box only where `crop_box.enabled` (else CloudConfig's unbounded one)."""
    kwargs = fields(values, 'cloud')
    if not values['crop_box.enabled']:
        kwargs.pop('crop_min'), kwargs.pop('crop_max')
    return CloudConfig(**kwargs)


def settings(values: Values, cpu_count: int | None = None):
    """grasp_service.Settings from the parameter values: what a request runs with. `verifier.workers` 0 = one
    worker per core (`cpu_count`, default os.cpu_count())."""
    from .request import Settings  # request.py takes its field defaults from this module
    from .scene_input import scene_settings

    kwargs = fields(values)
    kwargs['verifier_workers'] = kwargs['verifier_workers'] or cpu_count or os.cpu_count() or 1
    kwargs.update(num_grasps_range=SPECS['num_grasps'].range, num_samples_range=SPECS['num_samples'].range,
                  timeout_range=SPECS['timeout'].range)
    return Settings(**kwargs, cloud=cloud_config(values), scene=scene_settings(values))


def hand_options(values: Values, share_dir: Path | None = None):
    """grasp_service.HandOptions from the hand parameters; `share_dir`: the installed package's share folder,
    whose config/hands holds the mapping overrides by robot name."""
    from .hands import HandOptions

    return HandOptions(hand_root_link=values['hand_root_link'], pose_link=values['pose_link'],
                       override_file=values['hand_override_file'],
                       override_dirs=(str(share_dir / 'config' / 'hands'),) if share_dir is not None else (),
                       mesh_search_paths=tuple(p for p in values['mesh_search_paths'] if p))


def share_dir() -> Path | None:
    """share/unimorph_grasp_ros of the installed package (its config/hands holds the mapping overrides), through
    the ament index; None where the package is only imported (a plain venv)."""
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory('unimorph_grasp_ros'))
    except Exception:  # noqa: BLE001  not installed through ament
        return None


def hand_weights(values: Values, options: PlannerOptions):
    """Where hands' own weights are looked up (grasp_service.weights), or None (`checkpoint_dir` "none")."""
    from ..specialization.registry import default_folder
    from .weights import SpecializedWeights

    folder = values['checkpoint_dir']
    if folder == 'none':
        return None
    return SpecializedWeights(folder or default_folder(), options.specialized, options.checkpoint or None)


def planner_options(values: Values) -> PlannerOptions:
    """How the node builds planners (grasp_service.planners.PlannerOptions: each planner takes the keywords it
    knows): device, checkpoint and optimizer steps from the parameters."""
    return PlannerOptions(**fields(values, 'planner'))


def planner_problems(service: Any, values: Values) -> list[str]:
    """Build the default planner of a GraspService now, so a bad device or setting raises at configure. A missing
    or unreadable checkpoint only takes its planner out of service: one line per such planner is returned (the
    node logs them; requests naming it answer FAILED with the reason), and the optimization planner (no
    checkpoint) is built instead of a default that cannot be. A `checkpoint` given for a planner that is not the
    default is checked now as well; with `auto`, every planner is (auto chooses among those that build)."""
    default, available = values['planner'], available_planners()
    takes_checkpoint = [n for n in available if 'checkpoint' in planner_options(values).keywords(n)]
    names = [default] + ([n for n in takes_checkpoint if n != default] if values['checkpoint'] else [])
    if default == AUTO:
        names = [n for n in available if n not in names] + names
    out = []
    for name in names:
        problem = service.planner_problem(name)
        if problem:
            out.append(f'planner {name!r} unavailable: {problem}; requests naming it answer FAILED with this reason, '
                       'the others are served')
            if name == default and 'optimization' in available:
                service.planner('optimization')
    return out


def problem(values: Values, check_hand: Callable[[Any], str] | None = None, share_dir: Path | None = None) -> str:
    """Why these values cannot work together ('' if they can). Ranges and types are rclpy's job; this checks
    names and relations, so `ros2 param set` refuses a bad value with its reason instead of a later request
    failing on it. `check_hand(HandOptions) -> str` checks hand options against the hand in service."""
    from .core import planner_names, verifier_profiles
    from .scene_input import scene_problem

    if values['planner'] not in planner_names():
        return f'unknown planner {values["planner"]!r}; available: {planner_names()}'
    if values['verifier.profile'] not in verifier_profiles():
        return f'unknown verifier profile {values["verifier.profile"]!r}; choose one of {verifier_profiles()}'
    lo, hi = list(values['crop_box.min']), list(values['crop_box.max'])
    if len(lo) != 3 or len(hi) != 3:
        return 'crop_box.min and crop_box.max need 3 values each (x, y, z)'
    if any(a > b for a, b in zip(lo, hi)):
        return f'crop_box.min {lo} exceeds crop_box.max {hi} on some axis'
    for motion in ('approach', 'retreat'):
        if values[f'{motion}.min_distance'] > values[f'{motion}.desired_distance']:
            return f'{motion}.min_distance exceeds {motion}.desired_distance'
    return scene_problem(values) or (check_hand(hand_options(values, share_dir)) if check_hand else '')


def change_problem(values: Values, changes: Values, check_hand: Callable[[Any], str] | None = None,
                   share_dir: Path | None = None) -> str:
    """Why `changes` (a `ros2 param set`) cannot apply to `values` ('' if they can); `check_hand` checks changed
    hand parameters against the hand in service (which is then reloaded with them)."""
    hand = any(name in HAND_PARAMETERS for name in changes)
    return problem({**values, **changes}, check_hand if hand else None, share_dir)


# -- generated files: config/params.yaml and the table in docs/node.md ---------------------------------------------

TABLE_BEGIN = '<!-- parameter table: generated from unimorph_grasp_ros/grasp_service/parameters.py (make params) -->'
TABLE_END = '<!-- end of the generated parameter table -->'


def _yaml_value(value: Any) -> str:
    import yaml

    if isinstance(value, list):
        return '[' + ', '.join(_yaml_value(v) for v in value) + ']'
    if isinstance(value, bool):
        text = 'true' if value else 'false'
    elif isinstance(value, float):
        text = repr(value)
    elif isinstance(value, str):
        text = value if value and yaml.safe_load(value) == value and value.strip() == value else f"'{value}'"
    else:
        text = str(value)
    if yaml.safe_load(text) != value:
        raise ValueError(f'{value!r} does not survive YAML as {text!r}')
    return text


def params_yaml() -> str:
    """config/params.yaml: every parameter at its default, its description as a comment."""
    lines = ['# Default parameters of the unimorph_grasp node, generated from unimorph_grasp_ros/grasp_service/'
             'parameters.py', '# (make params); edit the schema, not this file.',
             '# Use: ros2 run unimorph_grasp_ros server --ros-args --params-file config/params.yaml',
             '/**:', '  ros__parameters:']
    opened: list[str] = []
    done: set[str] = set()
    for spec in PARAMETERS:
        *groups, key = spec.name.split('.')
        while opened and opened != groups[:len(opened)]:
            done.add('.'.join(opened))
            opened.pop()
        for g in groups[len(opened):]:
            opened.append(g)
            if '.'.join(opened) in done:
                raise ValueError(f'parameters of group {".".join(opened)!r} are not contiguous in PARAMETERS')
            lines.append('    ' + '  ' * (len(opened) - 1) + f'{g}:')
        indent = '    ' + '  ' * len(opened)
        note = spec.description + (' (read-only)' if spec.read_only else '')
        lines += textwrap.wrap(note, 118 - len(indent), initial_indent=indent + '# ', subsequent_indent=indent + '# ')
        lines.append(f'{indent}{key}: {_yaml_value(spec.default)}')
    return '\n'.join(lines) + '\n'


def _markdown_value(value: Any) -> str:
    if isinstance(value, bool):
        return f'`{str(value).lower()}`'
    if isinstance(value, str):
        return f"`'{value}'`"
    if isinstance(value, list):
        return '`[' + ', '.join(f"'{v}'" if isinstance(v, str) else repr(v) for v in value) + ']`'
    return f'`{value!r}`'


def _markdown_range(spec: Spec) -> str:
    if spec.range is None:
        return ''
    kind = float if isinstance(spec.default, float) else int
    return f'{kind(spec.range[0])!r} .. {kind(spec.range[1])!r}'


def docs_table() -> str:
    """The parameter table of docs/node.md, between its TABLE_BEGIN and TABLE_END lines."""
    rows = ['| name | type | default | range | description |', '|---|---|---|---|---|']
    for spec in PARAMETERS:
        note = spec.description.replace('|', '\\|') + (' (read-only)' if spec.read_only else '')
        rows.append(f'| `{spec.name}` | {spec.type_name} | {_markdown_value(spec.default)} | {_markdown_range(spec)} '
                    f'| {note} |')
    return '\n'.join(rows) + '\n'


def with_table(page: str) -> str:
    """`page` (docs/node.md) with the text between its TABLE_BEGIN and TABLE_END lines replaced by docs_table()."""
    start, end = page.find(TABLE_BEGIN), page.find(TABLE_END)
    if start < 0 or end < start:
        raise ValueError(f'the page has no {TABLE_BEGIN!r} ... {TABLE_END!r} region')
    return page[:start + len(TABLE_BEGIN)] + '\n' + docs_table() + page[end:]


def main(argv: list[str] | None = None) -> int:
    """Check (default) or rewrite config/params.yaml and docs/node.md's parameter table under --root."""
    ap = argparse.ArgumentParser(prog='make params', description=main.__doc__)
    ap.add_argument('--root', type=Path, default=Path.cwd(), help='the repository (default: the current folder)')
    ap.add_argument('--write', action='store_true', help='rewrite the files instead of checking them')
    args = ap.parse_args(argv)
    yaml_path, page_path = args.root / 'config' / 'params.yaml', args.root / 'docs' / 'node.md'
    wanted = {yaml_path: params_yaml(), page_path: with_table(page_path.read_text())}
    stale = [p for p, text in wanted.items() if p.read_text() != text]
    for path in stale if args.write else ():
        path.write_text(wanted[path])
        print(f'wrote {path}')
    if stale and not args.write:
        print('out of date (run make params): ' + ', '.join(map(str, stale)), file=sys.stderr)
        return 1
    return 0
