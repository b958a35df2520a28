"""DDPM noise schedule with a cosine alpha_bar (Nichol & Dhariwal), three readings of the network output
(noise, clean pose or velocity), and a DDIM / ancestral sampler.

Why cosine: with T=100 and the linear 1e-4..1e-2 betas of related public code, alpha_bar_T = 0.60, so training never
sees the pure noise that sampling starts from. The cosine schedule ends at alpha_bar_T ~ 0 for any T.
Why a choice of output: noise prediction asks for the most precision where contact is decided (small t, where the
noise is tiny and an error in it is amplified by 1/sqrt(alpha_bar)); x0 or v prediction do not (docs/model.md).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch

PREDICTIONS = ('eps', 'x0', 'v')


def cosine_alpha_bar(T: int, s: float = 0.008, max_beta: float = 0.999) -> torch.Tensor:
    """alpha_bar_t for t = 1..T (index 0 is t=1), from the squared-cosine schedule with betas clipped at max_beta."""
    f = lambda t: math.cos((t / T + s) / (1 + s) * math.pi / 2) ** 2  # noqa: E731
    betas = torch.tensor([min(1 - f(t + 1) / f(t), max_beta) for t in range(T)], dtype=torch.float64)
    return torch.cumprod(1 - betas, 0)


class NoiseSchedule:
    """Forward process q(x_t | x_0), the network's target, and the reverse-step sampler used at inference."""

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

    def predict_x0(self, xt: torch.Tensor, eps: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        ab = self._ab(t, xt)
        return (xt - (1 - ab).sqrt() * eps) / ab.sqrt()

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

    def ddim_timesteps(self, steps: int) -> list[int]:
        """Evenly spaced timesteps T..1 (always starting at T, the pure-noise end)."""
        steps = max(1, min(steps, self.T))
        return sorted({round(self.T - i * (self.T - 1) / max(steps - 1, 1)) for i in range(steps)}, reverse=True)

    @torch.no_grad()
    def sample(self, net: Callable[[torch.Tensor, torch.Tensor], torch.Tensor], shape: tuple[int, ...],
               steps: int | None = None, eta: float = 0.0, generator: torch.Generator | None = None,
               guidance: Callable[[torch.Tensor, torch.Tensor], torch.Tensor] | None = None,
               clip_x0: float | None = None, x_T: torch.Tensor | None = None,
               stop: Callable[[], bool] | None = None, start: int | None = None) -> torch.Tensor:
        """DDIM (eta=0, deterministic) or ancestral DDPM-like (eta=1) sampling over `steps` timesteps.

        `start` < T begins at that noise level instead of pure noise (SDEdit, Meng et al. 2022): `x_T` is then the
        caller's x_start (a guess noised to `start` by `add_noise`) and only the schedule's timesteps <= start run.

        `net(x_t, t)` is the network output (read by `self.prediction`); `guidance(x0_hat, t)` optionally returns a
        correction added to x0_hat (physics-guided sampling: minus a step along the gradient of the physics energy).
        `stop()` is asked after every denoiser pass: True ends sampling with the current x0 estimate (a deadline or
        a cancel: one pass is the longest wait).
        """
        device = generator.device if generator is not None else None
        x = torch.randn(shape, generator=generator, device=device) if x_T is None else x_T
        ts = self.ddim_timesteps(steps or self.T)
        if start is not None and start < self.T:
            if x_T is None:
                raise ValueError('start < T needs x_T: the guess noised to that level')
            ts = [t for t in ts if t <= start] or [max(1, int(start))]
        for i, t in enumerate(ts):
            tt = torch.full((shape[0],), t, dtype=torch.long, device=x.device)
            x0, eps = self.split(x, net(x, tt), tt)
            ab = self.alpha_bar[t - 1]
            if clip_x0 is not None:
                x0 = x0.clamp(-clip_x0, clip_x0)
            if guidance is not None:
                with torch.enable_grad():
                    x0 = x0 + guidance(x0, tt)
            if clip_x0 is not None or guidance is not None:
                eps = (x - ab.sqrt() * x0) / (1 - ab).sqrt()
            if i == len(ts) - 1 or (stop is not None and stop()):
                return x0
            ab_prev = self.alpha_bar[ts[i + 1] - 1]
            sigma = eta * ((1 - ab_prev) / (1 - ab) * (1 - ab / ab_prev)).sqrt()
            noise = torch.randn(shape, generator=generator, device=device) if eta > 0 else 0.0
            x = ab_prev.sqrt() * x0 + (1 - ab_prev - sigma ** 2).clamp(min=0).sqrt() * eps + sigma * noise
        return x
