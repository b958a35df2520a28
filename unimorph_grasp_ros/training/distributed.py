"""Training on several processes with torch.distributed: joining the group a launcher describes (torchrun, or any
that sets RANK / WORLD_SIZE / LOCAL_RANK / MASTER_ADDR / MASTER_PORT), which rank does what, and the few collectives
the trainer needs besides DDP's gradient averaging.

gloo on the CPU, NCCL on CUDA. On one machine with several interfaces, `GLOO_SOCKET_IFNAME` (gloo) or
`NCCL_SOCKET_IFNAME` pick the one the group talks over (docs/scale.md).
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from typing import Any

import torch
import torch.distributed as dist


@dataclass(frozen=True)
class Ranks:
    """This process's place in the group; one process alone is rank 0 of 1."""

    rank: int = 0
    world: int = 1
    local_rank: int = 0

    @property
    def main(self) -> bool:
        """Rank 0 writes checkpoints, exports, history and probes; the others only train."""
        return self.rank == 0

    def device(self, device: str) -> str:
        """This rank's device: 'cuda' becomes cuda:LOCAL_RANK (one GPU per process); others are taken as given."""
        return f'cuda:{self.local_rank}' if device == 'cuda' and self.world > 1 else device


def launched() -> bool:
    """Started by a launcher for more than one process (WORLD_SIZE > 1)?"""
    return int(os.environ.get('WORLD_SIZE', '1')) > 1


def join(device: str = 'cpu') -> Ranks:
    """Join the process group from the launcher's environment (env://), unless one is joined already (Ray Train's
    TorchTrainer joins it before the training function runs). NCCL when training on CUDA, else gloo."""
    if not dist.is_initialized():
        cuda = device.startswith('cuda')
        if cuda:
            torch.cuda.set_device(int(os.environ.get('LOCAL_RANK', '0')))
        dist.init_process_group('nccl' if cuda else 'gloo')
    return current()


def current() -> Ranks:
    if not (dist.is_available() and dist.is_initialized()):
        return Ranks()
    return Ranks(dist.get_rank(), dist.get_world_size(), int(os.environ.get('LOCAL_RANK', '0')))


def leave() -> None:
    if dist.is_available() and dist.is_initialized():
        dist.destroy_process_group()


def mean(values: torch.Tensor) -> torch.Tensor:
    """The element-wise mean over ranks (the logged losses: each rank's mean over its own batch)."""
    if not dist.is_initialized():
        return values
    out = values.detach().clone().to(_collective_device())
    dist.all_reduce(out)
    return out.cpu() / dist.get_world_size()


def total(value: int) -> int:
    """The sum over ranks (grasps in the global batch)."""
    if not dist.is_initialized():
        return value
    t = torch.tensor([value], dtype=torch.int64, device=_collective_device())
    dist.all_reduce(t)
    return int(t.item())


def any_rank(flag: bool) -> bool:
    """True on every rank when it is true on one: ranks stop together or a collective would wait forever."""
    if not dist.is_initialized():
        return flag
    t = torch.tensor([int(flag)], device=_collective_device())
    dist.all_reduce(t, op=dist.ReduceOp.MAX)
    return bool(t.item())


def barrier() -> None:
    if dist.is_initialized():
        dist.barrier()


def gather(obj: Any) -> list[Any]:
    """Every rank's `obj`, in rank order, on every rank (the sampler and RNG states a checkpoint keeps)."""
    if not dist.is_initialized():
        return [obj]
    out: list[Any] = [None] * dist.get_world_size()
    dist.all_gather_object(out, obj)
    return out


def _collective_device() -> torch.device:
    return torch.device('cuda', torch.cuda.current_device()) if dist.get_backend() == 'nccl' else torch.device('cpu')
