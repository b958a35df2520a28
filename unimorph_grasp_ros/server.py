"""The `unimorph_grasp` node: robot_description + object cloud in, verified grasps out.

Thin on purpose: what a request means (hands, validation, the anytime search, cancel, verifier lifetime) lives in
unimorph_grasp_ros.grasp_service; messages are converted by msg_adapters. What lives here is ROS plumbing:
parameters and their validation, QoS, callback groups, the service, the action, publishing.

Concurrency: one plan at a time across the service, the action and streaming. While one runs, a service call is
answered BUSY at once and an action goal is rejected (no queue: a grasp request is tied to a scene that may be
stale by the time a queue drains; the client decides whether to retry). Only the action can be cancelled.
"""

from __future__ import annotations

import inspect
import multiprocessing
import os
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import rclpy
from geometry_msgs.msg import PoseArray
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType, SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

import msg_adapters as ma
from msg_adapters.results import fill_feedback, fill_result, grasp_array, hand_status
from unimorph_grasp_interfaces.action import PlanGrasps
from unimorph_grasp_interfaces.msg import GraspArray, HandStatus
from unimorph_grasp_interfaces.srv import GenerateGrasps

from . import planning
from .clouds.preprocess import CloudConfig
from .grasp_service import GraspRequest, GraspService, HandOptions, Outcome, Settings, Status
from .grasp_service.choice import AUTO
from .grasp_service.core import planner_names, verifier_profiles
from .grasp_service.scene_input import scene_problem, scene_settings

NODE_NAME = 'unimorph_grasp'
EXECUTOR_THREADS = 4  # callbacks run concurrently: a plan never blocks cancels, parameters or the cloud topic
INF = float('inf')
LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)


@dataclass(frozen=True)
class ParamSpec:
    """One node parameter: default (the same as config/params.yaml), description, optional range."""

    name: str
    default: Any
    description: str
    range: tuple[float, float] | None = None
    read_only: bool = False


