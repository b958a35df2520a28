"""Planners by name (the node's `planner` parameter): registration, construction, the list of names.

The built-in planners (planning.optimization, planning.diffusion) register on first use, so importing the
registry costs nothing and a planner whose dependencies are missing simply does not appear.
"""

from __future__ import annotations

import importlib

from .interface import Planner

BUILTIN = ('unimorph_grasp_ros.planning.optimization', 'unimorph_grasp_ros.planning.diffusion')
_REGISTRY: dict[str, type] = {}


def register_planner(name: str):
    """Class decorator: make a planner constructible by name."""
    def deco(cls):
        _REGISTRY[name] = cls
        cls.name = name
        return cls
    return deco


def planner_class(name: str) -> type:
    """The class registered as `name`; ValueError naming the available ones otherwise."""
    _load_builtin_planners()
    if name not in _REGISTRY:
        raise ValueError(f'unknown planner {name!r}; available: {sorted(_REGISTRY)}')
    return _REGISTRY[name]


def make_planner(name: str, **kwargs) -> Planner:
    return planner_class(name)(**kwargs)


def available_planners() -> list[str]:
    _load_builtin_planners()
    return sorted(_REGISTRY)


def _load_builtin_planners() -> None:
    for mod in BUILTIN:
        try:
            importlib.import_module(mod)
        except ModuleNotFoundError as exc:  # the planner's own module is absent: it is just not offered
            if exc.name is None or not mod.startswith(exc.name):
                raise
