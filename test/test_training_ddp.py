"""DistributedDataParallel training on two real gloo processes over loopback: the ranks hold identical weights after
each step, their loss is the loss of one process on the doubled batch, and a run stopped and resumed on two ranks
continues from its step to exactly the weights of a run that was never stopped."""

from __future__ import annotations

import os
import socket
from pathlib import Path

import pytest
import torch
import torch.multiprocessing as mp

from unimorph_grasp_ros.model.network import MorphologyBatch
from unimorph_grasp_ros.model.point_transformer import PointIndices
from unimorph_grasp_ros.training.batches import Batch, ObjectGroupedSampler
from unimorph_grasp_ros.training.train import TrainConfig, Trainer
from unimorph_harness.training_sets import SMALL, tiny_set

pytestmark = pytest.mark.system

STEPS = 3
# One process on the doubled batch against two ranks on its halves: the same mean loss and, after DDP's average,
# the same gradient, summed in another order (float32 rounding, ~1e-7 relative per operation), and AdamW magnifies
# the rounding of near-zero gradient entries into the next steps' weights. Measured here over 3 steps: 6.7e-8
# relative (one float32 step of the loss). 1e-5 leaves 100x for other CPUs' kernels and still fails any real
# difference (a rank left out of the average, or batches not split as claimed, move the loss by percents).
LOSS_RTOL = 1e-5


def _cfg(**kw) -> TrainConfig:
    return TrainConfig(**{'steps': STEPS, 'lr': 3e-3, 'warmup': 1, 'objects_per_batch': 1, 'grasps_per_object': 4,
                          'checkpoint_every': 1000, 'physics_every': 1, **kw})


def _half(data, trainer: Trainer, rank: int) -> Batch:
    """Rank `rank`'s batch of a 2-rank run: its one object (the sampler's partition), all 4 of its grasps, one
    fixed point subset."""
    return ObjectGroupedSampler(data, 1, 4, SMALL.num_points, seed=rank, subsets=1, rank=rank,
                                world=2)(trainer.model.point_encoder)


def _noise(batch: Batch, rank: int, step: int) -> tuple[torch.Tensor, torch.Tensor]:
    g = torch.Generator().manual_seed(1000 * step + rank)
    return torch.randint(1, 101, (batch.x0.shape[0],), generator=g), torch.randn(batch.x0.shape, generator=g)


def _cat(a: Batch, b: Batch) -> Batch:
    """Two batches as one (the doubled batch): b's hand rows and object groups shifted past a's."""
    hands, objects = a.hands.mask.shape[0], a.points.shape[0]
    return Batch(MorphologyBatch.cat([a.hands, b.hands]), torch.cat([a.hand_row, b.hand_row + hands]),
                 torch.cat([a.hand_idx, b.hand_idx]), torch.cat([a.group, b.group + objects]),
                 *(torch.cat([getattr(a, f), getattr(b, f)]) for f in ('rotation', 'x0', 'mask', 'lower', 'upper',
                                                                       'points', 'normals', 'surface_normals')),
                 PointIndices.cat([a.point_idx, b.point_idx]))


