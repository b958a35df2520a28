#!/usr/bin/env python3
"""The narrow-band object field against the full-grid build it replaced, in node requests (docs/node.md, Latency).

Requests as bench_latency_steps (5 robust-verified grasps, 64 candidates per round, 75 optimizer steps, 2 verifier
workers, a 2048-point test-split cloud per request) for barrett_like and allegro_like; each request runs twice, once
per field builder, in alternating order, so that this machine's drift between runs (+-40 % measured) falls on both.

  source scripts/env.sh && python benchmarks/bench_object_field.py [--repeats 2]
"""

from __future__ import annotations

import argparse
import time

import numpy as np
import torch
from scipy.spatial import cKDTree
from startup import request_cloud

from unimorph_grasp_ros.grasp_service import GraspRequest, GraspService, HandOptions, Settings
from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.planning import make_planner, optimization
from unimorph_grasp_ros.synthesis import energy
from unimorph_grasp_ros.synthesis.catalog import objects_in_split

NARROW_BAND = energy.ObjectField.from_cloud.__func__


def full_grid(cls, points, normals, resolution=64, margin=0.04):
    """The build before 2026-12-17: every grid point through the 8-nearest-normals rule."""
    points, normals = np.asarray(points, dtype=np.float64), np.asarray(normals, dtype=np.float64)
    normals = normals / np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    lo, hi = points.min(0) - margin, points.max(0) + margin
    tree = cKDTree(points)
    spacing = float(np.median(tree.query(points, k=2)[0][:, 1]))
    x = energy._grid_points(lo, hi, resolution)
    sd = energy._signed_distance(x, points, normals, tree, spacing).reshape((resolution,) * 3)
    cell = (hi - lo) / (resolution - 1)
    gz, gy, gx = np.gradient(sd, cell[2], cell[1], cell[0])
    g = np.stack([gx, gy, gz], 0)
    g = g / np.maximum(np.linalg.norm(g, axis=0, keepdims=True), 1e-9)
    return cls(torch.as_tensor(np.concatenate([sd[None], g], 0)[None], dtype=torch.float32), lo, hi, points, normals)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--repeats', type=int, default=2)
    ap.add_argument('--hands', nargs='+', default=['barrett_like', 'allegro_like'])
    args = ap.parse_args()
    objects = [o.object_id for o in objects_in_split('test')][:5]
    clouds = [request_cloud(o, i) for i, o in enumerate(objects)]
    svc = GraspService(lambda name: make_planner(name, steps=75))
    settings = Settings(verifier_workers=2, timeout=60, num_samples=64)
    rows = []
    try:
        for hand in args.hands:
            svc.set_description((embedded_hands_dir() / f'{hand}.urdf').read_text(), HandOptions())
            for rep in range(args.repeats):
                for i, cloud in enumerate(clouds):
                    for mode in (('full', 'narrow') if (i + rep) % 2 == 0 else ('narrow', 'full')):
                        energy.ObjectField.from_cloud = classmethod(full_grid if mode == 'full' else NARROW_BAND)
                        optimization.CLOUDS.clear()  # every request builds its field
                        job = svc.begin()
                        t0 = time.monotonic()
                        with job:
                            out = svc.plan(job, GraspRequest(cloud=cloud, num_grasps=5, num_samples=64, seed=1 + i),
                                           settings)
                        rows.append((hand, mode, time.monotonic() - t0, out.time_sampling, len(out.grasps)))
                        print(f'{hand} {mode:>6} #{i}: {rows[-1][2]:.2f} s ({rows[-1][3]:.2f} s sampling), '
                              f'{rows[-1][4]} grasps', flush=True)
    finally:
        energy.ObjectField.from_cloud = classmethod(NARROW_BAND)
        svc.close()
    print('\n| hand | field | p50 (s) | mean (s) | sampling mean (s) |\n|---|---|---|---|---|')
    for hand in args.hands:
        for mode in ('full', 'narrow'):
            t = [r[2] for r in rows if r[:2] == (hand, mode)]
            s = [r[3] for r in rows if r[:2] == (hand, mode)]
            print(f'| {hand} | {mode} | {np.median(t):.2f} | {np.mean(t):.2f} | {np.mean(s):.2f} |')


if __name__ == '__main__':
    main()
