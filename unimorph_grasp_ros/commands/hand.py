"""`unimorph-grasp hand URDF`: show how a hand was mapped onto the canonical 24 slots."""

from __future__ import annotations

import argparse
import json
import sys

from .hand_args import add_mesh_path, hand_from_args


def register(sub: argparse._SubParsersAction) -> None:
    p = sub.add_parser('hand', help='print (and render) the canonical mapping of a hand URDF')
    p.add_argument('urdf', help='URDF file')
    p.add_argument('--json', action='store_true', help='print the mapping as JSON')
    p.add_argument('--png', metavar='OUT.png', help='render the hand with its links coloured by canonical finger')
    p.add_argument('--override', metavar='YAML', help='mapping override file (config/hands/*.yaml format)')
    add_mesh_path(p)
    p.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    from ..morphology import SLOT_NAMES

    hand = hand_from_args(args)
    if hand is None:
        return 2
    if args.json:
        print(json.dumps(hand.summary(), indent=2))
    else:
        print(f'hand {hand.name}: {len(hand.dof_names)} DoF ({len(hand.joint_names)} actuated joints), '
              f'palm link {hand.mapping.palm_link!r}, mapping {hand.mapping.source}')
        print(f'{"#":>2} {"slot":5} {"joint":28} {"axis (parent body)":22} {"limits [rad|m]":18} active')
        feats = hand.graph.features
        for i, (slot, joint) in enumerate(zip(SLOT_NAMES, hand.mapping.slot_joint)):
            if joint is None:
                print(f'{i:>2} {slot:5} {"-":28} {"":22} {"":18} no')
                continue
            ax = ' '.join(f'{v:+.2f}' for v in feats[i, 8:11])
            lim = f'{feats[i, 3]:+.3f} .. {feats[i, 4]:+.3f}'
            print(f'{i:>2} {slot:5} {joint:28} {ax:22} {lim:18} yes')
        mimic = [n for n in hand.joint_names if hand.tree.joints[n].is_mimic]
        if mimic:
            print('mimic (coupled, not slots): ' + ', '.join(
                f'{n} <- {hand.tree.joints[n].mimic_of}' for n in mimic))
    if args.png:
        from ..physics.render_mapping import render_mapping

        out = render_mapping(hand, args.png)
        print(f'wrote {out}', file=sys.stderr)
    return 0
