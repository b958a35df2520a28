"""The diffusion schedule: the forward process and the network's training target (`NoiseSchedule`), and the reverse
steps that the sampling loop (model/sampling.py) takes (`DDIMScheduler`, `DDPMScheduler`), split as in diffusers:
`set_timesteps` picks which timesteps run, `step` moves a sample from one of them to the next.

Why cosine: with T=100 and the linear 1e-4..1e-2 betas of related public code, alpha_bar_T = 0.60, so training never
sees the pure noise that sampling starts from. The cosine schedule ends at alpha_bar_T ~ 0 for any T.
Why a choice of output: noise prediction asks for the most precision where contact is decided (small t, where the
noise is tiny and an error in it is amplified by 1/sqrt(alpha_bar)); x0 or v prediction do not (docs/model.md).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

PREDICTIONS = ('eps', 'x0', 'v')


def cosine_alpha_bar(T: int, s: float = 0.008, max_beta: float = 0.999) -> torch.Tensor:
    """alpha_bar_t for t = 1..T (index 0 is t=1), from the squared-cosine schedule with betas clipped at max_beta."""
    f = lambda t: math.cos((t / T + s) / (1 + s) * math.pi / 2) ** 2  # noqa: E731
    betas = torch.tensor([min(1 - f(t + 1) / f(t), max_beta) for t in range(T)], dtype=torch.float64)
    return torch.cumprod(1 - betas, 0)


class NoiseSchedule:
    """Forward process q(x_t | x_0) and what the network is trained to output; t runs 1..T."""

    def __init__(self, num_steps: int = 100, prediction: str = 'eps'):
        if prediction not in PREDICTIONS:
            raise ValueError(f'prediction must be one of {PREDICTIONS}, got {prediction!r}')
        self.T = num_steps
        self.prediction = prediction
        self.alpha_bar = cosine_alpha_bar(num_steps).float()  # (T,), alpha_bar[t-1] for t in 1..T
        ab_prev = torch.cat([torch.ones(1), self.alpha_bar[:-1]])
        self.betas = 1 - self.alpha_bar / ab_prev

    def _ab(self, t: torch.Tensor, like: torch.Tensor) -> torch.Tensor:
        return self.alpha_bar.to(like.device)[t - 1].view(-1, *([1] * (like.dim() - 1)))

    def add_noise(self, x0: torch.Tensor, noise: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """x_t = sqrt(ab_t) x_0 + sqrt(1 - ab_t) eps, t in 1..T (long, shape (B,))."""
        ab = self._ab(t, x0)
        return ab.sqrt() * x0 + (1 - ab).sqrt() * noise

    def target(self, x0: torch.Tensor, noise: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """What the network is trained to output for (x0, eps, t)."""
        if self.prediction == 'eps':
            return noise
        if self.prediction == 'x0':
            return x0
        ab = self._ab(t, x0)
        return ab.sqrt() * noise - (1 - ab).sqrt() * x0

    def split(self, x_t: torch.Tensor, out: torch.Tensor, t: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Network output -> (x0_hat, eps_hat)."""
        ab = self._ab(t, x_t)
        if self.prediction == 'eps':
            return (x_t - (1 - ab).sqrt() * out) / ab.sqrt(), out
        if self.prediction == 'x0':
            return out, (x_t - ab.sqrt() * out) / (1 - ab).sqrt()
        return ab.sqrt() * x_t - (1 - ab).sqrt() * out, (1 - ab).sqrt() * x_t + ab.sqrt() * out

    def snr(self, t: torch.Tensor) -> torch.Tensor:
        ab = self.alpha_bar.to(t.device)[t - 1]
        return ab / (1 - ab)

    def loss_weight(self, t: torch.Tensor, min_snr_gamma: float = 0.0) -> torch.Tensor:
        """Per-sample weight of the target MSE: 1, or Min-SNR-gamma (Hang et al. 2023) expressed for this target."""
        if min_snr_gamma <= 0:
            return torch.ones(t.shape, device=t.device)
        snr = self.snr(t)
        w = snr.clamp(max=min_snr_gamma)
        return w / snr if self.prediction == 'eps' else w if self.prediction == 'x0' else w / (snr + 1)


@dataclass
class StepOutput:
    """One reverse step: the sample at the next (lower) timestep, and the clean-pose estimate it was made from."""

    prev_sample: torch.Tensor
    pred_original_sample: torch.Tensor


