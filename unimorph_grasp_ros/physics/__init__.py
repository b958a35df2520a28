"""Simulation check of grasps in pybullet (paper Sec. 4.2 protocol, `paper` and `robust` profiles).

Three rooms: `sim/` is what a worker process runs (pybullet world, protocol, pool, config, results; it imports
neither torch nor the morphology package), `shapes/` builds objects' collision shapes (meshes, point clouds,
decomposition, hulls, mass), and the caller side turns a Hand and grasp candidates into what the workers need
(parts_builder, task_builder) behind the `Verifier` facade. Public API below; names are imported on first use so
that worker processes do not pay for torch.
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING

_EXPORTS = {
    'Verifier': '.verifier',
    'VerifierConfig': '.sim.config',
    'GraspCandidate': '.sim.verdicts',
    'VerificationResult': '.sim.verdicts',
    'make_object': '.shapes.sim_object',
    'SimObject': '.shapes.sim_object',
    'render_grasp': '.render_grasp',
    'load_points': '.shapes.sim_object',
    'is_cloud_file': '.shapes.sim_object',
    'PROFILES': '.sim.config',
}
__all__ = ['PROFILES', 'GraspCandidate', 'SimObject', 'VerificationResult', 'Verifier', 'VerifierConfig',
           'is_cloud_file', 'load_points', 'make_object', 'render_grasp']

if TYPE_CHECKING:
    from .render_grasp import render_grasp
    from .shapes.sim_object import SimObject, is_cloud_file, load_points, make_object
    from .sim.config import PROFILES, VerifierConfig
    from .sim.verdicts import GraspCandidate, VerificationResult
    from .verifier import Verifier


def __getattr__(name: str):
    if name in _EXPORTS:
        return getattr(importlib.import_module(_EXPORTS[name], __name__), name)
    raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
