"""GraspService: everything between the node and the planners, with no ROS in it.

The node translates messages and callbacks; this object owns the rest: the hand in service (and why the last
description was rejected), planners by name, verifier lifetime (verifiers.VerifierCache), request validation,
the anytime search, cancellation and the outcome with its status. One plan runs at a time (`begin` hands out the
slot, None when taken: the node answers BUSY); the slot's Job carries the cancel.
"""

from __future__ import annotations

import hashlib
import itertools
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..clouds.preprocess import InvalidCloudError, preprocess
from ..deadline import Deadline
from ..morphology import HandModelError, MalformedURDFError, UnsupportedHandError
from ..planning import Planner, available_planners
from ..planning.scene import Scene
from .anytime import Progress, SearchResult, first_part_size, search
from .choice import AUTO, PREFERRED, PlannerChoice, planners_of
from .executable import ExecutableGrasp, make_executable
from .hands import HandEntry, HandOptions, check_options, description_sha1, load_entry
from .request import GraspRequest, InvalidRequest, Plan, Settings, Status, request_timeout, resolve
from .scene_input import SceneCloud, SceneRequest, resolve_scene, scene_cloud, split_normals
from .verifiers import VerifierCache, default_factory

PREPROCESSING = 'preprocessing'
WAITING_FOR_HAND = 'waiting for hand'


@dataclass
class HandStatus:
    """What became of the last robot_description (the node publishes it latched)."""

    loaded: bool
    sha1: str
    entry: HandEntry | None = None  # the hand in service afterwards (the kept one on rejection)
    error: str = ''
    error_type: str = ''


@dataclass
class Feedback:
    stage: str
    round: int
    num_candidates: int
    num_checked: int
    num_verified: int
    elapsed: float
    best: list[ExecutableGrasp]
    entry: HandEntry | None = None  # the hand this request plans for (a new description may be in service)


@dataclass
class Outcome:
    status: Status
    message: str
    grasps: list[ExecutableGrasp] = field(default_factory=list)
    entry: HandEntry | None = None
    num_points: int = 0
    num_candidates: int = 0
    num_checked: int = 0
    num_verified: int = 0
    rounds: int = 0
    time_preprocess: float = 0.0
    time_sampling: float = 0.0
    time_verification: float = 0.0
    time_total: float = 0.0
    planned: bool = False  # the search ran (the node publishes results only then)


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


