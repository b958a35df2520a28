"""Object encoder (paper Sec. 3.4): a small Point Transformer (Zhao et al. 2021) in pure torch, CPU friendly.

Vector self-attention over k nearest neighbours at three resolutions (N -> N/4 -> N/16 points), with farthest point
sampling + kNN max-pool transitions. Output: N_p group tokens with their centres, the keys/values of the denoiser's
object cross-attention.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn


@torch.no_grad()
def farthest_point_sample(xyz: torch.Tensor, m: int) -> torch.Tensor:
    """(B, N, 3) -> (B, m) indices; deterministic start at the point farthest from the centroid."""
    B, N, _ = xyz.shape
    m = min(m, N)
    idx = torch.zeros(B, m, dtype=torch.long, device=xyz.device)
    dist = torch.full((B, N), float('inf'), device=xyz.device)
    far = (xyz - xyz.mean(1, keepdim=True)).norm(dim=-1).argmax(-1)
    ar = torch.arange(B, device=xyz.device)
    for i in range(m):
        idx[:, i] = far
        d = (xyz - xyz[ar, far][:, None]).square().sum(-1)
        dist = torch.minimum(dist, d)
        far = dist.argmax(-1)
    return idx


@torch.no_grad()
def knn(query: torch.Tensor, ref: torch.Tensor, k: int) -> torch.Tensor:
    """(B, M, 3), (B, N, 3) -> (B, M, k) indices of the k nearest ref points."""
    return torch.cdist(query, ref).topk(min(k, ref.shape[1]), dim=-1, largest=False).indices


def gather(x: torch.Tensor, idx: torch.Tensor) -> torch.Tensor:
    """x (B, N, C), idx (B, M, ...) -> (B, M, ..., C)."""
    B = x.shape[0]
    flat = idx.reshape(B, -1)
    out = torch.gather(x, 1, flat[..., None].expand(-1, -1, x.shape[-1]))
    return out.reshape(*idx.shape, x.shape[-1])


class PointTransformerLayer(nn.Module):
    """y_i = sum_j softmax_j(gamma(q_i - k_j + delta_ij)) * (v_j + delta_ij), delta_ij = MLP(p_i - p_j)."""

    def __init__(self, dim: int):
        super().__init__()
        self.qkv = nn.Linear(dim, 3 * dim)
        self.pos = nn.Sequential(nn.Linear(3, dim), nn.ReLU(), nn.Linear(dim, dim))
        self.gamma = nn.Sequential(nn.Linear(dim, dim), nn.ReLU(), nn.Linear(dim, dim))

    def forward(self, x: torch.Tensor, xyz: torch.Tensor, nbr: torch.Tensor) -> torch.Tensor:
        q, k, v = self.qkv(x).chunk(3, dim=-1)
        delta = self.pos(xyz[:, :, None] - gather(xyz, nbr))  # (B, N, k, C)
        w = self.gamma(q[:, :, None] - gather(k, nbr) + delta).softmax(dim=2)
        return (w * (gather(v, nbr) + delta)).sum(2)


class PointTransformerBlock(nn.Module):
    def __init__(self, dim: int):
        super().__init__()
        self.ln1, self.ln2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.attn = PointTransformerLayer(dim)
        self.mlp = nn.Sequential(nn.Linear(dim, 2 * dim), nn.GELU(), nn.Linear(2 * dim, dim))

    def forward(self, x, xyz, nbr):
        x = x + self.attn(self.ln1(x), xyz, nbr)
        return x + self.mlp(self.ln2(x))


class TransitionDown(nn.Module):
    """FPS to m centres; each pools an MLP of (relative position, feature) over its k nearest input points."""

    def __init__(self, c_in: int, c_out: int):
        super().__init__()
        self.mlp = nn.Sequential(nn.Linear(c_in + 3, c_out), nn.LayerNorm(c_out), nn.ReLU(), nn.Linear(c_out, c_out))

    def forward(self, x, xyz, centres_idx, group_idx):
        centres = gather(xyz, centres_idx)
        rel = gather(xyz, group_idx) - centres[:, :, None]
        return self.mlp(torch.cat([rel, gather(x, group_idx)], -1)).max(2).values, centres


@dataclass
class PointIndices:
    """FPS/kNN indices of one cloud batch: geometry only, so they can be computed once per object and reused."""

    nbr: list[torch.Tensor]
    centres: list[torch.Tensor]
    groups: list[torch.Tensor]


class PointTransformerEncoder(nn.Module):
    """(B, N, 3) points [+ (B, N, 3) normals] -> tokens (B, N/16, D) and token centres (B, N/16, 3)."""

    def __init__(self, dim: int = 128, widths: tuple[int, int] = (32, 64), k: int = 16, ratio: int = 4,
                 stages: int = 3):
        super().__init__()
        chans = [*widths, dim][:stages]
        self.k, self.ratio = k, ratio
        self.stem = nn.Linear(6, chans[0])
        self.blocks = nn.ModuleList(PointTransformerBlock(c) for c in chans)
        self.down = nn.ModuleList(TransitionDown(chans[i], chans[i + 1]) for i in range(len(chans) - 1))
        self.centre_embed = nn.Sequential(nn.Linear(3, dim), nn.GELU(), nn.Linear(dim, dim))
        self.ln = nn.LayerNorm(dim)

    def indices(self, xyz: torch.Tensor) -> PointIndices:
        nbr, centres, groups = [knn(xyz, xyz, self.k)], [], []
        cur = xyz
        for _ in self.down:
            c_idx = farthest_point_sample(cur, max(cur.shape[1] // self.ratio, 1))
            c_xyz = gather(cur, c_idx)
            centres.append(c_idx)
            groups.append(knn(c_xyz, cur, self.k))
            nbr.append(knn(c_xyz, c_xyz, self.k))
            cur = c_xyz
        return PointIndices(nbr, centres, groups)

    def forward(self, xyz: torch.Tensor, normals: torch.Tensor | None = None,
                idx: PointIndices | None = None) -> tuple[torch.Tensor, torch.Tensor]:
        idx = idx or self.indices(xyz)
        n = normals if normals is not None else torch.zeros_like(xyz)
        x = self.stem(torch.cat([xyz, n], -1))
        x = self.blocks[0](x, xyz, idx.nbr[0])
        for i, down in enumerate(self.down):
            x, xyz = down(x, xyz, idx.centres[i], idx.groups[i])
            x = self.blocks[i + 1](x, xyz, idx.nbr[i + 1])
        return self.ln(x + self.centre_embed(xyz)), xyz
