"""Gymnasium environments of the simulated Orcahand, one module per task family (ids from ``conf/task``).

``import orca.sim`` registers the ids with Gymnasium; the classes load on first use.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

_CLASSES = {
    "OrcaSimEnv": "orca.sim.envs.base",
    "OrcaHandRight": "orca.sim.envs.hand",
    "OrcaHandLeft": "orca.sim.envs.hand",
    "OrcaHandRightCubeOrientation": "orca.sim.envs.cube",
    "OrcaHandLeftCubeOrientation": "orca.sim.envs.cube",
}

__all__ = sorted(_CLASSES)


def __getattr__(name: str) -> Any:
    module = _CLASSES.get(name)
    if module is None:
        raise AttributeError(f"module 'orca.sim.envs' has no attribute {name!r}")
    return getattr(import_module(module), name)
