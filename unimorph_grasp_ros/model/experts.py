"""Two denoisers on one noise schedule: the base network for t > max_t, a low-noise expert for t <= max_t.

Why (eDiff-I's expert denoisers, Balaji et al. 2022, applied to where a grasp is decided): contact is settled in
the last few of the 20 DDIM steps, and the probe measured the single network making penetration at t = 5 worse
than not denoising at all (docs/model.md). A copy of the network trained only on t <= max_t gives those steps all
of its capacity and all of a CPU training budget. Both networks see the same inputs; the contact tokens are
geometry only and are computed once per step for whichever network runs.
"""

from __future__ import annotations

import torch
from torch import nn

from .network import UniMorphGrasp


class NoiseExperts(nn.Module):
    """The interface of UniMorphGrasp (encode, condition, forward, sample) over a (base, low) pair.

    Encodings and conditions are pairs, one per network; `forward` runs the network whose range holds t."""

    def __init__(self, base: UniMorphGrasp, low: UniMorphGrasp, max_t: int):
        super().__init__()
        if not 0 < max_t < base.schedule.T:
            raise ValueError(f'max_t must be in 1..{base.schedule.T - 1}, got {max_t}')
        if (low.config.diffusion_steps, low.config.prediction) != (base.config.diffusion_steps,
                                                                  base.config.prediction):
            raise ValueError('the low-noise expert must share the base network\'s schedule and prediction')
        self.base, self.low, self.max_t = base, low, int(max_t)
        self.config, self.schedule = base.config, base.schedule
        self.point_encoder = base.point_encoder  # neighbour indices only: the same for both (same config)

    def encode_hands(self, morph):
        return self.base.encode_hands(morph), self.low.encode_hands(morph)

    def encode_objects(self, points: torch.Tensor, normals: torch.Tensor, idx=None):
        return self.base.encode_objects(points, normals, idx), self.low.encode_objects(points, normals, idx)

    def condition(self, M, hand_mask, objects, hand_of, object_of, rotation, canonical_points):
        return tuple(net.condition(m, hand_mask, o, hand_of, object_of, rotation, canonical_points)
                     for net, m, o in zip((self.base, self.low), M, objects))

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond, contact_feats: torch.Tensor,
                contact_slots: torch.Tensor) -> torch.Tensor:
        low = t <= self.max_t
        if bool(low.all()):
            return self.low(x_t, t, cond[1], contact_feats, contact_slots)
        if not bool(low.any()):
            return self.base(x_t, t, cond[0], contact_feats, contact_slots)
        return torch.where(low[:, None], self.low(x_t, t, cond[1], contact_feats, contact_slots),
                           self.base(x_t, t, cond[0], contact_feats, contact_slots))

    sample = UniMorphGrasp.sample
