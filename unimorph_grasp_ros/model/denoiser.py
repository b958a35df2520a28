"""Morphology-aware denoiser (paper Sec. 3.4): one hand token refined by 8 blocks of
[residual block + timestep embedding, cross-attention to morphology tokens, cross-attention to point tokens, FFN].

The morphology tokens carry each slot's contact token too (model/contact.py), so they change at every denoising
step: they are attended without projecting them to keys and values (CrossAttention.attend); the point tokens
depend on the grasp's rotation only, so their keys/values are computed once per sample.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from ..morphology.canonical import NUM_SLOTS
from .pose import X_DIM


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
    """softmax(q_h K^T / sqrt(d)) V with K, V from condition tokens (B, N, D)."""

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

    def attend(self, h: torch.Tensor, tokens: torch.Tensor, key_mask: torch.Tensor | None = None) -> torch.Tensor:
        """The same attention as forward(h, keys_values(tokens)), without projecting the tokens: with one query,
        q_h . (W_k x + b_k) = (W_k,h^T q_h) . x + q_h . b_k (the last term is the same for every key and cancels in
        the softmax), and sum_j a_j (W_v x_j + b_v) = W_v (sum_j a_j x_j) + b_v. Per sample that is O(N D) instead of
        the O(N D^2) of projecting N tokens, which for the morphology tokens (new contact tokens at every denoising
        step) was most of the denoiser's arithmetic (docs/model.md "Speed")."""
        B, D = h.shape
        H, d = self.heads, D // self.heads
        q = self.q(self.ln(h)).view(B, H, d) * d ** -0.5
        w_k, w_v = self.kv.weight[:D].view(H, d, D), self.kv.weight[D:].view(H, d, D)
        logits = torch.einsum('bhD,bnD->bhn', torch.einsum('bhd,hdD->bhD', q, w_k), tokens)
        if key_mask is not None:
            logits = logits.masked_fill(~key_mask[:, None, :], float('-inf'))
        mixed = torch.einsum('bhn,bnD->bhD', logits.softmax(-1), tokens)
        out = torch.einsum('bhD,hdD->bhd', mixed, w_v) + self.kv.bias[D:].view(H, d)
        return h + self.proj(out.reshape(B, D))

    def forward(self, h: torch.Tensor, kv: tuple[torch.Tensor, torch.Tensor],
                key_mask: torch.Tensor | None = None) -> torch.Tensor:
        B, D = h.shape
        k, v = kv
        q = self.q(self.ln(h)).view(B, self.heads, 1, D // self.heads)
        bias = None
        if key_mask is not None:
            bias = torch.zeros(key_mask.shape, dtype=q.dtype, device=q.device).masked_fill(~key_mask, float('-inf'))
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

    def forward(self, h, temb, hand_tokens, hand_mask, point_kv):
        h = self.res(h, temb)
        h = self.morph_attn.attend(h, hand_tokens, hand_mask)
        h = self.point_attn(h, point_kv)
        return h + self.ffn(self.ln(h))


class Condition:
    """What one batch of samples is conditioned on: per-sample morphology tokens M with the palm token (B, 25, D)
    and their mask (B, 25), and per-block keys/values of the point tokens in each sample's canonical frame."""

    def __init__(self, morph: torch.Tensor, mask: torch.Tensor, point_kv: list, shape: torch.Tensor | None = None):
        self.morph, self.mask, self.point_kv = morph, mask, point_kv
        self.shape = shape  # (B, D) global object-shape embedding, added to the timestep embedding

    def index(self, idx: torch.Tensor) -> Condition:
        return Condition(self.morph[idx], self.mask[idx], [(k[idx], v[idx]) for k, v in self.point_kv],
                         None if self.shape is None else self.shape[idx])


class Denoiser(nn.Module):
    """f_phi(H_t, mask, t | M + contact, P): the network output for the canonical pose (B, 27), read as noise, x0 or
    v by the schedule (model/scheduler.py)."""

    def __init__(self, dim: int = 128, heads: int = 4, blocks: int = 8, dropout: float = 0.0):
        super().__init__()
        self.dim = dim
        self.pose_in = nn.Linear(X_DIM, dim // 2)
        self.mask_in = nn.Linear(NUM_SLOTS, dim // 2)
        self.t_embed = nn.Sequential(nn.Linear(dim, dim), nn.SiLU(), nn.Linear(dim, dim))
        self.palm = nn.Parameter(torch.zeros(dim))
        nn.init.normal_(self.palm, std=0.02)
        self.blocks = nn.ModuleList(DenoiserBlock(dim, heads, dropout) for _ in range(blocks))
        self.out = nn.Sequential(nn.LayerNorm(dim), nn.Linear(dim, X_DIM))

    def condition(self, morph: torch.Tensor, mask: torch.Tensor, point_tokens: torch.Tensor) -> Condition:
        """`morph` (B, 24, D) and `mask` (B, 24) per sample; `point_tokens` (B, Np, D) already in each sample's
        canonical frame. Point keys/values are computed here once for all denoising steps."""
        B = morph.shape[0]
        palm = self.palm.expand(B, 1, -1)
        ones = torch.ones(B, 1, dtype=torch.bool, device=mask.device)
        return Condition(torch.cat([morph, palm], 1), torch.cat([mask.bool(), ones], 1),
                         [b.point_attn.keys_values(point_tokens) for b in self.blocks])

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: Condition, contact: torch.Tensor) -> torch.Tensor:
        """`contact` (B, 25, D): the contact tokens of x_t (ContactEncoder)."""
        h = torch.cat([self.pose_in(x_t), self.mask_in(cond.mask[:, :NUM_SLOTS].float())], dim=-1)
        temb = self.t_embed(timestep_embedding(t, self.dim))
        if cond.shape is not None:  # every residual block sees the object's extent, as it sees the timestep
            temb = temb + cond.shape
        tokens = cond.morph + contact
        for blk, pkv in zip(self.blocks, cond.point_kv):
            h = blk(h, temb, tokens, cond.mask, pkv)
        return self.out(h)