PARAMETERS: list[ParamSpec] = [
    ParamSpec('robot_description_topic', 'robot_description', 'URDF topic (std_msgs/String, transient local)',
              read_only=True),
    ParamSpec('cloud_topic', 'object_cloud', 'object point cloud topic (sensor_msgs/PointCloud2)', read_only=True),
    ParamSpec('planner', 'auto', 'default planner name: a registered planner (planning.available_planners()) '
              'or "auto" (each part of the search to the planner that has verified best on this hand so far)'),
    ParamSpec('num_grasps', 5, 'grasps returned when a request says 0 (range: what a request may ask for)', (1, 256)),
    ParamSpec('num_samples', 64, 'candidates proposed per round when a request says 0', (1, 8192)),
    ParamSpec('verify', True, 'streaming mode: verify grasps in pybullet (requests carry their own flag)'),
    ParamSpec('timeout', 60.0, 'seconds allowed per request when it says 0 (preprocessing + planning + verification)',
              (0.01, 3600.0)),
    ParamSpec('seed', 0, 'random seed when a request says 0', (0, 2**31 - 1)),
    ParamSpec('anytime.max_rounds', 0, 'proposal rounds per request at most (0 = until num_grasps passed or the '
              'deadline)', (0, 100_000)),
    ParamSpec('anytime.part_size', 16, 'candidates per part of a round, each verified as it comes (0 = the whole '
              'round at once); 16 with prefetch measured best (bench_latency_steps.py, docs/node.md Latency)',
              (0, 8192)),
    ParamSpec('anytime.prefetch', True, 'propose the next part while the verifier checks the current one (one '
              'part ahead, cancelled when not needed)'),
    ParamSpec('anytime.adaptive_first_part', True, 'size each round\'s first part to the candidates the hand needed '
              'so far (its pass rate over earlier requests), in whole parts, at most two'),
    ParamSpec('optimization.steps', 75, 'Adam steps per round of the optimization planner: 75 halves the time to 5 '
              'robust grasps against the library\'s 150 (benchmarks/bench_latency_steps.py, docs/node.md)', (1, 2000),
              read_only=True),
    ParamSpec('device', 'cpu', 'torch device for learned planners ("cpu", "cuda")', read_only=True),
    ParamSpec('checkpoint', '', 'model checkpoint for learned planners (empty = the one the package ships)',
              read_only=True),
    ParamSpec('verifier.profile', 'robust', 'pybullet check: "robust" (node default) or "paper" (reference protocol)'),
    ParamSpec('verifier.workers', 0, 'verification processes (0 = one per CPU core)', (0, 256)),
    ParamSpec('crop_box.enabled', False, 'keep only points inside [crop_box.min, crop_box.max] (cloud frame)'),
    ParamSpec('crop_box.min', [-1.0, -1.0, -1.0], 'crop box lower corner x, y, z [m] in the cloud frame'),
    ParamSpec('crop_box.max', [1.0, 1.0, 1.0], 'crop box upper corner x, y, z [m] in the cloud frame'),
    ParamSpec('remove_table', False, 'remove the dominant plane (support surface) and what lies behind it'),
    ParamSpec('table_distance', 0.01, 'plane inlier distance for table removal [m]', (0.0005, 0.1)),
    ParamSpec('voxel_size', 0.002, 'voxel grid downsampling cell [m] (0 = off)', (0.0, 0.1)),
    ParamSpec('max_points', 2048, 'point budget after downsampling (farthest-point sampling)', (32, 1_000_000)),
    ParamSpec('min_points', 32, 'fewer usable points than this is INVALID_CLOUD', (3, 100_000)),
    ParamSpec('streaming.enabled', False, 'plan on every new cloud and publish on ~/grasps'),
    ParamSpec('streaming.max_rate', 1.0, 'streaming plans per second at most (stale clouds are dropped)',
              (0.01, 30.0), read_only=True),
    ParamSpec('streaming.max_age', 5.0, 'streaming skips clouds received longer ago than this [s]', (0.01, 3600.0)),
    ParamSpec('hand_wait', 5.0, 'seconds a request with no hand in service waits for one to arrive on '
              'robot_description (one being loaded is waited for up to the request\'s timeout) before NO_HAND',
              (0.0, 600.0)),
    ParamSpec('hand_root_link', '', 'root link of the hand inside robot_description (empty = the URDF root: a bare '
              'hand); arm joints above it are ignored'),
    ParamSpec('pose_link', '', 'link whose pose grasp_pose reports (empty = the hand root; any link rigidly attached '
              'to it, e.g. the arm flange, or a hand link)'),
    ParamSpec('hand_override_file', '', 'mapping override YAML (empty = config/hands/<robot name>.yaml if present)'),
    ParamSpec('mesh_search_paths', [''], 'folders searched for package:// and relative mesh URIs'),
    ParamSpec('approach.desired_distance', 0.10, 'approach distance before the grasp pose [m]', (0.0, 2.0)),
    ParamSpec('approach.min_distance', 0.05, 'least approach distance that still counts [m]', (0.0, 2.0)),
    ParamSpec('retreat.desired_distance', 0.10, 'retreat distance after closing [m]', (0.0, 2.0)),
    ParamSpec('retreat.min_distance', 0.05, 'least retreat distance that still counts [m]', (0.0, 2.0)),
    ParamSpec('support_plane.coef', [0.0, 0.0, 0.0, 0.0], 'default support plane a b c d in the cloud frame, normal '
              'toward free space (all zero = none); requests may give their own'),
    ParamSpec('support_plane.from_table', True, 'use the plane remove_table found as the support plane'),
    ParamSpec('support_plane.tolerance', 0.005, 'how far hand collision points may reach below the support plane [m]',
              (0.0, 0.1)),
    ParamSpec('approach_cone.axis', [0.0, 0.0, 0.0], 'default approach cone axis in the cloud frame (direction of '
              'the hand toward the object)'),
    ParamSpec('approach_cone.half_angle', 0.0, 'default approach cone half angle [rad] (0 = any direction)',
              (0.0, 3.1416)),
    ParamSpec('approach_cone.standoff', 0.0, 'free travel required along the approach before the grasp [m] '
              '(0 = not checked)', (0.0, 1.0)),
    ParamSpec('single_view.detect', 'auto', 'is a cloud one sensor\'s view (normals turned toward the sensor, the '
              'hidden side completed)? "auto": where a sensor could be (a camera optical frame, the request\'s '
              'viewpoint, or a frame origin outside the cloud\'s box and farther than single_view.min_range) and the '
              'cloud looks like one view from there; "always"; "never" (a full cloud). Requests may say their own'),
    ParamSpec('single_view.min_range', 0.1, 'a frame origin closer than this to any cloud point is not a sensor '
              '[m] (depth cameras see from 0.07-0.5 m; docs/scenes.md)', (0.0, 5.0)),
    ParamSpec('single_view.completion', 'mirror_shadow', 'hidden side of a single-view cloud: "mirror_shadow" '
              '(planners get it mirrored in, the verifier also takes the occluded volume behind the seen surface as '
              'occupied), "mirror" (mirrored in for both), "shadow" (occluded volume for both) or "none"'),
    ParamSpec('single_view.shadow_depth', 1.0, 'depth of the occluded volume: with shadow_bound "back", times the '
              'cloud\'s smaller extent across the view beyond its nearest depth; with "ray", times its larger extent '
              'behind each seen point (it also ends at the support plane)', (0.05, 10.0)),
    ParamSpec('single_view.shadow_bound', 'back', 'where the occluded volume\'s rays end: "ray" (the depth cap behind '
              'each seen point) or "back" (all at the mirror\'s guessed back: nearest depth + shadow_depth x the '
              'smaller extent across the view)'),
    ParamSpec('single_view.mirror_frame', 'auto', 'where the hidden back is guessed: "view" (mirror perpendicular to '
              'the viewing direction), "upright" (perpendicular to the support plane and the view\'s horizontal '
              'direction: exact for cans and bottles), "auto" (upright unless the view rules out its back)'),
    ParamSpec('single_view.lean_check', True, 'with completion "mirror_shadow", a verified grasp must also hold the '
              'mirror completion alone (the union with the shadow gives fingers more to hold than is there)'),
    ParamSpec('markers.max_grasps', 10, 'grasps drawn on ~/markers', (0, 256)),
    ParamSpec('markers.alpha', 0.6, 'marker opacity', (0.0, 1.0)),
]
SPECS = {p.name: p for p in PARAMETERS}
HAND_PARAMS = ('hand_root_link', 'pose_link', 'hand_override_file', 'mesh_search_paths')


