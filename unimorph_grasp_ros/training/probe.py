"""A fast probe of a diffusion checkpoint, no pybullet: does the model denoise, and does it look at the object?

On a fixed set of held-out grasps (their hands, objects and rotations):
- x0-hat error at given t (position mm, joints rad), next to the error of not denoising at all (x_t / sqrt(ab));
- object-swap sensitivity: how far x0-hat moves when each grasp gets another object's cloud (point tokens and
  contact features both); a model that ignores the object moves millimetres;
- contact of x0-hat at small t and of pure samples (DDIM from noise, the data's rotations): penetration rate
  (> 5 mm inside), share holding (two fingers or palm on the surface, none inside) and the closest distance;
  the same numbers for the data's own grasps say what a perfect model would score.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch

from ..model.contact import HandGeometry, contact_inputs
from ..model.network import UniMorphGrasp
from ..model.pose import POS_SCALE, X_DIM, decode, pose_mask
from ..model.sampling import sample
from ..model.scheduler import DDIMScheduler
from ..model.sdf import cloud_sdf
from ..morphology.canonical import NON_THUMB_FINGERS, SLOT_FINGER
from .batches import Batch, ObjectGroupedSampler, TrainingSet

PENETRATION = 0.005  # m: what the verifier refuses
CONTACT = 0.005  # m: a finger this close to the surface counts as touching
PROBE_POINTS = 512  # hand surface points for the contact numbers (finer than the model's)
# canonical finger of each contact token (model/contact.py): wrist slots and the palm token form the palm
FINGER_GROUP = [0 if f == 'wrist' else 1 + NON_THUMB_FINGERS.index(f) if f in NON_THUMB_FINGERS else 5
                for f in SLOT_FINGER] + [0]


@dataclass
class ProbeSet:
    batch: Batch
    geometry: list[HandGeometry]  # the model's hand points
    fine: list[HandGeometry]  # PROBE_POINTS per hand, for the contact numbers


def probe_set(data: TrainingSet, model: UniMorphGrasp, objects: int = 8, grasps_per_object: int = 8,
              seed: int = 1234, variant_share: float = 0.0) -> ProbeSet:
    """A fixed batch of grasps (same every call for the same data and seed); with root variants in the data and
    `variant_share` 1, every hand in one of its re-rooted copies (training/root_variants.py)."""
    sampler = ObjectGroupedSampler(data, objects, grasps_per_object, model.config.num_points, seed=seed, subsets=1,
                                   variant_share=variant_share)
    batch = sampler(model.point_encoder)
    used = set(batch.hand_idx.tolist())
    return ProbeSet(batch, [HandGeometry(h, model.config.hand_points) for h in data.hands],
                    [HandGeometry(h, PROBE_POINTS) if i in used else None for i, h in enumerate(data.hands)])


class _ProbeDenoiser:
    """The network on the probe grasps' hands and rotations, with objects `group` (the sampling loop's Net),
    encoded once."""

    def __init__(self, model: UniMorphGrasp, ps: ProbeSet, group: torch.Tensor):
        b = ps.batch
        self.model, self.ps = model, ps
        self.obj_pts, self.obj_nrm = b.points[group] @ b.rotation, b.normals[group] @ b.rotation
        M = model.encode_hands(b.hands)
        objects = model.encode_objects(b.points, b.normals, b.point_idx)
        self.cond = model.condition(M, b.hands.mask, objects, b.hand_row, group, b.rotation, self.obj_pts)
        self.pose_mask = pose_mask(b.mask).float()

    def __call__(self, x_t: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        b, x_t = self.ps.batch, x_t * self.pose_mask
        feats, slots = contact_inputs(self.ps.geometry, b.hand_idx, x_t, b.mask, b.lower, b.upper, self.obj_pts,
                                      self.obj_nrm)
        return self.model(x_t, t, self.cond, feats, slots) * self.pose_mask


@torch.no_grad()
def _x0_hat(model: UniMorphGrasp, ps: ProbeSet, x_t: torch.Tensor, t: torch.Tensor, group: torch.Tensor):
    net = _ProbeDenoiser(model, ps, group)
    return model.schedule.split(x_t, net(x_t, t), t)[0] * net.pose_mask


def _pos_mm(a: torch.Tensor, b: torch.Tensor) -> float:
    return float((a[:, :3] - b[:, :3]).norm(dim=-1).mean() * POS_SCALE * 1000)


def _joint_rad(ps: ProbeSet, a: torch.Tensor, b: torch.Tensor) -> float:
    bt = ps.batch
    _, qa = decode(a, bt.mask, bt.lower, bt.upper)
    _, qb = decode(b, bt.mask, bt.lower, bt.upper)
    m = bt.mask.float()
    return float(((qa - qb).abs() * m).sum() / m.sum())


@torch.no_grad()
def run_probe(model: UniMorphGrasp, ps: ProbeSet, ts: tuple[int, ...] = (5, 10, 40, 70), seed: int = 0,
              samples: bool = True, steps: int = 20, sample_swap: bool = True) -> dict[str, float]:
    was_training = model.training
    model.eval()
    b = ps.batch
    B = b.x0.shape[0]
    gen = torch.Generator().manual_seed(seed)
    pm = pose_mask(b.mask).float()
    noise = torch.randn(B, X_DIM, generator=gen) * pm
    swapped = (b.group + 1) % b.points.shape[0]  # each grasp gets the next object's cloud
    out: dict[str, float] = {}
    for t_val in ts:
        t = torch.full((B,), t_val, dtype=torch.long)
        x_t = model.schedule.add_noise(b.x0, noise, t) * pm
        right = _x0_hat(model, ps, x_t, t, b.group)
        other = _x0_hat(model, ps, x_t, t, swapped)
        ab = model.schedule.alpha_bar[t_val - 1]
        out[f't{t_val}_pos_mm'] = _pos_mm(right, b.x0)
        out[f't{t_val}_pos_mm_undenoised'] = _pos_mm(x_t / ab.sqrt(), b.x0)
        out[f't{t_val}_joint_rad'] = _joint_rad(ps, right, b.x0)
        out[f't{t_val}_swap_mm'] = _pos_mm(right, other)
        if t_val <= 10:  # contact is decided here: does denoising fix it?
            out |= {f't{t_val}_{k}': v for k, v in contact_stats(ps, right).items()}
            out |= {f't{t_val}_{k}_undenoised': v for k, v in contact_stats(ps, x_t / ab.sqrt()).items()}
    out |= {f'data_{k}': v for k, v in contact_stats(ps, b.x0).items()}
    if samples:
        out |= _sample_stats(model, ps, gen, steps, sample_swap)
    model.train(was_training)
    return out


def _ddim(model: UniMorphGrasp, ps: ProbeSet, x: torch.Tensor, group: torch.Tensor, steps: int) -> torch.Tensor:
    """Pure DDIM from x (B, 27) for the probe grasps' hands and rotations, objects `group`."""
    net = _ProbeDenoiser(model, ps, group)
    scheduler = DDIMScheduler(model.schedule, clip_sample=3.0)
    scheduler.set_timesteps(steps)
    return sample(net, scheduler, x).x0


