"""pybullet, imported and driven without its C-level prints (build-time banner on stderr, URDF merge log and
inertia warnings on stdout), which would otherwise land in `verify --json` output or a node's log."""

from __future__ import annotations

import contextlib
import os
import sys


@contextlib.contextmanager
def quiet(streams: tuple[int, ...] = (1,)):
    """Point the given file descriptors (1 = stdout, 2 = stderr) at /dev/null for the duration."""
    for s in (sys.stdout, sys.stderr):
        try:
            s.flush()
        except (AttributeError, OSError, ValueError):
            pass
    saved, devnull = [], None
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        for fd in streams:
            saved.append((fd, os.dup(fd)))
            os.dup2(devnull, fd)
    except OSError:  # no such descriptor (embedded interpreters): print as usual
        pass
    try:
        yield
    finally:
        for s in (sys.stdout, sys.stderr):
            try:
                s.flush()
            except (AttributeError, OSError, ValueError):
                pass
        for fd, copy in saved:
            os.dup2(copy, fd)
            os.close(copy)
        if devnull is not None:
            os.close(devnull)


with quiet((1, 2)):
    import pybullet as pb  # noqa: E402

__all__ = ['pb', 'quiet']
