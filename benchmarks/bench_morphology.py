"""Benchmark: URDF -> mapping + morphology graph time per hand, FK + surface-point throughput at batch 256.

Hands: the embedded ones and the vendor-derived ones of ../shared/hands (where that folder exists).
Results: benchmarks/results/morphology.json (`make bench` runs it).

  source scripts/env.sh && python benchmarks/bench_morphology.py
  python benchmarks/bench_morphology.py --hands barrett_like --batch 16 --out /tmp/morphology.json   # smoke
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

from unimorph_harness.bench import SHARED_HANDS, Run, result_path, write_result


def hand_files(names: list[str] | None = None) -> list[Path]:
    """URDFs of the embedded and the shared hands; only those whose file stem is in `names`, when given."""
    from unimorph_grasp_ros.morphology import embedded_hands_dir

    files = sorted(embedded_hands_dir().glob('*.urdf')) + sorted(SHARED_HANDS.glob('*/*.urdf'))
    return [f for f in files if names is None or f.stem in names]


def timeit(fn, repeat: int) -> float:
    fn()  # warm-up
    t = time.perf_counter()
    for _ in range(repeat):
        fn()
    return (time.perf_counter() - t) / repeat


def bench(path: Path, batch: int) -> dict:
    import numpy as np
    import torch

    from unimorph_grasp_ros.morphology import Hand
    from unimorph_grasp_ros.morphology.features import build_graph
    from unimorph_grasp_ros.morphology.mapping import map_hand
    from unimorph_grasp_ros.morphology.tree import HandTree
    from unimorph_grasp_ros.morphology.urdf_loader import load_urdf

    urdf = load_urdf(path)
    t_load = timeit(lambda: load_urdf(path), 5)
    tree = HandTree(urdf.model)
    t_map = timeit(lambda: map_hand(HandTree(urdf.model)), 5)
    mapping = map_hand(tree)
    t_graph = timeit(lambda: build_graph(tree, mapping), 5)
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
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--batch', type=int, default=256)
    ap.add_argument('--hands', nargs='+', default=None, help='URDF file stems (default: every hand found)')
    ap.add_argument('--out', type=Path, default=result_path('morphology'))
    args = ap.parse_args()
    run = Run('morphology')
    import torch

    torch.set_num_threads(os.cpu_count() or 1)
    rows = [bench(p, args.batch) for p in hand_files(args.hands)]
    print(f'# {run.machine["cpu"]}, {os.cpu_count()} cores, torch {torch.__version__}, batch {args.batch}')
    print(f'{"hand":22} {"dof":>3} {"load ms":>8} {"map ms":>7} {"graph ms":>8} {"FK/s":>9} {"FK+pts/s":>9} '
          f'{"+grad/s":>8}')
    for r in rows:
        print(f'{r["hand"]:22} {r["dof"]:>3} {r["load_ms"]:8.1f} {r["map_ms"]:7.1f} {r["graph_ms"]:8.1f} '
              f'{r["fk_per_s"]:9.0f} {r["fk_surface_per_s"]:9.0f} {r["fk_surface_grad_per_s"]:8.0f}')
    write_result(args.out, run.record({'batch': args.batch, 'torch_threads': torch.get_num_threads(), 'rows': rows}))


if __name__ == '__main__':
    main()
