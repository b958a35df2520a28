"""The ROS-free core between the node and the planners: hands, verifiers, requests, the anytime search, cancel.

`GraspService` is what the node drives; tests drive it directly without DDS.
"""

from .core import Feedback, GraspService, HandStatus, Job, Outcome
from .executable import ExecutableGrasp, Translation
from .hands import HandEntry, HandOptions
from .request import GraspRequest, InvalidRequest, Settings, Status

__all__ = ['ExecutableGrasp', 'Feedback', 'GraspRequest', 'GraspService', 'HandEntry', 'HandOptions', 'HandStatus',
           'InvalidRequest', 'Job', 'Outcome', 'Settings', 'Status', 'Translation']