def _descriptor(spec: ParamSpec) -> ParameterDescriptor:
    d = ParameterDescriptor(description=spec.description, read_only=spec.read_only)
    if spec.range is not None:
        if isinstance(spec.default, bool) or not isinstance(spec.default, (int, float)):
            raise TypeError(f'range given for non-numeric parameter {spec.name}')
        if isinstance(spec.default, int):
            d.integer_range = [IntegerRange(from_value=int(spec.range[0]), to_value=int(spec.range[1]), step=1)]
        else:
            d.floating_point_range = [FloatingPointRange(from_value=float(spec.range[0]),
                                                         to_value=float(spec.range[1]), step=0.0)]
    if spec.name == 'mesh_search_paths':
        d.type = ParameterType.PARAMETER_STRING_ARRAY
    return d


def _share_dir() -> Path | None:
    """share/unimorph_grasp_ros of the installed package (config/hands overrides live there)."""
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory('unimorph_grasp_ros'))
    except Exception:  # not installed through ament (plain import in a venv)
        return None


def parameter_problem(values: dict[str, Any], check_hand=None) -> str:
    """Why these parameter values cannot work together ('' if they can). Ranges and types are rclpy's job; this
    checks names and relations, so `ros2 param set` refuses a bad value with its reason instead of a later
    request failing on it. `check_hand(HandOptions) -> str` checks hand options against the hand in service."""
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
    problem = scene_problem(values)
    if problem:
        return problem
    if check_hand is not None:
        return check_hand(hand_options(values))
    return ''


def hand_options(values: dict[str, Any]) -> HandOptions:
    share = _share_dir()
    return HandOptions(hand_root_link=values['hand_root_link'], pose_link=values['pose_link'],
                       override_file=values['hand_override_file'],
                       override_dirs=(str(share / 'config' / 'hands'),) if share is not None else (),
                       mesh_search_paths=tuple(p for p in values['mesh_search_paths'] if p))


