"""The optimizer's written-out Adam: the same numbers as torch.optim.Adam (that it keeps torch._dynamo unloaded, the
2 s every node start paid for it: test_imports.py)."""

from __future__ import annotations

import pytest
import torch

from unimorph_grasp_ros.synthesis.adam import Adam

pytestmark = pytest.mark.unit


def test_adam_matches_torch_adam_exactly():
    g = torch.Generator().manual_seed(0)
    shapes, lrs = [(8, 3), (8, 6), (8, 11)], (2e-3, 2e-2, 4e-2)
    ours = [torch.randn(s, generator=g).requires_grad_() for s in shapes]
    theirs = [p.detach().clone().requires_grad_() for p in ours]
    opt_ours = Adam(ours, lrs)
    opt_theirs = torch.optim.Adam([{'params': [p], 'lr': lr} for p, lr in zip(theirs, lrs)])
    for _ in range(30):
        grads = [torch.randn(s, generator=g) * 10 ** torch.randint(-4, 2, (1,), generator=g).item() for s in shapes]
        for ps, opt in ((ours, opt_ours), (theirs, opt_theirs)):
            opt.zero_grad()
            sum((p * gr).sum() for p, gr in zip(ps, grads)).backward()
            opt.step()
    for a, b in zip(ours, theirs):
        assert torch.equal(a, b)


def test_a_tensor_without_gradient_is_left_alone():
    p, q = torch.ones(3, requires_grad=True), torch.ones(2, requires_grad=True)
    opt = Adam([p, q], (0.1, 0.1))
    (2 * p).sum().backward()
    opt.step()
    assert torch.allclose(p.detach(), torch.full((3,), 0.9)) and torch.equal(q.detach(), torch.ones(2))
