"""UniMorphGrasp: morphology encoder + object encoder + contact encoder + denoiser + noise schedule; it predicts,
model/sampling.py samples with it.

Every grasp lives in its own canonical frame (model/pose.py): the object is encoded once, rotation invariantly
(model/point_transformer.py), and its tokens' centres and normals are rotated into each grasp's frame, which is the
paper's "rotate the cloud by R^-1" at the cost of one encoding per object.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass

import torch
from torch import nn

from .contact import ContactEncoder
from .denoiser import Condition, Denoiser
from .graphormer import MorphologyEncoder
from .point_transformer import OBJECT_SCALE, PointIndices, PointTransformerEncoder
from .scheduler import NoiseSchedule


def _directions() -> torch.Tensor:
    """The 26 unit directions of a 3 x 3 x 3 grid around its centre (faces, edges, corners)."""
    g = torch.stack(torch.meshgrid(*[torch.tensor([-1.0, 0.0, 1.0])] * 3, indexing='ij'), -1).reshape(-1, 3)
    g = g[g.abs().sum(-1) > 0]
    return g / g.norm(dim=-1, keepdim=True)


SUPPORT_DIRECTIONS = _directions()


def support(points: torch.Tensor) -> torch.Tensor:
    """Support function of centred clouds (B, N, 3) along SUPPORT_DIRECTIONS: (B, 26) how far the object reaches
    in each direction of the wrist frame. How far the palm must stay from the centroid is a fixed read-out of
    these for a given hand; the point tokens hold the same facts, but as a max over attention, which the
    denoiser did not learn to take in hundreds of steps (docs/model.md)."""
    return (points @ SUPPORT_DIRECTIONS.to(points).T).amax(1)


MODEL_VERSION = 2  # 1: rot6d in the object frame, no contact tokens (incompatible weights)
INPUT_NORMALS = 'visibility'  # how the input clouds' normals are oriented (clouds.normals), training and inference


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
    prediction: str = 'v'  # what the denoiser outputs: 'eps', 'x0' or 'v' (model/scheduler.py)
    contact: bool = True  # contact tokens from FK of the noisy pose (model/contact.py); False = ablation
    hand_points: int = 128  # hand surface points per sample for the contact tokens and physics losses
    support: bool = True  # the object's extent along 26 wrist-frame directions conditions every block
    version: int = MODEL_VERSION


@dataclass
class MorphologyBatch:
    """Graph tensors of the morphology encoder, batched (B, ...)."""

    features: torch.Tensor
    spatial: torch.Tensor
    parent: torch.Tensor
    child: torch.Tensor
    mask: torch.Tensor

    FIELDS = ('features', 'spatial', 'parent', 'child', 'mask')

    @classmethod
    def from_graph(cls, graph) -> MorphologyBatch:
        t = lambda a, dt: torch.as_tensor(a, dtype=dt)[None]  # noqa: E731
        return cls(t(graph.features, torch.float32), t(graph.spatial, torch.long), t(graph.parent, torch.long),
                   t(graph.child, torch.long), t(graph.mask, torch.bool))

    @classmethod
    def cat(cls, parts: list[MorphologyBatch]) -> MorphologyBatch:
        return cls(*(torch.cat([getattr(p, f) for p in parts]) for f in cls.FIELDS))

    def map(self, fn) -> MorphologyBatch:
        return MorphologyBatch(*(fn(getattr(self, f)) for f in self.FIELDS))

    @property
    def lower(self) -> torch.Tensor:
        return self.features[..., 3]

    @property
    def upper(self) -> torch.Tensor:
        return self.features[..., 4]


@dataclass
class ObjectTokens:
    """Rotation-invariant point tokens of O objects (O, Np, D) with their centres and normals (O, Np, 3)."""

    features: torch.Tensor
    centres: torch.Tensor
    normals: torch.Tensor


class UniMorphGrasp(nn.Module):
    def __init__(self, config: ModelConfig | None = None):
        super().__init__()
        self.config = config = config or ModelConfig()
        self.morph_encoder = MorphologyEncoder(config.dim, config.heads, config.morph_layers, config.dropout)
        self.point_encoder = PointTransformerEncoder(config.dim, k=config.point_k)
        self.point_pose = nn.Sequential(nn.Linear(6, config.dim), nn.GELU(), nn.Linear(config.dim, config.dim))
        self.contact_encoder = ContactEncoder(config.dim)
        if config.support:
            self.support_embed = nn.Sequential(nn.Linear(len(SUPPORT_DIRECTIONS), config.dim), nn.GELU(),
                                               nn.Linear(config.dim, config.dim))
        self.denoiser = Denoiser(config.dim, config.heads, config.denoiser_blocks, config.dropout)
        self.schedule = NoiseSchedule(config.diffusion_steps, config.prediction)

    # -- conditioning, once per hand / object / sample ----------------------------------------------------------
    def encode_hands(self, morph: MorphologyBatch) -> torch.Tensor:
        """(H, 24, D) morphology representations M of H distinct hands."""
        return self.morph_encoder(morph.features, morph.spatial, morph.parent, morph.child, morph.mask)

    def encode_objects(self, points: torch.Tensor, normals: torch.Tensor,
                       idx: PointIndices | None = None) -> ObjectTokens:
        """Centred clouds (O, N, 3) with outward unit normals -> their point tokens."""
        return ObjectTokens(*self.point_encoder(points, normals, idx))

    def condition(self, M: torch.Tensor, hand_mask: torch.Tensor, objects: ObjectTokens, hand_of: torch.Tensor,
                  object_of: torch.Tensor, rotation: torch.Tensor, canonical_points: torch.Tensor) -> Condition:
        """Per-sample condition: hand `hand_of[b]` (rows of M), object `object_of[b]`, grasp rotation R (B, 3, 3),
        and that object's centred cloud in the canonical frame (B, N, 3). The point tokens' centres and normals
        are expressed in the canonical frame, R^T (c - centroid)."""
        c = objects.centres[object_of] @ rotation
        n = objects.normals[object_of] @ rotation
        tokens = objects.features[object_of] + self.point_pose(torch.cat([c / OBJECT_SCALE, n], -1))
        cond = self.denoiser.condition(M[hand_of], hand_mask[hand_of], tokens)
        if self.config.support:
            cond.shape = self.support_embed(support(canonical_points) / OBJECT_SCALE)
        return cond

    def forward(self, x_t: torch.Tensor, t: torch.Tensor, cond: Condition, contact_feats: torch.Tensor,
                contact_slots: torch.Tensor) -> torch.Tensor:
        if self.config.contact:
            contact = self.contact_encoder(contact_feats, contact_slots)
        else:
            contact = torch.zeros_like(cond.morph)
        return self.denoiser(x_t, t, cond, contact)

    def config_dict(self) -> dict:
        return asdict(self.config)
