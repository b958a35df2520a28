"""Transitional alias, not part of the layout: the diffusion planner lives in planning/diffusion.py.

Kept only because test/test_training.py (being rewritten with the model) still imports it from here; delete this
file once that import reads `unimorph_grasp_ros.planning.diffusion`. The import-direction test names it as the one
exception.
"""

from ..planning.diffusion import DEFAULT_CHECKPOINT, DiffusionPlanner, contact_gap, load_model

__all__ = ['DEFAULT_CHECKPOINT', 'DiffusionPlanner', 'contact_gap', 'load_model']
