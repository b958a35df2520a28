"""Object encoder (paper Sec. 3.4): a small Point Transformer (Zhao et al. 2021) in pure torch, CPU friendly.

Vector self-attention over k nearest neighbours at three resolutions (N -> N/4 -> N/16 points), with farthest point
sampling + kNN max-pool transitions. Output: N_p group tokens with their centres and normals.

Two choices differ from the original, both measured (docs/model.md):
- Rotation invariance. Every geometric input is a point-pair feature (distances and angles between points and
  their normals), so the tokens do not change when the cloud rotates, while their centres and normals rotate with
  it. Encoding an object once and rotating the centres and normals into each grasp's frame is then exactly the
  paper's canonical frame (the cloud rotated by R^-1 per grasp), at the cost of one encoding per object.
- Unit-scale inputs. Distances are divided by a scale per resolution (about the neighbourhood radius there), so
  millimetre offsets and unit normals reach the network at comparable size.
"""

from __future__ import annotations

from dataclasses import dataclass

import torch
from torch import nn

OBJECT_SCALE = 0.05  # m: distances from the centroid (objects are 4-12 cm across)
LOCAL_SCALES = (0.006, 0.012, 0.025)  # m: kNN neighbourhood radius at 1024, 256 and 64 points of a ~8 cm object


@torch.no_grad()
def farthest_point_sample(xyz: torch.Tensor, m: int) -> torch.Tensor:
    """(B, N, 3) -> (B, m) indices; deterministic start at the point farthest from the centroid (so the choice
    is rotation invariant)."""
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


PAIR_DIM = 5


def pair_features(p: torch.Tensor, n: torch.Tensor, q: torch.Tensor, m: torch.Tensor,
                  scale: float) -> torch.Tensor:
    """Rotation-invariant features of point pairs (p, n) -> (q, m), shapes (..., 3) broadcast:
    |d|, n.d, m.d (scaled by `scale`), n.m, and the radial component of d (p's direction from the centroid)."""
    d = q - p
    radial = nn.functional.normalize(p, dim=-1)
    return torch.stack([d.norm(dim=-1) / scale, (n * d).sum(-1) / scale, (m * d).sum(-1) / scale,
                        (n * m).sum(-1), (radial * d).sum(-1) / scale], -1)


class PointTransformerLayer(nn.Module):
    """y_i = sum_j softmax_j(gamma(q_i - k_j + delta_ij)) * (v_j + delta_ij), delta_ij = MLP(ppf(i, j))."""

    def __init__(self, dim: int, scale: float):
        super().__init__()
        self.scale = scale
        self.qkv = nn.Linear(dim, 3 * dim)
        self.pos = nn.Sequential(nn.Linear(PAIR_DIM, dim), nn.ReLU(), nn.Linear(dim, dim))
        self.gamma = nn.Sequential(nn.Linear(dim, dim), nn.ReLU(), nn.Linear(dim, dim))

    def forward(self, x: torch.Tensor, xyz: torch.Tensor, nrm: torch.Tensor, nbr: torch.Tensor) -> torch.Tensor:
        q, k, v = self.qkv(x).chunk(3, dim=-1)
        delta = self.pos(pair_features(xyz[:, :, None], nrm[:, :, None], gather(xyz, nbr), gather(nrm, nbr),
                                       self.scale))  # (B, N, k, C)
        w = self.gamma(q[:, :, None] - gather(k, nbr) + delta).softmax(dim=2)
        return (w * (gather(v, nbr) + delta)).sum(2)


class PointTransformerBlock(nn.Module):
    def __init__(self, dim: int, scale: float):
        super().__init__()
        self.ln1, self.ln2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.attn = PointTransformerLayer(dim, scale)
        self.mlp = nn.Sequential(nn.Linear(dim, 2 * dim), nn.GELU(), nn.Linear(2 * dim, dim))

    def forward(self, x, xyz, nrm, nbr):
        x = x + self.attn(self.ln1(x), xyz, nrm, nbr)
        return x + self.mlp(self.ln2(x))


class TransitionDown(nn.Module):
    """FPS to m centres; each max-pools an MLP of (point-pair feature to the centre, feature) over its k nearest
    input points."""

    def __init__(self, c_in: int, c_out: int, scale: float):
        super().__init__()
        self.scale = scale
        self.mlp = nn.Sequential(nn.Linear(c_in + PAIR_DIM, c_out), nn.LayerNorm(c_out), nn.ReLU(),
                                 nn.Linear(c_out, c_out))

    def forward(self, x, xyz, nrm, centres_idx, group_idx):
        c_xyz, c_nrm = gather(xyz, centres_idx), gather(nrm, centres_idx)
        ppf = pair_features(c_xyz[:, :, None], c_nrm[:, :, None], gather(xyz, group_idx), gather(nrm, group_idx),
                            self.scale)
        return self.mlp(torch.cat([ppf, gather(x, group_idx)], -1)).max(2).values, c_xyz, c_nrm


@dataclass
class PointIndices:
    """FPS/kNN indices of one cloud batch: geometry only (rotation invariant), computed once per cloud."""

    nbr: list[torch.Tensor]
    centres: list[torch.Tensor]
    groups: list[torch.Tensor]

    @staticmethod
    def cat(parts: list[PointIndices]) -> PointIndices:
        def stacked(field: str) -> list[torch.Tensor]:
            return [torch.cat(level) for level in zip(*(getattr(p, field) for p in parts))]
        return PointIndices(stacked('nbr'), stacked('centres'), stacked('groups'))


class PointTransformerEncoder(nn.Module):
    """(B, N, 3) centred points + (B, N, 3) outward unit normals -> rotation-invariant tokens (B, N/16, D) and the
    tokens' centres and normals (B, N/16, 3), which rotate with the cloud."""

    def __init__(self, dim: int = 128, widths: tuple[int, int] = (32, 64), k: int = 16, ratio: int = 4,
                 stages: int = 3):
        super().__init__()
        chans = [*widths, dim][:stages]
        self.k, self.ratio = k, ratio
        self.stem = nn.Sequential(nn.Linear(2, chans[0]), nn.GELU(), nn.Linear(chans[0], chans[0]))
        self.blocks = nn.ModuleList(PointTransformerBlock(c, s) for c, s in zip(chans, LOCAL_SCALES))
        self.down = nn.ModuleList(TransitionDown(chans[i], chans[i + 1], LOCAL_SCALES[i + 1])
                                  for i in range(len(chans) - 1))
        self.centre_embed = nn.Sequential(nn.Linear(2, dim), nn.GELU(), nn.Linear(dim, dim))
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

    @staticmethod
    def _radial(xyz: torch.Tensor, nrm: torch.Tensor) -> torch.Tensor:
        """Per point: distance from the centroid (in OBJECT_SCALE units) and the cosine of normal vs radius."""
        r = xyz.norm(dim=-1, keepdim=True)
        return torch.cat([r / OBJECT_SCALE, (nrm * xyz).sum(-1, keepdim=True) / r.clamp(min=1e-6)], -1)

    def forward(self, xyz: torch.Tensor, normals: torch.Tensor,
                idx: PointIndices | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        idx = idx or self.indices(xyz)
        nrm = normals
        x = self.stem(self._radial(xyz, nrm))
        x = self.blocks[0](x, xyz, nrm, idx.nbr[0])
        for i, down in enumerate(self.down):
            x, xyz, nrm = down(x, xyz, nrm, idx.centres[i], idx.groups[i])
            x = self.blocks[i + 1](x, xyz, nrm, idx.nbr[i + 1])
        return self.ln(x + self.centre_embed(self._radial(xyz, nrm))), xyz, nrm