class GraspServer(Node):
    """Serves ~/generate_grasps and ~/plan_grasps for the hand last published on robot_description."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        for spec in PARAMETERS:
            self.declare_parameter(spec.name, spec.default, _descriptor(spec))
        problem = parameter_problem(self._values())
        if problem:
            raise ValueError(problem)
        self._core = GraspService(self._make_planner)
        self._check_planners()
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self._lock = threading.Lock()  # guards the latest cloud and the goal -> job map
        self._cloud: PointCloud2 | None = None
        self._cloud_seq, self._cloud_time, self._streamed_seq = 0, 0.0, 0
        self._jobs: dict[bytes, Any] = {}
        self._hand_reload = threading.Event()
        self._closing = threading.Event()

        hand_group, cloud_group, stream_group = (MutuallyExclusiveCallbackGroup() for _ in range(3))
        # reentrant: BUSY answers, goal rejections and cancels must get through while one plan runs
        request_group = ReentrantCallbackGroup()
        self.create_subscription(String, self._p('robot_description_topic'), self._on_description, LATCHED,
                                 callback_group=hand_group)
        self.create_subscription(PointCloud2, self._p('cloud_topic'), self._on_cloud, qos_profile_sensor_data,
                                 callback_group=cloud_group)
        self.create_service(GenerateGrasps, '~/generate_grasps', self._on_generate, callback_group=request_group)
        self._action = ActionServer(self, PlanGrasps, '~/plan_grasps', execute_callback=self._on_execute,
                                    goal_callback=self._on_goal, cancel_callback=self._on_cancel,
                                    callback_group=request_group)
        # latched: an RViz or a planner started after a result still gets the last one
        self._grasps_pub = self.create_publisher(GraspArray, '~/grasps', LATCHED)
        self._poses_pub = self.create_publisher(PoseArray, '~/grasp_poses', LATCHED)
        self._markers_pub = self.create_publisher(MarkerArray, '~/markers', LATCHED)
        self._joints_pub = self.create_publisher(JointState, '~/best_grasp/joint_states', 10)
        self._hand_status_pub = self.create_publisher(HandStatus, '~/hand_status', LATCHED)
        self.create_timer(1.0 / self._p('streaming.max_rate'), self._on_stream_tick, callback_group=stream_group)
        self.create_timer(0.25, self._on_hand_reload_tick, callback_group=hand_group)
        self.get_logger().info(
            f'ready: planner {self._p("planner")!r}, waiting for a URDF on {self._p("robot_description_topic")!r} '
            f'and clouds on {self._p("cloud_topic")!r}; service {self.get_fully_qualified_name()}/generate_grasps, '
            f'action {self.get_fully_qualified_name()}/plan_grasps')

    # -- parameters ------------------------------------------------------------------------------------------
    def _p(self, name: str) -> Any:
        return self.get_parameter(name).value

    def _values(self) -> dict[str, Any]:
        return {spec.name: self._p(spec.name) for spec in PARAMETERS}

    def _on_set_parameters(self, params) -> SetParametersResult:
        values = self._values()
        values.update({p.name: p.value for p in params})
        hand_change = any(p.name in HAND_PARAMS for p in params)
        problem = parameter_problem(values, self._core.check_options if hand_change else None)
        if problem:
            return SetParametersResult(successful=False, reason=problem)
        if hand_change:
            self._hand_reload.set()  # applied to the hand in service on the hand thread (loading takes seconds)
        return SetParametersResult(successful=True)

    def _settings(self) -> Settings:
        crop = self._p('crop_box.enabled')
        cloud = CloudConfig(
            crop_min=tuple(self._p('crop_box.min')) if crop else (-INF, -INF, -INF),
            crop_max=tuple(self._p('crop_box.max')) if crop else (INF, INF, INF),
            remove_table=self._p('remove_table'), table_distance=self._p('table_distance'),
            voxel_size=self._p('voxel_size'), max_points=self._p('max_points'), min_points=self._p('min_points'))
        return Settings(
            num_grasps=self._p('num_grasps'), num_samples=self._p('num_samples'), timeout=self._p('timeout'),
            seed=self._p('seed'), planner=self._p('planner'), verifier_profile=self._p('verifier.profile'),
            verifier_workers=self._workers(), num_grasps_range=SPECS['num_grasps'].range,
            num_samples_range=SPECS['num_samples'].range, timeout_range=SPECS['timeout'].range,
            max_rounds=self._p('anytime.max_rounds'), part_size=self._p('anytime.part_size'),
            prefetch=self._p('anytime.prefetch'), adaptive_first_part=self._p('anytime.adaptive_first_part'),
            cloud=cloud,
            approach_distance=(self._p('approach.desired_distance'), self._p('approach.min_distance')),
            retreat_distance=(self._p('retreat.desired_distance'), self._p('retreat.min_distance')),
            cloud_topic=self._p('cloud_topic'), description_topic=self._p('robot_description_topic'),
            hand_wait=self._p('hand_wait'), scene=scene_settings(self._values()))

    def _workers(self) -> int:
        return self._p('verifier.workers') or (os.cpu_count() or 1)

    def _check_planners(self) -> None:
        """Build the default planner now (a bad device or setting stops the node with its reason). A missing or
        unreadable checkpoint only takes its planner out of service: the error is logged here and repeated in
        the answer to each request that names it, and the optimization planner (no checkpoint) is built instead
        so the node keeps serving. A `checkpoint` given for a non-default planner is checked now as well."""
        default = self._p('planner')
        names = [default] + ([n for n in planning.available_planners() if n != default
                              and 'checkpoint' in _constructor_params(n)] if self._p('checkpoint') else [])
        if default == AUTO:  # auto chooses among the planners that build: say which ones do not
            names = [n for n in planning.available_planners() if n not in names] + names
        for name in names:
            problem = self._core.planner_problem(name)
            if problem:
                self.get_logger().error(f'planner {name!r} unavailable: {problem}; requests naming it answer '
                                        'FAILED with this reason, the others are served')
                if name == default and 'optimization' in planning.available_planners():
                    self._core.planner('optimization')

    def _make_planner(self, name: str) -> planning.Planner:
        kwargs = {'device': self._p('device'), 'checkpoint': self._p('checkpoint') or None}
        if name == 'optimization':
            kwargs['steps'] = self._p('optimization.steps')
        accepted = _constructor_params(name)
        return planning.make_planner(name, **{k: v for k, v in kwargs.items() if k in accepted and v is not None})

    # -- robot_description -----------------------------------------------------------------------------------
    def _on_description(self, msg: String) -> None:
        """Parse, map and build the graph once per URDF; a bad URDF is reported and the old hand stays."""
        self._apply_hand(self._core.set_description(msg.data, hand_options(self._values()), self._warm()))

    def _on_hand_reload_tick(self) -> None:
        if self._hand_reload.is_set():
            self._hand_reload.clear()
            status = self._core.reload(hand_options(self._values()), self._warm())
            if status is not None:
                self._apply_hand(status)

    def _warm(self) -> tuple[str, int]:
        """The verifier to start as soon as a hand arrives (the default profile's), so the first request finds
        its worker processes up."""
        return (self._p('verifier.profile'), self._workers())

    def _apply_hand(self, status) -> None:
        entry = status.entry
        if status.loaded:
            self.get_logger().info(
                f'hand {entry.hand.name!r} (root {entry.root_link!r}): {len(entry.hand.joint_names)} joints '
                f'({len(entry.hand.dof_names)} DoF), grasp poses of {entry.pose_link!r}'
                + (f', ignoring {len(entry.ignored_joints)} joints outside the hand' if entry.ignored_joints else '')
                + f', mapped in {entry.seconds:.2f} s')
        else:
            self.get_logger().error(f'robot_description rejected ({status.error_type}): {status.error}; '
                                    + (f'keeping hand {entry.hand.name!r}' if entry else 'no hand in service'))
        self._hand_status_pub.publish(hand_status(status, Header(stamp=self.get_clock().now().to_msg())))

    # -- clouds ------------------------------------------------------------------------------------------------
    def _on_cloud(self, msg: PointCloud2) -> None:
        """Keep only the latest cloud; it is decoded and cleaned when a plan needs it."""
        with self._lock:
            self._cloud, self._cloud_seq, self._cloud_time = msg, self._cloud_seq + 1, time.monotonic()

    def _request(self, fields: Any) -> tuple[GraspRequest, Header]:
        """A GraspRequest from a service request or an action goal (same fields), and its result header."""
        cloud = None if ma.is_unset(fields.cloud) else fields.cloud
        if cloud is None:
            with self._lock:
                cloud = self._cloud
        header = Header(frame_id=cloud.header.frame_id, stamp=cloud.header.stamp) if cloud is not None else Header()
        if header.stamp.sec == 0 and header.stamp.nanosec == 0:
            header.stamp = self.get_clock().now().to_msg()
        source = (lambda: ma.pointcloud2_to_points(cloud)) if cloud is not None else None
        a, v = fields.approach_axis, fields.viewpoint
        return GraspRequest(cloud=source, num_grasps=fields.num_grasps, num_samples=fields.num_samples,
                            timeout=fields.timeout, seed=fields.seed, verify=bool(fields.verify),
                            planner=fields.planner, verifier_profile=fields.verifier_profile,
                            support_plane=tuple(float(c) for c in fields.support_plane.coef),
                            approach_axis=(a.x, a.y, a.z), approach_half_angle=fields.approach_half_angle,
                            approach_standoff=fields.approach_standoff, viewpoint=(v.x, v.y, v.z),
                            single_view=fields.single_view, frame_id=header.frame_id), header

    # -- service -------------------------------------------------------------------------------------------------
    def _on_generate(self, request: GenerateGrasps.Request, response: GenerateGrasps.Response):
        job = self._core.begin()
        if job is None:
            response.status = Status.BUSY
            response.message = 'busy: another grasp request or goal is being planned; retry later'
            return response
        with job:
            req, header = self._request(request)
            outcome = self._core.plan(job, req, self._settings())
        return self._answer(response, outcome, header)

    # -- action ----------------------------------------------------------------------------------------------------
    def _on_goal(self, goal: PlanGrasps.Goal) -> GoalResponse:
        if self._core.busy or self._closing.is_set():
            self.get_logger().warning('plan_grasps goal rejected: another grasp request or goal is being planned')
            return GoalResponse.REJECT
        return GoalResponse.ACCEPT

    def _on_cancel(self, goal_handle) -> CancelResponse:
        with self._lock:
            job = self._jobs.get(bytes(goal_handle.goal_id.uuid))
        if job is not None:
            job.cancel()  # the search stops at its next deadline check; execute then returns what it has
        return CancelResponse.ACCEPT

    def _on_execute(self, goal_handle) -> PlanGrasps.Result:
        result = PlanGrasps.Result()
        job = self._core.begin()
        if job is None:  # a service call took the slot between accept and execute
            goal_handle.abort()
            result.status, result.message = Status.BUSY, 'busy: another grasp request or goal is being planned'
            return result
        key = bytes(goal_handle.goal_id.uuid)
        with self._lock:
            self._jobs[key] = job
        try:
            with job:
                if goal_handle.is_cancel_requested:
                    job.cancel()
                req, header = self._request(goal_handle.request)

                def feedback(f) -> None:
                    goal_handle.publish_feedback(fill_feedback(PlanGrasps.Feedback(), f, header))
                outcome = self._core.plan(job, req, self._settings(), feedback)
        finally:
            with self._lock:
                self._jobs.pop(key, None)
        self._answer(result, outcome, header)
        if goal_handle.is_cancel_requested:
            goal_handle.canceled()
        elif outcome.status == Status.SUCCESS:
            goal_handle.succeed()
        else:
            goal_handle.abort()
        return result

    # -- streaming -------------------------------------------------------------------------------------------------
    def _on_stream_tick(self) -> None:
        """Plan on the newest cloud if one arrived since the last streaming plan (rate = timer period)."""
        if not self._p('streaming.enabled') or self._closing.is_set():
            return
        with self._lock:
            seq, age, msg = self._cloud_seq, time.monotonic() - self._cloud_time, self._cloud
        if seq == self._streamed_seq or msg is None or self._core.entry is None or age > self._p('streaming.max_age'):
            return
        job = self._core.begin()
        if job is None:
            return  # a request is running; this cloud is dropped, the next tick takes a newer one
        with job:
            self._streamed_seq = seq
            goal = GenerateGrasps.Request(cloud=msg, verify=self._p('verify'))
            req, header = self._request(goal)
            outcome = self._core.plan(job, req, self._settings())
        resp = self._answer(GenerateGrasps.Response(), outcome, header)
        self.get_logger().info(f'streaming: {ma.status_name(resp.status)}: {resp.message} ({resp.time_total:.2f} s)')

    # -- results -----------------------------------------------------------------------------------------------------
    def _answer(self, msg: Any, outcome: Outcome, header: Header) -> Any:
        """Fill the response/result, log it, and publish the result when the search ran."""
        try:
            fill_result(msg, outcome, header)
        except Exception as exc:  # noqa: BLE001  a result that cannot be expressed is a failure, not a crash
            msg.status, msg.message, msg.grasps = Status.FAILED, f'result not expressible: {exc}', []
        text = (f'{ma.status_name(msg.status)}: {msg.message} [{msg.hand_name}, {msg.num_points} points, '
                f'preprocess {msg.time_preprocess:.2f} s, sampling {msg.time_sampling:.2f} s, verification '
                f'{msg.time_verification:.2f} s, total {msg.time_total:.2f} s]')
        # one call site per severity: rclpy raises "Logger severity cannot be changed between calls" when a line
        # that logged at one severity logs at another (a FAILED answer after a SUCCESS ended the node)
        if msg.status == Status.FAILED:
            self.get_logger().error(text)
        else:
            self.get_logger().info(text)
        if outcome.planned:
            self._publish(outcome, msg.grasps, header)
        return msg

    def _publish(self, outcome: Outcome, grasps: list, header: Header) -> None:
        self._grasps_pub.publish(grasp_array(outcome, header, grasps))
        self._poses_pub.publish(PoseArray(header=header, poses=[g.grasp_pose.pose for g in grasps]))
        if grasps:
            self._joints_pub.publish(grasps[0].joint_state)
        try:
            hand = outcome.entry.hand
            self._markers_pub.publish(ma.to_marker_array(hand, [e.grasp for e in outcome.grasps], header,
                                                         alpha=self._p('markers.alpha'),
                                                         max_grasps=self._p('markers.max_grasps')))
        except Exception as exc:  # noqa: BLE001  markers are for people; never fail a request over them
            self.get_logger().warning(f'markers not published: {exc}')

    @property
    def busy(self) -> bool:
        return self._core.busy

    def close(self) -> None:
        """Stop streaming, cancel a running plan, release verifier worker processes."""
        self._closing.set()
        self._core.close()


def _constructor_params(name: str) -> set[str]:
    """Keyword names a registered planner's constructor accepts (device/checkpoint only go to those that take them)."""
    try:
        cls = planning.planner_class(name)
    except ValueError:
        return set()  # make_planner then says which names exist
    params = inspect.signature(cls).parameters.values()
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params):
        return {'device', 'checkpoint'}
    return {p.name for p in params}


