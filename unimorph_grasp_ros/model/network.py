"""UniMorphGrasp: morphology encoder + object encoder + denoiser + noise schedule, with a sampler."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

from ..morphology.canonical import POSE_DIM
from .denoiser import Condition, Denoiser
from .graphormer import MorphologyEncoder
from .point_transformer import PointIndices, PointTransformerEncoder
from .pose import pose_mask
from .scheduler import NoiseSchedule


@dataclass
class ModelConfig:
    dim: int = 128
    heads: int = 4
    morph_layers: int = 4
    denoiser_blocks: int = 8
    point_k: int = 16
    num_points: int = 1024  # object cloud size the encoder sees (N/16 = 64 group tokens)
    diffusion_steps: int = 100
    dropout: float = 0.0


@dataclass
class MorphologyBatch:
    """Graph tensors of the morphology encoder, batched (B, ...)."""

    features: torch.Tensor
    spatial: torch.Tensor
    parent: torch.Tensor
    child: torch.Tensor
    mask: torch.Tensor

    @classmethod
    def from_graph(cls, graph) -> MorphologyBatch:
        t = lambda a, dt: torch.as_tensor(a, dtype=dt)[None]  # noqa: E731
        return cls(t(graph.features, torch.float32), t(graph.spatial, torch.long), t(graph.parent, torch.long),
                   t(graph.child, torch.long), t(graph.mask, torch.bool))

    def to(self, device) -> MorphologyBatch:
        return MorphologyBatch(*(getattr(self, f).to(device) for f in ('features', 'spatial', 'parent', 'child',
                                                                        'mask')))

    def index(self, idx) -> MorphologyBatch:
        return MorphologyBatch(*(getattr(self, f)[idx] for f in ('features', 'spatial', 'parent', 'child', 'mask')))


class UniMorphGrasp(nn.Module):
    def __init__(self, config: ModelConfig | None = None):
        super().__init__()
        self.config = config = config or ModelConfig()
        self.morph_encoder = MorphologyEncoder(config.dim, config.heads, config.morph_layers, config.dropout)
        self.point_encoder = PointTransformerEncoder(config.dim, k=config.point_k)
        self.denoiser = Denoiser(config.dim, config.heads, config.denoiser_blocks, config.dropout)
        self.schedule = NoiseSchedule(config.diffusion_steps)

    def condition(self, morph: MorphologyBatch, points: torch.Tensor, normals: torch.Tensor | None = None,
                  point_idx: PointIndices | None = None, point_group: torch.Tensor | None = None) -> Condition:
        """Encode hand and object once; the keys/values serve every denoising step and sample.
        `point_group` (B,) says which of the O clouds each of the B hands grasps (training batches)."""
        M = self.morph_encoder(morph.features, morph.spatial, morph.parent, morph.child, morph.mask)
        P, _ = self.point_encoder(points, normals, point_idx)
        return self.denoiser.condition(M, morph.mask, P, point_group)

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: Condition) -> torch.Tensor:
        return self.denoiser(x_t, t, cond)

    @torch.no_grad()
    def sample(self, morph: MorphologyBatch, points: torch.Tensor, normals: torch.Tensor | None, n: int,
               steps: int = 20, eta: float = 0.0, generator: torch.Generator | None = None,
               guidance=None) -> torch.Tensor:
        """n normalized poses x0 (n, 33) for one hand (batch 1) and one object cloud (1, N, 3)."""
        cond = self.condition(morph, points, normals)
        pm = pose_mask(morph.mask).float()

        def eps_fn(x, t):
            return self.denoiser(x * pm, t, cond) * pm
        x0 = self.schedule.sample(eps_fn, (n, POSE_DIM), steps=steps, eta=eta, generator=generator,
                                  guidance=guidance, clip_x0=3.0)
        return x0 * pm

    def config_dict(self) -> dict:
        return asdict(self.config)
