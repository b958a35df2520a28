"""Grasp planning behind one interface: planners propose candidates, `plan` verifies and ranks them.

The node sees only this package: `make_planner(name)` and `plan(...)`; which planner runs is a parameter.
"""

from .interface import PlannedGrasp, Planner, PlanResult
from .pipeline import plan
from .registry import available_planners, make_planner, planner_class, register_planner

__all__ = ['PlanResult', 'PlannedGrasp', 'Planner', 'available_planners', 'make_planner', 'plan', 'planner_class',
           'register_planner']