@torch.no_grad()
def _sample_stats(model: UniMorphGrasp, ps: ProbeSet, gen: torch.Generator, steps: int,
                  swap: bool = True) -> dict[str, float]:
    """Pure DDIM samples for each probe grasp's (hand, object, rotation): contact numbers, and (`swap`) how far
    the same noise lands with another object's cloud (what decides whether a request's grasps fit its object)."""
    b = ps.batch
    x = torch.randn(b.x0.shape[0], X_DIM, generator=gen) * pose_mask(b.mask).float()
    x0 = _ddim(model, ps, x, b.group, steps)
    out = {f'sample_{k}': v for k, v in contact_stats(ps, x0).items()} | {'sample_pos_err_mm': _pos_mm(x0, b.x0)}
    if swap:
        out['sample_swap_mm'] = _pos_mm(x0, _ddim(model, ps, x, (b.group + 1) % b.points.shape[0], steps))
    return out


@torch.no_grad()
def contact_stats(ps: ProbeSet, x0: torch.Tensor) -> dict[str, float]:
    """How poses x0 of the probe grasps meet their objects (true surface normals, PROBE_POINTS hand points):
    share penetrating > 5 mm, share holding (>= 2 fingers or palm within 5 mm of the surface and no penetration:
    what a squeeze needs), median closest distance (mm)."""
    b = ps.batch
    pos, q24 = decode(x0, b.mask, b.lower, b.upper)
    obj_pts, obj_nrm = b.canonical_clouds(surface=True)
    pen, gap, fingers = [], [], []
    for h in b.hand_idx.unique().tolist():
        sel = torch.nonzero(b.hand_idx == h).squeeze(1)
        g = ps.fine[h]
        pts, _ = g.points(pos[sel], None, q24[sel])
        sdf, d, _ = cloud_sdf(pts, obj_pts[sel], obj_nrm[sel])
        pen.append((-sdf).clamp(min=0).max(-1).values)
        gap.append(d.min(-1).values)
        near = (d < CONTACT) | (sdf < 0)  # (B, P)
        member = torch.nn.functional.one_hot(torch.as_tensor([FINGER_GROUP[int(s)] for s in g.slot]), 6).float()
        fingers.append(((near.float() @ member) > 0).sum(-1))
    pen_t, gap_t, fing_t = torch.cat(pen), torch.cat(gap), torch.cat(fingers)
    return {'penetrating': float((pen_t > PENETRATION).float().mean()),
            'holding': float(((fing_t >= 2) & (pen_t <= PENETRATION)).float().mean()),
            'gap_mm': float(gap_t.median() * 1000)}


def format_probe(res: dict[str, float]) -> str:
    keys = sorted({k.split('_')[0] for k in res if k.startswith('t')}, key=lambda s: int(s[1:]))
    rows = []
    for k in keys:
        row = (f'{k}: x0-hat {res[f"{k}_pos_mm"]:.1f} mm (undenoised {res[f"{k}_pos_mm_undenoised"]:.1f}), '
               f'joints {res[f"{k}_joint_rad"]:.3f} rad, swap {res[f"{k}_swap_mm"]:.1f} mm')
        if f'{k}_holding' in res:
            row += (f'; holding {100 * res[f"{k}_holding"]:.0f} % (undenoised '
                    f'{100 * res[f"{k}_holding_undenoised"]:.0f}), penetrating {100 * res[f"{k}_penetrating"]:.0f} %'
                    f' ({100 * res[f"{k}_penetrating_undenoised"]:.0f})')
        rows.append(row)
    if 'data_holding' in res:
        rows.append(f'data: holding {100 * res["data_holding"]:.0f} %, penetrating '
                    f'{100 * res["data_penetrating"]:.0f} %, gap median {res["data_gap_mm"]:.1f} mm')
    if 'sample_penetrating' in res:
        rows.append(f'samples: penetrating {100 * res["sample_penetrating"]:.0f} %, holding '
                    f'{100 * res["sample_holding"]:.0f} %, gap median {res["sample_gap_mm"]:.1f} mm, '
                    f'object swap moves them {res["sample_swap_mm"]:.1f} mm')
    return '\n'.join(rows)


def summary(res: dict[str, float]) -> dict[str, float]:
    return {f'probe/{k}': round(float(v), 4) for k, v in res.items() if np.isfinite(v)}
