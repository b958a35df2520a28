"""Grasp planning behind one interface: planners propose candidates for a hand and an object cloud.

Planners are made by name (`make_planner`); the request path that verifies and ranks what they propose is
grasp_service (GraspService), the one path of the node, the CLI and the benchmarks.
"""

from .interface import PlannedGrasp, Planner
from .registry import available_planners, make_planner, planner_class, register_planner

__all__ = ['PlannedGrasp', 'Planner', 'available_planners', 'make_planner', 'planner_class', 'register_planner']
