"""The closed joint loop of encoder hands: a PI trim on top of the motors' own position control.

What orca_core engages on an encoder hand, and what this does too: each motor still runs its internal position
PID on its own encoder; the host measures the *joint* (the encoder past the tendon, so slack, stretch and friction
show up as an error the motor cannot see) and shifts the joint target by a correction

    correction = clip(Kp * e + Ki * integral(e), -c_max, +c_max),    e = target - measured

that is then mapped to motor positions as usual.  Kp is dimensionless (a joint radian of correction per radian of
error; 1 would command the whole error every tick), Ki per second.  Anti-windup is conditional integration: while
the output sits at the clamp and the error pushes further, the integral holds, so the banked integral never
exceeds ``c_max`` (whatever it banks is paid back as overshoot on release: keep it a trim).  No D term: the motor
loop is damped already and a derivative of a 14-bit encoder is mostly noise.

Defaults (orca_core 0.12.0's tuning): Kp 0.5, Ki 2.0 /s, c_max 15 degrees; the thumb's cmc and abd joints, more
stiffly coupled, Kp 0.35.  The encoder-freshness tiers are also theirs: older than 50 ms the integral holds, older
than 200 ms the trim is dropped (the plain motor target), older than 1 s the loop switches itself off.
"""

from __future__ import annotations

import math

import numpy as np

from orca.core.joints import JOINT_INDEX, NUM_JOINTS

DEFAULT_KP = 0.5
DEFAULT_KI = 2.0
DEFAULT_CORRECTION_MAX = math.radians(15.0)
KP_OVERRIDES = {"thumb_cmc": 0.35, "thumb_abd": 0.35}
DT_MIN_S, DT_MAX_S = 0.001, 0.050
HOLD_INTEGRAL_AFTER_S = 0.050
DROP_TRIM_AFTER_S = 0.200
STOP_LOOP_AFTER_S = 1.0


def default_gains() -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    kp = np.full(NUM_JOINTS, DEFAULT_KP)
    for j, v in KP_OVERRIDES.items():
        kp[JOINT_INDEX[j]] = v
    return kp, np.full(NUM_JOINTS, DEFAULT_KI), np.full(NUM_JOINTS, DEFAULT_CORRECTION_MAX)


class JointTrim:
    """Per-joint PI (vectorised, JOINT_NAMES order); ``active`` masks the joints with a live encoder."""

    def __init__(self, active: np.ndarray | None = None) -> None:
        self.kp, self.ki, self.cmax = default_gains()
        self.active = np.ones(NUM_JOINTS, dtype=bool) if active is None else np.asarray(active, dtype=bool)
        self.integral: np.ndarray = np.zeros(NUM_JOINTS)
        self.correction: np.ndarray = np.zeros(NUM_JOINTS)
        self.hold_integral = False

    def set_gains(self, kp: float | np.ndarray | None = None, ki: float | np.ndarray | None = None,
                  correction_max: float | np.ndarray | None = None) -> None:  # fmt: skip
        """Scalars broadcast; arrays are per joint.  All must be finite and >= 0 (validated before any is set)."""
        new = []
        for name, value, old in (
            ("kp", kp, self.kp),
            ("ki", ki, self.ki),
            ("correction_max", correction_max, self.cmax),
        ):
            arr = old if value is None else np.broadcast_to(np.asarray(value, dtype=float), (NUM_JOINTS,)).copy()
            if not np.all(np.isfinite(arr)) or np.any(arr < 0):
                raise ValueError(f"joint loop gain {name} must be finite and >= 0, got {value}")
            new.append(arr)
        self.kp, self.ki, self.cmax = new
        self.integral = np.where(self.ki > 0, self.integral, 0.0)

    def reset(self) -> None:
        self.integral[:] = 0.0
        self.correction[:] = 0.0

    def step(self, target: np.ndarray, measured: np.ndarray, dt: float) -> np.ndarray:
        """The correction (rad) to add to ``target``; joints inactive or without a measurement get none."""
        dt = float(np.clip(dt, DT_MIN_S, DT_MAX_S))
        live = self.active & np.isfinite(measured)
        err = np.where(live, np.asarray(target) - np.nan_to_num(measured), 0.0)
        unsat = self.kp * err + self.ki * self.integral
        if not self.hold_integral:
            pushing = (np.abs(unsat) >= self.cmax) & (np.sign(err) == np.sign(unsat))
            self.integral = np.where(live & ~pushing, self.integral + err * dt, self.integral)
            self.integral = np.where(self.ki > 0, self.integral, 0.0)
        u = np.clip(self.kp * err + self.ki * self.integral, -self.cmax, self.cmax)
        self.correction = np.where(live, u, 0.0)
        return self.correction.copy()
