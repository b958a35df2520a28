"""`unimorph-grasp`: one CLI for the library. Each subcommand lives in `unimorph_grasp_ros/commands/<name>.py`
and exposes `register(subparsers)` which adds its parser and sets `func(args) -> int` (modules without it are
helpers the subcommands share)."""

from __future__ import annotations

import argparse
import faulthandler
import importlib
import pkgutil
import signal
import sys

from . import commands


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog='unimorph-grasp', description=__doc__.split('\n')[0])
    sub = parser.add_subparsers(dest='command', required=True)
    for info in sorted(pkgutil.iter_modules(commands.__path__), key=lambda m: m.name):
        module = importlib.import_module(f'{commands.__name__}.{info.name}')
        if hasattr(module, 'register'):
            module.register(sub)
    return parser


def _stacks_on_sigusr1() -> None:
    """A run that seems stuck: `kill -USR1 PID` prints every thread's stack to stderr and the run goes on."""
    try:
        faulthandler.register(signal.SIGUSR1, all_threads=True)
    except (AttributeError, ValueError, OSError):  # stderr is not a file (the CLI called in-process): no stacks
        pass


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    _stacks_on_sigusr1()
    try:
        return int(args.func(args) or 0)
    except KeyboardInterrupt:
        return 130


if __name__ == '__main__':
    sys.exit(main())
