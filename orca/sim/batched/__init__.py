"""Batched simulation on MuJoCo MJX (JAX): the Gymnasium envs' twins for GPU-parallel RL (the ``rl`` extra).

``MjxHandRight`` (``OrcaHandRight-v1``) and ``MjxCubeOrientation`` (``OrcaHandRightCubeOrientation-v1``) load
on first use, so ``import orca.sim.batched`` costs nothing and imports no JAX.
"""

from __future__ import annotations

from importlib import import_module
from typing import Any

_CLASSES = {
    "MjxSimEnv": "orca.sim.batched.env",
    "MjxHandRight": "orca.sim.batched.env",
    "MjxCubeOrientation": "orca.sim.batched.cube",
}

__all__ = sorted(_CLASSES)


def __getattr__(name: str) -> Any:
    module = _CLASSES.get(name)
    if module is None:
        raise AttributeError(f"module 'orca.sim.batched' has no attribute {name!r}")
    return getattr(import_module(module), name)
