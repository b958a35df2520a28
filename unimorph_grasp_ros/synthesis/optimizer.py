"""Batched grasp optimization: hundreds of candidates at once, Adam with annealed Langevin noise (DFC style).

Initialisation puts the palm in front of the object from a random approach direction, at a random stand-off from
the object's surface along that direction, with a random roll, fingers near their open rest posture plus jitter.
Which fingers must touch is drawn per candidate (thumb always, others mostly, palm sometimes), which spreads the
batch over precision and power grasps. After the last step, candidates are filtered by contact distance and
penetration depth and ranked by energy, so the verifier only sees plausible ones.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import torch

from ..morphology.rotations import matrix_to_quaternion, rot6d_to_matrix
from .adam import Adam
from .antipodal import antipodal_poses, open_posture
from .energy import SCENE_TERMS, TERMS, EnergyWeights, GraspEnergy, ObjectField, SceneTerms
from .handinfo import HandInfo


@dataclass
class OptimizerConfig:
    batch: int = 256
    steps: int = 150  # chosen by verified grasps per step count (docs/synthesis.md)
    lr_t: float = 2e-3  # m per step (Adam step size)
    lr_r: float = 2e-2
    lr_q: float = 4e-2
    noise: float = 0.3  # Langevin noise in units of each group's step size, annealed to 0 ...
    noise_until: float = 0.5  # ... by this fraction of the steps
    standoff: tuple[float, float] = (0.005, 0.04)  # palm centre to object surface at init (m)
    tilt: float = 0.25  # rad std of the palm axis off the approach direction
    flex: tuple[float, float] = (0.15, 0.45)  # initial flexion as a fraction of the closing range
    jitter: float = 0.05  # joint jitter as a fraction of the range
    finger_keep: float = 0.8  # probability that a non-thumb finger must touch
    palm_contact: float = 0.25  # probability that the palm must touch
    weights: EnergyWeights = field(default_factory=EnergyWeights)
    # two-finger hands start from antipodal point pairs of the cloud with the wrist held there while the jaws
    # close (synthesis.antipodal; measured in docs/scenes.md)
    antipodal: bool = True
    # torch intra-op threads while optimizing (restored after): the ops are small, so more threads only spin
    # (measured in docs/synthesis.md)
    threads: int = 1
    # filters before verification: a required contact this far away still passes often (the controller closes
    # further); deeper starts are refused by pybullet anyway (docs/synthesis.md)
    max_contact: float = 0.02
    max_pen: float = 0.003
    max_spen: float = 0.004


@dataclass
class Candidates:
    """Optimized grasps in the object frame, best (lowest energy) first after `select`."""

    position: np.ndarray  # (N, 3) root-link position
    rotation: np.ndarray  # (N, 3, 3)
    quaternion: np.ndarray  # (N, 4) x, y, z, w
    joints: np.ndarray  # (N, J) URDF order, mimic filled in
    energy: np.ndarray  # (N,)
    terms: dict[str, np.ndarray]
    contact: np.ndarray  # (N,) worst distance of a required contact (m)
    pen_depth: np.ndarray  # (N,)
    spen_depth: np.ndarray  # (N,)
    seconds: float = 0.0

    def __len__(self) -> int:
        return len(self.energy)

    def take(self, idx: np.ndarray) -> Candidates:
        return Candidates(self.position[idx], self.rotation[idx], self.quaternion[idx], self.joints[idx],
                          self.energy[idx], {k: v[idx] for k, v in self.terms.items()}, self.contact[idx],
                          self.pen_depth[idx], self.spen_depth[idx], self.seconds)

    def plausible(self, cfg: OptimizerConfig) -> np.ndarray:
        return (self.contact < cfg.max_contact) & (self.pen_depth < cfg.max_pen) & (self.spen_depth < cfg.max_spen)

    def select(self, cfg: OptimizerConfig) -> Candidates:
        """Plausible candidates only, lowest energy first."""
        idx = np.flatnonzero(self.plausible(cfg))
        return self.take(idx[np.argsort(self.energy[idx], kind='stable')])


def _frames(a: torch.Tensor, g: torch.Generator) -> torch.Tensor:
    """(B, 3) unit vectors -> (B, 3, 3) rotations whose first column is `a`, random roll about it."""
    r = torch.randn(a.shape, generator=g)
    b1 = torch.nn.functional.normalize(r - (r * a).sum(-1, keepdim=True) * a, dim=-1)
    return torch.stack([a, b1, torch.cross(a, b1, dim=-1)], -1)


def initial_poses(info: HandInfo, field: ObjectField, n: int, cfg: OptimizerConfig,
                  g: torch.Generator, rotations: np.ndarray | None = None) -> tuple[torch.Tensor, torch.Tensor,
                                                                                   torch.Tensor]:
    """Root translation (n, 3), rotation (n, 3, 3) and DoF angles (n, D) of the starting hands. `rotations`
    (n, 3, 3) fixes the wrist rotations (e.g. drawn inside an approach cone by planning.wrist_rotations); the hand then
    comes from the side its palm faces away from."""
    a = torch.as_tensor(info.approach_axis, dtype=torch.float32)
    if rotations is None:
        d = torch.nn.functional.normalize(torch.randn(n, 3, generator=g), dim=-1)  # hand comes from the +d side
        face = torch.nn.functional.normalize(-d + cfg.tilt * torch.randn(n, 3, generator=g), dim=-1)
        hand_frame = _frames(a.expand(1, 3), g)[0]  # fixed frame in the hand with first column a
        R = _frames(face, g) @ hand_frame.T  # R a = face
    else:
        R = torch.as_tensor(np.asarray(rotations), dtype=torch.float32)
        d = -(R @ a)
    rel = field.points - field.center
    support = (rel[None] * d[:, None]).sum(-1).max(-1).values  # (n,) object extent along d
    lo, hi = cfg.standoff
    gap = lo + (hi - lo) * torch.rand(n, generator=g)
    palm_world = field.center + d * (support + gap)[:, None]
    P = torch.as_tensor(info.palm_center, dtype=torch.float32)
    t = palm_world - (R @ P)
    close_lim = torch.where(info.closing > 0, info.upper, info.lower)
    start = open_posture(info)  # rest, or the open limit for a joint resting closed (a gripper closed at 0)
    frac = cfg.flex[0] + (cfg.flex[1] - cfg.flex[0]) * torch.rand(n, len(info.rest), generator=g)
    q = start + frac * (close_lim - start)
    q = q + cfg.jitter * (info.upper - info.lower) * torch.randn(q.shape, generator=g)
    q = torch.maximum(torch.minimum(q, info.upper), info.lower)
    return t, R, q


def contact_groups(info: HandInfo, n: int, cfg: OptimizerConfig, g: torch.Generator) -> torch.Tensor:
    """(n, F+1) bool: which fingers (and the palm, last) each candidate must bring into contact."""
    F = len(info.fingers)
    keep = torch.rand(n, F, generator=g) < cfg.finger_keep
    if 'thumb' in info.fingers:
        keep[:, info.fingers.index('thumb')] = True
    few = keep.sum(1) < min(2, F)
    keep[few] = True
    palm = (torch.rand(n, 1, generator=g) < cfg.palm_contact) & bool((info.contacts.group == F).any())
    return torch.cat([keep, palm], 1)


def antipodal_start(info: HandInfo, field: ObjectField, t: torch.Tensor, R: torch.Tensor, q: torch.Tensor,
                    g: torch.Generator, keep_faces: bool, scene: SceneTerms | None = None):
    """Two-finger hands: replace the starting hands by antipodal ones (synthesis.antipodal) where the cloud has
    pairs the jaws can span; returns (t, R, q, held). `keep_faces`: the wrist rotations came from the caller (an
    approach cone), so each candidate keeps its approach direction and gets a pair across it."""
    rng = np.random.default_rng(int(torch.randint(2 ** 31, (1,), generator=g)))
    a = torch.as_tensor(info.approach_axis, dtype=R.dtype)
    faces = (R @ a).double().numpy() if keep_faces else None
    plane = None
    if scene is not None and scene.plane_normal is not None:
        plane = (np.asarray(scene.plane_normal, dtype=float), float(scene.plane_offset), scene.plane_margin)
    R2, t2, ok = antipodal_poses(info, field.points.double().numpy(), field.normals.double().numpy(), len(t), rng,
                                 faces, plane=plane)
    held = torch.as_tensor(ok)
    R = torch.where(held[:, None, None], torch.as_tensor(R2, dtype=R.dtype), R)
    t = torch.where(held[:, None], torch.as_tensor(t2, dtype=t.dtype), t)
    q = torch.where(held[:, None], open_posture(info)[None].to(q.dtype), q)  # jaws open around the pair
    return t, R, q, held


Init = tuple[torch.Tensor, torch.Tensor, torch.Tensor]  # root translation (n, 3), rotation (n, 3, 3), DoFs (n, D)


def optimize(info: HandInfo, field: ObjectField, n: int, seed: int, cfg: OptimizerConfig | None = None,
             deadline: float | None = None, init: Init | None = None, scene: SceneTerms | None = None,
             rotations: np.ndarray | None = None) -> Candidates:
    """Run `cfg.steps` of Adam (+ annealed noise) on n candidates; returns all of them, unfiltered.

    `init` replaces the random starting hands (the diffusion planner refines its samples this way); `rotations`
    only their wrist rotations. `scene` adds the support-plane and approach-cone terms."""
    cfg = cfg or OptimizerConfig()
    threads = torch.get_num_threads()
    if cfg.threads > 0:
        torch.set_num_threads(cfg.threads)
    try:
        return _optimize(info, field, n, seed, cfg, deadline, init, scene, rotations)
    finally:
        torch.set_num_threads(threads)


def _optimize(info: HandInfo, field: ObjectField, n: int, seed: int, cfg: OptimizerConfig,
              deadline: float | None, init: Init | None, scene: SceneTerms | None = None,
              rotations: np.ndarray | None = None) -> Candidates:
    t0 = time.monotonic()
    g = torch.Generator().manual_seed(int(seed))
    energy = GraspEnergy(info, field, cfg.weights, seed=int(seed), scene=scene)
    held = torch.zeros(n, dtype=torch.bool)  # candidates whose wrist stays at its start (antipodal ones)
    if init is None:
        t, R, q = initial_poses(info, field, n, cfg, g, rotations)
        if cfg.antipodal and len(info.fingers) == 2:
            t, R, q, held = antipodal_start(info, field, t, R, q, g, rotations is not None, scene)
    else:
        t, R, q = (torch.as_tensor(x, dtype=torch.float32) for x in init)
        if len(t) != n or R.shape != (n, 3, 3) or q.shape != (n, len(info.rest)):
            raise ValueError(f'init shapes {tuple(t.shape)}, {tuple(R.shape)}, {tuple(q.shape)} do not match '
                             f'{n} candidates with {len(info.rest)} DoFs')
        q = torch.maximum(torch.minimum(q, info.upper), info.lower)
    groups = contact_groups(info, n, cfg, g)
    r6 = torch.cat([R[..., 0], R[..., 1]], -1)
    unit = info.dof_scale  # the joints are optimized in units of this (rad, or `length` m for prismatic)
    lo_u, hi_u = info.lower / unit, info.upper / unit
    params = [t.clone().requires_grad_(), r6.clone().requires_grad_(), (q / unit).clone().requires_grad_()]
    t_held, r6_held = t[held].clone(), r6[held].clone()
    lrs = (cfg.lr_t, cfg.lr_r, cfg.lr_q)
    opt = Adam(params, lrs)
    cut = max(int(cfg.noise_until * cfg.steps), 1)
    for step in range(cfg.steps):
        if deadline is not None and time.monotonic() > deadline:
            break  # asked before each step: a deadline that passed while the caller waited costs no step
        opt.zero_grad()
        terms, _ = energy.terms(params[0], params[1], params[2] * unit, groups)
        energy.total(terms).sum().backward()
        opt.step()
        with torch.no_grad():
            if step < cut and cfg.noise > 0:
                scale = cfg.noise * (1 - step / cut)
                for p, lr in zip(params, lrs):
                    p.add_(torch.randn(p.shape, generator=g) * lr * scale)
            params[2].copy_(torch.maximum(torch.minimum(params[2], hi_u), lo_u))
            if held.any():
                params[0][held], params[1][held] = t_held, r6_held
    with torch.no_grad():
        terms, diag = energy.terms(params[0], params[1], params[2] * unit, groups, exact=True)
        total = energy.total(terms)
        R = rot6d_to_matrix(params[1])
        joints = info.full_joints(params[2] * unit)
        quat = matrix_to_quaternion(R)
    return Candidates(params[0].detach().numpy().astype(np.float64), R.numpy().astype(np.float64),
                      quat.numpy().astype(np.float64), joints.numpy().astype(np.float64),
                      total.numpy().astype(np.float64), {k: terms[k].numpy() for k in TERMS if k in terms}
                      | {k: terms[k].numpy() for k in SCENE_TERMS if k in terms},
                      diag['contact'].numpy(), diag['pen_depth'].numpy(), diag['spen_depth'].numpy(),
                      time.monotonic() - t0)
