"""The training loop: the denoising target (noise, x0 or v) + L_m + physics losses, object-grouped batches in the
canonical frame, resumable, seeded, on the CPU or a CUDA device, in one process or as one rank of a
DistributedDataParallel group (training/distributed.py: each rank draws its own objects, rank 0 writes)."""

from __future__ import annotations

import json
import math
import os
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch.nn.parallel import DistributedDataParallel
from tqdm import tqdm

from ..model.checkpoint import read_weights
from ..model.contact import HandGeometry, contact_inputs
from ..model.losses import LossWeights, kinematic_tree_loss, physics_losses, reconstruction_loss
from ..model.network import ModelConfig, UniMorphGrasp
from ..model.point_transformer import PointIndices
from ..model.pose import decode, pose_mask
from ..model.sdf import CloudIndex
from . import distributed
from .batches import Batch, ObjectGroupedSampler, TrainingSet
from .root_variants import training_frame, with_root_variants


@dataclass
class TrainConfig:
    steps: int = 20000
    lr: float = 3e-4
    weight_decay: float = 1e-4
    warmup: int = 500
    objects_per_batch: int = 16
    grasps_per_object: int = 8
    physics_every: int = 1  # physics losses every k steps (they cost FK per hand in the batch)
    physics_max_t: int = 50  # physics losses only where x0_hat is a grasp, not a mean (t <= this)
    min_snr_gamma: float = 0.0  # 0: plain MSE on the target; > 0: Min-SNR-gamma weighting
    antithetic: bool = True  # timesteps in pairs (t, T + 1 - t): lower-variance loss estimates
    root_variants: int = 0  # > 0: that many re-rooted copies of each hand (training/root_variants.py)
    root_max_angle: float = 90.0  # degrees: their root frames turned by up to this much
    root_share: float = 0.5  # probability that a hand of a batch is drawn as one of its copies
    grad_clip: float = 1.0
    seed: int = 0
    checkpoint_every: int = 250
    device: str = 'cpu'
    losses: LossWeights = field(default_factory=LossWeights)


def _lr(step: int, cfg: TrainConfig) -> float:
    if step < cfg.warmup:
        return cfg.lr * (step + 1) / cfg.warmup
    p = (step - cfg.warmup) / max(cfg.steps - cfg.warmup, 1)
    return cfg.lr * (0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * min(p, 1.0))))


