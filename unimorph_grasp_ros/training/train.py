"""The training loop: DDPM noise prediction + L_m + physics losses, object-grouped batches, resumable, seeded."""

from __future__ import annotations

import json
import math
import os
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import torch
from tqdm import tqdm

from ..model.losses import HandSurface, LossWeights, kinematic_tree_loss, physics_losses, reconstruction_loss
from ..model.network import ModelConfig, UniMorphGrasp
from ..model.pose import decode, pose_mask
from .batches import Batch, ObjectGroupedSampler, TrainingSet


@dataclass
class TrainConfig:
    steps: int = 20000
    lr: float = 3e-4
    weight_decay: float = 1e-4
    warmup: int = 500
    objects_per_batch: int = 16
    grasps_per_object: int = 8
    physics_every: int = 1  # physics losses every k steps (they cost FK per hand in the batch)
    grad_clip: float = 1.0
    seed: int = 0
    checkpoint_every: int = 250
    losses: LossWeights = field(default_factory=LossWeights)


def _lr(step: int, cfg: TrainConfig) -> float:
    if step < cfg.warmup:
        return cfg.lr * (step + 1) / cfg.warmup
    p = (step - cfg.warmup) / max(cfg.steps - cfg.warmup, 1)
    return cfg.lr * (0.05 + 0.95 * 0.5 * (1 + math.cos(math.pi * min(p, 1.0))))


class Trainer:
    def __init__(self, data: TrainingSet, out_dir: str | Path, model_cfg: ModelConfig | None = None,
                 cfg: TrainConfig | None = None):
        self.data, self.cfg = data, cfg or TrainConfig()
        self.out = Path(out_dir)
        self.out.mkdir(parents=True, exist_ok=True)
        torch.manual_seed(self.cfg.seed)
        self.model = UniMorphGrasp(model_cfg)
        self.opt = torch.optim.AdamW(self.model.parameters(), lr=self.cfg.lr, weight_decay=self.cfg.weight_decay)
        self.sampler = ObjectGroupedSampler(data, self.cfg.objects_per_batch, self.cfg.grasps_per_object,
                                            self.model.config.num_points, seed=self.cfg.seed)
        self.surfaces = [HandSurface(h) for h in data.hands]
        self.weights = [torch.as_tensor(h.graph.loss_weights) for h in data.hands]
        self.step = 0
        self.history: list[dict] = []
        self._resume()

    # -- checkpoints -------------------------------------------------------------------------------------
    def _resume(self) -> None:
        path = self.out / 'last.pt'
        if not path.is_file():
            return
        ck = torch.load(path, weights_only=False)
        self.model.load_state_dict(ck['model'])
        self.opt.load_state_dict(ck['optimizer'])
        self.sampler.load_state(ck['sampler'])
        torch.set_rng_state(ck['torch_rng'])
        self.step, self.history = ck['step'], ck.get('history', [])

    def save(self) -> None:
        ck = {'model': self.model.state_dict(), 'optimizer': self.opt.state_dict(), 'step': self.step,
              'sampler': self.sampler.state(), 'torch_rng': torch.get_rng_state(), 'history': self.history,
              'model_config': self.model.config_dict(), 'train_config': asdict(self.cfg)}
        tmp = self.out / 'last.pt.tmp'
        torch.save(ck, tmp)
        os.replace(tmp, self.out / 'last.pt')
        (self.out / 'history.json').write_text(json.dumps(self.history))

    # -- one step --------------------------------------------------------------------------------------
    def losses(self, b: Batch, with_physics: bool) -> dict[str, torch.Tensor]:
        m, sched, w = self.model, self.model.schedule, self.cfg.losses
        B = b.x0.shape[0]
        pm = pose_mask(b.mask).float()
        t = torch.randint(1, sched.T + 1, (B,))
        eps = torch.randn_like(b.x0) * pm
        x_t = sched.add_noise(b.x0, eps, t) * pm
        cond = m.condition(b.morph, b.points, b.normals, b.point_idx, b.group)
        eps_pred = m(x_t, t, cond) * pm
        out = {'recon': reconstruction_loss(eps_pred, eps, b.mask)}
        x0_pred = sched.predict_x0(x_t, eps_pred, t).clamp(-3, 3) * pm
        lo, hi = b.morph.features[..., 3], b.morph.features[..., 4]
        wts = torch.stack([self.weights[h] for h in b.hand_idx.tolist()])
        # x0_hat terms are weighted by alpha_bar_t: near t=T the prediction is a mean, not a grasp
        ab = sched.alpha_bar[t - 1]
        out['kinematic'] = kinematic_tree_loss(x0_pred, b.x0, b.mask, wts, lo, hi, ab)
        if with_physics:
            acc = {k: torch.zeros(B) for k in ('spf', 'erf', 'srf')}
            pos, R, q24 = decode(x0_pred, b.mask, lo, hi)
            for h in b.hand_idx.unique().tolist():
                sel = torch.nonzero(b.hand_idx == h).squeeze(1)
                pts = self.surfaces[h].points(pos[sel], R[sel], q24[sel])
                phys = physics_losses(pts, b.points[b.group[sel]], b.normals[b.group[sel]], self.surfaces[h], w)
                for k in acc:
                    acc[k] = acc[k].index_put((sel,), phys[k])
            for k in acc:
                out[k] = (ab * acc[k]).mean()
        out['total'] = (w.recon * out['recon'] + w.kinematic * out['kinematic']
                        + sum(getattr(w, k) * out[k] for k in ('spf', 'erf', 'srf') if k in out))
        return out

    def fit(self, steps: int | None = None, progress: bool = True) -> list[dict]:
        steps = steps or self.cfg.steps
        self.model.train()
        bar = tqdm(total=steps, initial=self.step, disable=not progress, desc='train', dynamic_ncols=True)
        t0 = time.time()
        while self.step < steps:
            for g in self.opt.param_groups:
                g['lr'] = _lr(self.step, self.cfg)
            batch = self.sampler(self.model.point_encoder)
            loss = self.losses(batch, with_physics=self.step % self.cfg.physics_every == 0)
            self.opt.zero_grad(set_to_none=True)
            loss['total'].backward()
            torch.nn.utils.clip_grad_norm_(self.model.parameters(), self.cfg.grad_clip)
            self.opt.step()
            self.step += 1
            rec = {k: v.detach().item() for k, v in loss.items()} | {'step': self.step, 'time': time.time() - t0}
            self.history.append(rec)
            bar.update(1)
            bar.set_postfix(loss=f'{rec["total"]:.3f}', recon=f'{rec["recon"]:.3f}')
            if self.step % self.cfg.checkpoint_every == 0 or self.step == steps:
                self.save()
        bar.close()
        return self.history

    def export(self, path: str | Path, meta: dict | None = None) -> Path:
        """Weights only, fp16 (half the size; the planner loads them back to fp32), plus the model config."""
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        state = {k: v.half() if v.is_floating_point() else v for k, v in self.model.state_dict().items()}
        torch.save({'model': state, 'model_config': self.model.config_dict(), 'step': self.step,
                    'meta': meta or {}}, path)
        return path
