"""How an RL policy's output becomes the envs' action: one mapping shared by training (JAX) and evaluation (NumPy).

Policies output ``a`` in [-1, 1]^17 (brax's tanh-squashed Gaussian); the env takes joint targets in radians.  The
target is an offset from the task's start pose, scaled by each joint's half range of motion::

    target = clip(nominal + scale * a * (upper - lower) / 2, lower, upper)

so ``a = 0`` holds the cradle pose and ``scale = 1`` can reach every joint limit from the middle of its range.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import numpy as np


@dataclass(frozen=True)
class ActionMap:
    """The mapping above for one task (all arrays 17, rad, canonical joint order)."""

    nominal: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    scale: float

    def targets(self, a: Any, xp: Any = np) -> Any:
        half = xp.asarray((self.upper - self.lower) / 2.0)
        return xp.clip(xp.asarray(self.nominal) + self.scale * a * half, xp.asarray(self.lower),
                       xp.asarray(self.upper))  # fmt: skip

    def to_dict(self) -> dict[str, Any]:
        return {"nominal": self.nominal.tolist(), "lower": self.lower.tolist(), "upper": self.upper.tolist(),
                "scale": float(self.scale)}  # fmt: skip

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> ActionMap:
        nominal, lower, upper = (np.asarray(d[k], dtype=np.float64) for k in ("nominal", "lower", "upper"))
        return cls(nominal, lower, upper, float(d["scale"]))
