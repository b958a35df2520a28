"""What a request gets back (Outcome), what a running one reports (Feedback), and the words of its message.

The message says what the search found and why it stopped, then what the scene did to the request (support
plane, approach cone, one view or a full cloud and why, hidden-side points, candidates the scene dropped)."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from ..planning.scene import Scene
from .anytime import Progress, SearchResult
from .choice import AUTO, planners_of
from .executable import ExecutableGrasp
from .hands import HandEntry
from .request import Plan, Status
from .scene_input import SceneCloud

PREPROCESSING = 'preprocessing'
WAITING_FOR_HAND = 'waiting for hand'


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

    def finish(self, status: Status, message: str, t0: float) -> Outcome:
        self.status, self.message, self.time_total = status, message, time.monotonic() - t0
        return self

    def account(self, s: SearchResult) -> None:
        """Copy the search's counts and times."""
        self.num_candidates, self.num_checked, self.num_verified = s.num_candidates, s.num_checked, s.num_verified
        self.rounds, self.time_sampling, self.time_verification = s.rounds, s.time_sampling, s.time_verification


class Reporter:
    """Feedback of one request to its caller (nothing when the caller wants none)."""

    def __init__(self, feedback: Callable[[Feedback], None] | None, t0: float):
        self.feedback, self.t0, self.entry = feedback, t0, None

    def __call__(self, stage: str, p: Progress | None = None, best: list[ExecutableGrasp] | None = None) -> None:
        if self.feedback is not None:
            self.feedback(Feedback(stage, p.round if p else 0, p.num_candidates if p else 0,
                                   p.num_checked if p else 0, p.num_verified if p else 0,
                                   time.monotonic() - self.t0, best or [], self.entry))


def message(s: SearchResult, plan: Plan, scene: Scene, seen: SceneCloud, error: BaseException | None,
            entry: HandEntry) -> tuple[Status, str]:
    """Status and message of a finished search, with the scene's note, auto's split, clamping notes, and the last
    rejected description's reason when an older hand served the request."""
    status, text = _status(s, plan)
    text += _scene_note(scene, seen, s)
    if plan.planner == AUTO:
        used = planners_of(s.grasps)
        text += f' (auto: {", ".join(f"{n} {k}" for n, k in used.items())})' if used else ''
    if plan.notes:
        text += ' (' + '; '.join(plan.notes) + ')'
    if error is not None:
        text += f' (note: the last robot_description was rejected, kept {entry.hand.name!r}: {error})'
    return status, text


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
