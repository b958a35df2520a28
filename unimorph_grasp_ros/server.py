"""The `unimorph_grasp` node: robot_description + object cloud in, verified grasps out.

ROS plumbing only (lifecycle, QoS, callback groups, service, action, publishing): parameters come from the schema
(grasp_service.parameters), what the node serves with from grasp_service.serving, messages from msg_adapters.
A lifecycle node (docs/node.md "Lifecycle"). As in nav2's servers, the service and the action live from configure
to cleanup and are gated while inactive: a client that finds them is told why (FAILED "node inactive: ..."; a goal
is rejected, the reason logged) instead of waiting for a server that is not there. One plan at a time across the
service, the action and streaming: while one runs, a call is answered BUSY and a goal rejected (no queue: a scene
may be stale by the time a queue drains).
"""

from __future__ import annotations

import signal
import threading
from typing import Any

import rclpy
from geometry_msgs.msg import PoseArray
from rcl_interfaces.msg import SetParametersResult
from rclpy.action import ActionServer, CancelResponse, GoalResponse
from rclpy.action.server import GoalEvent
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.lifecycle import LifecycleNode, TransitionCallbackReturn
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy, qos_profile_sensor_data
from rclpy.signals import SignalHandlerOptions
from rclpy.timer import Timer
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Header, String
from visualization_msgs.msg import MarkerArray

from msg_adapters.parameters import descriptor
from msg_adapters.requests import grasp_request
from msg_adapters.results import fill_answer, fill_feedback, hand_status, hand_summary, outputs, refusal, summary
from unimorph_grasp_interfaces.action import PlanGrasps
from unimorph_grasp_interfaces.msg import GraspArray, HandStatus
from unimorph_grasp_interfaces.srv import GenerateGrasps

from .grasp_service import Outcome, Status
from .grasp_service import parameters as schema
from .grasp_service.serving import configure

NODE_NAME = 'unimorph_grasp'
EXECUTOR_THREADS = 4  # callbacks run concurrently: a plan never blocks cancels, parameters or the cloud topic
STOP_WAIT = 10.0  # s a transition waits for a cancelled plan (planners and the verifier stop within about a second)
LATCHED = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL, reliability=ReliabilityPolicy.RELIABLE)
OUTPUTS = (('grasps', GraspArray, LATCHED), ('grasp_poses', PoseArray, LATCHED), ('markers', MarkerArray, LATCHED),
           ('best_grasp/joint_states', JointState, 10), ('hand_status', HandStatus, LATCHED))
T = TransitionCallbackReturn


