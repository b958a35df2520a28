"""`make readme-image`: docs/images/grasp.png, the README's picture, made by the product's own commands.

`unimorph-grasp plan` (the optimization planner, a fixed seed) plans grasps of an embedded hand on a pybullet_data
object, `unimorph-grasp verify --png` re-checks them on the true mesh in the robust profile and renders each one that
passed; the first picture is kept (PNG, palette-reduced when it would exceed the size budget). Same seed, same
picture on the same software; a different hand, object or seed is an option away.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
MAX_BYTES = 200_000


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--hand', default='allegro_like', help='embedded hand (unimorph_grasp_ros/hands)')
    ap.add_argument('--object', default='pb_duck', help='object id of synthesis.catalog')
    ap.add_argument('--seed', type=int, default=7)
    ap.add_argument('--out', default=str(REPO / 'docs' / 'images' / 'grasp.png'))
    args = ap.parse_args(argv)

    from PIL import Image

    from unimorph_grasp_ros.cli import main as cli
    from unimorph_grasp_ros.morphology import embedded_hands_dir, load_hand
    from unimorph_grasp_ros.synthesis.catalog import object_scale, scaled_mesh
    from unimorph_grasp_ros.synthesis.handinfo import hand_info

    urdf = embedded_hands_dir() / f'{args.hand}.urdf'
    hand = load_hand(urdf)
    with tempfile.TemporaryDirectory(prefix='unimorph_readme_') as tmp:
        obj = Path(tmp) / f'{args.object}.obj'
        scaled_mesh(args.object, object_scale(args.object, hand_info(hand).object_size())).export(obj)
        grasps, pngs = Path(tmp) / 'grasps.json', Path(tmp) / 'png'
        common = ['--urdf', str(urdf), '--object', str(obj)]
        if cli(['plan', *common, '--planner', 'optimization', '--seed', str(args.seed), '--num-grasps', '3',
                '--workers', '2', '--out', str(grasps)]) != 0:
            print('[readme-image] planning found no verified grasp', file=sys.stderr)
            return 1
        if cli(['verify', *common, '--grasps', str(grasps), '--png', str(pngs)]) != 0:
            return 1
        found = sorted(pngs.glob('grasp_*.png'))
        if not found:
            print('[readme-image] no grasp passed verification on the true mesh', file=sys.stderr)
            return 1
        image = Image.open(found[0]).convert('RGB')
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    image.save(out, optimize=True)
    if out.stat().st_size > MAX_BYTES:
        image.quantize(colors=128, method=Image.Quantize.MEDIANCUT).save(out, optimize=True)
    print(f'[readme-image] wrote {out} ({out.stat().st_size // 1000} kB): {args.hand} on {args.object}, '
          f'seed {args.seed}, {found[0].name}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
