"""GraspService: the request path, with no ROS in it. The node, `unimorph-grasp plan` and the benchmarks run it.

A request goes through one fixed sequence: wait for a hand (hand_registry) -> resolve it against the settings
(request) -> build its context once (context: prepared cloud, normals, scene, collision object) -> propose, filter
by the scene, verify in parts until enough passed or the deadline (anytime) -> rank -> executable grasps
(executable) -> the Outcome and its message (outcome). The service owns what outlives a request: the hand in
service, planners by name (planners.PlannerCache), warm verifiers (verifiers.VerifierCache) and each hand's pass
statistics (PassCounts). One plan runs at a time (`begin` hands out the slot, None when taken: the node answers
BUSY); the slot's Job carries the cancel.
"""

from __future__ import annotations

import itertools
import threading
import time
from collections.abc import Callable

from ..deadline import Deadline
from ..planning import Planner, available_planners
from .anytime import Progress, SearchResult, first_part_size, search
from .choice import AUTO, PlannerChoice
from .context import RequestContext, RequestError, build_context
from .executable import ExecutableGrasp, make_executable
from .hand_registry import Arrival, HandRegistry, HandStatus, no_hand_reason
from .hands import HandEntry, HandOptions
from .outcome import PREPROCESSING, WAITING_FOR_HAND, Feedback, Outcome, Reporter, message
from .planners import PlannerCache, fixed_call_cost, observer, planner_names
from .request import GraspRequest, InvalidRequest, Plan, Settings, Status, request_timeout, resolve
from .verifiers import Lease, VerifierCache, default_factory
from .weights import HandWeights, SpecializedWeights

__all__ = ['Feedback', 'GraspService', 'HandStatus', 'Job', 'Outcome', 'PassCounts', 'planner_names',
           'verifier_profiles']


class Job:
    """The one-plan-at-a-time slot, held from `begin` to `end`; `cancel()` may come from any thread."""

    def __init__(self, service: GraspService):
        self._service = service
        self._lock = threading.Lock()
        self._cancelled = False
        self.deadline: Deadline | None = None

    def cancel(self) -> None:
        with self._lock:
            self._cancelled = True
            if self.deadline is not None:
                self.deadline.cancel()

    @property
    def cancelled(self) -> bool:
        return self._cancelled

    def _arm(self, seconds: float, t0: float) -> Deadline:
        with self._lock:
            self.deadline = Deadline(t0 + seconds)
            if self._cancelled:
                self.deadline.cancel()
            return self.deadline

    def end(self) -> None:
        self._service._end(self)

    def __enter__(self) -> Job:
        return self

    def __exit__(self, *exc) -> None:
        self.end()


