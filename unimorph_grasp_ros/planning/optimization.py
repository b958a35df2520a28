"""The optimization planner (name 'optimization'): the DFC-style grasp energy of `synthesis`, per request.

It works from what the node has, a point cloud in the cloud's frame: normals are estimated when the cloud has
only xyz, the signed-distance grid is built from points + normals, and the candidates come back in that frame,
plausible ones first, each ordered by energy. `plan()` then verifies them.
"""

from __future__ import annotations

import hashlib
import time
from concurrent.futures import Future, ThreadPoolExecutor
from concurrent.futures import TimeoutError as FutureTimeout

import numpy as np

from ..clouds.normals import estimate_normals
from ..morphology import Hand
from ..synthesis.energy import ObjectField
from ..synthesis.handinfo import hand_info
from ..synthesis.optimizer import Candidates, OptimizerConfig, optimize
from .interface import PlannedGrasp
from .pregrasp import object_in_root_frames, pre_grasp
from .registry import register_planner
from .scene import optimizer_scene


class CloudCache:
    """Normals and distance fields of the newest clouds, shared by the planners of this process for as long as it
    runs (one instance, CLOUDS): the parts of one request propose on the same cloud, and the diffusion planner's
    refinement reads the optimizer's field of it; a new request's cloud pushes out the oldest (`keep` clouds each).
    Fields build on one helper thread, so a caller can start one and do other work meanwhile."""

    def __init__(self, keep: int = 2):
        self.keep = keep
        self._normals: dict[tuple, np.ndarray] = {}
        self._fields: dict[str, Future] = {}
        self._builder = ThreadPoolExecutor(max_workers=1, thread_name_prefix='object-field')

    def normals(self, cloud: np.ndarray, orientation: str) -> np.ndarray:
        """Outward unit normals of `cloud` (clouds.normals), estimated once per cloud; a copy goes out."""
        key = (hashlib.sha1(np.ascontiguousarray(cloud).tobytes()).hexdigest(), orientation)
        return self._newest(self._normals, key, lambda: estimate_normals(cloud, orientation=orientation)).copy()

    def start_field(self, points: np.ndarray, normals: np.ndarray) -> tuple[str, Future]:
        """The build of the cloud's distance field, started now (or found built or under way): (key, future)."""
        key = hashlib.sha1(np.ascontiguousarray(points).tobytes() + np.ascontiguousarray(normals).tobytes()).hexdigest()
        return key, self._newest(self._fields, key, lambda: self._builder.submit(ObjectField.from_cloud, points,
                                                                                  normals, workers=-1))

    def drop_field(self, key: str) -> None:
        self._fields.pop(key, None)

    def clear(self) -> None:
        """Forget every cloud (benchmarks that time a new cloud's cost)."""
        self._normals.clear()
        self._fields.clear()

    def __len__(self) -> int:
        return max(len(self._normals), len(self._fields))

    def _newest(self, cache: dict, key, make):
        if key not in cache:
            while len(cache) >= self.keep:
                cache.pop(next(iter(cache)))
            cache[key] = make()
        return cache[key]


CLOUDS = CloudCache()


def cloud_points_normals(cloud: np.ndarray, max_points: int, seed: int,
                         orientation: str = 'centroid') -> tuple[np.ndarray, np.ndarray]:
    """(N, 3) or (N, 6: xyz + normal) cloud -> at most `max_points` points and outward unit normals (estimated with
    `orientation`, clouds.normals, when the cloud has none; once per cloud, CLOUDS)."""
    cloud = np.asarray(cloud, dtype=np.float64)
    if cloud.ndim != 2 or cloud.shape[1] not in (3, 6) or len(cloud) < 16:
        raise ValueError(f'object cloud must be (N>=16, 3) or (N, 6) with normals, got {cloud.shape}')
    if len(cloud) > max_points:
        cloud = cloud[np.random.default_rng(seed).choice(len(cloud), max_points, replace=False)]
    if cloud.shape[1] == 6:
        return cloud[:, :3], cloud[:, 3:]
    return cloud, CLOUDS.normals(cloud, orientation)


def start_object_field(points: np.ndarray, normals: np.ndarray) -> tuple[str, Future]:
    """Start building the cloud's distance field on the helper thread (or find it built or under way) and return
    at once: a caller with other work before it needs the field (the diffusion planner denoises first) overlaps
    the build with that work. Returns the cache key and the build's future."""
    return CLOUDS.start_field(points, normals)


def object_field(points: np.ndarray, normals: np.ndarray, deadline: float | None = None) -> ObjectField | None:
    """The object's distance field, built once per cloud (about 1 s; CLOUDS keeps the last two). The build is one
    long numpy call, so it runs on a helper thread and this waits in short slices: None once `deadline` passed (a
    cancel included); the build then finishes in the background for the next request on that cloud."""
    key, future = start_object_field(points, normals)
    while True:
        try:
            return future.result(timeout=0.05)
        except FutureTimeout:
            if deadline is not None and time.monotonic() > deadline:
                return None
        except Exception:
            CLOUDS.drop_field(key)  # a failed build is not kept
            raise


@register_planner('optimization')
class OptimizationPlanner:
    """Batched energy optimization per request; no learned weights, so it works for any hand at once."""

    fixed_call_cost = True  # 75 steps: ~0.4 s per call + 0.025 s per candidate (docs/decisions.md)

    def __init__(self, steps: int = 150, max_cloud_points: int = 2048, config: OptimizerConfig | None = None):
        self.config = config or OptimizerConfig(steps=steps)
        self.max_cloud_points = max_cloud_points

    def propose(self, hand: Hand, cloud: np.ndarray, num_samples: int, seed: int, deadline: float | None = None, *,
                support_plane=None, approach=None) -> list[PlannedGrasp]:
        """Candidates in the cloud's frame; a support plane and an approach cone (planning.interface) become
        energy terms, and the starting wrists face into the cone (or down onto the plane)."""
        info = hand_info(hand)
        pts, normals = cloud_points_normals(cloud, self.max_cloud_points, seed)
        field = object_field(pts, normals, deadline)
        if field is None or (deadline is not None and time.monotonic() > deadline):
            return []  # the deadline passed (or the request was cancelled) before any step could be taken
        n = max(int(num_samples), 1)
        scene, rotations = optimizer_scene(hand, n, seed, support_plane, approach)
        cands = optimize(info, field, n, seed, self.config, deadline=deadline, scene=scene, rotations=rotations)
        return planned_grasps(hand, cands, self.config, pts.mean(0))


def planned_grasps(hand: Hand, cands: Candidates, cfg: OptimizerConfig, centre: np.ndarray) -> list[PlannedGrasp]:
    """Optimized candidates as planner output: plausible ones first, each group by energy, with pre-grasps
    (`centre`: the object's centroid in the cloud frame)."""
    plausible = cands.plausible(cfg)
    order = np.lexsort((cands.energy, ~plausible))  # plausible first, then by energy
    pre = pre_grasp(hand, cands.joints, object_in_root_frames(cands.position, cands.rotation, centre))
    out = []
    for i in order:
        out.append(PlannedGrasp(
            position=cands.position[i], quaternion=cands.quaternion[i], joints=cands.joints[i],
            pre_grasp=pre[i], score=-float(cands.energy[i]),
            metrics={'energy': float(cands.energy[i]), 'contact_distance': float(cands.contact[i]),
                     'penetration_estimate': float(cands.pen_depth[i]), 'plausible': bool(plausible[i]),
                     **{f'E_{k}': float(v[i]) for k, v in cands.terms.items()}}))
    return out
