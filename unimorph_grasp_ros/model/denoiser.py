"""Morphology-aware denoiser (paper Sec. 3.4): one hand token refined by 8 blocks of
[residual block + timestep embedding, cross-attention to morphology tokens, cross-attention to point tokens, FFN]."""

from __future__ import annotations

import math

import torch
from torch import nn

from ..morphology.canonical import NUM_SLOTS, POSE_DIM


def timestep_embedding(t: torch.Tensor, dim: int, max_period: float = 10000.0) -> torch.Tensor:
    """Sinusoidal embedding of integer timesteps (B,) -> (B, dim)."""
    half = dim // 2
    freqs = torch.exp(-math.log(max_period) * torch.arange(half, dtype=torch.float32, device=t.device) / half)
    args = t.float()[:, None] * freqs[None]
    return torch.cat([torch.cos(args), torch.sin(args)], dim=-1)


class ResBlock(nn.Module):
    """h + f(h, t): the UNet-style residual block (1x1 convolutions on a single token are linear layers)."""

    def __init__(self, dim: int, groups: int = 8, dropout: float = 0.0):
        super().__init__()
        self.in_layers = nn.Sequential(nn.GroupNorm(groups, dim), nn.SiLU(), nn.Linear(dim, dim))
        self.t_proj = nn.Sequential(nn.SiLU(), nn.Linear(dim, dim))
        self.out_layers = nn.Sequential(nn.GroupNorm(groups, dim), nn.SiLU(), nn.Dropout(dropout), nn.Linear(dim, dim))
        nn.init.zeros_(self.out_layers[-1].weight)
        nn.init.zeros_(self.out_layers[-1].bias)

    def forward(self, h: torch.Tensor, temb: torch.Tensor) -> torch.Tensor:
        return h + self.out_layers(self.in_layers(h) + self.t_proj(temb))


class CrossAttention(nn.Module):
    """softmax(q_h K^T / sqrt(d)) V with K, V from condition tokens; K/V are computable once per condition."""

    def __init__(self, dim: int, heads: int):
        super().__init__()
        self.heads = heads
        self.ln = nn.LayerNorm(dim)
        self.q = nn.Linear(dim, dim)
        self.kv = nn.Linear(dim, 2 * dim)
        self.proj = nn.Linear(dim, dim)

    def keys_values(self, tokens: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        B, N, D = tokens.shape
        k, v = self.kv(tokens).view(B, N, 2, self.heads, D // self.heads).permute(2, 0, 3, 1, 4)
        return k, v

    def forward(self, h: torch.Tensor, kv: tuple[torch.Tensor, torch.Tensor],
                key_mask: torch.Tensor | None = None) -> torch.Tensor:
        B, D = h.shape
        k, v = kv
        if k.shape[0] != B:  # one condition shared by all samples
            k, v = k.expand(B, -1, -1, -1), v.expand(B, -1, -1, -1)
        q = self.q(self.ln(h)).view(B, self.heads, 1, D // self.heads)
        bias = None
        if key_mask is not None:
            km = key_mask if key_mask.shape[0] == B else key_mask.expand(B, -1)
            bias = torch.zeros(km.shape, dtype=q.dtype, device=q.device).masked_fill(~km, float('-inf'))
            bias = bias[:, None, None, :]
        out = nn.functional.scaled_dot_product_attention(q, k, v, attn_mask=bias)
        return h + self.proj(out.reshape(B, D))


class DenoiserBlock(nn.Module):
    def __init__(self, dim: int, heads: int, dropout: float = 0.0):
        super().__init__()
        self.res = ResBlock(dim, dropout=dropout)
        self.morph_attn = CrossAttention(dim, heads)
        self.point_attn = CrossAttention(dim, heads)
        self.ln = nn.LayerNorm(dim)
        self.ffn = nn.Sequential(nn.Linear(dim, 4 * dim), nn.GELU(), nn.Linear(4 * dim, dim))

    def forward(self, h, temb, morph_kv, morph_mask, point_kv):
        h = self.res(h, temb)
        h = self.morph_attn(h, morph_kv, morph_mask)
        h = self.point_attn(h, point_kv)
        return h + self.ffn(self.ln(h))


class Condition:
    """Per-block cross-attention keys/values of one (hand, object) pair, computed once for all samples."""

    def __init__(self, morph_kv: list, point_kv: list, mask: torch.Tensor):
        self.morph_kv, self.point_kv, self.mask = morph_kv, point_kv, mask


class Denoiser(nn.Module):
    """eps_phi(H_t, mask, t | M, P): predicts the noise on the canonical pose (B, 33)."""

    def __init__(self, dim: int = 128, heads: int = 4, blocks: int = 8, dropout: float = 0.0):
        super().__init__()
        self.dim = dim
        self.pose_in = nn.Linear(POSE_DIM, dim // 2)
        self.mask_in = nn.Linear(NUM_SLOTS, dim // 2)
        self.t_embed = nn.Sequential(nn.Linear(dim, dim), nn.SiLU(), nn.Linear(dim, dim))
        self.blocks = nn.ModuleList(DenoiserBlock(dim, heads, dropout) for _ in range(blocks))
        self.out = nn.Sequential(nn.LayerNorm(dim), nn.Linear(dim, POSE_DIM))

    def condition(self, morph: torch.Tensor, mask: torch.Tensor, points: torch.Tensor,
                  point_group: torch.Tensor | None = None) -> Condition:
        """K/V per block. `point_group` (B,) maps each sample to its object's row in `points` (O, Np, D), so
        that objects shared by several grasps are projected once."""
        pkv = [b.point_attn.keys_values(points) for b in self.blocks]
        if point_group is not None:
            pkv = [(k[point_group], v[point_group]) for k, v in pkv]
        return Condition([b.morph_attn.keys_values(morph) for b in self.blocks], pkv, mask.bool())

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: Condition) -> torch.Tensor:
        B = x_t.shape[0]
        mask = cond.mask if cond.mask.shape[0] == B else cond.mask.expand(B, -1)
        h = torch.cat([self.pose_in(x_t), self.mask_in(mask.float())], dim=-1)
        temb = self.t_embed(timestep_embedding(t, self.dim))
        for blk, mkv, pkv in zip(self.blocks, cond.morph_kv, cond.point_kv):
            h = blk(h, temb, mkv, mask, pkv)
        return self.out(h)
