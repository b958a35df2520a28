"""The `unimorph_grasp` node: robot_description + object cloud in, verified grasps out.

Thin on purpose: messages are converted by msg_adapters, clouds cleaned by unimorph_grasp_ros.clouds, grasps planned
and verified by unimorph_grasp_ros.planning. What lives here is ROS plumbing: parameters, QoS, threads, publishing.

Threading: a MultiThreadedExecutor with separate callback groups, so planning (service or streaming) occupies one
worker thread while robot_description, clouds and further service calls are still served. One plan runs at a time;
a request arriving meanwhile is answered BUSY at once (no queue: a client decides whether to retry, and a stale
request never runs late).
"""

from __future__ import annotations

import hashlib
import inspect
import json
import os
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import rclpy
from geometry_msgs.msg import PoseArray
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor, ParameterType
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import ExternalShutdownException, MultiThreadedExecutor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

import msg_adapters as ma
from unimorph_grasp_interfaces.msg import GraspArray
from unimorph_grasp_interfaces.srv import GenerateGrasps

from . import planning
from .clouds.preprocess import CloudConfig, preprocess
from .morphology import HandModelError, MalformedURDFError, load_hand, load_override
from .morphology.mapping import find_override

R = GenerateGrasps.Response
NODE_NAME = 'unimorph_grasp'
INF = float('inf')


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
    ParamSpec('planner', 'optimization', 'default planner name (see planning.available_planners())'),
    ParamSpec('num_grasps', 5, 'grasps returned when a request says 0', (1, 256)),
    ParamSpec('num_samples', 64, 'candidates sampled when a request says 0', (1, 8192)),
    ParamSpec('verify', True, 'streaming mode: verify grasps in pybullet (requests carry their own flag)'),
    ParamSpec('timeout', 60.0, 'seconds allowed per request when it says 0 (preprocessing + planning + verification)',
              (0.01, 3600.0)),
    ParamSpec('seed', 0, 'random seed when a request says 0', (0, 2**31 - 1)),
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
    ParamSpec('hand_override_file', '', 'mapping override YAML (empty = config/hands/<robot name>.yaml if present)'),
    ParamSpec('mesh_search_paths', [''], 'folders searched for package:// and relative mesh URIs'),
    ParamSpec('markers.max_grasps', 10, 'grasps drawn on ~/markers', (0, 256)),
    ParamSpec('markers.alpha', 0.6, 'marker opacity', (0.0, 1.0)),
]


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


def _robot_name(urdf_text: str) -> str:
    """The <robot name=...> without a full parse (to pick an override before loading)."""
    from lxml import etree
    try:
        return etree.fromstring(urdf_text.encode()).get('name') or ''
    except etree.XMLSyntaxError:
        return ''


