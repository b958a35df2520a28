"""Differentiable batched forward kinematics (pytorch-kinematics) in the hand's own joint order."""

from __future__ import annotations

import pytorch_kinematics as pk
import torch

from .tree import HandTree


class HandKinematics:
    """FK from the hand's actuated joint vector (URDF order, mimic joints included) to every link's pose.

    pytorch-kinematics orders joints by walking the tree and treats mimic joints as free; this class hides both.
    """

    def __init__(self, xml: str, tree: HandTree, dtype: torch.dtype = torch.float32):
        self.chain = pk.build_chain_from_urdf(xml).to(dtype=dtype)
        self.dtype = dtype
        self.joint_names = tree.joint_names
        pk_names = self.chain.get_joint_parameter_names()
        missing = set(pk_names) - set(self.joint_names)
        if missing:
            raise ValueError(f'pytorch-kinematics sees joints the URDF tree does not: {sorted(missing)}')
        self._perm = torch.tensor([self.joint_names.index(n) for n in pk_names], dtype=torch.long)
        self.link_names = [ln.name for ln in tree.model.robot.links]
        self._frame_idx = torch.tensor([self.chain.frame_to_idx[n] for n in self.link_names], dtype=torch.long)

    def link_index(self, name: str) -> int:
        return self.link_names.index(name)

    def forward(self, q: torch.Tensor, position: torch.Tensor | None = None,
                rotation: torch.Tensor | None = None) -> torch.Tensor:
        """Link poses (B, L, 4, 4) for joints q (B, J); optional wrist pose (B,3), (B,3,3) of the root link."""
        q = q.to(self.dtype)
        frames = self.chain.forward_kinematics_tensor(q[:, self._perm])  # (F, B, 4, 4)
        T = frames[self._frame_idx].transpose(0, 1)  # (B, L, 4, 4)
        if position is None and rotation is None:
            return T
        B = q.shape[0]
        W = torch.eye(4, dtype=self.dtype).expand(B, 4, 4).clone()
        if rotation is not None:
            W[:, :3, :3] = rotation.to(self.dtype)
        if position is not None:
            W[:, :3, 3] = position.to(self.dtype)
        return W[:, None] @ T
