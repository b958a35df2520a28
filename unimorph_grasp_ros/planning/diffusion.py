"""The diffusion planner (name 'diffusion'): UniMorphGrasp samples for (hand, cloud), decoded to the hand's joints.

Optionally refined by the optimization planner's grasp energy; ranked, with the common pre-grasp (planning.pregrasp).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from ..clouds.normals import estimate_normals
from ..model.losses import HandSurface, LossWeights, physics_losses
from ..model.network import ModelConfig, MorphologyBatch, UniMorphGrasp
from ..model.pose import decode
from ..morphology import Hand
from ..morphology.rotations import matrix_to_quaternion
from ..synthesis.energy import ObjectField
from ..synthesis.handinfo import hand_info
from ..synthesis.optimizer import OptimizerConfig, optimize
from .interface import PlannedGrasp
from .optimization import cloud_points_normals, planned_grasps
from .pregrasp import object_in_root_frames, pre_grasp
from .registry import register_planner

DEFAULT_CHECKPOINT = Path(__file__).resolve().parent.parent / 'checkpoints' / 'unimorph_v1.pt'


def load_model(path: str | Path | None = None) -> UniMorphGrasp:
    """Weights exported by training/train.py (fp16 on disk, fp32 in memory)."""
    path = Path(path) if path else DEFAULT_CHECKPOINT
    if not path.is_file():
        raise FileNotFoundError(f'no diffusion checkpoint at {path}: train one (unimorph-grasp train) or use '
                                'the optimization planner')
    ck = torch.load(path, map_location='cpu', weights_only=False)
    model = UniMorphGrasp(ModelConfig(**ck['model_config']))
    model.load_state_dict({k: v.float() if v.is_floating_point() else v for k, v in ck['model'].items()})
    return model.eval()


def contact_gap(hand_pts: torch.Tensor, obj_pts: torch.Tensor, k: int = 8) -> torch.Tensor:
    """(B,) mean distance of the k hand points closest to the object cloud (m): how far the grasp is from touching."""
    dmin = torch.cdist(hand_pts, obj_pts).min(-1).values
    return dmin.topk(min(k, dmin.shape[1]), dim=-1, largest=False).values.mean(-1)


@register_planner('diffusion')
class DiffusionPlanner:
    """Samples n canonical poses for (hand, cloud), decodes them to the hand's joints, ranks by physics energy.

    `refine_steps` > 0 continues each sample with that many steps of the optimization planner's grasp energy
    (noise-free): the learned prior supplies the starting hands that the baseline otherwise draws at random.
    Default 150: pure sampling (0, the paper's method) verified 1.7 % of proposals with the shipped checkpoint
    (6000 CPU training steps), refined 31.9 % (docs/evaluation.md)."""

    def __init__(self, checkpoint: str | Path | None = None, steps: int = 20, guidance: float = 0.0,
                 eta: float = 0.0, refine_steps: int = 150, max_cloud_points: int = 2048, device: str = 'cpu'):
        self.device = torch.device(device)
        if self.device.type == 'cuda' and not torch.cuda.is_available():
            raise ValueError(f'device {device!r} requested but torch sees no CUDA device: use device "cpu"')
        # the network runs on `device`; decoding, FK, ranking, guidance and refinement stay on the CPU
        self.model = load_model(checkpoint).to(self.device)
        self.steps, self.guidance, self.eta = steps, guidance, eta
        self.refine = OptimizerConfig(steps=int(refine_steps), noise=0.0) if refine_steps > 0 else None
        self.max_cloud_points = max_cloud_points
        self._hand_cache: dict[str, tuple[MorphologyBatch, HandSurface, MorphologyBatch]] = {}
        self.weights = LossWeights()

    def _hand(self, hand: Hand) -> tuple[MorphologyBatch, HandSurface, MorphologyBatch]:
        if hand.hand_id not in self._hand_cache:
            morph = MorphologyBatch.from_graph(hand.graph)
            self._hand_cache[hand.hand_id] = (morph, HandSurface(hand), morph.to(self.device))
        return self._hand_cache[hand.hand_id]

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                deadline: float | None = None) -> list[PlannedGrasp]:
        morph, surf, morph_dev = self._hand(hand)
        cloud = np.asarray(cloud, dtype=np.float64)
        rng = np.random.default_rng(seed)
        n_pts = self.model.config.num_points
        sel = rng.choice(len(cloud), n_pts, replace=len(cloud) < n_pts)
        centre = cloud[sel].mean(0)
        pts = torch.as_tensor(cloud[sel] - centre, dtype=torch.float32)[None]
        nrm = torch.as_tensor(estimate_normals(cloud[sel]), dtype=torch.float32)[None]
        lo, hi, mask = morph.features[..., 3], morph.features[..., 4], morph.mask
        guide = None
        if self.guidance > 0:
            def guide(x0, t):  # physics-guided sampling: step x0_hat down the SPF/ERF/SRF energy
                x = x0.detach().requires_grad_(True)
                p, R, q = decode(x, mask.expand(len(x), -1), lo.expand(len(x), -1), hi.expand(len(x), -1))
                phys = physics_losses(surf.points(p, R, q), pts.expand(len(x), -1, -1),
                                      nrm.expand(len(x), -1, -1), surf, self.weights)
                e = (self.weights.spf * phys['spf'] + self.weights.erf * phys['erf']
                     + self.weights.srf * phys['srf']).sum()
                (g,) = torch.autograd.grad(e, x)
                return -self.guidance * g
        dev = self.device
        gen = torch.Generator(device=dev).manual_seed(int(seed))
        guide_dev = None if guide is None else (lambda x0, t: guide(x0.cpu(), t.cpu()).to(dev))
        x0 = self.model.sample(morph_dev, pts.to(dev), nrm.to(dev), num_samples, steps=self.steps, eta=self.eta,
                               generator=gen, guidance=guide_dev).cpu()
        B = len(x0)
        pos, R, q24 = decode(x0, mask.expand(B, -1), lo.expand(B, -1), hi.expand(B, -1))
        joints = np.clip(hand.canonical_to_joints(q24.double().numpy()), hand.lower, hand.upper)
        joints = hand.expand_mimic(joints)
        position = pos.double().numpy() + centre
        Rn = R.double().numpy()
        if self.refine is not None:  # the refinement ranks by its own energy: skip the ranking below
            return self._refined(hand, cloud, position, Rn, joints, seed, deadline)
        with torch.no_grad():
            hand_pts = surf.points(pos, R, q24)
            phys = physics_losses(hand_pts, pts.expand(B, -1, -1), nrm.expand(B, -1, -1), surf, self.weights)
            gap = contact_gap(hand_pts, pts.expand(B, -1, -1))
        # SPF alone is 0 for a hand nowhere near the object (no point within its threshold): rank by the gap first
        energy = (gap + self.weights.spf * phys['spf'] + 10 * self.weights.erf * phys['erf']
                  + self.weights.srf * phys['srf']).numpy()
        quats = matrix_to_quaternion(R).double().numpy()
        opened = pre_grasp(hand, joints, object_in_root_frames(position, Rn, centre))
        out = [PlannedGrasp(position[i], quats[i], joints[i], opened[i], score=-float(energy[i]),
                            metrics={'gap': float(gap[i]), 'spf': float(phys['spf'][i]),
                                     'erf': float(phys['erf'][i]), 'srf': float(phys['srf'][i])}) for i in range(B)]
        out.sort(key=lambda g: -g.score)
        return out  # sampling takes well under a second: the deadline binds in verification

    def _refined(self, hand: Hand, cloud: np.ndarray, position: np.ndarray, R: np.ndarray, joints: np.ndarray,
                 seed: int, deadline: float | None) -> list[PlannedGrasp]:
        info = hand_info(hand)
        pts, normals = cloud_points_normals(cloud, self.max_cloud_points, seed)
        field = ObjectField.from_cloud(pts, normals)
        init = (torch.as_tensor(position), torch.as_tensor(R), torch.as_tensor(joints[:, info.dof_index]))
        cands = optimize(info, field, len(position), seed, self.refine, deadline=deadline, init=init)
        return planned_grasps(hand, cands, self.refine, pts.mean(0))