class GraspServer(LifecycleNode):
    """Serves ~/generate_grasps and ~/plan_grasps for the hand last published on robot_description."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(NODE_NAME, **kwargs)
        for spec in schema.PARAMETERS:  # declared while unconfigured: `ros2 param` works in every state
            self.declare_parameter(spec.name, spec.default, descriptor(spec))
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.add_post_set_parameters_callback(self._on_parameters_set)
        self._share, self._serving, self.finalized, self.problem = schema.share_dir(), None, threading.Event(), ''
        # configure .. cleanup: publishers, the service and the action server; activate .. deactivate: inputs, timers
        self._pubs, self._served, self._inputs = {}, [], []
        self._groups = {name: MutuallyExclusiveCallbackGroup() for name in ('hand', 'cloud', 'stream')}
        self._groups['request'] = ReentrantCallbackGroup()  # BUSY answers, rejections, cancels while a plan runs

    # -- lifecycle -------------------------------------------------------------------------------------------------
    def on_configure(self, state) -> T:
        self._serving, self.problem, lines = configure(self._values, self.get_fully_qualified_name(), self._share)
        for line in lines + ([f'configure failed: {self.problem}'] if self.problem else []):
            self.get_logger().error(line)
        if self._serving is None:
            return T.FAILURE
        self._pubs = {name: self.create_lifecycle_publisher(kind, f'~/{name}', qos) for name, kind, qos in OUTPUTS}
        group = self._groups['request']
        self._served = [
            self.create_service(GenerateGrasps, '~/generate_grasps', self._on_generate, callback_group=group),
            ActionServer(self, PlanGrasps, '~/plan_grasps', execute_callback=self._on_execute,
                         goal_callback=self._on_goal, cancel_callback=self._on_cancel, callback_group=group)]
        self.get_logger().info(f'configured: planner {self._p("planner")!r}')
        return T.SUCCESS

    def on_activate(self, state) -> T:
        super().on_activate(state)  # the lifecycle publishers first: a hand loaded from here on is reported
        g, p, name = self._groups, self._p, self.get_fully_qualified_name()
        self._serving.activate()
        self._inputs = [
            self.create_subscription(String, p('robot_description_topic'), self._on_description, LATCHED,
                                     callback_group=g['hand']),
            self.create_subscription(PointCloud2, p('cloud_topic'), self._serving.put_cloud, qos_profile_sensor_data,
                                     callback_group=g['cloud']),
            self.create_timer(1.0 / p('streaming.max_rate'), self._on_stream_tick, callback_group=g['stream'])]
        self.get_logger().info(f'ready: planner {p("planner")!r}, waiting for a URDF on '
                               f'{p("robot_description_topic")!r} and clouds on {p("cloud_topic")!r}; service '
                               f'{name}/generate_grasps, action {name}/plan_grasps')
        return T.SUCCESS

    def on_deactivate(self, state) -> T:
        self._stop(self._serving.stop)
        self.get_logger().info('deactivated: requests are refused until activated again')
        return super().on_deactivate(state)

    def on_cleanup(self, state) -> T:
        if self._serving is not None:
            self._stop(self._serving.close)  # every verifier worker process ends
        for entity in self._served:
            entity.destroy() if isinstance(entity, ActionServer) else self.destroy_service(entity)
        for pub in self._pubs.values():
            self.destroy_lifecycle_publisher(pub)
        self._served, self._pubs, self._serving = [], {}, None
        return T.SUCCESS

    on_error = on_cleanup  # an exception in a transition: release everything, back to unconfigured

    def on_shutdown(self, state) -> T:
        self.on_cleanup(state)
        self.finalized.set()  # main() ends the process
        return T.SUCCESS

    def _stop(self, stop) -> None:
        """Drop inputs and timers, then `stop` serving: a running plan is cancelled and waited for."""
        for entity in self._inputs:
            self.destroy_timer(entity) if isinstance(entity, Timer) else self.destroy_subscription(entity)
        self._inputs = []
        if not stop(STOP_WAIT):
            self.get_logger().warning(f'a plan still runs {STOP_WAIT:.0f} s after its cancel; it ends on its own')

    # -- parameters ------------------------------------------------------------------------------------------------
    def _p(self, name: str) -> Any:
        return self.get_parameter(name).value

    def _values(self) -> dict[str, Any]:
        return {spec.name: self._p(spec.name) for spec in schema.PARAMETERS}

    def _on_set_parameters(self, params) -> SetParametersResult:
        check = self._serving.service.check_options if self._serving else None
        problem = schema.change_problem(self._values(), {p.name: p.value for p in params}, check, self._share)
        return SetParametersResult(successful=not problem, reason=problem)

    def _on_parameters_set(self, params) -> None:
        if any(p.name in schema.HAND_PARAMETERS for p in params):  # the hand in service, reloaded off this thread
            self.executor.create_task(self._on_description, None)

    # -- inputs ------------------------------------------------------------------------------------------------------
    def _on_description(self, msg: String | None) -> None:
        """Map a URDF once (None: reload the one in service with new hand parameters); a bad one keeps the old hand."""
        def report(status) -> None:
            if status.loaded:
                self.get_logger().info(hand_summary(status))
            else:
                self.get_logger().error(hand_summary(status))
            self._pubs['hand_status'].publish(hand_status(status, Header(stamp=self.get_clock().now().to_msg())))
        if (serving := self._serving) is not None:  # None: unconfigured (hand parameters apply at activate)
            serving.load(None if msg is None else msg.data, report)

    # -- requests and results ------------------------------------------------------------------------------------------
    def _plan(self, job, fields: Any, latest: PointCloud2 | None = None, feedback=None) -> tuple[Outcome, Header]:
        latest = self._serving.latest_cloud() if latest is None else latest  # streaming: the cloud it took
        req, header = grasp_request(fields, latest, self.get_clock().now().to_msg())
        wrapped = (lambda f: feedback(fill_feedback(PlanGrasps.Feedback(), f, header))) if feedback else None
        return self._serving.plan(job, req, wrapped), header

    def _on_generate(self, request: GenerateGrasps.Request, response: GenerateGrasps.Response):
        job, status, why = self._serving.begin()
        if job is None:
            return refusal(response, status, why)
        with job:  # answered (and published) before the slot is free: stopping waits for all of it
            outcome, header = self._plan(job, request)
            return self._answer(response, outcome, header)

    def _on_goal(self, goal: PlanGrasps.Goal) -> GoalResponse:
        why = self._serving.refusal()
        if why:
            self.get_logger().warning(f'plan_grasps goal rejected: {why}')
        return GoalResponse.REJECT if why else GoalResponse.ACCEPT

    def _on_cancel(self, goal_handle) -> CancelResponse:
        self._serving.cancel(bytes(goal_handle.goal_id.uuid))
        return CancelResponse.ACCEPT

    def _on_execute(self, goal_handle) -> PlanGrasps.Result:
        job, status, why = self._serving.begin()
        if job is None:  # deactivated, or a service call took the slot, between accept and execute
            goal_handle.abort()
            return refusal(PlanGrasps.Result(), status, why)
        with self._serving.tracked(bytes(goal_handle.goal_id.uuid), job):
            if goal_handle.is_cancel_requested:
                job.cancel()
            outcome, header = self._plan(job, goal_handle.request, feedback=goal_handle.publish_feedback)
            result = self._answer(PlanGrasps.Result(), outcome, header)
            if outcome.status == Status.CANCELED and not goal_handle.is_cancel_requested:
                goal_handle._update_state(GoalEvent.CANCEL_GOAL)  # cancelled by deactivate: no public call for it
            done = goal_handle.succeed if outcome.status == Status.SUCCESS else goal_handle.abort
            (goal_handle.canceled if goal_handle.is_cancel_requested else done)()
            return result

    def _on_stream_tick(self) -> None:
        """Plan on the newest cloud if one arrived since the last streaming plan (rate = timer period)."""
        msg = self._serving.streaming_cloud()
        job = None if msg is None else self._serving.begin()[0]
        if job is None:
            return  # nothing new, or a request is running: this cloud is dropped, a later tick takes a newer one
        with job:
            outcome, header = self._plan(job, GenerateGrasps.Request(verify=self._p('verify')), latest=msg)
            self._answer(GenerateGrasps.Response(), outcome, header, 'streaming: ')

    def _answer(self, msg: Any, outcome: Outcome, header: Header, prefix: str = '') -> Any:
        """Fill the response/result, log it, and publish the result when the search ran."""
        fill_answer(msg, outcome, header)
        # one call site per severity: rclpy raises "Logger severity cannot be changed between calls" otherwise
        if msg.status == Status.FAILED:
            self.get_logger().error(prefix + summary(msg))
        else:
            self.get_logger().info(prefix + summary(msg))
        if outcome.planned:
            out, problem = outputs(outcome, msg.grasps, header, self._p('markers.alpha'), self._p('markers.max_grasps'))
            for topic, message in out.items():
                self._pubs[topic].publish(message)
            if problem:
                self.get_logger().warning(f'markers not published: {problem}')
        return msg


def main(args: list[str] | None = None) -> None:
    """`ros2 run unimorph_grasp_ros server`; SIGINT, SIGTERM or the shutdown transition end it (exit 0)."""
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stop.set())
    node, executor, failed = GraspServer(), MultiThreadedExecutor(num_threads=EXECUTOR_THREADS), ''
    executor.add_node(node)
    try:
        if not node.get_parameter('autostart').value:
            node.get_logger().info(f'unconfigured: configure and activate it (ros2 lifecycle set '
                                   f'{node.get_fully_qualified_name()} configure, then activate)')
        elif node.trigger_configure() != T.SUCCESS or node.trigger_activate() != T.SUCCESS:
            failed = node.problem or 'a lifecycle transition failed (see above)'
        while not failed and not stop.is_set() and not node.finalized.is_set():
            executor.spin_once(timeout_sec=0.1)  # an exception from a callback ends the node with its traceback
    finally:
        if not node.finalized.is_set():
            node.trigger_shutdown()  # from whatever state: cancels a running plan, ends every worker process
        if failed:
            node.get_logger().fatal(f'cannot start: {failed}')
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    if failed:
        raise SystemExit(1)