def _rank(rank: int, port: int, out: Path) -> None:
    """One of the two processes (torch.multiprocessing.spawn): join the group on loopback, train, save results."""
    os.environ.update(MASTER_ADDR='127.0.0.1', MASTER_PORT=str(port), GLOO_SOCKET_IFNAME='lo', RANK=str(rank),
                      WORLD_SIZE='2', LOCAL_RANK=str(rank), LOCAL_WORLD_SIZE='2')
    torch.set_num_threads(1)
    from unimorph_grasp_ros.training import distributed
    ranks = distributed.join('cpu')
    assert (ranks.rank, ranks.world) == (rank, 2)
    data = tiny_set()
    # 1: fixed halves, fixed noise: the step's loss and the weights after it
    trainer = Trainer(data, out / 'fixed', SMALL, _cfg())
    batch, losses = _half(data, trainer, rank), []
    for step in range(STEPS):
        losses.append(trainer.train_step(batch, True, *_noise(batch, rank, step))[0]['total'])
        if step == 0:
            grads = _grads(trainer)
    # 2: a run of 4 steps, and the same run stopped at 2 and resumed by new trainers to 4
    full = Trainer(data, out / 'full', SMALL, _cfg(steps=4, objects_per_batch=2, grasps_per_object=2))
    full.fit(progress=False)
    Trainer(data, out / 'part', SMALL, _cfg(steps=4, objects_per_batch=2, grasps_per_object=2)).fit(2, progress=False)
    resumed = Trainer(data, out / 'part', SMALL, _cfg(steps=4, objects_per_batch=2, grasps_per_object=2))
    resumed_from = resumed.step
    resumed.fit(progress=False)
    torch.save({'losses': losses, 'grads': grads, 'fixed': trainer.model.state_dict(), 'full': full.model.state_dict(),
                'resumed': resumed.model.state_dict(), 'resumed_from': resumed_from, 'step': resumed.step,
                'objects': full.sampler.objects.tolist(), 'history': len(resumed.history)}, out / f'rank{rank}.pt')
    distributed.leave()


def _grads(trainer: Trainer) -> dict[str, torch.Tensor]:
    """The gradient the last step applied (DDP's average, clipped to the norm limit, before AdamW)."""
    return {k: p.grad.clone() for k, p in trainer.model.named_parameters() if p.grad is not None}


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


@pytest.mark.timeout(300)
def test_two_gloo_ranks_match_one_process_on_the_doubled_batch_and_resume_exactly(tmp_path):
    mp.spawn(_rank, args=(_free_port(), tmp_path), nprocs=2, join=True)
    r0, r1 = (torch.load(tmp_path / f'rank{r}.pt', weights_only=False) for r in range(2))
    for key in ('fixed', 'full', 'resumed'):  # DDP keeps every rank's weights bit-identical
        assert all(torch.equal(r0[key][k], r1[key][k]) for k in r0[key]), f'{key}: weights differ between ranks'
    assert r0['objects'] == [0] and r1['objects'] == [1]  # each rank draws its own objects
    # one process, the same two halves as one batch, the same noise per grasp
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        data = tiny_set()
        single = Trainer(data, tmp_path / 'single', SMALL, _cfg())
        halves = [_half(data, single, r) for r in range(2)]
        batch = _cat(*halves)
        losses = []
        for step in range(STEPS):
            (t0, n0), (t1, n1) = (_noise(h, r, step) for r, h in enumerate(halves))
            losses.append(single.train_step(batch, True, torch.cat([t0, t1]), torch.cat([n0, n1]))[0]['total'])
            if step == 0:
                grads = _grads(single)
    finally:
        torch.set_num_threads(threads)
    assert r0['losses'] == r1['losses']  # both ranks report the mean over the ranks
    dev = max(abs(a - b) / abs(b) for a, b in zip(r0['losses'], losses))
    assert dev < LOSS_RTOL, f'DDP {r0["losses"]} vs one process {losses}: {dev:.2e} relative'
    assert losses[-1] < losses[0]  # they trained, and compared more than the first step's forward pass
    # DDP's average gradient is the doubled batch's gradient (compared before AdamW: its first step is about
    # lr x sign(gradient), so an entry whose gradient is zero up to rounding, a key bias under softmax, moves by
    # +-lr on either side and the weights themselves cannot be compared that tightly)
    assert r0['grads'].keys() == grads.keys() and len(grads) > 10
    scale = max(float(g.abs().max()) for g in grads.values())
    worst = max(float((r0['grads'][k] - g).abs().max()) for k, g in grads.items())
    assert worst < 1e-4 * scale, f'gradients differ by {worst:.2e} (largest entry {scale:.2e})'
    # resumed at the step the stopped run saved, and on to the weights of the run never stopped
    assert (r0['resumed_from'], r1['resumed_from'], r0['step'], r0['history']) == (2, 2, 4, 4)
    assert all(torch.equal(r0['resumed'][k], r0['full'][k]) for k in r0['full'])
