"""The hand arguments every subcommand takes (URDF, mesh search folders, optional override) and their loading."""

from __future__ import annotations

import argparse
import sys
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the hand model imports torch: `--help` of every subcommand stays quick without it
    from ..morphology import Hand


def add_mesh_path(p: argparse.ArgumentParser) -> None:
    p.add_argument('--mesh-path', action='append', default=[], help='extra mesh search folder (repeatable)')


def hand_from_args(args: argparse.Namespace) -> Hand | None:
    """The hand `args.urdf` names (with `args.override` if the subcommand has one); None after printing why it
    cannot be used (the caller exits with status 2)."""
    from ..morphology import HandModelError, load_hand, load_override

    try:
        override = load_override(args.override) if getattr(args, 'override', None) else None
        return load_hand(args.urdf, mesh_search_paths=args.mesh_path, override=override)
    except HandModelError as exc:
        print(f'error: {exc}', file=sys.stderr)
        return None
