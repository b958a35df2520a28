"""Morphology encoder (paper Sec. 3.3): joint-morphology tokens through Graphormer self-attention whose logits are
biased by the hand's kinematic tree (spatial distance, parent, child) and by the active-joint mask."""

from __future__ import annotations

import torch
from torch import nn

from ..morphology.canonical import FEATURE_DIM, NUM_SLOTS

MAX_DISTANCE = 12  # tree distances above this share one embedding (the Shadow hand's largest is 10)


class GraphBias(nn.Module):
    """b_graph(i, j) + b_mask(delta_i, delta_j): one learned scalar per head for each matrix entry value."""

    def __init__(self, heads: int):
        super().__init__()
        self.spatial = nn.Embedding(MAX_DISTANCE + 2, heads)  # index 0: unreachable / inactive pair
        self.parent = nn.Embedding(2, heads)
        self.child = nn.Embedding(2, heads)
        self.mask = nn.Embedding(4, heads)  # (delta_i, delta_j) in {00, 01, 10, 11}

    def forward(self, spatial: torch.Tensor, parent: torch.Tensor, child: torch.Tensor,
                mask: torch.Tensor) -> torch.Tensor:
        """(B, 24, 24) matrices and (B, 24) mask -> additive attention bias (B, heads, 24, 24)."""
        dist = (spatial + 1).clamp(0, MAX_DISTANCE + 1)  # -1 (unreachable) -> 0
        m = mask.long()
        pair = 2 * m[:, :, None] + m[:, None, :]
        bias = self.spatial(dist) + self.parent(parent) + self.child(child) + self.mask(pair)
        return bias.permute(0, 3, 1, 2)


class BiasedSelfAttention(nn.Module):
    def __init__(self, dim: int, heads: int, dropout: float = 0.0):
        super().__init__()
        self.heads = heads
        self.qkv = nn.Linear(dim, 3 * dim)
        self.proj = nn.Linear(dim, dim)
        self.dropout = dropout

    def forward(self, x: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
        B, N, D = x.shape
        q, k, v = self.qkv(x).view(B, N, 3, self.heads, D // self.heads).permute(2, 0, 3, 1, 4)
        out = nn.functional.scaled_dot_product_attention(q, k, v, attn_mask=bias,
                                                         dropout_p=self.dropout if self.training else 0.0)
        return self.proj(out.transpose(1, 2).reshape(B, N, D))


class GraphormerLayer(nn.Module):
    def __init__(self, dim: int, heads: int, dropout: float = 0.0):
        super().__init__()
        self.ln1, self.ln2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.attn = BiasedSelfAttention(dim, heads, dropout)
        self.mlp = nn.Sequential(nn.Linear(dim, 4 * dim), nn.GELU(), nn.Linear(4 * dim, dim))

    def forward(self, x: torch.Tensor, bias: torch.Tensor) -> torch.Tensor:
        x = x + self.attn(self.ln1(x), bias)
        return x + self.mlp(self.ln2(x))


class MorphologyEncoder(nn.Module):
    """J (B, 24, 11) + graph -> morph representations M (B, 24, D). Inactive slots keep zero features, and
    the mask bias lets the network learn to ignore them; they are zeroed at the output too."""

    def __init__(self, dim: int = 128, heads: int = 4, layers: int = 4, dropout: float = 0.0,
                 feature_scale: torch.Tensor | None = None):
        super().__init__()
        self.embed = nn.Sequential(nn.Linear(FEATURE_DIM, dim), nn.GELU(), nn.Linear(dim, dim))
        self.slot = nn.Parameter(torch.zeros(NUM_SLOTS, dim))  # which canonical slot a token is
        nn.init.normal_(self.slot, std=0.02)
        self.bias = GraphBias(heads)
        self.layers = nn.ModuleList(GraphormerLayer(dim, heads, dropout) for _ in range(layers))
        self.ln = nn.LayerNorm(dim)
        # features mix metres (~0.01-0.1) and radians (~1); a fixed per-feature scale keeps them comparable
        scale = feature_scale if feature_scale is not None else torch.tensor(
            [20.0, 20.0, 20.0, 1.0, 1.0, 20.0, 20.0, 20.0, 1.0, 1.0, 1.0])
        self.register_buffer('feature_scale', scale.float())

    def forward(self, features: torch.Tensor, spatial: torch.Tensor, parent: torch.Tensor, child: torch.Tensor,
                mask: torch.Tensor) -> torch.Tensor:
        m = mask.float()[..., None]
        x = (self.embed(features * self.feature_scale) + self.slot) * m
        bias = self.bias(spatial, parent, child, mask)
        for layer in self.layers:
            x = layer(x, bias)
        return self.ln(x) * m
