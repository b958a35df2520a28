"""Planners by name for one service: how each is built from the node's settings, and the built ones kept.

The node and `unimorph-grasp plan` build planners the same way (`PlannerOptions`), so the same request gets the
same candidates from both. AUTO is a PlannerChoice over every registered planner that builds.
"""

from __future__ import annotations

import threading
from collections.abc import Callable
from dataclasses import dataclass, field

from ..morphology import Hand
from ..planning import Planner, available_planners, make_planner
from .choice import AUTO, PREFERRED, PlannerChoice

PlannerFactory = Callable[[str], Planner]
NODE_OPTIMIZATION_STEPS = 75  # the node's optimization.steps: half the time to 5 robust grasps of the library's 150


@dataclass(frozen=True)
class PlannerOptions:
    """What the node's parameters (device, checkpoint, optimization.steps) and the CLI's options say about planners;
    `diffusion` holds further keywords of the diffusion planner (refine_steps, guidance: CLI only)."""

    device: str = 'cpu'
    checkpoint: str = ''  # '' = the shipped weights
    optimization_steps: int = NODE_OPTIMIZATION_STEPS
    diffusion: dict = field(default_factory=dict)

    def keywords(self, name: str) -> dict:
        """Constructor keywords of planner `name`: each planner takes only what it knows."""
        if name == 'optimization':
            return {'steps': int(self.optimization_steps)}
        if name == 'diffusion':
            return {'device': self.device, **({'checkpoint': self.checkpoint} if self.checkpoint else {}),
                    **self.diffusion}
        return {}

    def factory(self) -> PlannerFactory:
        return lambda name: make_planner(name, **self.keywords(name))

    def specialized(self, checkpoint: str) -> Planner:
        """The diffusion planner on a hand's own weights (grasp_service.weights), otherwise as configured."""
        return make_planner('diffusion', **{**self.keywords('diffusion'), 'checkpoint': checkpoint})


def planner_names() -> list[str]:
    """What a request or the `planner` parameter may name: every registered planner, and AUTO."""
    return available_planners() + [AUTO]


class PlannerCache:
    """Planners built on first use and kept for the service's life (a model checkpoint loads once); with a hand's
    own weights (grasp_service.weights.HandWeights), 'diffusion' and AUTO are built on them, once per file."""

    def __init__(self, factory: PlannerFactory, specialized: Callable[[str], Planner] | None = None):
        self._factory, self._specialized = factory, specialized
        self._lock = threading.Lock()
        self._planners: dict[tuple[str, str], Planner] = {}

    def get(self, name: str, weights: str | None = None) -> Planner:
        """The planner called `name` (on the specialized checkpoint `weights` where given and it has weights); AUTO
        chooses among the registered planners that build, the optimizer first (it needs no weights and serves any
        hand, so a new hand's first part is its), or the hand's own diffusion weights first (they measured better)."""
        weights = weights if weights and self._specialized is not None and name in (AUTO, 'diffusion') else None
        key = (name, weights or '')
        with self._lock:
            if key in self._planners:
                return self._planners[key]
        if name == AUTO:
            first = 'diffusion' if weights else PREFERRED
            names = sorted(available_planners(), key=lambda n: n != first)
            planner = PlannerChoice({n: self.get(n, weights) for n in names if not self.problem(n, weights)})
        else:
            planner = self._specialized(weights) if weights else self._factory(name)
        with self._lock:
            return self._planners.setdefault(key, planner)

    def problem(self, name: str, weights: str | None = None) -> str:
        """Why planner `name` cannot be built ('' if it can): a missing or unreadable checkpoint makes a planner
        unavailable, not the node unable to run. Other errors (a bad device, a bug) propagate. Not cached: a
        checkpoint put in place later is picked up."""
        from ..model.checkpoint import CheckpointError

        try:
            self.get(name, weights)
        except (FileNotFoundError, CheckpointError) as exc:
            return str(exc)
        except ValueError as exc:  # AUTO with no planner that builds; elsewhere a bad setting, which propagates
            if name != AUTO:
                raise
            return str(exc)
        return ''


def fixed_call_cost(planner: Planner, hand: Hand) -> bool:
    """Whether one call costs about the same whatever its size (planning.interface.Planner): AUTO answers for
    the planner a call for `hand` would most likely get."""
    if hasattr(planner, 'fixed_call_cost_for'):
        return planner.fixed_call_cost_for(hand)
    return bool(getattr(planner, 'fixed_call_cost', False))


def observer(planner: Planner, hand: Hand):
    """The search's `observe` for a planner that learns from verdicts (AUTO), else None."""
    observe = getattr(planner, 'observe', None)
    return None if observe is None else (lambda candidates, passed: observe(hand, candidates, passed))
