"""One read of every motor (``MotorState``): a plain record shared by the real hand, the mock and the simulated
hand, so it lives in the core layer that all three import down to."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class MotorState:
    """One read of every motor, chain order.  ``fresh`` says which values came from this read."""

    t: float
    position: np.ndarray
    velocity: np.ndarray
    current_ma: np.ndarray
    load: np.ndarray
    temperature_c: np.ndarray
    voltage_v: np.ndarray
    error: np.ndarray
    fresh: np.ndarray
    age_s: np.ndarray
