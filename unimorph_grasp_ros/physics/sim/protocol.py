"""The grasp-and-shake test on a World (paper Sec. 4.2 as run by the baselines' evaluators).

1. Place the hand at the predicted pose; refuse if it starts more than `penetration_threshold` inside the object
   (or below the object's support plane, when it stands on one).
2. Set the joints to the outer pose (more open), drive position targets to the inner pose (further closed) for
   `grasp_duration`: the fingers close on and squeeze the object.
3. Apply |F| along +x, +y, +z, -x, -y, -z, `force_duration` each, without reset in between.
4. Success when the object ends within `success_threshold` of where it was after step 2.
A run stops early (a failure) once the object is free of the hand and `early_exit_distance` away: nothing can
bring it back, so the remaining seconds would only confirm the verdict. With `skip_settled`, the squeeze and each
force phase end early once object and fingers have been at rest for `settle_periods`: under constant targets and a
constant force a static grasp stays static, so the rest of the phase would change nothing measurable (agreement
with full runs: docs/verifier.md).
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np
from scipy.spatial.transform import Rotation

from .config import VerifierConfig
from .settle import SettleDetector
from .verdicts import RunRecord
from .world import World

FORCE_DIRECTIONS = np.array([[1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1]], dtype=float)


@dataclass
class SimTask:
    """Everything one run needs, in the object's frame (built by physics/task_builder.py in the caller)."""

    index: int
    wrist: np.ndarray  # 4x4
    static_rel: dict[str, np.ndarray]  # static body link -> pose relative to the wrist
    chain_rel: dict[str, np.ndarray]  # chain root joint -> its parent link's pose relative to the wrist
    q: np.ndarray  # predicted joints, clipped to the limits
    q_outer: np.ndarray
    q_inner: np.ndarray
    closing: np.ndarray  # per joint, +1 / -1 / 0
    perturbations: tuple[np.ndarray, ...] = ()  # 4x4 wrist offsets (object frame, about the wrist origin)
    deadline: float | None = None
    generation: int = 0


def perturbation_set(cfg: VerifierConfig) -> tuple[np.ndarray, ...]:
    """k fixed wrist offsets: `perturb_translation` in a random direction and `perturb_rotation_deg` about a
    random axis, seeded by cfg.seed so every candidate and every call sees the same set."""
    rng = np.random.default_rng(cfg.seed)
    out = []
    for _ in range(cfg.perturbations):
        d = rng.normal(size=3)
        a = rng.normal(size=3)
        T = np.eye(4)
        T[:3, :3] = Rotation.from_rotvec(a / np.linalg.norm(a) * np.deg2rad(cfg.perturb_rotation_deg)).as_matrix()
        T[:3, 3] = d / np.linalg.norm(d) * cfg.perturb_translation
        out.append(T)
    return tuple(out)


