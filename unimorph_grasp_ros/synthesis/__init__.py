"""Optimization-based grasp synthesis (DFC family): the baseline planner and the dataset engine."""

from .energy import EnergyWeights, GraspEnergy, ObjectField
from .engine import EngineConfig, ObjectResult, synthesize_object
from .handinfo import HandInfo, hand_info
from .optimizer import Candidates, OptimizerConfig, optimize

__all__ = [
    'Candidates', 'EnergyWeights', 'EngineConfig', 'GraspEnergy', 'HandInfo', 'ObjectField', 'ObjectResult',
    'OptimizerConfig', 'hand_info', 'optimize', 'synthesize_object',
]
