"""The noise schedule (forward process, three targets), its reverse steps (DDIM, DDPM: set_timesteps / step) against
closed forms, and the sampling loop (guidance, stopping, the hand-off to refinement) with oracle networks."""

from __future__ import annotations

import pytest
import torch

from unimorph_grasp_ros.model.pose import X_DIM
from unimorph_grasp_ros.model.sampling import sample
from unimorph_grasp_ros.model.scheduler import PREDICTIONS, DDIMScheduler, DDPMScheduler, NoiseSchedule

pytestmark = pytest.mark.unit


class Oracle:
    """The exact network for one known x0: at every (x_t, t) it outputs the target that maps x0 to x_t, and it
    records what it was asked."""

    def __init__(self, schedule: NoiseSchedule, x0: torch.Tensor, mask: torch.Tensor | None = None):
        self.schedule, self.x0, self.seen = schedule, x0, []
        self.pose_mask = torch.ones_like(x0) if mask is None else mask

    def __call__(self, x: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        self.seen.append((int(t[0]), x.clone()))
        ab = self.schedule.alpha_bar[t - 1][:, None]
        return self.schedule.target(self.x0, (x - ab.sqrt() * self.x0) / (1 - ab).sqrt(), t)


def test_schedule_reaches_pure_noise():
    s = NoiseSchedule(100)
    assert s.alpha_bar[-1] < 1e-3  # the linear 1e-4..1e-2 schedule would leave 0.60 here
    assert torch.all(s.alpha_bar[1:] < s.alpha_bar[:-1])
    assert torch.allclose(torch.cumprod(1 - s.betas, 0), s.alpha_bar, rtol=1e-5)


def test_timesteps_run_from_pure_noise_to_one_evenly():
    scheduler = DDIMScheduler(NoiseSchedule(100))
    assert scheduler.timesteps == list(range(100, 0, -1))  # all of them by default
    scheduler.set_timesteps(10)
    assert scheduler.timesteps == [100, 89, 78, 67, 56, 45, 34, 23, 12, 1]
    assert [scheduler.next_timestep(t) for t in scheduler.timesteps] == [89, 78, 67, 56, 45, 34, 23, 12, 1, 0]
    scheduler.set_timesteps(20)
    ts = scheduler.timesteps
    assert len(ts) == 20 and ts[0] == 100 and ts[-1] == 1 and all(4 <= a - b <= 6 for a, b in zip(ts, ts[1:]))
    scheduler.set_timesteps(10, start=40)  # SDEdit: only the steps at or below the start level
    assert scheduler.timesteps == [34, 23, 12, 1]
    scheduler.set_timesteps(10, start=5)
    assert scheduler.timesteps == [1]
    scheduler.set_timesteps(500)
    assert len(scheduler.timesteps) == 100


@pytest.mark.parametrize('prediction', PREDICTIONS)
def test_every_target_splits_back(prediction):
    s = NoiseSchedule(100, prediction)
    x0, eps = torch.randn(16, X_DIM), torch.randn(16, X_DIM)
    t = torch.randint(1, 101, (16,))
    x_t = s.add_noise(x0, eps, t)
    x0_hat, eps_hat = s.split(x_t, s.target(x0, eps, t), t)
    assert torch.allclose(x0_hat, x0, atol=1e-3) and torch.allclose(eps_hat, eps, atol=1e-3)


@pytest.mark.parametrize('prediction', PREDICTIONS)
def test_ddim_with_an_exact_network_walks_the_noised_data(prediction):
    """eta = 0 on the exact network of a known x0: every sample the loop visits is x0 noised with the starting
    noise to that step's level (DDIM keeps eps fixed), and the loop ends at x0."""
    s = NoiseSchedule(100, prediction)
    x0, eps = torch.randn(16, X_DIM), torch.randn(16, X_DIM)
    oracle = Oracle(s, x0)
    scheduler = DDIMScheduler(s)
    scheduler.set_timesteps(10)
    out = sample(oracle, scheduler, s.add_noise(x0, eps, torch.full((16,), 100)))
    assert [t for t, _ in oracle.seen] == scheduler.timesteps
    for t, x in oracle.seen:
        assert torch.allclose(x, s.add_noise(x0, eps, torch.full((16,), t)), atol=1e-4), t
    assert torch.allclose(out.x0, x0, atol=1e-4) and not out.stopped


def test_ddpm_posterior_is_the_gaussian_product():
    """DDPM's step draws from q(x_{t-1} | x_t, x0) ~ q(x_t | x_{t-1}) q(x_{t-1} | x0): its mean and variance
    against the product of the two Gaussians (precisions add), on all T steps; and the draws have them."""
    s = NoiseSchedule(100, 'v')
    ddpm = DDPMScheduler(s)
    x0, x_t = torch.randn(4, X_DIM).double(), torch.randn(4, X_DIM).double()
    for t in (2, 10, 50, 100):
        beta, ab_prev = float(s.betas[t - 1]), float(s.alpha_bar[t - 2])
        precision = (1 - beta) / beta + 1 / (1 - ab_prev)
        mean = ((1 - beta) ** 0.5 / beta * x_t + ab_prev ** 0.5 / (1 - ab_prev) * x0) / precision
        got_mean, got_var = ddpm.posterior(x0.float(), t, x_t.float())
        assert torch.allclose(got_mean.double(), mean, rtol=1e-4, atol=1e-5), t
        assert float(got_var) == pytest.approx(1 / precision, rel=1e-4), t
    g = torch.Generator().manual_seed(0)
    x0, x_t = torch.zeros(20000, 2), torch.ones(20000, 2)
    draws = ddpm.step(x0, 50, x_t, g).prev_sample
    mean, var = ddpm.posterior(x0, 50, x_t)
    assert torch.allclose(draws.mean(0), mean[0], atol=0.01) and torch.allclose(draws.var(0), var.expand(2),
                                                                                rtol=0.05)
    assert torch.equal(ddpm.step(x0, 1, x_t, g).prev_sample, x0)  # past t = 1: the clean pose itself


def test_ddim_with_eta_one_is_ddpm_on_the_same_steps():
    """DDIM's eta = 1 is DDPM's posterior on a subsequence of steps: the same draws for the same noise."""
    s = NoiseSchedule(100, 'v')
    ddim, ddpm = DDIMScheduler(s, eta=1.0), DDPMScheduler(s)
    for sch in (ddim, ddpm):
        sch.set_timesteps(10)
    x0, x_t = torch.randn(8, X_DIM), torch.randn(8, X_DIM)
    for t in ddim.timesteps[:-1]:
        a = ddim.step(x0, t, x_t, torch.Generator().manual_seed(t)).prev_sample
        b = ddpm.step(x0, t, x_t, torch.Generator().manual_seed(t)).prev_sample
        assert torch.allclose(a, b, atol=1e-4), t  # float32: 3e-5 at t = 100, where alpha_bar is 2e-7
    g = torch.Generator().manual_seed(3)
    state = g.get_state()
    DDIMScheduler(s).step(x0, 100, x_t, g)
    assert torch.equal(g.get_state(), state)  # eta = 0 draws nothing: deterministic


def test_clipping_and_guidance_act_on_the_clean_estimate():
    """The loop reads x0_hat (clipped by the scheduler), adds guidance to it and returns it masked."""
    s = NoiseSchedule(100, 'v')
    x0 = torch.full((4, X_DIM), 5.0)
    mask = torch.ones(4, X_DIM)
    mask[:, -1] = 0
    scheduler = DDIMScheduler(s, clip_sample=3.0)
    scheduler.set_timesteps(5)
    eps = torch.randn(4, X_DIM)
    out = sample(Oracle(s, x0, mask), scheduler, s.add_noise(x0, eps, torch.full((4,), 100)),
                 guidance=lambda x, t: torch.full_like(x, -0.5))
    assert torch.allclose(out.x0[:, :-1], torch.full((4, X_DIM - 1), 2.5)) and torch.all(out.x0[:, -1] == 0)


def test_stopping_ends_after_the_pass_that_asked_and_refines_only_finished_samples():
    s = NoiseSchedule(100, 'eps')
    x0 = torch.randn(4, 3)
    oracle, refined = Oracle(s, x0), []
    scheduler = DDIMScheduler(s)
    scheduler.set_timesteps(10)
    out = sample(oracle, scheduler, torch.randn(4, 3), stop=lambda: len(oracle.seen) >= 3,
                 refine=lambda x: refined.append(x) or 'refined')
    assert len(oracle.seen) == 3 and out.stopped and out.refined is None and refined == []
    oracle.seen.clear()
    out = sample(oracle, scheduler, torch.randn(4, 3), stop=lambda: False, refine=lambda x: refined.append(x) or 7)
    assert len(oracle.seen) == 10 and not out.stopped and out.refined == 7 and torch.equal(refined[0], out.x0)


def test_min_snr_weights_are_bounded_and_favour_no_end():
    s = NoiseSchedule(100, 'v')
    t = torch.arange(1, 101)
    w = s.loss_weight(t, 5.0)
    assert torch.all(w > 0) and torch.all(w <= 1.0 + 1e-6)
    assert torch.equal(s.loss_weight(t, 0.0), torch.ones(100))