def perturb(wrist: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """Rotate the wrist about its own origin and shift it, both expressed in the object frame."""
    out = wrist.copy()
    out[:3, :3] = offset[:3, :3] @ wrist[:3, :3]
    out[:3, 3] = wrist[:3, 3] + offset[:3, 3]
    return out


class Aborted(Exception):
    """The deadline passed or the caller withdrew the batch."""


def _place(world: World, task: SimTask, wrist: np.ndarray) -> None:
    world.reset_object()
    world.place_hand(wrist, task.static_rel, task.chain_rel, task.q)


def run_once(world: World, task: SimTask, wrist: np.ndarray, check_penetration: bool = True,
             cancelled=None) -> RunRecord:
    """One run of the protocol with the wrist at `wrist` (object frame)."""
    cfg = world.cfg
    t0 = time.perf_counter()
    _place(world, task, wrist)
    depth, links = world.penetration()
    if check_penetration and depth > cfg.penetration_threshold:
        return RunRecord('penetrating', depth, tuple(links), seconds=time.perf_counter() - t0,
                         reason=f'starts {depth * 1000:.1f} mm inside the object')
    below, under = world.plane_penetration()
    if check_penetration and below > cfg.penetration_threshold:
        return RunRecord('penetrating', below, tuple(under), seconds=time.perf_counter() - t0,
                         reason=f'starts {below * 1000:.1f} mm below the support plane')
    world.set_substeps(cfg.phase_substeps(forces=False), task.q_inner)
    world.set_joints(task.q_outer)
    world.drive(task.q_inner)
    start = world.object_position()
    every = max(1, cfg.early_exit_check_every)

    def checkpoint(step: int, ref: np.ndarray) -> bool:
        """True when the run should stop as a clear failure; raises Aborted past the deadline."""
        if step % every:
            return False
        if (task.deadline is not None and time.monotonic() > task.deadline) or (cancelled is not None and cancelled()):
            raise Aborted('deadline' if task.deadline is not None and time.monotonic() > task.deadline else 'withdrawn')
        if not cfg.early_exit:
            return False
        return float(np.linalg.norm(world.object_position() - ref)) > cfg.early_exit_distance and not world.in_contact()

    rec = RunRecord('failed', depth, tuple(links))
    settle = SettleDetector(world, cfg)
    grasp_steps = cfg.grasp_steps
    for s in range(1, cfg.grasp_steps + 1):
        world.step()
        if cfg.skip_settled and settle.update():
            grasp_steps = s
            break
        if checkpoint(s, start):
            rec.early_exit, rec.reason = True, 'object lost during the squeeze'
            rec.grasp_displacement = float(np.linalg.norm(world.object_position() - start))
            rec.seconds, rec.steps = time.perf_counter() - t0, s
            return rec
    contacts = world.contacts()
    rec.contacts = len(contacts)
    rec.contact_links = tuple(sorted({n for n, _ in contacts}))
    rec.grasp_joints = tuple(float(v) for v in world.joint_positions())
    pos, quat = world.object_pose()
    rec.object_pose = tuple(float(v) for v in (*pos, *quat))
    ref = world.object_position()
    ref_rot = Rotation.from_quat(quat)
    rec.grasp_displacement = float(np.linalg.norm(ref - start))
    magnitude = cfg.force_magnitude(world.mass)
    world.set_substeps(cfg.phase_substeps(forces=True), task.q_inner)
    phases: list[float | None] = [None] * 6
    steps = grasp_steps
    for k, direction in enumerate(FORCE_DIRECTIONS):
        force = direction * magnitude
        settle.reset()
        for s in range(1, cfg.force_steps + 1):
            world.step(force)
            steps += 1
            if cfg.skip_settled and settle.update():
                break
            if checkpoint(s, ref):
                phases[k] = float(np.linalg.norm(world.object_position() - ref))
                rec.phase_displacements, rec.displacement = tuple(phases), phases[k]
                rec.early_exit, rec.reason = True, f'object lost during the {"+-"[k // 3]}{"xyz"[k % 3]} force'
                rec.seconds, rec.steps = time.perf_counter() - t0, steps
                return rec
        phases[k] = float(np.linalg.norm(world.object_position() - ref))
    rec.phase_displacements = tuple(phases)
    rec.displacement = phases[-1]
    rec.rotation_deg = float(np.rad2deg((Rotation.from_quat(world.object_pose()[1]) * ref_rot.inv()).magnitude()))
    if rec.displacement <= cfg.success_threshold:
        rec.status = 'success'
    else:
        rec.reason = f'object moved {rec.displacement * 100:.1f} cm'
    rec.seconds, rec.steps = time.perf_counter() - t0, steps
    return rec


def run_task(world: World, task: SimTask, cancelled=None, alternatives: tuple = ()) -> list[RunRecord]:
    """The nominal run, then (if it passed) the perturbed re-runs, stopping at the first failure; then, if all
    passed, one nominal run on each of `alternatives` (SimObjects: other guesses of the same object's shape, e.g.
    the hidden back of a single view), stopping at the first failure. The world holds the last object run."""
    try:
        runs = [run_once(world, task, task.wrist, True, cancelled)]
        if runs[0].status == 'success':
            for offset in task.perturbations:
                runs.append(run_once(world, task, perturb(task.wrist, offset), False, cancelled))
                if runs[-1].status != 'success':
                    break
        if all(r.status == 'success' for r in runs):
            for alt in alternatives:
                world.set_object(alt)
                runs.append(run_once(world, task, task.wrist, True, cancelled))
                runs[-1].shape = alt.name
                if runs[-1].status != 'success':
                    break
    except Aborted as exc:
        return [RunRecord('unchecked', reason=str(exc))]
    return runs
