"""Adam (Kingma & Ba 2015) for the grasp optimizer's three tensors, written out instead of torch.optim.Adam.

Why: the first torch.optim optimizer of a process imports torch._dynamo, 2-2.5 s that every node start, every
`unimorph-grasp plan` and every test process paid for an update of three small tensors. The arithmetic is
torch's single-tensor Adam (same operations in the same order, no weight decay, no amsgrad), so the optimizer's
results are unchanged (test_adam.py compares both on the same gradients).
"""

from __future__ import annotations

import math

import torch


class Adam:
    """Adam over a list of leaf tensors, one learning rate each; `step()` reads their `.grad`."""

    def __init__(self, params: list[torch.Tensor], lrs: tuple[float, ...] | list[float],
                 betas: tuple[float, float] = (0.9, 0.999), eps: float = 1e-8):
        if len(params) != len(lrs):
            raise ValueError(f'{len(params)} tensors but {len(lrs)} learning rates')
        self.params, self.lrs = list(params), [float(lr) for lr in lrs]
        self.betas, self.eps = betas, eps
        self.m = [torch.zeros_like(p) for p in self.params]
        self.v = [torch.zeros_like(p) for p in self.params]
        self.steps = 0

    def zero_grad(self) -> None:
        for p in self.params:
            p.grad = None

    @torch.no_grad()
    def step(self) -> None:
        self.steps += 1
        b1, b2 = self.betas
        bias1, bias2 = 1 - b1 ** self.steps, 1 - b2 ** self.steps
        for p, lr, m, v in zip(self.params, self.lrs, self.m, self.v):
            if p.grad is None:
                continue
            g = p.grad
            m.lerp_(g, 1 - b1)
            v.mul_(b2).addcmul_(g, g, value=1 - b2)
            denom = (v.sqrt() / math.sqrt(bias2)).add_(self.eps)
            p.addcdiv_(m, denom, value=-lr / bias1)