def sample_timesteps(B: int, T: int, antithetic: bool, generator: torch.Generator | None = None) -> torch.Tensor:
    """t in 1..T; antithetic pairs (t, T + 1 - t) cover both ends of the chain in every batch."""
    if not antithetic:
        return torch.randint(1, T + 1, (B,), generator=generator)
    half = torch.randint(1, T + 1, ((B + 1) // 2,), generator=generator)
    return torch.cat([half, T + 1 - half])[:B]


class _Losses(torch.nn.Module):
    """The whole loss as one module's forward: DistributedDataParallel averages the gradients of what runs inside
    its forward, and the loss calls several of the network's methods, not just its forward."""

    def __init__(self, trainer: Trainer):
        super().__init__()
        self.model = trainer.model  # registered: its parameters are the ones DDP keeps in step
        self._losses = trainer.losses

    def forward(self, b: Batch, with_physics: bool, t: torch.Tensor | None = None,
                noise: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
        return self._losses(b, with_physics, t, noise)


class Trainer:
    def __init__(self, data: TrainingSet, out_dir: str | Path, model_cfg: ModelConfig | None = None,
                 cfg: TrainConfig | None = None, init: str | Path | None = None):
        """`init`: weights to start from when the run folder has no last.pt yet (e.g. the shipped checkpoint, so
        training continues from what is committed); its model config wins over `model_cfg`. In a process group
        (distributed.join first) every rank builds its trainer the same way; each draws its own share of the
        objects, rank 0 writes the run folder."""
        self.cfg = cfg or TrainConfig()
        self.ranks = distributed.current()
        # K > 0 appends turned copies of every hand (seeded: a resumed run rebuilds the same); 0 returns data as is
        self._own_hands = len(data.hands)  # the hands in their own frames come first, any turned copies after
        data = self.data = with_root_variants(data, self.cfg.root_variants, math.radians(self.cfg.root_max_angle),
                                              self.cfg.seed)
        self.device = torch.device(self.cfg.device)
        if self.device.type == 'cuda' and not torch.cuda.is_available():
            raise ValueError(f'device {self.cfg.device!r} requested but torch sees no CUDA device')
        self.out = Path(out_dir)
        if self.ranks.main:
            self.out.mkdir(parents=True, exist_ok=True)
        torch.manual_seed(self.cfg.seed)  # the same initial weights on every rank (DDP also broadcasts rank 0's)
        init_state = None
        if init is not None and not (self.out / 'last.pt').is_file():
            init_state, init_cfg = read_weights(init)
            model_cfg = ModelConfig(**init_cfg)
        self.model = UniMorphGrasp(model_cfg)
        if init_state is not None:
            self.model.load_state_dict(init_state)
        self.model.to(self.device)
        self.opt = torch.optim.AdamW(self.model.parameters(), lr=self.cfg.lr, weight_decay=self.cfg.weight_decay)
        self.sampler = self._sampler(self._rank_seed())
        if self.ranks.world > 1:  # each rank's own noise and timesteps from here on
            torch.manual_seed(int(np.random.SeedSequence(self._rank_seed()).generate_state(1)[0]))
        self.geometry = [HandGeometry(h, self.model.config.hand_points) for h in data.hands]
        self.weights = [torch.as_tensor(h.graph.loss_weights, dtype=torch.float32) for h in data.hands]
        self.step = 0
        self.history: list[dict] = []
        self.init = str(init) if init_state is not None else None
        self._resume()
        steps = distributed.gather(self.step)
        if len(set(steps)) > 1:
            raise RuntimeError(f'the ranks resumed at different steps {steps}: every rank must read the same run '
                               f'folder ({self.out}: a filesystem they share, or the same copy of last.pt on each)')
        self._loss_module = _Losses(self)
        # after the resume: every rank holds the same weights; DDP checks that and keeps them in step
        self._ddp = DistributedDataParallel(self._loss_module) if self.ranks.world > 1 else None

    def _rank_seed(self, *more: int) -> int | list[int]:
        """The sampler's seed: the run's seed alone in one process (as before distributed training existed),
        (seed, rank, ...) in a group, so every rank draws differently."""
        return [self.cfg.seed, self.ranks.rank, *more] if self.ranks.world > 1 or more else self.cfg.seed

    def _sampler(self, seed: int | list[int]) -> ObjectGroupedSampler:
        return ObjectGroupedSampler(self.data, self.cfg.objects_per_batch, self.cfg.grasps_per_object,
                                    self.model.config.num_points, seed=seed, variant_share=self.cfg.root_share,
                                    rank=self.ranks.rank, world=self.ranks.world)

    # -- checkpoints -------------------------------------------------------------------------------------
    def _resume(self) -> None:
        path = self.out / 'last.pt'
        if not path.is_file():
            return
        ck = torch.load(path, map_location='cpu', weights_only=False)
        self.model.load_state_dict(ck['model'])
        self.opt.load_state_dict(ck['optimizer'])
        self.step, self.history = ck['step'], ck.get('history', [])
        self.init = ck.get('init')
        # each rank's draws go on where they stopped; a run resumed on another number of ranks shares the objects
        # out anew, and each rank starts a fresh stream seeded by (seed, rank, step)
        ranks = ck.get('ranks') or [{'sampler': ck['sampler'], 'torch_rng': ck['torch_rng']}]
        if len(ranks) == self.ranks.world:
            self.sampler.load_state(ranks[self.ranks.rank]['sampler'])
            torch.set_rng_state(ranks[self.ranks.rank]['torch_rng'])
        else:
            self.sampler = self._sampler(self._rank_seed(self.step))
            torch.manual_seed(int(np.random.SeedSequence(self._rank_seed(self.step)).generate_state(1)[0]))

    def save(self) -> None:
        """last.pt (and history.json) in the run folder, by rank 0; in a group every rank must call it (their
        sampler and RNG states are gathered into the checkpoint)."""
        ranks = distributed.gather({'sampler': self.sampler.state(), 'torch_rng': torch.get_rng_state()})
        if not self.ranks.main:
            distributed.barrier()
            return
        ck = {'model': self.model.state_dict(), 'optimizer': self.opt.state_dict(), 'step': self.step,
              'sampler': ranks[0]['sampler'], 'torch_rng': ranks[0]['torch_rng'], 'history': self.history,
              'model_config': self.model.config_dict(), 'train_config': asdict(self.cfg), 'init': self.init,
              'world': self.ranks.world}
        if self.ranks.world > 1:
            ck['ranks'] = ranks
        tmp = self.out / 'last.pt.tmp'
        torch.save(ck, tmp)
        os.replace(tmp, self.out / 'last.pt')
        (self.out / 'history.json').write_text(json.dumps(self.history))
        distributed.barrier()  # no rank goes on (or reads last.pt) before rank 0 has written it

    # -- one step --------------------------------------------------------------------------------------
    def losses(self, b: Batch, with_physics: bool, t: torch.Tensor | None = None,
               noise: torch.Tensor | None = None) -> dict[str, torch.Tensor]:
        m, sched, w, dev = self.model, self.model.schedule, self.cfg.losses, self.device
        B = b.x0.shape[0]
        x0, mask, lo, hi = b.x0.to(dev), b.mask.to(dev), b.lower.to(dev), b.upper.to(dev)
        pm = pose_mask(mask).float()
        t = (sample_timesteps(B, sched.T, self.cfg.antithetic) if t is None else t).to(dev)
        noise = (torch.randn(x0.shape) if noise is None else noise).to(dev) * pm
        x_t = sched.add_noise(x0, noise, t) * pm
        M = m.encode_hands(b.hands.map(lambda a: a.to(dev)))
        objects = m.encode_objects(b.points.to(dev), b.normals.to(dev), _to(b.point_idx, dev))
        obj_pts, obj_nrm = (c.to(dev) for c in b.canonical_clouds())
        cond = m.condition(M, b.hands.mask.to(dev), objects, b.hand_row.to(dev), b.group.to(dev),
                           b.rotation.to(dev), obj_pts)
        true_nrm = b.canonical_clouds(surface=True)[1].to(dev)
        index = CloudIndex(b.points, b.group, b.rotation)
        feats, slots = contact_inputs(self.geometry, b.hand_idx, x_t, mask, lo, hi, obj_pts, obj_nrm, index)
        out = m(x_t, t, cond, feats, slots) * pm
        sw = sched.loss_weight(t, self.cfg.min_snr_gamma)
        out_d = {'recon': reconstruction_loss(out, sched.target(x0, noise, t) * pm, mask, sw)}
        x0_pred = sched.split(x_t, out, t)[0].clamp(-3, 3) * pm
        wts = torch.stack([self.weights[h] for h in b.hand_idx.tolist()]).to(dev)
        # x0_hat terms are weighted by alpha_bar_t: near t=T the prediction is a mean, not a grasp
        ab = sched.alpha_bar.to(dev)[t - 1]
        out_d['kinematic'] = kinematic_tree_loss(x0_pred, x0, mask, wts, lo, hi, ab)
        if with_physics:
            acc = {k: torch.zeros(B, device=dev) for k in ('spf', 'erf', 'srf')}
            pos, q24 = decode(x0_pred, mask, lo, hi)
            near = t <= self.cfg.physics_max_t
            for h in b.hand_idx[near.cpu()].unique().tolist():
                sel = torch.nonzero((b.hand_idx.to(dev) == h) & near).squeeze(1)
                g = self.geometry[h]
                pts, _ = g.points(pos[sel].cpu(), None, q24[sel].cpu())
                phys = physics_losses(pts.to(dev), obj_pts[sel], true_nrm[sel], g, w, index.knn(pts, sel.cpu()).to(dev))
                for k in acc:
                    acc[k] = acc[k].index_put((sel,), phys[k])
            for k in acc:
                out_d[k] = (ab * acc[k]).mean()
        out_d['total'] = (w.recon * out_d['recon'] + w.kinematic * out_d['kinematic']
                          + sum(getattr(w, k) * out_d[k] for k in ('spf', 'erf', 'srf') if k in out_d))
        return out_d

    def fit(self, steps: int | None = None, progress: bool = True,
            callback: Callable[[Trainer], dict | None] | None = None, callback_every: int = 0,
            time_limit: float = 0.0) -> list[dict]:
        """Train to `steps`, or for `time_limit` seconds of this call (> 0: then checkpoint and return, so a run
        on a machine held for a fixed time ends with its weights saved); `callback(trainer)` every `callback_every`
        steps may return numbers (e.g. the probe) that are stored in the history."""
        steps = steps or self.cfg.steps
        started = time.monotonic()
        self.model.train()
        bar = tqdm(total=steps, initial=self.step, disable=not progress or not self.ranks.main, desc='train',
                   dynamic_ncols=True)
        t0 = time.time() - (self.history[-1]['time'] if self.history else 0.0)
        while self.step < steps:
            # ranks stop together: one that left the loop alone would leave the others waiting in a collective
            if time_limit > 0 and distributed.any_rank(time.monotonic() - started > time_limit):
                self.save()
                break
            batch = self.sampler(self.model.point_encoder)
            loss, grasps = self.train_step(batch, with_physics=self.step % self.cfg.physics_every == 0)
            rec = loss | {'step': self.step, 'time': time.time() - t0, 'batch': grasps}
            if callback is not None and callback_every and self.step % callback_every == 0 and self.ranks.main:
                self.model.eval()
                rec |= callback(self) or {}
                self.model.train()
            self.history.append(rec)
            bar.update(1)
            bar.set_postfix(loss=f'{rec["total"]:.3f}', recon=f'{rec["recon"]:.3f}')
            if self.step % self.cfg.checkpoint_every == 0 or self.step == steps:
                self.save()
        bar.close()
        return self.history

    def train_step(self, batch: Batch, with_physics: bool, t: torch.Tensor | None = None,
                   noise: torch.Tensor | None = None) -> tuple[dict[str, float], int]:
        """One optimizer step on this rank's batch (in a group DDP averages the gradients over the ranks, so every
        rank takes the same step); returns the losses averaged over the ranks and the grasps of the global batch."""
        for g in self.opt.param_groups:
            g['lr'] = _lr(self.step, self.cfg)
        loss = (self._ddp or self._loss_module)(batch, with_physics, t, noise)
        self.opt.zero_grad(set_to_none=True)
        loss['total'].backward()
        torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.cfg.grad_clip)
        self.opt.step()
        self.step += 1
        values = distributed.mean(torch.stack([v.detach().float().cpu() for v in loss.values()]))
        return dict(zip(loss, values.tolist())), distributed.total(int(batch.x0.shape[0]))

    def export(self, path: str | Path, meta: dict | None = None) -> Path:
        """Weights only, fp16 (half the size; the planner loads them back to fp32), plus the model config and, in
        the meta, the training hands' frame (the planner re-roots hands outside it: planning/hand_frame.py)."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        state = {k: v.detach().cpu().half() if v.is_floating_point() else v.cpu()
                 for k, v in self.model.state_dict().items()}
        tmp = path.with_name(path.name + '.tmp')
        torch.save({'model': state, 'model_config': self.model.config_dict(), 'step': self.step,
                    'meta': (meta or {}) | {'training_frame': training_frame(self.data.hands, self._own_hands)}},
                   tmp)
        os.replace(tmp, path)
        return path


def _to(idx: PointIndices, dev: torch.device) -> PointIndices:
    return PointIndices(*([t.to(dev) for t in getattr(idx, f)] for f in ('nbr', 'centres', 'groups')))
