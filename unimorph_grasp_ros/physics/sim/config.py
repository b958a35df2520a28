"""Every parameter of the simulation check in one object; `paper` and `robust` profiles.

`paper` follows the reference evaluators of the paper's baselines (DRO-Grasp / GenDexGrasp, Isaac Gym): friction 3.0
on hand and object, density 500 kg/m^3, force 0.5 x mass per direction, 1 s grasp + 6 x 1 s forces, 2 cm threshold,
100 Hz control with 2 physics sub-steps. It is what evaluation tables use, for comparability. `robust` (the node's
default) asks what a robot needs: friction 1.0, forces equal to the object's weight, and the verdict must hold under
small wrist perturbations. Both refuse grasps that start inside the object.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass, field

PROFILES = ('paper', 'robust')


@dataclass(frozen=True)
class VerifierConfig:
    """Parameters of the grasp-and-shake protocol (SI units: m, kg, s, N, rad)."""

    profile: str = 'paper'
    # contact
    hand_friction: float = 3.0
    object_friction: float = 3.0
    spinning_friction: float = 0.0
    rolling_friction: float = 0.0
    friction_anchor: bool = True  # without anchors a held object creeps 1-4 cm over the 6 s (measured)
    # object
    object_density: float = 500.0  # used when no mass is given
    object_mass: float | None = None  # overrides density x volume
    # forces
    force_scale: float = 0.5  # |F| = force_scale x mass (paper), or mass x 9.81 when force_is_weight
    force_is_weight: bool = False
    gravity: float = 0.0
    # timing
    time_step: float = 0.01  # control period (s)
    substeps: int = 2  # physics sub-steps per control period: 5 ms steps as the reference's 2 PhysX sub-steps
    force_substeps: int | None = None  # sub-steps during the force phases (None: `substeps`)
    solver_iterations: int = 8  # reference: 8 position iterations
    grasp_duration: float = 1.0
    force_duration: float = 1.0  # per direction, six directions, no reset in between
    # grasp controller: outer pose = q - open_fraction * range * dir; target = q + close_fraction * range * dir
    open_fraction: float = 0.25
    close_fraction: float = 0.15
    closing_override: dict[str, object] = field(default_factory=dict)  # {joint: +1 | -1 | 0 | 'upper' | ...}
    closing_min_effect: float = 2e-3  # m/rad below which a joint is held (see morphology.closing)
    # joint drive: pybullet position motor tuned to the reference PD (stiffness 1000, damping 200): the joint error
    # decays with time constant damping / stiffness = 0.2 s (pybullet's default gains close ~5x faster)
    drive_time_constant: float = 0.2
    joint_max_force: float = 5.0  # N m (N for prismatic), used where the URDF effort is 0 or missing
    use_urdf_effort: bool = True
    # hand links: light bodies with inertia from their collision shapes (vendor inertials are not trusted)
    hand_density: float = 1000.0
    hand_link_min_mass: float = 0.005
    hand_link_max_mass: float = 0.2
    hand_link_min_inertia: float = 1e-3  # "armature": see docs/verifier.md (squeeze force vs PGS iterations)
    prismatic_min_mass: float = 0.2  # kg, the armature of a prismatic jaw: ~ min inertia / (7 cm lever)^2
    hand_hull_vertices: int | None = 32  # collision hulls thinned to this many vertices (None: the URDF's meshes)
    # verdict
    success_threshold: float = 0.02  # object displacement after all six forces (m)
    penetration_threshold: float = 0.005  # a hand starting deeper than this inside the object is never verified
    # early exit (clear failure): object free of the hand and this far from its post-grasp position
    early_exit: bool = True
    early_exit_distance: float = 0.03  # success threshold + 1 cm
    early_exit_check_every: int = 5  # control periods between checks
    # settled force phase: object and joints at rest this long -> the phase's remaining time is skipped
    skip_settled: bool = True
    settle_speed: float = 5e-4  # m/s (object; angular limit = settle_speed / 5 cm)
    settle_joint_speed: float = 0.01  # rad/s
    settle_periods: int = 5
    # ... or, for a trembling grasp, the drift of the mean positions over this many periods below this speed
    # (sim/settle.py; 0 = speeds only; measured in docs/verifier.md)
    settle_window: int = 20
    settle_window_speed: float = 1e-3  # m/s (points of the object; joints: settle_joint_speed)
    # robustness: k re-runs with the wrist perturbed; all must pass
    perturbations: int = 0
    perturb_translation: float = 0.001
    perturb_rotation_deg: float = 0.5
    seed: int = 0

    @property
    def physics_dt(self) -> float:
        return self.time_step / self.substeps

    def phase_substeps(self, forces: bool) -> int:
        return self.force_substeps if (forces and self.force_substeps) else self.substeps

    def position_gain(self, substeps: int | None = None) -> float:
        """pybullet positionGain: per physics step the motor removes this fraction of the joint error, so that
        the error decays with `drive_time_constant` whatever the step."""
        dt = self.time_step / (substeps or self.substeps)
        return min(1.0, dt / self.drive_time_constant)

    @property
    def grasp_steps(self) -> int:
        return max(1, round(self.grasp_duration / self.time_step))

    @property
    def force_steps(self) -> int:
        return max(1, round(self.force_duration / self.time_step))

    def force_magnitude(self, mass: float) -> float:
        return mass * 9.81 if self.force_is_weight else self.force_scale * mass

    def replace(self, **changes) -> VerifierConfig:
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)

    @classmethod
    def paper(cls, **changes) -> VerifierConfig:
        """Reference protocol of the paper's evaluation (for tables)."""
        return cls(**changes)

    @classmethod
    def robust(cls, **changes) -> VerifierConfig:
        """What a robot needs: realistic friction, weight-sized forces, verdict stable under wrist perturbation."""
        base = dict(profile='robust', hand_friction=1.0, object_friction=1.0, force_is_weight=True, perturbations=4)
        base.update(changes)
        return cls(**base)

    @classmethod
    def from_profile(cls, name: str, **changes) -> VerifierConfig:
        if name not in PROFILES:
            raise ValueError(f'unknown verifier profile {name!r}; choose one of {PROFILES}')
        return getattr(cls, name)(**changes)
