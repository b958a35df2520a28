"""Simulation check of grasps in pybullet (paper Sec. 4.2 protocol, `paper` and `robust` profiles).

Public API: Verifier, VerifierConfig, GraspCandidate, VerificationResult, make_object. Names are imported on
first use so that worker processes, which need only the simulation side, do not pay for torch.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_EXPORTS = {
    'Verifier': '.verifier',
    'VerifierConfig': '.config',
    'GraspCandidate': '.results',
    'VerificationResult': '.results',
    'make_object': '.objects',
    'SimObject': '.objects',
    'render_grasp': '.render',
}
__all__ = ['GraspCandidate', 'SimObject', 'VerificationResult', 'Verifier', 'VerifierConfig', 'make_object',
           'render_grasp']

if TYPE_CHECKING:
    from .config import VerifierConfig
    from .objects import SimObject, make_object
    from .render import render_grasp
    from .results import GraspCandidate, VerificationResult
    from .verifier import Verifier


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name], __name__), name)
    raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