class DDIMScheduler:
    """DDIM (Song et al. 2021) on a subsequence of the schedule's timesteps; eta = 0 is deterministic, eta = 1 draws
    from DDPM's posterior on that subsequence (what DDPMScheduler computes in closed form).

    `step` takes the clean-pose estimate, not the raw network output: the sampling loop reads the output with
    `pred_original_sample` and may correct that estimate (physics guidance) before stepping; the noise estimate is
    derived from the estimate it is given, so a correction moves both."""

    def __init__(self, schedule: NoiseSchedule, eta: float = 0.0, clip_sample: float | None = None):
        self.schedule, self.eta, self.clip_sample = schedule, float(eta), clip_sample
        self.set_timesteps(schedule.T)

    def set_timesteps(self, num_inference_steps: int, start: int | None = None) -> None:
        """Evenly spaced timesteps T..1 (always from T, the pure-noise end, down to 1). `start` < T keeps only those
        <= start (SDEdit, Meng et al. 2022: denoising begins from a guess noised to that level; at least `start`)."""
        T = self.schedule.T
        steps = max(1, min(int(num_inference_steps), T))
        ts = sorted({round(T - i * (T - 1) / max(steps - 1, 1)) for i in range(steps)}, reverse=True)
        if start is not None and start < T:
            ts = [t for t in ts if t <= start] or [max(1, int(start))]
        self.timesteps: list[int] = ts
        self._next = dict(zip(ts, ts[1:] + [0]))  # 0: past the last step, the clean pose

    def next_timestep(self, timestep: int) -> int:
        """The timestep after `timestep` in the current subsequence (0 after the last)."""
        return self._next[timestep]

    def pred_original_sample(self, model_output: torch.Tensor, timestep: int, sample: torch.Tensor) -> torch.Tensor:
        """The network output read as the clean pose x0_hat (by the schedule's prediction), clipped to +-clip_sample."""
        t = torch.full((sample.shape[0],), timestep, dtype=torch.long, device=sample.device)
        x0 = self.schedule.split(sample, model_output, t)[0]
        return x0 if self.clip_sample is None else x0.clamp(-self.clip_sample, self.clip_sample)

    def step(self, pred_original_sample: torch.Tensor, timestep: int, sample: torch.Tensor,
             generator: torch.Generator | None = None) -> StepOutput:
        """x_t -> x_prev for the next timestep of the subsequence; past the last one, x_prev is x0_hat itself."""
        x0, prev = pred_original_sample, self.next_timestep(timestep)
        if prev == 0:
            return StepOutput(x0, x0)
        ab, ab_prev = self.schedule.alpha_bar[timestep - 1], self.schedule.alpha_bar[prev - 1]
        eps = (sample - ab.sqrt() * x0) / (1 - ab).sqrt()
        sigma = self.eta * ((1 - ab_prev) / (1 - ab) * (1 - ab / ab_prev)).sqrt()
        x = ab_prev.sqrt() * x0 + (1 - ab_prev - sigma ** 2).clamp(min=0).sqrt() * eps
        if self.eta > 0:
            x = x + sigma * torch.randn(sample.shape, generator=generator, device=sample.device)
        return StepOutput(x, x0)


class DDPMScheduler(DDIMScheduler):
    """Ancestral sampling (Ho et al. 2020): x_prev drawn from the posterior q(x_prev | x_t, x0_hat), here on the
    subsequence of `set_timesteps` (all T steps by default, where it is the original DDPM sampler)."""

    def __init__(self, schedule: NoiseSchedule, clip_sample: float | None = None):
        super().__init__(schedule, eta=1.0, clip_sample=clip_sample)

    def posterior(self, pred_original_sample: torch.Tensor, timestep: int,
                  sample: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Mean and variance of q(x_prev | x_t, x0) for the next timestep (prev >= 1), from alpha_bar alone."""
        prev = self.next_timestep(timestep)
        ab, ab_prev = self.schedule.alpha_bar[timestep - 1], self.schedule.alpha_bar[prev - 1]
        beta = 1 - ab / ab_prev  # of the one step t -> prev that the subsequence takes
        mean = (ab_prev.sqrt() * beta * pred_original_sample + (1 - beta).sqrt() * (1 - ab_prev) * sample) / (1 - ab)
        return mean, beta * (1 - ab_prev) / (1 - ab)

    def step(self, pred_original_sample: torch.Tensor, timestep: int, sample: torch.Tensor,
             generator: torch.Generator | None = None) -> StepOutput:
        x0 = pred_original_sample
        if self.next_timestep(timestep) == 0:
            return StepOutput(x0, x0)
        mean, var = self.posterior(x0, timestep, sample)
        noise = torch.randn(sample.shape, generator=generator, device=sample.device)
        return StepOutput(mean + var.sqrt() * noise, x0)