class GraspService:
    def __init__(self, planner_factory: Callable[[str], Planner], verifier_factory=default_factory):
        self._make_planner = planner_factory
        self._planners: dict[str, Planner] = {}
        self._verifiers = VerifierCache(verifier_factory)
        self._state = threading.Lock()
        self._slot = threading.Lock()
        self._job: Job | None = None
        self._entry: HandEntry | None = None
        self._entry_text: str | None = None
        self._error: BaseException | None = None
        self._seen: tuple[str, str] | None = None  # (description sha1, options key) last processed
        self._hand_changed = threading.Condition(self._state)  # a description finished loading (or failed to)
        self._arrived = 0  # descriptions received so far
        self._loading = 0  # descriptions being loaded now
        self._requests = itertools.count(1)
        # verified candidates [checked, passed] per (description, planner, profile): sizes the first part
        self._pass_counts: dict[tuple[str, str, str], list[int]] = {}

    # -- hands ----------------------------------------------------------------------------------------------------
    def set_description(self, urdf_text: str, options: HandOptions, warm: tuple[str, int] | None = None) -> HandStatus:
        """Load the hand from a robot_description (a repeat of the one in service costs nothing); a rejected one
        leaves the previous hand in service. `warm` = (profile, workers) starts that verifier right away."""
        sha1 = description_sha1(urdf_text)
        with self._state:
            self._arrived += 1
            entry = self._entry
            if entry is not None and self._seen == (sha1, options.key()) and self._entry_text == urdf_text:
                self._error = None
                return HandStatus(True, sha1, entry)
            self._loading += 1
        try:
            new = load_entry(urdf_text, options)
        except Exception as exc:  # noqa: BLE001  anything wrong with a description must not stop the node
            err = exc if isinstance(exc, HandModelError) else MalformedURDFError(f'{type(exc).__name__}: {exc}')
            with self._state:
                self._error, kept = err, self._entry
                self._loading -= 1
                self._hand_changed.notify_all()
            return HandStatus(False, sha1, kept, str(err), type(err).__name__)
        with self._state:
            self._entry, self._entry_text, self._error = new, urdf_text, None
            self._seen = (sha1, options.key())
            self._loading -= 1
            self._hand_changed.notify_all()
        self._verifiers.retire_except(new.hand.sha1)
        if warm is not None:
            try:
                self._verifiers.warm(new.hand, *warm)
            except RuntimeError:  # shutting down: nothing to warm for
                pass
        return HandStatus(True, sha1, new)

    def reload(self, options: HandOptions, warm: tuple[str, int] | None = None) -> HandStatus | None:
        """Apply new hand options to the description in service (None if there is none)."""
        with self._state:
            text = self._entry_text
        return None if text is None else self.set_description(text, options, warm)

    def check_options(self, options: HandOptions) -> str:
        """Why `options` would not work with the description in service ('' if they would)."""
        with self._state:
            text = self._entry_text
        return check_options(text, options)

    @property
    def entry(self) -> HandEntry | None:
        with self._state:
            return self._entry

    # -- planners ----------------------------------------------------------------------------------------------
    def planner(self, name: str) -> Planner:
        """The planner called `name`, built on first use; AUTO is a PlannerChoice over every registered planner
        that builds (a missing model checkpoint leaves it the others)."""
        if name == AUTO:
            with self._state:
                if AUTO in self._planners:
                    return self._planners[AUTO]
            # the optimizer first: it needs no weights and serves any hand, so a new hand's first part is its
            names = sorted(available_planners(), key=lambda n: n != PREFERRED)
            arms = {n: self.planner(n) for n in names if not self.planner_problem(n)}
            with self._state:
                return self._planners.setdefault(AUTO, PlannerChoice(arms))
        with self._state:
            if name not in self._planners:
                self._planners[name] = self._make_planner(name)
            return self._planners[name]

    def planner_problem(self, name: str) -> str:
        """Why planner `name` cannot be built ('' if it can): a missing or unreadable model checkpoint is a planner
        that is unavailable, not a node that cannot run (the optimization planner needs none). Other errors
        (a bad device, a bug) propagate. Not cached: a checkpoint put in place later is picked up."""
        from ..model.checkpoint import CheckpointError

        try:
            self.planner(name)
        except (FileNotFoundError, CheckpointError) as exc:
            return str(exc)
        except ValueError as exc:  # AUTO with no planner that builds; elsewhere a bad setting, which propagates
            if name != AUTO:
                raise
            return str(exc)
        return ''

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

    # -- planning ---------------------------------------------------------------------------------------------------
    def plan(self, job: Job, request: GraspRequest, settings: Settings,
             feedback: Callable[[Feedback], None] | None = None) -> Outcome:
        """Run one request in the caller's thread; never raises for bad input or a failing planner."""
        t0 = time.monotonic()
        request_id = str(next(self._requests))
        entry: HandEntry | None = None

        def report(stage: str, p: Progress | None = None, best: list[ExecutableGrasp] | None = None) -> None:
            if feedback is not None:
                feedback(Feedback(stage, p.round if p else 0, p.num_candidates if p else 0,
                                  p.num_checked if p else 0, p.num_verified if p else 0,
                                  time.monotonic() - t0, best or [], entry))

        out = self._wait_for_hand(job, request, settings, t0, report)
        if not isinstance(out, Outcome):
            entry, error = out
            out = self._prepare(request, settings, entry, error)
        if isinstance(out, Outcome):
            out.time_total = time.monotonic() - t0
            return out
        plan = out
        deadline = job._arm(plan.timeout, t0)

        report(PREPROCESSING)
        result = Outcome(Status.FAILED, '', entry=entry)
        leases: list = []  # the verifier lent to this request (given back in `finally`)
        try:
            try:
                points = request.cloud() if callable(request.cloud) else request.cloud
                xyz, given_normals = split_normals(points)
                cleaned = preprocess(xyz, settings.cloud, seed=plan.seed)
                prepared = cleaned.points
            except (ValueError, InvalidCloudError) as exc:
                return self._finish(result, Status.INVALID_CLOUD, f'invalid cloud: {exc}', t0)
            result.num_points = int(len(prepared))
            try:
                scene = resolve_scene(_scene_request(request), settings.scene, cleaned.stats.get('table_plane'))
            except InvalidRequest as exc:
                return self._finish(result, Status.INVALID_REQUEST, f'invalid request: {exc}', t0)
            seen = scene_cloud(xyz, given_normals, prepared, scene, settings.scene, request.viewpoint,
                               request.frame_id, request.single_view)
            plane = None if scene.support_plane is None else scene.support_plane.coefficients
            problem = self.planner_problem(plan.planner)
            if problem:
                others = [n for n in available_planners() if n != plan.planner]
                return self._finish(result, Status.FAILED, f'planner {plan.planner!r} unavailable: {problem}'
                                    + (f' (other planners: {", ".join(others)})' if others else ''), t0)
            planner = self.planner(plan.planner)
            centre = prepared.mean(0)

            def lease_verifier():
                """Called by the search before its first verification: the workers start meanwhile."""
                lease = self._verifiers.lease(entry.hand, plan.verifier_profile, settings.verifier_workers, deadline)
                if lease is None:
                    return None
                leases.append(lease)
                lean = seen.lean_points
                cloud_key = hashlib.sha1(np.ascontiguousarray(seen.object_points).tobytes()
                                         + (b'' if lean is None else b'lean' + np.ascontiguousarray(lean).tobytes())
                                         + repr(None if plane is None else plane.tolist()).encode()).hexdigest()

                def make():
                    obj = _make_object(seen.object_points).on_plane(plane)
                    try:
                        alt = None if lean is None else _make_object(lean, 'mirror alone').on_plane(plane)
                    except ValueError:  # a flat front shell: the union above is all there is to check
                        alt = None
                    return obj if alt is None else (obj, (alt,))

                lease.set_object(cloud_key, make)
                return lease.verifier

            if plan.verify:  # start (or keep warming) the verifier now; the first round proposes meanwhile
                self._verifiers.warm(entry.hand, plan.verifier_profile, settings.verifier_workers)
            result.time_preprocess = time.monotonic() - t0

            def progress(p: Progress) -> None:
                verifier = leases[0].verifier if leases else None
                best = make_executable(entry, p.best, centre, request_id, settings.approach_distance,
                                       settings.retreat_distance, verifier) if p.best else []
                report(p.stage, p, best)

            counts_key = (entry.description_sha1, plan.planner, plan.verifier_profile)
            first_part = 0
            if plan.verify and settings.adaptive_first_part and _fixed_call_cost(planner, entry.hand):
                first_part = first_part_size(plan.num_grasps, *self._pass_counts.get(counts_key, (0, 0)),
                                             settings.part_size, plan.num_samples)
            search_result = search(planner, entry.hand, seen.planner_cloud, plan.num_grasps, plan.num_samples,
                                   plan.seed, verifier=lease_verifier if plan.verify else None, deadline=deadline,
                                   max_rounds=settings.max_rounds, progress=progress if feedback else None,
                                   scene=scene, part_size=settings.part_size, prefetch=settings.prefetch,
                                   first_part=first_part,
                                   observe=_observer(planner, entry.hand) if plan.verify else None)
            if plan.verify:
                counts = self._pass_counts.setdefault(counts_key, [0, 0])
                counts[0] += search_result.num_checked
                counts[1] += search_result.num_verified
            result.grasps = make_executable(entry, search_result.grasps, centre, request_id,
                                            settings.approach_distance, settings.retreat_distance,
                                            search_result.verifier)
        except Exception as exc:  # noqa: BLE001  a failing planner or verifier is a status, not a crash
            text = ' '.join(str(exc).split())  # one line, bounded: some libraries raise pages of detail
            text = text if len(text) <= 500 else text[:500] + ' ...'
            return self._finish(result, Status.FAILED, f'planning failed: {type(exc).__name__}: {text}', t0)
        finally:
            for lease in leases:
                lease.release()
        self._account(result, search_result)
        status, message = _status(search_result, plan)
        message += _scene_note(scene, seen, search_result)
        if plan.planner == AUTO:
            used = planners_of(search_result.grasps)
            message += f' (auto: {", ".join(f"{n} {k}" for n, k in used.items())})' if used else ''
        if plan.notes:
            message += ' (' + '; '.join(plan.notes) + ')'
        if error is not None:
            message += f' (note: the last robot_description was rejected, kept {entry.hand.name!r}: {error})'
        result.planned = True
        return self._finish(result, status, message, t0)

    def _wait_for_hand(self, job: Job, request: GraspRequest, settings: Settings, t0: float,
                       report: Callable[[str], None]) -> tuple[HandEntry, BaseException | None] | Outcome:
        """The hand in service, waiting for one where none is yet: a description being loaded (until it is, or the
        request's timeout) or one still to arrive (`settings.hand_wait`, never past the timeout): a stack that
        starts with the node publishes robot_description and calls at once. The Outcome answers NO_HAND (what
        became of the descriptions, if any), UNSUPPORTED_HAND, or CANCELED."""
        with self._state:
            if self._entry is None and (self._error is None or self._loading):
                timeout = request_timeout(request, settings)
                report(WAITING_FOR_HAND)
                while self._entry is None and not job.cancelled and (self._error is None or self._loading):
                    now = time.monotonic()
                    end = t0 + (timeout if self._loading else min(settings.hand_wait, timeout))
                    if now >= end:
                        break
                    self._hand_changed.wait(min(0.1, end - now))
            entry, error, loading, arrived = self._entry, self._error, self._loading, self._arrived
        if entry is not None:
            return entry, error
        waited = time.monotonic() - t0
        if job.cancelled:
            return Outcome(Status.CANCELED, f'canceled after {waited:.1f} s waiting for a hand')
        if isinstance(error, UnsupportedHandError):
            return Outcome(Status.UNSUPPORTED_HAND, f'robot_description cannot be mapped: {error}')
        if error is not None:
            return Outcome(Status.NO_HAND, f'no usable hand: robot_description rejected: {error}')
        if loading:
            return Outcome(Status.NO_HAND, f'no hand yet: a robot_description arrived and was still being loaded '
                                           f'when the request ran out of time ({waited:.1f} s)')
        return Outcome(Status.NO_HAND, f'no hand: no URDF arrived on {settings.description_topic!r} in '
                                       f'{waited:.1f} s of waiting (parameter hand_wait {settings.hand_wait:g} s; '
                                       f'descriptions received: {arrived})')

    def _prepare(self, request: GraspRequest, settings: Settings, entry: HandEntry,
                 error: BaseException | None) -> Plan | Outcome:
        """The request resolved, or the Outcome that answers it without planning."""
        try:
            plan = resolve(request, settings, planner_names(), verifier_profiles())
        except InvalidRequest as exc:
            return Outcome(Status.INVALID_REQUEST, f'invalid request: {exc}', entry=entry)
        if request.cloud is None:
            return Outcome(Status.NO_CLOUD, f'no cloud: none in the request and none received on '
                                            f'{settings.cloud_topic!r}', entry=entry)
        return plan

    @staticmethod
    def _account(result: Outcome, s: SearchResult) -> None:
        result.num_candidates, result.num_checked, result.num_verified = s.num_candidates, s.num_checked, s.num_verified
        result.rounds, result.time_sampling, result.time_verification = s.rounds, s.time_sampling, s.time_verification

    @staticmethod
    def _finish(result: Outcome, status: Status, message: str, t0: float) -> Outcome:
        result.status, result.message, result.time_total = status, message, time.monotonic() - t0
        return result

    def close(self) -> None:
        """Cancel a running plan and close every verifier (worker processes) once nobody uses it."""
        self.cancel_running()
        self._verifiers.close()

    def pass_counts(self, planner: str, profile: str) -> tuple[int, int]:
        """(checked, passed) verified candidates of the current hand's requests with this planner and profile:
        the pass rate that sizes a round's first part (Settings.adaptive_first_part)."""
        with self._state:
            entry = self._entry
        if entry is None:
            return 0, 0
        return tuple(self._pass_counts.get((entry.description_sha1, planner, profile), (0, 0)))

    @property
    def verifiers(self) -> VerifierCache:
        return self._verifiers


