"""The optimization planner (name 'optimization'): the DFC-style baseline behind the node's planner interface.

It works from what the node has, a point cloud in the cloud's frame: normals are estimated when the cloud has
only xyz, the signed-distance grid is built from points + normals, and the candidates come back in that frame,
plausible ones first, each ordered by energy. `plan()` then verifies them.
"""

from __future__ import annotations

import numpy as np
import torch

from ..morphology import Hand
from ..normals import estimate_normals
from ..planner import PlannedGrasp, register_planner
from .energy import ObjectField
from .handinfo import HandInfo, hand_info
from .optimizer import Candidates, OptimizerConfig, optimize

OPEN_FRACTION = 0.25  # pre-grasp: this fraction of each joint's range further open than the grasp


def cloud_points_normals(cloud: np.ndarray, max_points: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) or (N, 6: xyz + normal) cloud -> at most `max_points` points and outward unit normals."""
    cloud = np.asarray(cloud, dtype=np.float64)
    if cloud.ndim != 2 or cloud.shape[1] not in (3, 6) or len(cloud) < 16:
        raise ValueError(f'object cloud must be (N>=16, 3) or (N, 6) with normals, got {cloud.shape}')
    if len(cloud) > max_points:
        cloud = cloud[np.random.default_rng(seed).choice(len(cloud), max_points, replace=False)]
    pts = cloud[:, :3]
    normals = cloud[:, 3:] if cloud.shape[1] == 6 else estimate_normals(pts)
    return pts, normals


@register_planner('optimization')
class OptimizationPlanner:
    """Batched energy optimization per request; no learned weights, so it works for any hand at once."""

    def __init__(self, steps: int = 150, max_cloud_points: int = 2048, config: OptimizerConfig | None = None):
        self.config = config or OptimizerConfig(steps=steps)
        self.max_cloud_points = max_cloud_points

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int,
                deadline: float | None = None) -> list[PlannedGrasp]:
        info = hand_info(hand)
        pts, normals = cloud_points_normals(cloud, self.max_cloud_points, seed)
        field = ObjectField.from_cloud(pts, normals)
        cands = optimize(info, field, max(int(num_samples), 1), seed, self.config, deadline=deadline)
        return planned_grasps(info, cands, self.config)


def planned_grasps(info: HandInfo, cands: Candidates, cfg: OptimizerConfig) -> list[PlannedGrasp]:
    """Optimized candidates as planner output: plausible ones first, each group by energy, with pre-grasps."""
    plausible = cands.plausible(cfg)
    order = np.lexsort((cands.energy, ~plausible))  # plausible first, then by energy
    q_dof = torch.as_tensor(cands.joints[:, info.dof_index], dtype=torch.float32)
    opened = q_dof - OPEN_FRACTION * (info.upper - info.lower) * info.closing
    opened = torch.maximum(torch.minimum(opened, info.upper), info.lower)
    pre = info.full_joints(opened).numpy().astype(np.float64)
    out = []
    for i in order:
        out.append(PlannedGrasp(
            position=cands.position[i], quaternion=cands.quaternion[i], joints=cands.joints[i],
            pre_grasp=pre[i], score=-float(cands.energy[i]),
            metrics={'energy': float(cands.energy[i]), 'contact_distance': float(cands.contact[i]),
                     'penetration_estimate': float(cands.pen_depth[i]), 'plausible': bool(plausible[i]),
                     **{f'E_{k}': float(v[i]) for k, v in cands.terms.items()}}))
    return out
