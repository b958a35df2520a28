"""The one sampling loop: timesteps from a scheduler (model/scheduler.py), a network conditioned once per request,
optional physics guidance on each clean-pose estimate, early stopping, and the hand-off of the result to a
refinement; the planner (planning/diffusion.py) and the probe (training/probe.py) both sample through it.

`PoseDenoiser` is the network conditioned on one hand, one object and n grasp rotations: hand and object are
encoded once, and every call adds the contact tokens of the noisy pose (FK against the cloud, model/contact.py).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Generic, Protocol, TypeVar

import torch

from .contact import HandGeometry, contact_inputs
from .network import MorphologyBatch, UniMorphGrasp
from .pose import pose_mask
from .scheduler import DDIMScheduler
from .sdf import CloudIndex

#: a correction added to x0_hat (B, 27) at timestep t (B,): physics guidance (model/guidance.py)
Guidance = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]
Refined = TypeVar('Refined')


class Net(Protocol):
    """A conditioned network: output for (x_t (B, 27), t (B,)); `pose_mask` (B, 27) is 1 where a pose entry exists
    (the translation, the active slots' angles), and what the loop returns is zero elsewhere."""

    pose_mask: torch.Tensor

    def __call__(self, x: torch.Tensor, t: torch.Tensor) -> torch.Tensor: ...


class PoseDenoiser:
    """UniMorphGrasp for one hand (batch 1), one centred cloud (N, 3) with normals and n grasp rotations (n, 3, 3):
    x_t (n, 27), t (n,) -> the network's output, zero in the pose entries the hand does not have."""

    @torch.no_grad()
    def __init__(self, model: UniMorphGrasp, geometry: HandGeometry, morph: MorphologyBatch, points: torch.Tensor,
                 normals: torch.Tensor, rotation: torch.Tensor, index: CloudIndex | None = None):
        n = rotation.shape[0]
        self.model, self.geometry = model, geometry
        self.rows = torch.zeros(n, dtype=torch.long, device=rotation.device)
        self.obj_pts, self.obj_nrm = points[None] @ rotation, normals[None] @ rotation  # each sample's frame
        M = model.encode_hands(morph)
        objects = model.encode_objects(points[None], normals[None])
        self.cond = model.condition(M, morph.mask, objects, self.rows, self.rows, rotation, self.obj_pts)
        self.mask = morph.mask.expand(n, -1)
        self.lower, self.upper = morph.lower.expand(n, -1), morph.upper.expand(n, -1)
        self.pose_mask = pose_mask(self.mask).to(points.dtype)
        # nearest cloud points by one KD-tree for all samples (same neighbours as brute force, docs/model.md)
        self.index = CloudIndex(points[None], self.rows, rotation) if index is None else index

    @torch.no_grad()
    def __call__(self, x: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        x = x * self.pose_mask
        feats, slots = contact_inputs([self.geometry], self.rows, x, self.mask, self.lower, self.upper,
                                      self.obj_pts, self.obj_nrm, self.index)
        return self.model(x, t, self.cond, feats, slots) * self.pose_mask


@dataclass
class Sampled(Generic[Refined]):
    """What the loop ends with: x0_hat, `stopped` when `stop()` ended it before the last pass (an unfinished
    estimate), and what the refinement made of x0_hat (None without one, or when stopped)."""

    x0: torch.Tensor
    stopped: bool = False
    refined: Refined | None = None


def sample(net: Net, scheduler: DDIMScheduler, x: torch.Tensor, generator: torch.Generator | None = None,
           guidance: Guidance | None = None, stop: Callable[[], bool] | None = None,
           refine: Callable[[torch.Tensor], Refined] | None = None) -> Sampled[Refined]:
    """Denoise x (at the scheduler's first timestep: pure noise, or a guess noised to `set_timesteps`' start) over
    `scheduler.timesteps`. `guidance(x0_hat, t)` is added to every clean-pose estimate before the step.
    `stop()` is asked after every pass but the last: True ends sampling there (a deadline or a cancel: one pass is
    the longest wait). A finished x0_hat goes to `refine` when given (the planner's optimization, with autograd)."""
    x0, stopped = _denoise(net, scheduler, x, generator, guidance, stop)
    if stopped or refine is None:
        return Sampled(x0, stopped)
    return Sampled(x0, refined=refine(x0))


@torch.no_grad()
def _denoise(net: Net, scheduler: DDIMScheduler, x: torch.Tensor, generator: torch.Generator | None,
             guidance: Guidance | None, stop: Callable[[], bool] | None) -> tuple[torch.Tensor, bool]:
    ts = scheduler.timesteps
    for i, t in enumerate(ts):
        tt = torch.full((x.shape[0],), t, dtype=torch.long, device=x.device)
        x0 = scheduler.pred_original_sample(net(x, tt), t, x)
        if guidance is not None:
            with torch.enable_grad():
                x0 = x0 + guidance(x0, tt)
        if i == len(ts) - 1 or (stop is not None and stop()):
            return x0 * net.pose_mask, i < len(ts) - 1
        x = scheduler.step(x0, t, x, generator).prev_sample
    raise AssertionError('a scheduler has at least one timestep')
