"""DDPM noise schedule with a cosine alpha_bar (Nichol & Dhariwal) and DDPM / DDIM samplers.

Why cosine: with T=100 and the linear 1e-4..1e-2 betas of related public code, alpha_bar_T = 0.60, so training never
sees the pure noise that sampling starts from. The cosine schedule ends at alpha_bar_T ~ 0 for any T.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import torch


def cosine_alpha_bar(T: int, s: float = 0.008, max_beta: float = 0.999) -> torch.Tensor:
    """alpha_bar_t for t = 1..T (index 0 is t=1), from the squared-cosine schedule with betas clipped at max_beta."""
    f = lambda t: math.cos((t / T + s) / (1 + s) * math.pi / 2) ** 2  # noqa: E731
    betas = torch.tensor([min(1 - f(t + 1) / f(t), max_beta) for t in range(T)], dtype=torch.float64)
    return torch.cumprod(1 - betas, 0)


class NoiseSchedule:
    """Forward process q(x_t | x_0) and the reverse-step samplers used at inference."""

    def __init__(self, num_steps: int = 100):
        self.T = num_steps
        self.alpha_bar = cosine_alpha_bar(num_steps).float()  # (T,), alpha_bar[t-1] for t in 1..T
        ab_prev = torch.cat([torch.ones(1), self.alpha_bar[:-1]])
        self.betas = 1 - self.alpha_bar / ab_prev

    def add_noise(self, x0: torch.Tensor, noise: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        """x_t = sqrt(ab_t) x_0 + sqrt(1 - ab_t) eps, t in 1..T (long, shape (B,))."""
        ab = self.alpha_bar[t - 1].view(-1, *([1] * (x0.dim() - 1)))
        return ab.sqrt() * x0 + (1 - ab).sqrt() * noise

    def predict_x0(self, xt: torch.Tensor, eps: torch.Tensor, t: torch.Tensor) -> torch.Tensor:
        ab = self.alpha_bar[t - 1].view(-1, *([1] * (xt.dim() - 1)))
        return (xt - (1 - ab).sqrt() * eps) / ab.sqrt()

    def ddim_timesteps(self, steps: int) -> list[int]:
        """Evenly spaced timesteps T..1 (always starting at T, the pure-noise end)."""
        steps = max(1, min(steps, self.T))
        return sorted({round(self.T - i * (self.T - 1) / max(steps - 1, 1)) for i in range(steps)}, reverse=True)

    @torch.no_grad()
    def sample(self, eps_fn: Callable[[torch.Tensor, torch.Tensor], torch.Tensor], shape: tuple[int, ...],
               steps: int | None = None, eta: float = 0.0, generator: torch.Generator | None = None,
               guidance: Callable[[torch.Tensor, torch.Tensor], torch.Tensor] | None = None,
               clip_x0: float | None = None) -> torch.Tensor:
        """DDIM (eta=0, deterministic) or ancestral DDPM-like (eta=1) sampling over `steps` timesteps.

        `eps_fn(x_t, t)` predicts noise; `guidance(x0_hat, t)` optionally returns a correction added to x0_hat
        (physics-guided sampling: minus a step along the gradient of the physics energy).
        """
        device = generator.device if generator is not None else None
        x = torch.randn(shape, generator=generator, device=device)
        ts = self.ddim_timesteps(steps or self.T)
        for i, t in enumerate(ts):
            tt = torch.full((shape[0],), t, dtype=torch.long, device=device)
            eps = eps_fn(x, tt)
            ab = self.alpha_bar[t - 1]
            x0 = (x - (1 - ab).sqrt() * eps) / ab.sqrt()
            if clip_x0 is not None:
                x0 = x0.clamp(-clip_x0, clip_x0)
            if guidance is not None:
                with torch.enable_grad():
                    x0 = x0 + guidance(x0, tt)
                eps = (x - ab.sqrt() * x0) / (1 - ab).sqrt()
            if i == len(ts) - 1:
                return x0
            ab_prev = self.alpha_bar[ts[i + 1] - 1]
            sigma = eta * ((1 - ab_prev) / (1 - ab) * (1 - ab / ab_prev)).sqrt()
            noise = torch.randn(shape, generator=generator, device=device) if eta > 0 else 0.0
            x = ab_prev.sqrt() * x0 + (1 - ab_prev - sigma ** 2).clamp(min=0).sqrt() * eps + sigma * noise
        return x
