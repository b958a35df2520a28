"""The node's serving state, without ROS: the GraspService of a configured node, whether it serves (active), the
latest cloud as received, the running action goals' jobs (for their cancel), streaming's choice of cloud, stopping.

The node (server.py) creates one at configure and drops it at cleanup; its lifecycle transitions call `activate`,
`stop` and `close`. Clouds and descriptions are kept as the messages came (opaque here): decoding happens when a
plan needs them.
"""

from __future__ import annotations

import threading
import time
import traceback
from collections.abc import Callable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import Any

from ..planning import make_planner
from . import parameters
from .core import Feedback, GraspService, HandStatus, Job, Outcome
from .request import GraspRequest, Settings, Status

BUSY = 'busy: another grasp request or goal is being planned; retry later'


def configure(values: Callable[[], Mapping[str, Any]], node_name: str,
              share_dir: Path | None = None) -> tuple[Serving | None, str, list[str]]:
    """What the configure transition does without ROS: check the parameter values, build the GraspService and its
    default planner (reading the checkpoint; a planner gets the options of when it is built).
    Returns (the Serving, '', lines to log: planners out of service) or (None, why it cannot serve: a bad value,
    device or setting, [])."""
    problem = parameters.problem(values())
    if problem:
        return None, problem, []
    service = GraspService(lambda name: make_planner(name, **parameters.planner_options(values()).keywords(name)),
                           weights=parameters.hand_weights(values(), parameters.planner_options(values())))
    try:
        lines = parameters.planner_problems(service, values())
    except (ValueError, FileNotFoundError) as exc:  # a bad device or setting: its reason
        service.close()
        return None, str(exc), []
    except Exception:  # a bug: its traceback (a lifecycle transition that raises says nothing itself)
        service.close()
        return None, f'building the planners raised\n{traceback.format_exc()}', []
    return Serving(service, values, node_name, share_dir), '', lines


class Serving:
    """One configured node's GraspService and what the node needs around it. `values()`: the parameter values now
    (read per call, so `ros2 param set` applies to the next request); `node_name`: named in the inactive reason."""

    def __init__(self, service: GraspService, values: Callable[[], Mapping[str, Any]], node_name: str,
                 share_dir: Path | None = None):
        self.service, self._values, self._share = service, values, share_dir
        self.inactive_reason = f'node inactive: activate it (ros2 lifecycle set {node_name} activate)'
        self._active = threading.Event()
        self._lock = threading.Lock()  # the latest cloud, the goal -> job map
        self._hand_lock = threading.Lock()  # held while a description loads: stop() waits for it
        self._cloud: Any = None
        self._cloud_seq, self._cloud_time, self._streamed_seq = 0, 0.0, 0
        self._jobs: dict[bytes, Job] = {}

    def settings(self) -> Settings:
        return parameters.settings(self._values())

    @property
    def active(self) -> bool:
        return self._active.is_set()

    def activate(self) -> None:
        self._active.set()

    # -- hands -------------------------------------------------------------------------------------------------------
    def load(self, urdf: str | None, report: Callable[[HandStatus], None]) -> None:
        """Take a description (None: reload the one in service with the hand parameters now) while the node serves,
        and `report` what became of it (not when a reload changed nothing); its default-profile verifier starts
        with the hand, so the first request finds its workers up. stop() waits for both."""
        with self._hand_lock:
            if not self.active:
                return
            values, s = self._values(), self.settings()
            options, warm = parameters.hand_options(values, self._share), (s.verifier_profile, s.verifier_workers)
            status = self.service.reload(options, warm) if urdf is None else self.service.set_description(
                urdf, options, warm)
            if status is not None:
                report(status)

    # -- clouds ------------------------------------------------------------------------------------------------------
    def put_cloud(self, msg: Any) -> None:
        """Keep only the latest cloud (a 30 Hz camera costs nothing between requests)."""
        with self._lock:
            self._cloud, self._cloud_seq, self._cloud_time = msg, self._cloud_seq + 1, time.monotonic()

    def latest_cloud(self) -> Any:
        with self._lock:
            return self._cloud

    def streaming_cloud(self) -> Any:
        """The cloud a streaming plan takes now, or None: streaming on, the node serving, a hand in service, a cloud
        newer than the last one taken and younger than `streaming.max_age`. A cloud taken counts as streamed even
        where the slot turns out busy (dropped: the next tick takes a newer one)."""
        values = self._values()
        with self._lock:
            fresh = (self._cloud is not None and self._cloud_seq != self._streamed_seq
                     and time.monotonic() - self._cloud_time <= values['streaming.max_age'])
            if not (fresh and values['streaming.enabled'] and self.active and self.service.entry is not None):
                return None
            self._streamed_seq = self._cloud_seq
            return self._cloud

    # -- the planning slot -----------------------------------------------------------------------------------------
    def begin(self) -> tuple[Job | None, Status, str]:
        """The planning slot, or (None, status, why): the node inactive (FAILED) or a plan running (BUSY)."""
        if not self.active:
            return None, Status.FAILED, self.inactive_reason
        return self.service.begin(), Status.BUSY, BUSY

    def refusal(self) -> str:
        """Why a new goal is rejected now ('' if it is accepted)."""
        return '' if self.active and not self.service.busy else (BUSY if self.active else self.inactive_reason)

    def plan(self, job: Job, request: GraspRequest, feedback: Callable[[Feedback], None] | None = None) -> Outcome:
        return self.service.plan(job, request, self.settings(), feedback)

    @contextmanager
    def tracked(self, key: bytes, job: Job) -> Iterator[Job]:
        """Hold the slot as `job`, known by `key` (an action goal's id) to cancel() while it runs."""
        with self._lock:
            self._jobs[key] = job
        try:
            with job:
                yield job
        finally:
            with self._lock:
                self._jobs.pop(key, None)

    def cancel(self, key: bytes) -> None:
        """Cancel the job of goal `key`: the search stops at its next deadline check and returns what it has."""
        with self._lock:
            job = self._jobs.get(key)
        if job is not None:
            job.cancel()

    def stop(self, wait: float) -> bool:
        """Serve nothing new, cancel the running plan and wait up to `wait` s until it returned (True if it did);
        a description being loaded is let finish."""
        self._active.clear()
        end = time.monotonic() + wait
        while self.service.busy and time.monotonic() < end:
            self.service.cancel_running()  # each time: a request that passed the gate just before is cancelled too
            time.sleep(0.02)
        with self._hand_lock:
            pass
        return not self.service.busy

    def close(self, wait: float) -> bool:
        """stop(), then close the GraspService: every verifier's worker processes end (one still held by a plan
        that did not return: when it is given back)."""
        stopped = self.stop(wait)
        self.service.close()
        with self._lock:
            self._cloud = None
        return stopped
