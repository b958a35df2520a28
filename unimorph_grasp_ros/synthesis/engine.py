"""One (hand, object) synthesis job: optimize a batch, drop implausible candidates, verify the rest in pybullet.

The dataset generator runs many of these in parallel worker processes, each with its own in-process verifier
world (one per object, reused for every candidate of it), so both cores stay busy with optimization and
simulation and no process pool has to be started per object.
"""

from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass, field

import numpy as np
import torch

from ..morphology import Hand
from ..morphology.rotations import matrix_to_rot6d
from .catalog import object_scale, sample_cloud, scaled_mesh
from .energy import ObjectField
from .handinfo import HandInfo, hand_info
from .optimizer import Candidates, OptimizerConfig, optimize

METRICS = ('displacement', 'quality', 'penetration', 'grasp_displacement', 'rotation_deg', 'contacts',
           'energy', 'contact_distance', 'sim_seconds')


@dataclass
class EngineConfig:
    candidates: int = 48  # optimized per (hand, object): about enough to reach grasps_per_object at ~35 % yield
    grasps_per_object: int = 16  # verified grasps kept per (hand, object); verification stops there
    cloud_points: int = 4096  # object surface sample the energy is built from
    profile: str = 'paper'  # verifier profile that decides acceptance
    robust_metric: bool = False  # also run the `robust` profile on accepted grasps (5x the simulation cost)
    optimizer: OptimizerConfig = field(default_factory=OptimizerConfig)


@dataclass
class ObjectResult:
    """Outcome of one job; `records` holds one row per verified grasp (see dataset.RECORD_FIELDS)."""

    object_id: str
    scale: float
    candidates: int
    plausible: int
    checked: int
    verified: int
    seconds_optimize: float
    seconds_verify: float
    records: dict[str, np.ndarray]
    cpu_seconds: float = 0.0  # CPU time of the whole job in its process (what sizes a cluster; 0: not measured)


def job_seed(seed: int, hand: Hand, object_id: str) -> int:
    """Seed of one (hand, object) job: independent of job order and of which worker runs it."""
    return int(hashlib.sha1(f'{seed}/{hand.sha1}/{object_id}'.encode()).hexdigest()[:8], 16)


def mask_bits(hand: Hand) -> int:
    """The 24-slot active mask as an integer, bit i = slot i."""
    return int(sum(1 << i for i, m in enumerate(hand.mapping.mask) if m))


def canonical_rows(hand: Hand, cands: Candidates) -> dict[str, np.ndarray]:
    """Canonical pose columns of a set of candidates: t (N,3), rot6d (N,6), angles (N,24)."""
    R = torch.as_tensor(cands.rotation)
    return {'t': cands.position.astype(np.float32),
            'rot6d': matrix_to_rot6d(R).numpy().astype(np.float32),
            'angles': np.asarray(hand.joints_to_canonical(cands.joints), dtype=np.float32)}


def _verifier(hand: Hand, mesh, profile: str, workers: int):
    from ..physics import Verifier, VerifierConfig, make_object
    return Verifier(hand, make_object(mesh), VerifierConfig.from_profile(profile), workers=workers)


def _candidates(cands: Candidates) -> list:
    from ..physics import GraspCandidate
    return [GraspCandidate(cands.position[i], cands.quaternion[i], cands.joints[i]) for i in range(len(cands))]


def synthesize_object(hand: Hand, object_id: str, seed: int, cfg: EngineConfig | None = None,
                      info: HandInfo | None = None, workers: int = 1) -> ObjectResult:
    """Optimize `cfg.candidates` grasps of one object, verify the plausible ones best-first until
    `cfg.grasps_per_object` passed, and return the verified ones with their metrics."""
    cfg = cfg or EngineConfig()
    info = info or hand_info(hand)
    s = job_seed(seed, hand, object_id)
    scale = object_scale(object_id, info.object_size())
    mesh = scaled_mesh(object_id, scale)
    points, normals = sample_cloud(mesh, cfg.cloud_points, s)
    field_ = ObjectField.from_cloud(points, normals)
    cands = optimize(info, field_, cfg.candidates, s, cfg.optimizer)
    plausible = cands.select(cfg.optimizer)
    t0 = time.monotonic()
    kept = _empty_records(hand)
    checked = 0
    if len(plausible):
        with _verifier(hand, mesh, cfg.profile, workers) as ver:
            results = ver.verify(_candidates(plausible), stop_after=cfg.grasps_per_object)
        checked = sum(r.checked for r in results)
        ok = np.array([r.checked and r.success for r in results], dtype=bool)
        idx = np.flatnonzero(ok)
        if len(idx):
            kept = _records(hand, object_id, scale, plausible.take(idx), [results[i] for i in idx])
            if cfg.robust_metric:
                with _verifier(hand, mesh, 'robust', workers) as ver:
                    rob = ver.verify(_candidates(plausible.take(idx)))
                kept['robust'] = np.array([r.success for r in rob], dtype=np.int8)
    return ObjectResult(object_id, scale, len(cands), len(plausible), checked, int(len(kept['t'])),
                        cands.seconds, time.monotonic() - t0, kept)


def _records(hand: Hand, object_id: str, scale: float, cands: Candidates, results: list) -> dict[str, np.ndarray]:
    n = len(cands)
    out = canonical_rows(hand, cands)
    out.update({
        'object_id': np.array([object_id] * n), 'object_scale': np.full(n, scale, dtype=np.float32),
        'mask_bits': np.full(n, mask_bits(hand), dtype=np.int64),
        'joints': cands.joints.astype(np.float32), 'quaternion': cands.quaternion.astype(np.float32),
        'displacement': np.array([r.displacement for r in results], dtype=np.float32),
        'quality': np.array([r.quality for r in results], dtype=np.float32),
        'penetration': np.array([r.penetration for r in results], dtype=np.float32),
        'grasp_displacement': np.array([r.grasp_displacement or 0.0 for r in results], dtype=np.float32),
        'rotation_deg': np.array([r.rotation_deg or 0.0 for r in results], dtype=np.float32),
        'contacts': np.array([r.contacts for r in results], dtype=np.int16),
        'energy': cands.energy.astype(np.float32), 'contact_distance': cands.contact.astype(np.float32),
        'sim_seconds': np.array([r.seconds for r in results], dtype=np.float32),
        'robust': np.full(n, -1, dtype=np.int8),  # -1: not checked, else the robust profile's verdict
    })
    return out


def _empty_records(hand: Hand) -> dict[str, np.ndarray]:
    J = len(hand.joint_names)
    z = np.zeros
    out = {'t': z((0, 3), np.float32), 'rot6d': z((0, 6), np.float32), 'angles': z((0, 24), np.float32),
           'object_id': np.array([], dtype='<U1'), 'object_scale': z(0, np.float32), 'mask_bits': z(0, np.int64),
           'joints': z((0, J), np.float32), 'quaternion': z((0, 4), np.float32), 'contacts': z(0, np.int16),
           'robust': z(0, np.int8)}
    for k in METRICS:
        out.setdefault(k, z(0, np.float32))
    return out
