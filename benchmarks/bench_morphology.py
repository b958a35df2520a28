"""Benchmark: URDF -> mapping + morphology graph time per hand, FK + surface-point throughput at batch 256.

Run: `source scripts/env.sh && python benchmarks/bench_morphology.py [--out docs/bench_morphology.json]`
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from pathlib import Path

import numpy as np
import torch
from startup import SHARED_HANDS

from unimorph_grasp_ros.morphology import embedded_hands_dir
from unimorph_grasp_ros.morphology.features import build_graph
from unimorph_grasp_ros.morphology.mapping import map_hand
from unimorph_grasp_ros.morphology.tree import HandTree
from unimorph_grasp_ros.morphology.urdf_loader import load_urdf


def hand_files() -> list[Path]:
    return sorted(embedded_hands_dir().glob('*.urdf')) + sorted(SHARED_HANDS.glob('*/*.urdf'))


def timeit(fn, repeat: int) -> float:
    fn()  # warm-up
    t = time.perf_counter()
    for _ in range(repeat):
        fn()
    return (time.perf_counter() - t) / repeat


def bench(path: Path, batch: int) -> dict:
    urdf = load_urdf(path)
    t_load = timeit(lambda: load_urdf(path), 5)
    tree = HandTree(urdf.model)
    t_map = timeit(lambda: map_hand(HandTree(urdf.model)), 5)
    mapping = map_hand(tree)
    t_graph = timeit(lambda: build_graph(tree, mapping), 5)
    from unimorph_grasp_ros.morphology import Hand
    hand = Hand(urdf)
    kin, surf = hand.kinematics, hand.surface
    q = torch.as_tensor(np.random.default_rng(0).uniform(hand.lower, hand.upper, (batch, len(hand.joint_names))),
                        dtype=torch.float32)
    t_fk = timeit(lambda: kin.forward(q), 10)
    t_fk_surf = timeit(lambda: surf.world(kin.forward(q)), 10)
    qg = q.clone().requires_grad_(True)

    def fwd_bwd():
        pts, _ = surf.world(kin.forward(qg))
        pts.square().sum().backward()
    t_grad = timeit(fwd_bwd, 5)
    return {
        'hand': hand.name, 'file': path.name, 'dof': len(hand.dof_names), 'links': len(kin.link_names),
        'surface_points': len(surf.points),
        'load_ms': 1e3 * t_load, 'map_ms': 1e3 * t_map, 'graph_ms': 1e3 * t_graph,
        'fk_per_s': batch / t_fk, 'fk_surface_per_s': batch / t_fk_surf, 'fk_surface_grad_per_s': batch / t_grad,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    ap.add_argument('--batch', type=int, default=256)
    ap.add_argument('--out', type=Path, default=None, help='write results as JSON')
    args = ap.parse_args()
    torch.set_num_threads(os.cpu_count() or 1)
    rows = [bench(p, args.batch) for p in hand_files()]
    print(f'# {platform.processor() or platform.machine()}, {os.cpu_count()} cores, torch {torch.__version__}, '
          f'batch {args.batch}')
    print(f'{"hand":22} {"dof":>3} {"load ms":>8} {"map ms":>7} {"graph ms":>8} {"FK/s":>9} {"FK+pts/s":>9} '
          f'{"+grad/s":>8}')
    for r in rows:
        print(f'{r["hand"]:22} {r["dof"]:>3} {r["load_ms"]:8.1f} {r["map_ms"]:7.1f} {r["graph_ms"]:8.1f} '
              f'{r["fk_per_s"]:9.0f} {r["fk_surface_per_s"]:9.0f} {r["fk_surface_grad_per_s"]:8.0f}')
    if args.out:
        args.out.write_text(json.dumps(rows, indent=2))


if __name__ == '__main__':
    main()