class PassCounts:
    """Verified candidates (checked, passed) per (hand, planner, profile), over the service's life: the pass rate
    that sizes a round's first part (Settings.adaptive_first_part)."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._counts: dict[tuple[str, str, str], tuple[int, int]] = {}

    def get(self, key: tuple[str, str, str]) -> tuple[int, int]:
        with self._lock:
            return self._counts.get(key, (0, 0))

    def start(self, key: tuple[str, str, str], checked: int, passed: int) -> None:
        """Counts for a key that has none yet (what a hand's own weights measured before any request)."""
        with self._lock:
            self._counts.setdefault(key, (int(checked), int(passed)))

    def add(self, key: tuple[str, str, str], checked: int, passed: int) -> None:
        with self._lock:
            c, p = self._counts.get(key, (0, 0))
            self._counts[key] = (c + int(checked), p + int(passed))


class GraspService:
    def __init__(self, planner_factory: Callable[[str], Planner], verifier_factory=default_factory,
                 weights: SpecializedWeights | None = None):
        """`weights`: where hands' own diffusion weights are looked up (None: the base weights for every hand)."""
        self._hands = HandRegistry()
        self._weights = weights
        self._planners = PlannerCache(planner_factory, None if weights is None else weights.make)
        self._verifiers = VerifierCache(verifier_factory)
        self._pass_counts = PassCounts()
        self._slot = threading.Lock()
        self._job: Job | None = None
        self._requests = itertools.count(1)

    # -- hands ----------------------------------------------------------------------------------------------------
    def set_description(self, urdf_text: str, options: HandOptions, warm: tuple[str, int] | None = None) -> HandStatus:
        """Load the hand from a robot_description (a repeat of the one in service costs nothing); a rejected one
        leaves the previous hand in service. `warm` = (profile, workers) starts that verifier right away."""
        status, new = self._hands.set_description(urdf_text, options)
        if new:
            if self._weights is not None:  # a file installed since the hand was last in service is found
                self._weights.forget(status.entry.description_sha1)
                status.weights = self._weights.for_hand(status.entry.description_sha1).message
            self._verifiers.retire_except(status.entry.hand.sha1)
            if warm is not None:
                try:
                    self._verifiers.warm(status.entry.hand, *warm)
                except RuntimeError:  # shutting down: nothing to warm for
                    pass
        return status

    def reload(self, options: HandOptions, warm: tuple[str, int] | None = None) -> HandStatus | None:
        """Apply new hand options to the description in service (None if there is none)."""
        text = self._hands.text
        return None if text is None else self.set_description(text, options, warm)

    def check_options(self, options: HandOptions) -> str:
        """Why `options` would not work with the description in service ('' if they would)."""
        return self._hands.check_options(options)

    @property
    def entry(self) -> HandEntry | None:
        return self._hands.entry

    # -- planners ----------------------------------------------------------------------------------------------
    def planner(self, name: str) -> Planner:
        """The planner called `name`, built on first use (planners.PlannerCache), on the base weights."""
        return self._planners.get(name)

    def hand_weights(self, entry: HandEntry | None = None) -> HandWeights | None:
        """The diffusion weights for the hand in service (or `entry`); None without a checkpoint folder."""
        entry = entry or self._hands.entry
        return None if self._weights is None or entry is None else self._weights.for_hand(entry.description_sha1)

    def planner_problem(self, name: str) -> str:
        """Why planner `name` cannot be built ('' if it can): a missing checkpoint is a planner unavailable."""
        return self._planners.problem(name)

    # -- the slot ------------------------------------------------------------------------------------------------
    def begin(self) -> Job | None:
        """The planning slot, or None if a plan runs (BUSY). Hold it with `with job:` or call job.end()."""
        if not self._slot.acquire(blocking=False):
            return None
        job = Job(self)
        self._job = job
        return job

    def _end(self, job: Job) -> None:
        if self._job is job:
            self._job = None
            self._slot.release()

    @property
    def busy(self) -> bool:
        return self._slot.locked()

    def cancel_running(self) -> None:
        job = self._job
        if job is not None:
            job.cancel()

    # -- the request path ------------------------------------------------------------------------------------------
    def plan(self, job: Job, request: GraspRequest, settings: Settings,
             feedback: Callable[[Feedback], None] | None = None) -> Outcome:
        """Run one request in the caller's thread; never raises for bad input or a failing planner."""
        t0 = time.monotonic()
        request_id = str(next(self._requests))
        report = Reporter(feedback, t0)
        arrival = self._wait_for_hand(job, request, settings, t0, report)
        if arrival.entry is None:
            if job.cancelled:
                return Outcome(Status.CANCELED, '').finish(
                    Status.CANCELED, f'canceled after {arrival.waited:.1f} s waiting for a hand', t0)
            name, text = no_hand_reason(arrival, settings.description_topic, settings.hand_wait)
            return Outcome(Status[name], text).finish(Status[name], text, t0)
        entry = report.entry = arrival.entry
        result = Outcome(Status.FAILED, '', entry=entry)
        try:
            plan = self._resolve(request, settings)
            report(PREPROCESSING)
            ctx = build_context(request, plan, settings, entry, request_id, job._arm(plan.timeout, t0))
            result.num_points = ctx.num_points
            weights = self.hand_weights(entry)
            planner = self._ready_planner(plan.planner, weights)
            self._start_from(ctx, planner, weights)
            if plan.verify:  # start (or keep warming) the verifier now; the first part proposes meanwhile
                self._verifiers.warm(entry.hand, plan.verifier_profile, settings.verifier_workers)
            result.time_preprocess = time.monotonic() - t0
            found, result.grasps = self._search(ctx, planner, report if feedback else None)
        except RequestError as exc:
            return result.finish(exc.status, exc.message, t0)
        except Exception as exc:  # noqa: BLE001  a failing planner or verifier is a status, not a crash
            text = ' '.join(str(exc).split())  # one line, bounded: some libraries raise pages of detail
            text = text if len(text) <= 500 else text[:500] + ' ...'
            return result.finish(Status.FAILED, f'planning failed: {type(exc).__name__}: {text}', t0)
        result.account(found)
        result.planned = True
        status, text = message(found, plan, ctx.scene, ctx.seen, arrival.error, entry)
        if weights is not None and plan.planner in (AUTO, 'diffusion'):
            text += f' (weights: {weights.message})'
        return result.finish(status, text, t0)

    def _wait_for_hand(self, job: Job, request: GraspRequest, settings: Settings, t0: float,
                       report: Reporter) -> Arrival:
        """The hand in service, waiting where none is yet (hand_registry.HandRegistry.wait; feedback 'waiting for
        hand'): a stack that starts with the node publishes robot_description and calls at once."""
        if not self._hands.ready():
            report(WAITING_FOR_HAND)
        return self._hands.wait(settings.hand_wait, request_timeout(request, settings), t0, lambda: job.cancelled)

    def _resolve(self, request: GraspRequest, settings: Settings) -> Plan:
        try:
            plan = resolve(request, settings, planner_names(), verifier_profiles())
        except InvalidRequest as exc:
            raise RequestError(Status.INVALID_REQUEST, f'invalid request: {exc}') from None
        if request.cloud is None:
            raise RequestError(Status.NO_CLOUD, f'no cloud: none in the request and none received on '
                                                f'{settings.cloud_topic!r}')
        return plan

    def _ready_planner(self, name: str, weights: HandWeights | None) -> Planner:
        path = None if weights is None else weights.path
        problem = self._planners.problem(name, path)
        if problem:
            others = [n for n in available_planners() if n != name]
            raise RequestError(Status.FAILED, f'planner {name!r} unavailable: {problem}'
                               + (f' (other planners: {", ".join(others)})' if others else ''))
        return self._planners.get(name, path)

    def _start_from(self, ctx: RequestContext, planner: Planner, weights: HandWeights | None) -> None:
        """A hand's own weights start the search from what they measured (grasp_service.weights): the first part is
        sized from their pass rate, and `auto` starts them with their verdicts (and gives them the first part)."""
        plan = ctx.plan
        if weights is None or weights.path is None or plan.planner not in (AUTO, 'diffusion'):
            return
        checked, passed = weights.measured.get(plan.verifier_profile, (0, 0))
        self._pass_counts.start((ctx.entry.description_sha1, plan.planner, plan.verifier_profile), checked, passed)
        if isinstance(planner, PlannerChoice):
            planner.prior(ctx.entry.hand, 'diffusion', checked, passed)

    def _search(self, ctx: RequestContext, planner: Planner,
                report: Reporter | None) -> tuple[SearchResult, list[ExecutableGrasp]]:
        """Propose -> scene filter -> verify in parts (anytime.search) -> rank -> executable grasps; the verifier is
        leased for the search and given back after."""
        plan, settings, hand = ctx.plan, ctx.settings, ctx.entry.hand
        leases: list[Lease] = []
        counts_key = (ctx.entry.description_sha1, plan.planner, plan.verifier_profile)
        try:
            found = search(planner, hand, ctx.seen.planner_cloud, plan.num_grasps, plan.num_samples, plan.seed,
                           verifier=self._verifier_source(ctx, leases) if plan.verify else None,
                           deadline=ctx.deadline, max_rounds=settings.max_rounds,
                           progress=None if report is None else self._progress(ctx, leases, report),
                           scene=ctx.scene, part_size=settings.part_size, prefetch=settings.prefetch,
                           first_part=self._first_part(ctx, planner, counts_key),
                           observe=observer(planner, hand) if plan.verify else None)
            if plan.verify:
                self._pass_counts.add(counts_key, found.num_checked, found.num_verified)
            return found, self._executable(ctx, found.grasps, found.verifier)
        finally:
            for lease in leases:
                lease.release()

    def _verifier_source(self, ctx: RequestContext, leases: list[Lease]):
        """What the search calls before its first verification: the workers start meanwhile."""
        def lease_verifier():
            lease = self._verifiers.lease(ctx.entry.hand, ctx.plan.verifier_profile, ctx.settings.verifier_workers,
                                          ctx.deadline)
            if lease is None:
                return None
            leases.append(lease)
            lease.set_object(ctx.object_key, ctx.collision_object)
            return lease.verifier
        return lease_verifier

    def _progress(self, ctx: RequestContext, leases: list[Lease], report: Reporter):
        def progress(p: Progress) -> None:
            best = self._executable(ctx, p.best, leases[0].verifier if leases else None) if p.best else []
            report(p.stage, p, best)
        return progress

    def _first_part(self, ctx: RequestContext, planner: Planner, counts_key: tuple[str, str, str]) -> int:
        """Size of each round's first part from the hand's pass rate so far (0: parts of part_size)."""
        plan, settings = ctx.plan, ctx.settings
        if not (plan.verify and settings.adaptive_first_part and fixed_call_cost(planner, ctx.entry.hand)):
            return 0
        return first_part_size(plan.num_grasps, *self._pass_counts.get(counts_key), settings.part_size,
                               plan.num_samples)

    @staticmethod
    def _executable(ctx: RequestContext, grasps, verifier) -> list[ExecutableGrasp]:
        s = ctx.settings
        return make_executable(ctx.entry, grasps, ctx.centre, ctx.id, s.approach_distance, s.retreat_distance,
                               verifier)

    # -- life ------------------------------------------------------------------------------------------------------
    def close(self) -> None:
        """Cancel a running plan and close every verifier (worker processes) once nobody uses it."""
        self.cancel_running()
        self._verifiers.close()

    def pass_counts(self, planner: str, profile: str) -> tuple[int, int]:
        """(checked, passed) verified candidates of the current hand's requests with this planner and profile."""
        entry = self._hands.entry
        return (0, 0) if entry is None else self._pass_counts.get((entry.description_sha1, planner, profile))

    @property
    def verifiers(self) -> VerifierCache:
        return self._verifiers


def verifier_profiles() -> tuple[str, ...]:
    """The verifier's profile names (physics keeps them as PROFILES beside VerifierConfig)."""
    from ..physics import PROFILES

    return tuple(PROFILES)