def main(args: list[str] | None = None) -> None:
    """Entry point of `ros2 run unimorph_grasp_ros server`; Ctrl-C stops it without a traceback."""
    rclpy.init(args=args)
    node = None
    executor = None
    try:
        try:
            node = GraspServer()
        except (ValueError, FileNotFoundError) as exc:  # configuration errors: say what, no traceback
            rclpy.logging.get_logger(NODE_NAME).fatal(f'cannot start: {exc}')
            rclpy.try_shutdown()
            raise SystemExit(1) from None
        executor = MultiThreadedExecutor(num_threads=EXECUTOR_THREADS)
        executor.add_node(node)
        executor.spin()  # an exception from a callback ends the node with its traceback (a bug, not a status)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        busy = False
        if node is not None:
            node.close()  # cancels a running plan: it returns within about a second
            end = time.monotonic() + 3.0
            while node.busy and time.monotonic() < end:
                time.sleep(0.05)
            busy = node.busy
            node.destroy_node()
        rclpy.try_shutdown()
    if busy:
        # the plan did not stop in time (a planner that ignores its deadline): its result has nowhere to go.
        # End verifier workers it may still be starting first, or they would outlive the node.
        for child in multiprocessing.active_children():
            child.terminate()
        for child in multiprocessing.active_children():
            child.join(2.0)
        os._exit(0)