def planner_names() -> list[str]:
    """What a request or the `planner` parameter may name: every registered planner, and AUTO."""
    return available_planners() + [AUTO]


def _fixed_call_cost(planner: Planner, hand) -> bool:
    """Whether one call costs about the same whatever its size (planning.interface.Planner): AUTO answers for
    the planner a call for `hand` would most likely get."""
    if hasattr(planner, 'fixed_call_cost_for'):
        return planner.fixed_call_cost_for(hand)
    return bool(getattr(planner, 'fixed_call_cost', False))


def _observer(planner: Planner, hand):
    """The search's `observe` for a planner that learns from verdicts (AUTO), else None."""
    observe = getattr(planner, 'observe', None)
    return None if observe is None else (lambda candidates, passed: observe(hand, candidates, passed))


def verifier_profiles() -> tuple[str, ...]:
    """The verifier's profile names (physics keeps them as PROFILES beside VerifierConfig)."""
    import inspect

    from ..physics import VerifierConfig

    return tuple(inspect.getmodule(VerifierConfig).PROFILES)


def _make_object(points: np.ndarray, name: str | None = None):
    """The verifier's collision object; a cloud no solid can be built from (flat, a line, degenerate) says so."""
    from ..physics import make_object

    try:
        return make_object(points, name=name)
    except Exception as exc:  # noqa: BLE001  qhull and friends raise assorted errors with pages of detail
        extent = np.ptp(points, axis=0)
        detail = str(exc).strip().splitlines()[0][:200] if str(exc).strip() else type(exc).__name__
        raise ValueError(f'no collision shape for the verifier can be built from this cloud ({len(points)} points, '
                         f'bounding box {extent[0]:.3g} x {extent[1]:.3g} x {extent[2]:.3g} m; flat or degenerate?): '
                         f'{detail}') from None


