"""The diffusion planner (name 'diffusion'): UniMorphGrasp samples for (hand, cloud), decoded to the hand's joints.

For n wrist rotations drawn by planning.wrist_rotations (uniform, or inside the caller's approach cone), the model
generates the wrist position and joint angles in each rotation's canonical frame (paper Sec. 4.1); the samples are
optionally refined by the optimization planner's grasp energy, ranked, and given the common pre-grasp. This module
prepares the conditioning and turns poses into candidates; sampling itself is model/sampling.py's loop.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from ..model.checkpoint import load_model
from ..model.contact import HandGeometry
from ..model.guidance import physics_guidance
from ..model.losses import LossWeights, physics_losses
from ..model.network import INPUT_NORMALS, MorphologyBatch
from ..model.pose import X_DIM, canonical_position, decode, encode, pose_mask, world_position
from ..model.sampling import PoseDenoiser, sample
from ..model.scheduler import DDIMScheduler, DDPMScheduler
from ..model.sdf import CloudIndex
from ..morphology import Hand
from ..morphology.rotations import matrix_to_quaternion
from ..synthesis.handinfo import hand_info
from ..synthesis.optimizer import OptimizerConfig, initial_poses, optimize
from .hand_frame import reframed, root_pose
from .interface import PlannedGrasp
from .optimization import cloud_points_normals, object_field, planned_grasps, start_object_field
from .pregrasp import object_in_root_frames, pre_grasp
from .registry import register_planner
from .wrist_rotations import ApproachCone, rotation_proposals

__all__ = ['DiffusionPlanner', 'contact_gap']

PLANE_CONE = np.deg2rad(75.0)  # approaches at most this far from straight down onto a support plane
#: physics guidance of pure sampling (no refinement) unless one is given: measured to pay there at steps 500 and
#: 6000 (pure success seen 9.6 -> 13.8 %, unseen 3.5 -> 6.2 %, real 0.8 -> 5.4 %; 3000 is worse) and to hurt
#: before refinement, which then gets none (docs/decisions.md)
PURE_GUIDANCE = 1000.0
THREADS = 1  # torch intra-op threads while proposing (measured: docs/decisions.md)
#: DDIM steps unless given: the paper's 20 for pure sampling; 10 before refinement, where the refinement's 50
#: energy steps make up for the coarser steps (verified share level or better on every group, 0.6x the planner time:
#: docs/decisions.md)
PURE_STEPS = 20
REFINED_STEPS = 10
CLIP_X0 = 3.0  # clean-pose estimates are clipped to this (normalized units: 30 cm, twice the joint range)
SAMPLERS = ('ddim', 'ddpm')


def contact_gap(hand_pts: torch.Tensor, obj_pts: torch.Tensor, k: int = 8) -> torch.Tensor:
    """(B,) mean distance of the k hand points closest to the object cloud (m): how far the grasp is from touching."""
    dmin = torch.cdist(hand_pts, obj_pts).min(-1).values
    return dmin.topk(min(k, dmin.shape[1]), dim=-1, largest=False).values.mean(-1)


@dataclass
class Request:
    """One call's conditioning, on the CPU: the hand, the cloud (`pts_all`, `nrm_all`: what refinement and the
    optimizer's starting hands see), the centred subset the network sees, the n wrist rotations and each sample's
    view of the subset in its canonical frame."""

    hand: Hand
    morph: MorphologyBatch
    geometry: HandGeometry
    pts_all: np.ndarray
    nrm_all: np.ndarray
    centre: np.ndarray
    points: torch.Tensor  # (N, 3) centred
    normals: torch.Tensor
    rotation: torch.Tensor  # (n, 3, 3)
    seed: int

    def __post_init__(self):
        n = len(self.rotation)
        self.mask, self.lower, self.upper = (a.expand(n, -1) for a in (self.morph.mask, self.morph.lower,
                                                                       self.morph.upper))
        self.obj_pts, self.obj_nrm = self.points[None] @ self.rotation, self.normals[None] @ self.rotation
        # nearest cloud points by KD-tree for the contact tokens, guidance and ranking (the same neighbours as brute
        # force, which was a fifth of guided sampling: docs/model.md "Speed")
        self.index = CloudIndex(self.points[None], torch.zeros(n, dtype=torch.long), self.rotation)

    def decoded(self, x0: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, np.ndarray, np.ndarray]:
        """Normalized poses (n, 27) -> canonical wrist position t' and q24, the hand's joints (mimic filled in, in
        the limits) and the wrist position in the cloud frame."""
        hand = self.hand
        t_prime, q24 = decode(x0, self.mask, self.lower, self.upper)
        joints = hand.expand_mimic(np.clip(hand.canonical_to_joints(q24.double().numpy()), hand.lower, hand.upper))
        position = world_position(t_prime.double(), torch.as_tensor(self.centre), self.rotation.double()).numpy()
        return t_prime, q24, joints, position


@register_planner('diffusion')
class DiffusionPlanner:
    """Samples n canonical poses for (hand, cloud), decodes them to the hand's joints, ranks by physics energy.

    `refine_steps` > 0 continues each sample with that many noise-free steps of the optimization planner's grasp
    energy; 0 is the paper's method (pure sampling). `steps` denoising steps; None = PURE_STEPS without refinement,
    REFINED_STEPS with it. `sampler` 'ddim' (`eta` 0: deterministic, 1: ancestral on DDIM's steps) or 'ddpm'
    (ancestral, DDPM's posterior on the same steps). `guidance` > 0 steps each x0-hat out of penetration during
    sampling (helps pure sampling, hurts before refinement); None = PURE_GUIDANCE without refinement, 0 with it.
    `init_t` in 1..T-1 starts denoising at that noise level from the optimization planner's starting hands (palm
    toward the object at a stand-off, fingers part-closed) noised to it (SDEdit) instead of from pure noise.
    `align_approach`: a hand whose palm faces more than `align_spread` (None: the checkpoint's training frame,
    model.checkpoint.TrainingFrame) from the training hands' mean is planned re-rooted so that it faces that way
    (planning.hand_frame). `threads` > 0 caps torch's intra-op threads while proposing (0 = torch's setting): in the
    node a part is proposed beside the verifier's worker processes, and only the proposing thread is reniced, not
    torch's pool (docs/decisions.md). The defaults are the measured best (docs/decisions.md: 10 DDIM
    steps and 50 refinement steps for the node)."""

    def __init__(self, checkpoint: str | Path | None = None, steps: int | None = None, guidance: float | None = None,
                 eta: float = 0.0, refine_steps: int = 50, max_cloud_points: int = 2048, device: str = 'cpu',
                 init_t: int = 0, align_approach: bool = True, align_spread: float | None = None,
                 threads: int = THREADS, sampler: str = 'ddim'):
        self.device = torch.device(device)
        self.threads = int(threads)
        if self.device.type == 'cuda' and not torch.cuda.is_available():
            raise ValueError(f'device {device!r} requested but torch sees no CUDA device: use device "cpu"')
        if sampler not in SAMPLERS:
            raise ValueError(f'sampler must be one of {SAMPLERS}, got {sampler!r}')
        # the network runs on `device`; FK, ranking, guidance and refinement stay on the CPU
        self.checkpoint = Path(checkpoint) if checkpoint else None  # None: the shipped weights
        self.model = load_model(checkpoint).to(self.device)
        self.refine = OptimizerConfig(steps=int(refine_steps), noise=0.0) if refine_steps > 0 else None
        if guidance is None:
            guidance = PURE_GUIDANCE if self.refine is None else 0.0
        if steps is None:
            steps = PURE_STEPS if self.refine is None else REFINED_STEPS
        self.steps, self.guidance, self.eta, self.sampler = int(steps), float(guidance), eta, sampler
        self.max_cloud_points = max_cloud_points
        T = self.model.schedule.T
        if not 0 <= int(init_t) < T:
            raise ValueError(f'init_t must be 0 (pure noise) or 1..{T - 1}, got {init_t}')
        self.init_t = int(init_t)
        frame = self.model.training_frame
        self.align_target, self.align_approach = frame.approach, bool(align_approach)
        self.align_spread = frame.spread if align_spread is None else float(align_spread)
        self._reframed: dict[str, tuple[Hand, np.ndarray]] = {}
        self._hand_cache: dict[str, tuple[MorphologyBatch, HandGeometry]] = {}
        self.weights = LossWeights()

    def _hand(self, hand: Hand) -> tuple[MorphologyBatch, HandGeometry]:
        if hand.sha1 not in self._hand_cache:
            self._hand_cache[hand.sha1] = (MorphologyBatch.from_graph(hand.graph),
                                              HandGeometry(hand, self.model.config.hand_points))
        return self._hand_cache[hand.sha1]

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline: float | None = None,
                *, support_plane=None, approach: ApproachCone | None = None) -> list[PlannedGrasp]:
        """See planning.interface.Planner. Rotations are drawn inside `approach`; with only a `support_plane`,
        inside the half-space cone of approaches from the free side (PLANE_CONE around minus its normal), so no
        hand is asked to reach up through the table. With `align_approach` a hand whose palm faces outside the
        training hands' spread is planned re-rooted (planning.hand_frame), its poses mapped back to its root."""
        threads = torch.get_num_threads()
        if self.threads > 0:
            torch.set_num_threads(self.threads)
        try:
            return self._aligned(hand, cloud, num_samples, seed, deadline, support_plane=support_plane,
                                 approach=approach)
        finally:
            torch.set_num_threads(threads)

    def _aligned(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline: float | None = None,
                 *, support_plane=None, approach: ApproachCone | None = None) -> list[PlannedGrasp]:
        if not self.align_approach:
            return self._propose(hand, cloud, num_samples, seed, deadline, support_plane=support_plane,
                                 approach=approach)
        if hand.sha1 not in self._reframed:
            self._reframed[hand.sha1] = reframed(hand, self.align_spread, self.align_target)
        inner, R = self._reframed[hand.sha1]
        out = self._propose(inner, cloud, num_samples, seed, deadline, support_plane=support_plane, approach=approach)
        if inner is hand:
            return out
        for g in out:
            _, rot = root_pose(g.position, Rotation.from_quat(g.quaternion).as_matrix(), R)
            g.quaternion = Rotation.from_matrix(rot).as_quat()
        return out

    def _propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline: float | None = None,
                 *, support_plane=None, approach: ApproachCone | None = None) -> list[PlannedGrasp]:
        if deadline is not None and time.monotonic() > deadline:
            return []  # not even one denoiser pass fits (a pass of 256 samples takes about a second)
        if approach is None and support_plane is not None:
            approach = ApproachCone(-np.asarray(support_plane.normal, dtype=float), PLANE_CONE)
        req, dev = self._request(hand, cloud, num_samples, seed, approach), self.device
        gen = torch.Generator(device=dev).manual_seed(int(seed))
        x = (self._start(req, deadline) if self.init_t
             else torch.randn((len(req.rotation), X_DIM), generator=gen, device=dev))
        if x is None:
            return []  # the deadline came while the optimizer's starting hands were placed
        to = lambda a: a.to(dev)  # noqa: E731
        net = PoseDenoiser(self.model, req.geometry, req.morph.map(to), to(req.points), to(req.normals),
                           to(req.rotation), req.index)
        guide = (physics_guidance(self.guidance, req.geometry, req.mask, req.lower, req.upper, req.obj_pts,
                                  req.obj_nrm, req.index, self.weights) if self.guidance > 0 else None)
        refine = (lambda x0: self._refined(req, x0.cpu(), deadline)) if self.refine is not None else None
        out = sample(net, self._scheduler(), x.to(dev), generator=gen, guidance=guide,
                     stop=lambda: deadline is not None and time.monotonic() > deadline, refine=refine)
        if out.stopped:
            return []  # the deadline came mid-denoising: an unfinished estimate is not a proposal
        return out.refined if refine is not None else self._ranked(req, out.x0.cpu())

    def _scheduler(self) -> DDIMScheduler:
        """The reverse steps for this call (a fresh scheduler: its timesteps are per call state)."""
        if self.sampler == 'ddpm':
            scheduler = DDPMScheduler(self.model.schedule, clip_sample=CLIP_X0)
        else:
            scheduler = DDIMScheduler(self.model.schedule, eta=self.eta, clip_sample=CLIP_X0)
        scheduler.set_timesteps(self.steps, start=self.init_t or None)
        return scheduler

    def _request(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                 approach: ApproachCone | None) -> Request:
        """The cloud subset the network sees (num_points of at most max_cloud_points), centred, and n rotations."""
        morph, geom = self._hand(hand)
        pts_all, nrm_all = cloud_points_normals(cloud, self.max_cloud_points, seed, INPUT_NORMALS)
        if self.refine is not None or self.init_t:
            start_object_field(pts_all, nrm_all)  # built on its thread while the network denoises
        rng = np.random.default_rng(seed)
        n_pts = self.model.config.num_points
        sel = rng.choice(len(pts_all), n_pts, replace=len(pts_all) < n_pts)
        centre = pts_all[sel].mean(0)
        pts = torch.as_tensor(pts_all[sel] - centre, dtype=torch.float32)
        nrm = torch.as_tensor(nrm_all[sel], dtype=torch.float32)
        n = max(int(num_samples), 1)
        R = torch.as_tensor(rotation_proposals(n, rng, hand_info(hand).approach_axis if approach else None,
                                               approach), dtype=torch.float32)
        return Request(hand, morph, geom, pts_all, nrm_all, centre, pts, nrm, R, int(seed))

    def _start(self, req: Request, deadline: float | None) -> torch.Tensor | None:
        """x at noise level init_t: the optimizer's starting hands for these rotations, encoded and noised."""
        field = object_field(req.pts_all, req.nrm_all, deadline)
        if field is None:
            return None
        info, R = hand_info(req.hand), req.rotation
        g = torch.Generator().manual_seed(req.seed + 1)
        t, _, q_dof = initial_poses(info, field, len(R), OptimizerConfig(), g, R.double().numpy())
        q24 = torch.as_tensor(req.hand.joints_to_canonical(info.full_joints(q_dof).double().numpy()),
                              dtype=torch.float32)
        t_prime = canonical_position(t.float(), torch.as_tensor(req.centre, dtype=torch.float32), R)
        x = encode(t_prime, q24, req.mask, req.lower, req.upper) * pose_mask(req.mask).float()
        k = torch.full((len(R),), self.init_t, dtype=torch.long)
        return self.model.schedule.add_noise(x, torch.randn(x.shape, generator=g), k)

    def _ranked(self, req: Request, x0: torch.Tensor) -> list[PlannedGrasp]:
        """Pure samples as candidates, ranked by contact gap and the physics terms."""
        t_prime, q24, joints, position = req.decoded(x0)
        Rn = req.rotation.double().numpy()
        with torch.no_grad():
            hand_pts, _ = req.geometry.points(t_prime, None, q24)
            idx = req.index.knn(hand_pts, torch.arange(len(hand_pts)))
            phys = physics_losses(hand_pts, req.obj_pts, req.obj_nrm, req.geometry, self.weights, idx=idx)
            gap = contact_gap(hand_pts, req.obj_pts)
        # SPF alone is 0 for a hand nowhere near the object (no point within its threshold): rank by the gap first
        energy = (gap + self.weights.spf * phys['spf'] + 10 * self.weights.erf * phys['erf']
                  + self.weights.srf * phys['srf']).numpy()
        quats = matrix_to_quaternion(req.rotation).double().numpy()
        opened = pre_grasp(req.hand, joints, object_in_root_frames(position, Rn, req.centre))
        out = [PlannedGrasp(position[i], quats[i], joints[i], opened[i], score=-float(energy[i]),
                            metrics={'gap': float(gap[i]), 'spf': float(phys['spf'][i]),
                                     'erf': float(phys['erf'][i]), 'srf': float(phys['srf'][i])})
               for i in range(len(position))]
        out.sort(key=lambda g: -g.score)
        return out

    def _refined(self, req: Request, x0: torch.Tensor, deadline: float | None) -> list[PlannedGrasp]:
        """Samples continued by the optimization planner's energy, which then ranks them."""
        _, _, joints, position = req.decoded(x0)
        info = hand_info(req.hand)
        field = object_field(req.pts_all, req.nrm_all, deadline)
        if field is None:  # the deadline (or a cancel) came during the field build: nothing refined in time
            return []
        init = (torch.as_tensor(position), torch.as_tensor(req.rotation.double().numpy()),
                torch.as_tensor(joints[:, info.dof_index]))
        cands = optimize(info, field, len(position), req.seed, self.refine, deadline=deadline, init=init)
        return planned_grasps(req.hand, cands, self.refine, req.pts_all.mean(0))
