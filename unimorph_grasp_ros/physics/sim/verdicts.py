"""What goes into the verifier (a grasp candidate) and what comes out (its verdict and measurements)."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, field

import numpy as np

STATUSES = ('success', 'failed', 'penetrating', 'unchecked')
DIRECTIONS = ('+x', '+y', '+z', '-x', '-y', '-z')


@dataclass
class GraspCandidate:
    """A wrist pose of the hand's root link in the object's frame and the hand's joints (hand.joint_names order)."""

    position: np.ndarray  # (3,)
    quaternion: np.ndarray  # (4,) x, y, z, w
    joints: np.ndarray  # (J,)

    def __post_init__(self):
        self.position = np.asarray(self.position, dtype=float).reshape(3)
        q = np.asarray(self.quaternion, dtype=float).reshape(4)
        n = np.linalg.norm(q)
        if not n > 0:
            raise ValueError('grasp quaternion has zero norm')
        self.quaternion = q / n
        self.joints = np.asarray(self.joints, dtype=float).reshape(-1)

    def matrix(self) -> np.ndarray:
        """4x4 wrist pose."""
        from scipy.spatial.transform import Rotation

        T = np.eye(4)
        T[:3, :3] = Rotation.from_quat(self.quaternion).as_matrix()
        T[:3, 3] = self.position
        return T


@dataclass
class RunRecord:
    """One simulated run (the nominal grasp or one perturbed copy)."""

    status: str  # 'success', 'failed', 'penetrating', 'unchecked'
    penetration: float = 0.0
    penetration_links: tuple[str, ...] = ()
    grasp_displacement: float | None = None  # object motion during the squeeze (m)
    phase_displacements: tuple[float | None, ...] = (None,) * 6  # after each force direction, from post-grasp pos
    displacement: float | None = None  # after the last phase reached (m)
    rotation_deg: float | None = None
    contacts: int = 0
    contact_links: tuple[str, ...] = ()
    early_exit: bool = False
    grasp_joints: tuple[float, ...] = ()  # joint positions at the end of the squeeze
    object_pose: tuple[float, ...] = ()  # object (x, y, z, qx, qy, qz, qw) at the end of the squeeze
    seconds: float = 0.0
    steps: int = 0  # control periods simulated (a cost measure free of machine load)
    reason: str = ''
    shape: str = ''  # '' = the object; else the name of an alternative shape the grasp must also hold

    @property
    def worst_displacement(self) -> float:
        """Largest distance from the post-grasp position over the force phases (inf if none was reached)."""
        vals = [d for d in (*self.phase_displacements, self.displacement) if d is not None]
        return max(vals) if vals else math.inf


@dataclass
class VerificationResult:
    """Verdict on one candidate; `success` only after the whole protocol (and every perturbed re-run) passed."""

    index: int
    status: str
    success: bool
    displacement: float | None  # m, final, nominal run
    phase_displacements: tuple[float | None, ...]
    rotation_deg: float | None
    grasp_displacement: float | None
    contacts: int
    contact_links: tuple[str, ...]
    penetration: float  # m, at the predicted pose, before anything moved
    penetration_links: tuple[str, ...]
    quality: float  # 0..1: 1 - worst displacement / threshold over all runs (0 unless checked and not penetrating)
    early_exit: bool
    perturbation_success: tuple[bool, ...] = ()
    grasp_joints: tuple[float, ...] = ()
    object_pose: tuple[float, ...] = ()
    seconds: float = 0.0
    profile: str = 'paper'
    reason: str = ''
    runs: list[RunRecord] = field(default_factory=list, repr=False)

    @property
    def checked(self) -> bool:
        return self.status != 'unchecked'

    def to_dict(self, runs: bool = False) -> dict:
        d = asdict(self)
        if not runs:
            d.pop('runs')
        return _jsonable(d)

    @classmethod
    def unchecked(cls, index: int, profile: str, reason: str) -> VerificationResult:
        return cls(index, 'unchecked', False, None, (None,) * 6, None, None, 0, (), 0.0, (), 0.0, False,
                   profile=profile, reason=reason)

    @classmethod
    def from_runs(cls, index: int, runs: list[RunRecord], threshold: float, profile: str) -> VerificationResult:
        nominal = runs[0]
        if nominal.status == 'unchecked' or any(r.status == 'unchecked' for r in runs[1:]):
            res = cls.unchecked(index, profile, nominal.reason or next(r.reason for r in runs if r.reason))
            res.runs = runs
            return res
        success = all(r.status == 'success' for r in runs)
        if nominal.status == 'penetrating':
            quality = 0.0
        else:
            worst = max(r.worst_displacement for r in runs)
            quality = float(np.clip(1.0 - worst / threshold, 0.0, 1.0))
        status = 'success' if success else ('penetrating' if nominal.status == 'penetrating' else 'failed')
        perturbed = [r for r in runs[1:] if not r.shape]
        reason = nominal.reason or next((f'on the {r.shape}: {r.reason or r.status}' if r.shape else
                                         f'perturbed run {perturbed.index(r)}: {r.reason or r.status}'
                                         for r in runs[1:] if r.status != 'success'), '')
        return cls(index, status, success, nominal.displacement, nominal.phase_displacements, nominal.rotation_deg,
                   nominal.grasp_displacement, nominal.contacts, nominal.contact_links, nominal.penetration,
                   nominal.penetration_links, quality, nominal.early_exit,
                   tuple(r.status == 'success' for r in perturbed), nominal.grasp_joints, nominal.object_pose,
                   sum(r.seconds for r in runs), profile, reason, runs)


def _jsonable(x):
    if isinstance(x, dict):
        return {k: _jsonable(v) for k, v in x.items()}
    if isinstance(x, (list, tuple)):
        return [_jsonable(v) for v in x]
    if isinstance(x, (np.floating, float)):
        return None if not math.isfinite(float(x)) else float(x)
    if isinstance(x, (np.integer,)):
        return int(x)
    if isinstance(x, np.bool_):
        return bool(x)
    if isinstance(x, np.ndarray):
        return _jsonable(x.tolist())
    return x
