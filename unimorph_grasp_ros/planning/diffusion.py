"""The diffusion planner (name 'diffusion'): UniMorphGrasp samples for (hand, cloud), decoded to the hand's joints.

For n wrist rotations drawn by planning.rotations (uniform, or inside the caller's approach cone), the model
generates the wrist position and joint angles in each rotation's canonical frame (paper Sec. 4.1); the samples are
optionally refined by the optimization planner's grasp energy, ranked, and given the common pre-grasp.
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import torch
from scipy.spatial.transform import Rotation

from ..model.checkpoint import DEFAULT_CHECKPOINT, load_model
from ..model.contact import HandGeometry
from ..model.losses import LossWeights, physics_losses
from ..model.network import INPUT_NORMALS, MorphologyBatch
from ..model.pose import canonical_position, decode, encode, pose_mask, world_position
from ..model.sdf import CloudIndex
from ..morphology import Hand
from ..morphology.rotations import matrix_to_quaternion
from ..synthesis.handinfo import hand_info
from ..synthesis.optimizer import OptimizerConfig, initial_poses, optimize
from .hand_frame import TRAINING_APPROACH, TRAINING_SPREAD, reframed, root_pose
from .interface import PlannedGrasp
from .optimization import cloud_points_normals, object_field, planned_grasps, start_object_field
from .pregrasp import object_in_root_frames, pre_grasp
from .registry import register_planner
from .rotations import ApproachCone, rotation_proposals

__all__ = ['DEFAULT_CHECKPOINT', 'DiffusionPlanner', 'contact_gap', 'load_model']

PLANE_CONE = np.deg2rad(75.0)  # approaches at most this far from straight down onto a support plane
#: physics guidance of pure sampling (no refinement) unless one is given: measured to pay there at steps 500 and
#: 6000 (pure success seen 9.6 -> 13.8 %, unseen 3.5 -> 6.2 %, real 0.8 -> 5.4 %; 3000 is worse) and to hurt
#: before refinement, which then gets none (docs/evaluation.md "Sampling variants")
PURE_GUIDANCE = 1000.0
#: added to a checkpoint's training spread: the training hand that sets the spread must not be re-rooted by rounding
#: (barrett_like sits on the edge; TRAINING_SPREAD, the fallback, is already rounded up to 37 degrees)
SPREAD_TOLERANCE = float(np.deg2rad(1.0))
THREADS = 1  # torch intra-op threads while proposing (measured in docs/node.md "Planner per hand")
#: DDIM steps unless given: the paper's 20 for pure sampling; 10 before refinement, where the refinement's 50
#: energy steps make up for the coarser steps (verified share level or better on every group, 0.6x the planner time:
#: docs/evaluation.md "Denoising steps before refinement")
PURE_STEPS = 20
REFINED_STEPS = 10


def contact_gap(hand_pts: torch.Tensor, obj_pts: torch.Tensor, k: int = 8) -> torch.Tensor:
    """(B,) mean distance of the k hand points closest to the object cloud (m): how far the grasp is from touching."""
    dmin = torch.cdist(hand_pts, obj_pts).min(-1).values
    return dmin.topk(min(k, dmin.shape[1]), dim=-1, largest=False).values.mean(-1)


@register_planner('diffusion')
class DiffusionPlanner:
    """Samples n canonical poses for (hand, cloud), decodes them to the hand's joints, ranks by physics energy.

    `refine_steps` > 0 continues each sample with that many noise-free steps of the optimization planner's grasp
    energy; 0 is the paper's method (pure sampling). `steps` DDIM steps; None = PURE_STEPS without refinement,
    REFINED_STEPS with it. `guidance` > 0 steps each x0-hat out of penetration during
    sampling (helps pure sampling, hurts before refinement); None = PURE_GUIDANCE without refinement, 0 with it.
    `init_t` in 1..T-1 starts denoising at that noise level from the optimization planner's starting hands (palm
    toward the object at a stand-off, fingers part-closed) noised to it (SDEdit) instead of from pure noise.
    `align_approach`: a hand whose palm faces more than `align_spread` (None: the checkpoint's training hands'
    spread in their own frames)
    from the training hands' mean is planned re-rooted so that it faces that way (planning.hand_frame). The
    `threads` > 0 caps torch's intra-op threads while proposing (0 = torch's setting): in the node a part is
    proposed beside the verifier's worker processes, and only the proposing thread is reniced, not torch's pool
    (docs/node.md "Planner per hand"). The defaults are the measured best (docs/evaluation.md: 50 refinement steps
    for the node)."""

    def __init__(self, checkpoint: str | Path | None = None, steps: int | None = None, guidance: float | None = None,
                 eta: float = 0.0, refine_steps: int = 50, max_cloud_points: int = 2048, device: str = 'cpu',
                 init_t: int = 0, align_approach: bool = True, align_spread: float | None = None,
                 threads: int = THREADS):
        self.device = torch.device(device)
        self.threads = int(threads)
        if self.device.type == 'cuda' and not torch.cuda.is_available():
            raise ValueError(f'device {device!r} requested but torch sees no CUDA device: use device "cpu"')
        # the network runs on `device`; FK, ranking, guidance and refinement stay on the CPU
        self.model = load_model(checkpoint).to(self.device)
        self.refine = OptimizerConfig(steps=int(refine_steps), noise=0.0) if refine_steps > 0 else None
        if guidance is None:
            guidance = PURE_GUIDANCE if self.refine is None else 0.0
        if steps is None:
            steps = PURE_STEPS if self.refine is None else REFINED_STEPS
        self.steps, self.guidance, self.eta = int(steps), float(guidance), eta
        self.max_cloud_points = max_cloud_points
        T = self.model.schedule.T
        if not 0 <= int(init_t) < T:
            raise ValueError(f'init_t must be 0 (pure noise) or 1..{T - 1}, got {init_t}')
        self.init_t = int(init_t)
        # the hands' own frames (exports since session 16; before: all hands, root-variant copies included), or the
        # constants of the step-6000 file, which predates the meta
        frame = (getattr(self.model, 'meta', None) or {}).get('training_frame')
        self.align_target = np.asarray(frame.get('own_approach', frame['approach'])) if frame else TRAINING_APPROACH
        own_spread = float(frame.get('own_spread', frame['spread'])) if frame else None
        default_spread = TRAINING_SPREAD if own_spread is None else own_spread + SPREAD_TOLERANCE
        self.align_approach = bool(align_approach)
        self.align_spread = default_spread if align_spread is None else float(align_spread)
        self._reframed: dict[str, tuple[Hand, np.ndarray]] = {}
        self._hand_cache: dict[str, tuple[MorphologyBatch, HandGeometry]] = {}
        self.weights = LossWeights()

    def _hand(self, hand: Hand) -> tuple[MorphologyBatch, HandGeometry]:
        if hand.hand_id not in self._hand_cache:
            self._hand_cache[hand.hand_id] = (MorphologyBatch.from_graph(hand.graph),
                                              HandGeometry(hand, self.model.config.hand_points))
        return self._hand_cache[hand.hand_id]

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
        if hand.hand_id not in self._reframed:
            self._reframed[hand.hand_id] = reframed(hand, self.align_spread, self.align_target)
        inner, R = self._reframed[hand.hand_id]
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
        mask, lo, hi = morph.mask.expand(n, -1), morph.lower.expand(n, -1), morph.upper.expand(n, -1)
        obj_pts, obj_nrm = pts[None] @ R, nrm[None] @ R  # each sample's canonical frame
        # nearest cloud points by KD-tree for guidance and ranking (the same neighbours as brute force, which was a
        # fifth of guided sampling: docs/model.md "Speed")
        index, rows = CloudIndex(pts[None], torch.zeros(n, dtype=torch.long), R), torch.arange(n)
        guide = self._guidance(geom, mask, lo, hi, obj_pts, obj_nrm, index) if self.guidance > 0 else None
        dev = self.device
        gen = torch.Generator(device=dev).manual_seed(int(seed))
        cut: list[bool] = []  # set when sampling was stopped before its last pass

        def stop() -> bool:
            if deadline is not None and time.monotonic() > deadline:
                cut.append(True)
            return bool(cut)
        x_start = None
        if self.init_t:
            x_start = self._start(hand, pts_all, nrm_all, centre, R, mask, lo, hi, seed, deadline)
            if x_start is None:
                return []
            x_start = x_start.to(dev)
        x0 = self.model.sample(geom, morph.map(lambda a: a.to(dev)), pts.to(dev), nrm.to(dev), R.to(dev),
                               steps=self.steps, eta=self.eta, generator=gen,
                               guidance=None if guide is None else (lambda x, t: guide(x.cpu()).to(dev)),
                               stop=stop, x_T=x_start, start=self.init_t or None).cpu()
        if cut:
            return []  # the deadline came mid-denoising: an unfinished estimate is not a proposal
        t_prime, q24 = decode(x0, mask, lo, hi)
        joints = hand.expand_mimic(np.clip(hand.canonical_to_joints(q24.double().numpy()), hand.lower, hand.upper))
        position = world_position(t_prime.double(), torch.as_tensor(centre), R.double()).numpy()
        Rn = R.double().numpy()
        if self.refine is not None:  # the refinement ranks by its own energy
            return self._refined(hand, pts_all, nrm_all, position, Rn, joints, seed, deadline)
        with torch.no_grad():
            hand_pts, _ = geom.points(t_prime, None, q24)
            phys = physics_losses(hand_pts, obj_pts, obj_nrm, geom, self.weights, idx=index.knn(hand_pts, rows))
            gap = contact_gap(hand_pts, obj_pts)
        # SPF alone is 0 for a hand nowhere near the object (no point within its threshold): rank by the gap first
        energy = (gap + self.weights.spf * phys['spf'] + 10 * self.weights.erf * phys['erf']
                  + self.weights.srf * phys['srf']).numpy()
        quats = matrix_to_quaternion(R).double().numpy()
        opened = pre_grasp(hand, joints, object_in_root_frames(position, Rn, centre))
        out = [PlannedGrasp(position[i], quats[i], joints[i], opened[i], score=-float(energy[i]),
                            metrics={'gap': float(gap[i]), 'spf': float(phys['spf'][i]),
                                     'erf': float(phys['erf'][i]), 'srf': float(phys['srf'][i])}) for i in range(n)]
        out.sort(key=lambda g: -g.score)
        return out

    def _start(self, hand: Hand, pts: np.ndarray, normals: np.ndarray, centre: np.ndarray, R: torch.Tensor,
               mask, lo, hi, seed: int, deadline: float | None) -> torch.Tensor | None:
        """x at noise level init_t: the optimizer's starting hands for these rotations, encoded and noised."""
        field = object_field(pts, normals, deadline)
        if field is None:
            return None
        info = hand_info(hand)
        g = torch.Generator().manual_seed(int(seed) + 1)
        t, _, q_dof = initial_poses(info, field, len(R), OptimizerConfig(), g, R.double().numpy())
        q24 = torch.as_tensor(hand.joints_to_canonical(info.full_joints(q_dof).double().numpy()), dtype=torch.float32)
        t_prime = canonical_position(t.float(), torch.as_tensor(centre, dtype=torch.float32), R)
        x = encode(t_prime, q24, mask, lo, hi) * pose_mask(mask).float()
        k = torch.full((len(R),), self.init_t, dtype=torch.long)
        return self.model.schedule.add_noise(x, torch.randn(x.shape, generator=g), k)

    def _guidance(self, geom: HandGeometry, mask, lo, hi, obj_pts, obj_nrm, index: CloudIndex):
        """Physics-guided sampling: x0-hat moved by -guidance x the gradient of the penetration terms (ERF + SRF).
        SPF is left out: its pull (the gradient of sqrt(d) grows without bound near the surface) drove samples
        into the object, and the verifier's squeeze closes the last millimetres anyway (docs/evaluation.md)."""
        w = self.weights

        def guide(x0: torch.Tensor) -> torch.Tensor:
            x = x0.detach().requires_grad_(True)
            t_prime, q = decode(x, mask, lo, hi)
            pts, _ = geom.points(t_prime, None, q)
            phys = physics_losses(pts, obj_pts, obj_nrm, geom, w, idx=index.knn(pts, torch.arange(len(pts))))
            e = (w.erf * phys['erf'] + w.srf * phys['srf']).sum()
            (g,) = torch.autograd.grad(e, x)
            return -self.guidance * g
        return guide

    def _refined(self, hand: Hand, pts: np.ndarray, normals: np.ndarray, position: np.ndarray, R: np.ndarray,
                 joints: np.ndarray, seed: int, deadline: float | None) -> list[PlannedGrasp]:
        info = hand_info(hand)
        field = object_field(pts, normals, deadline)
        if field is None:  # the deadline (or a cancel) came during the field build: nothing refined in time
            return []
        init = (torch.as_tensor(position), torch.as_tensor(R), torch.as_tensor(joints[:, info.dof_index]))
        cands = optimize(info, field, len(position), seed, self.refine, deadline=deadline, init=init)
        return planned_grasps(hand, cands, self.refine, pts.mean(0))