def _scene_request(request: GraspRequest) -> SceneRequest:
    return SceneRequest(request.support_plane, request.approach_axis, request.approach_half_angle,
                        request.approach_standoff, request.viewpoint)


def _scene_note(scene: Scene, seen: SceneCloud, s: SearchResult) -> str:
    """What the scene did to this request, for the message ('' when nothing)."""
    parts = [seen.view] if seen.view and not seen.single_view else []
    if scene.support_plane is not None:
        parts.append(f'support plane from the {scene.plane_source}')
    if scene.approach is not None:
        parts.append(f'approach within {np.degrees(scene.approach.half_angle):.0f} deg')
    if seen.normals == 'fields':
        parts.append("normals from the cloud's fields")
    if seen.single_view:
        how = 'mirrored in' if seen.completion == 'mirror' else f'added ({seen.completion})'
        back = f', back guessed {seen.mirror_frame}' if seen.completed and seen.mirror_frame else ''
        parts.append((seen.view or 'single view')
                     + (f', {seen.completed} hidden-side points {how}{back}' if seen.completed else ''))
    if s.num_dropped:
        parts.append(f'{s.num_dropped} candidates dropped by the scene')
    return f' ({"; ".join(parts)})' if parts else ''


def _status(s: SearchResult, plan: Plan) -> tuple[Status, str]:
    """Status and message of a finished search."""
    n, want = len(s.grasps), plan.num_grasps
    what = 'verified grasps' if plan.verify else 'grasps (unverified)'
    found = (f'{n} of {want} {what} from {s.num_candidates} candidates in {s.rounds} '
             f'round{"" if s.rounds == 1 else "s"}')
    if s.stop == 'cancelled':
        return Status.CANCELED, f'canceled: {found}'
    if n >= want:
        return Status.SUCCESS, found
    if s.stop == 'deadline':
        return Status.TIMEOUT, f'timeout: {found}'
    if n == 0:
        why = 'no candidate passed the force test' if plan.verify else 'the planner proposed no candidate'
        return Status.FAILED, f'{why} ({found})'
    why = 'round limit (anytime.max_rounds) reached' if s.stop == 'max_rounds' else 'the planner proposed nothing more'
    return Status.SUCCESS, f'{found}; {why}'