class GraspServer(Node):
    """Serves ~/generate_grasps for the hand last published on robot_description."""

    def __init__(self) -> None:
        super().__init__(NODE_NAME)
        for spec in PARAMETERS:
            self.declare_parameter(spec.name, spec.default, _descriptor(spec))
        self._state = threading.Lock()  # guards hand, cloud, verifier cache
        self._planning = threading.Lock()  # one plan at a time; held = BUSY
        self._closing = threading.Event()
        self._hand = None
        self._hand_error: BaseException | None = None
        self._hand_sha1 = ''
        self._cloud: PointCloud2 | None = None
        self._cloud_seq = 0
        self._cloud_time = 0.0
        self._streamed_seq = 0
        self._verifier = None
        self._verifier_key: tuple | None = None
        self._verifier_cloud = ''
        self._planners: dict[str, planning.Planner] = {}
        self._planner_for(self._p('planner'))  # fail at start-up on an unknown planner name

        latched = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                             reliability=ReliabilityPolicy.RELIABLE)
        hand_group, cloud_group = MutuallyExclusiveCallbackGroup(), MutuallyExclusiveCallbackGroup()
        # reentrant: a second request must reach _on_generate while one plans, to be answered BUSY at once
        service_group, stream_group = ReentrantCallbackGroup(), MutuallyExclusiveCallbackGroup()
        self.create_subscription(String, self._p('robot_description_topic'), self._on_description, latched,
                                 callback_group=hand_group)
        self.create_subscription(PointCloud2, self._p('cloud_topic'), self._on_cloud, qos_profile_sensor_data,
                                 callback_group=cloud_group)
        self.create_service(GenerateGrasps, '~/generate_grasps', self._on_generate, callback_group=service_group)
        self._grasps_pub = self.create_publisher(GraspArray, '~/grasps', 10)
        self._joints_pub = self.create_publisher(JointState, '~/best_grasp/joint_states', 10)
        self._poses_pub = self.create_publisher(PoseArray, '~/grasp_poses', 10)
        self._markers_pub = self.create_publisher(MarkerArray, '~/markers', 10)
        self._hand_status_pub = self.create_publisher(String, '~/hand_status', latched)
        self._stream_timer = self.create_timer(1.0 / self._p('streaming.max_rate'), self._on_stream_tick,
                                               callback_group=stream_group)
        self.get_logger().info(
            f'ready: planner {self._p("planner")!r}, waiting for a URDF on {self._p("robot_description_topic")!r} '
            f'and clouds on {self._p("cloud_topic")!r}; service {self.get_fully_qualified_name()}/generate_grasps')

    # -- helpers ---------------------------------------------------------------------------------------------
    def _p(self, name: str) -> Any:
        return self.get_parameter(name).value

    def _planner_for(self, name: str) -> planning.Planner:
        if name not in self._planners:
            kwargs = {'device': self._p('device'), 'checkpoint': self._p('checkpoint') or None}
            cls_sig = _constructor_params(name)
            self._planners[name] = planning.make_planner(name, **{k: v for k, v in kwargs.items()
                                                                  if k in cls_sig and v is not None})
        return self._planners[name]

    def _cloud_config(self) -> CloudConfig:
        crop = self._p('crop_box.enabled')
        return CloudConfig(
            crop_min=tuple(self._p('crop_box.min')) if crop else (-INF, -INF, -INF),
            crop_max=tuple(self._p('crop_box.max')) if crop else (INF, INF, INF),
            remove_table=self._p('remove_table'), table_distance=self._p('table_distance'),
            voxel_size=self._p('voxel_size'), max_points=self._p('max_points'), min_points=self._p('min_points'))

    def _publish_hand_status(self, **fields: Any) -> None:
        self._hand_status_pub.publish(String(data=json.dumps(fields)))

    # -- robot_description -----------------------------------------------------------------------------------
    def _on_description(self, msg: String) -> None:
        """Parse, map and build the graph once per URDF; a bad URDF is reported and the old hand stays."""
        sha1 = hashlib.sha1(msg.data.encode()).hexdigest()
        if sha1 == self._hand_sha1:  # the hand in service, published again: nothing to rebuild
            with self._state:
                self._hand_error, hand = None, self._hand
            self._publish_hand_status(state='loaded', hand=hand.name, sha1=sha1, joints=list(hand.joint_names),
                                      dof=len(hand.dof_names), seconds=0.0)
            return
        t0 = time.monotonic()
        try:
            override_file = self._p('hand_override_file')
            if override_file:
                override = load_override(override_file)
            else:
                dirs = [d / 'config' / 'hands' for d in (_share_dir(),) if d is not None]
                override = find_override(_robot_name(msg.data), dirs) if dirs else None
            paths = [p for p in self._p('mesh_search_paths') if p]
            hand = load_hand(msg.data, paths, override)
            hand.kinematics, hand.surface  # noqa: B018  build FK and surface samples now, not on the first request
        except Exception as exc:  # noqa: BLE001  anything wrong with the URDF must not stop the node
            err = exc if isinstance(exc, HandModelError) else MalformedURDFError(f'{type(exc).__name__}: {exc}')
            with self._state:
                self._hand_error = err
                kept = self._hand.name if self._hand is not None else None
            self.get_logger().error(f'robot_description rejected ({type(err).__name__}): {err}; '
                                    + (f'keeping hand {kept!r}' if kept else 'no hand in service'))
            self._publish_hand_status(state='rejected', error=str(err), error_type=type(err).__name__,
                                      sha1=sha1, hand=kept)
            return
        with self._state:
            self._hand, self._hand_sha1, self._hand_error = hand, sha1, None
            self._drop_verifier()
        dt = time.monotonic() - t0
        self.get_logger().info(f'hand {hand.name!r}: {len(hand.joint_names)} joints '
                               f'({len(hand.dof_names)} DoF) mapped in {dt:.2f} s')
        self._publish_hand_status(state='loaded', hand=hand.name, sha1=sha1, joints=list(hand.joint_names),
                                  dof=len(hand.dof_names), seconds=round(dt, 3))

    # -- clouds ------------------------------------------------------------------------------------------------
    def _on_cloud(self, msg: PointCloud2) -> None:
        """Keep only the latest cloud; it is decoded and cleaned when a plan needs it."""
        with self._state:
            self._cloud, self._cloud_seq, self._cloud_time = msg, self._cloud_seq + 1, time.monotonic()

    # -- service -------------------------------------------------------------------------------------------------
    def _on_generate(self, request: GenerateGrasps.Request, response: GenerateGrasps.Response):
        if not self._planning.acquire(blocking=False):
            response.status, response.message = R.BUSY, 'busy: another grasp request is being planned; retry later'
            return response
        try:
            cloud = None if ma.is_unset(request.cloud) else request.cloud
            return self._plan(response, cloud, request.num_grasps or self._p('num_grasps'),
                              request.num_samples or self._p('num_samples'), bool(request.verify),
                              request.timeout if request.timeout > 0 else self._p('timeout'),
                              request.seed or self._p('seed'), request.planner or self._p('planner'))
        finally:
            self._planning.release()

    # -- streaming -------------------------------------------------------------------------------------------------
    def _on_stream_tick(self) -> None:
        """Plan on the newest cloud if one arrived since the last streaming plan (rate = timer period)."""
        if not self._p('streaming.enabled') or self._closing.is_set():
            return
        with self._state:
            seq, age, ready = self._cloud_seq, time.monotonic() - self._cloud_time, self._hand is not None
        if seq == self._streamed_seq or not ready or age > self._p('streaming.max_age'):
            return
        if not self._planning.acquire(blocking=False):
            return  # a service request is running; this cloud is dropped, the next tick takes a newer one
        try:
            self._streamed_seq = seq
            resp = self._plan(GenerateGrasps.Response(), None, self._p('num_grasps'), self._p('num_samples'),
                              self._p('verify'), self._p('timeout'), self._p('seed'), self._p('planner'))
            self.get_logger().info(f'streaming: {ma.status_name(resp.status)}: {resp.message} '
                                   f'({resp.time_total:.2f} s)')
        finally:
            self._planning.release()

    # -- planning -------------------------------------------------------------------------------------------------
    def _plan(self, response: GenerateGrasps.Response, cloud: PointCloud2 | None, num_grasps: int,
              num_samples: int, verify: bool, timeout: float, seed: int, planner_name: str):
        """Fill `response` for one request; publish the result when planning ran."""
        t0 = time.monotonic()
        deadline = t0 + timeout
        with self._state:
            hand, hand_error = self._hand, self._hand_error
            if cloud is None:
                cloud = self._cloud
        if hand is None:
            response.status, response.message = ma.status_for_no_hand(hand_error)
            return response
        response.hand_name = hand.name
        if cloud is None:
            response.status = R.NO_CLOUD
            response.message = (f'no cloud: none in the request and none received on {self._p("cloud_topic")!r}')
            return response
        try:
            points = ma.pointcloud2_to_xyz(cloud)
            prepared = preprocess(points, self._cloud_config(), seed=seed)
            planner = self._planner_for(planner_name)
            verifier = self._verifier_for(hand, prepared.points) if verify else None
        except Exception as exc:  # noqa: BLE001  reported to the caller as a status
            response.status, response.message = ma.status_for_error(exc)
            response.time_total = time.monotonic() - t0
            if response.status == R.FAILED:
                self.get_logger().error(response.message)
            return response
        response.num_points = int(prepared.points.shape[0])
        response.time_preprocess = time.monotonic() - t0
        try:
            result = planning.plan(planner, hand, prepared.points, int(num_grasps), int(num_samples), verify=verify,
                                   verifier=verifier, seed=int(seed), deadline=deadline)
        except Exception as exc:  # noqa: BLE001
            self.get_logger().error(f'planner {planner_name!r} raised: {type(exc).__name__}: {exc}')
            response.status, response.message = ma.status_for_error(exc)
            response.time_total = time.monotonic() - t0
            return response
        if time.monotonic() > deadline and len(result.grasps) < num_grasps:
            result.timed_out = True
        response.status, response.message = ma.status_for_result(result, int(num_grasps), verify)
        if hand_error is not None:
            response.message += f' (note: the last robot_description was rejected, kept {hand.name!r}: {hand_error})'
        header = Header(frame_id=cloud.header.frame_id, stamp=cloud.header.stamp)
        if header.stamp.sec == 0 and header.stamp.nanosec == 0:
            header.stamp = self.get_clock().now().to_msg()
        wrist = hand.tree.root_link
        response.grasps = [ma.to_grasp(g, hand.joint_names, header, wrist) for g in result.grasps]
        response.num_candidates, response.num_verified = int(result.num_candidates), int(result.num_verified)
        response.time_sampling, response.time_verification = result.time_sampling, result.time_verification
        response.time_total = time.monotonic() - t0
        self.get_logger().info(
            f'{ma.status_name(response.status)}: {response.message} [{hand.name}, {response.num_points} points, '
            f'preprocess {response.time_preprocess:.2f} s, sampling {result.time_sampling:.2f} s, verification '
            f'{result.time_verification:.2f} s, total {response.time_total:.2f} s]')
        self._publish_result(hand, result.grasps, response, header)
        return response

    def _verifier_for(self, hand: Any, points: np.ndarray) -> Any:
        """The physics.Verifier of this hand and profile, pointed at this cloud's object. One per hand: its worker
        processes keep the hand loaded, and a new cloud only swaps the object (starting workers costs seconds)."""
        from .physics import Verifier, VerifierConfig, make_object

        profile, workers = self._p('verifier.profile'), self._p('verifier.workers') or (os.cpu_count() or 1)
        key = (hand.sha1, profile, workers)
        cloud_key = hashlib.sha1(np.ascontiguousarray(points).tobytes()).hexdigest()
        with self._state:
            verifier = self._verifier if self._verifier_key == key else None
            if verifier is None:
                self._drop_verifier()
            elif self._verifier_cloud == cloud_key:
                return verifier
        obj = make_object(points)
        if verifier is not None:
            verifier.set_object(obj)
        else:
            verifier = Verifier(hand, obj, VerifierConfig.from_profile(profile), workers=workers)
        with self._state:
            if self._closing.is_set():  # shutting down meanwhile: do not leave its workers behind
                verifier.close()
                raise RuntimeError('node is shutting down')
            self._verifier, self._verifier_key, self._verifier_cloud = verifier, key, cloud_key
        return verifier

    def _drop_verifier(self) -> None:
        """Close the cached verifier (its worker processes); caller holds self._state."""
        if self._verifier is not None and hasattr(self._verifier, 'close'):
            self._verifier.close()
        self._verifier, self._verifier_key, self._verifier_cloud = None, None, ''

    def _publish_result(self, hand: Any, grasps: list, response: GenerateGrasps.Response, header: Header) -> None:
        self._grasps_pub.publish(GraspArray(header=header, hand_name=hand.name, grasps=response.grasps))
        self._poses_pub.publish(ma.to_pose_array(grasps, header))
        if grasps:
            self._joints_pub.publish(response.grasps[0].joint_state)
        try:
            self._markers_pub.publish(ma.to_marker_array(hand, grasps, header, alpha=self._p('markers.alpha'),
                                                         max_grasps=self._p('markers.max_grasps')))
        except Exception as exc:  # noqa: BLE001  markers are for people; never fail a request over them
            self.get_logger().warning(f'markers not published: {exc}')

    @property
    def busy(self) -> bool:
        return self._planning.locked()

    def close(self) -> None:
        """Stop streaming and release verifier worker processes (a running plan then ends quickly)."""
        self._closing.set()
        with self._state:
            self._drop_verifier()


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
    try:
        node = GraspServer()
        executor = MultiThreadedExecutor(num_threads=4)
        executor.add_node(node)
        executor.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except (ValueError, FileNotFoundError) as exc:  # configuration errors: say what, no traceback
        rclpy.logging.get_logger(NODE_NAME).fatal(f'cannot start: {exc}')
        rclpy.try_shutdown()
        raise SystemExit(1) from None
    finally:
        if node is not None:
            node.close()
            busy = node.busy
            node.destroy_node()
        rclpy.try_shutdown()
    if node is not None and busy:
        # a plan is still running in a worker thread: it cannot be interrupted, and waiting for it would make
        # Ctrl-C feel broken; its result has nowhere to go. Its verifier may still be starting worker processes
        # (not yet cached, so close() missed them): end those first, or they would outlive the node.
        import multiprocessing

        for child in multiprocessing.active_children():
            child.terminate()
        for child in multiprocessing.active_children():
            child.join(2.0)
        os._exit(0)
