"""``MockOrcaHand``: the full hand interface, in memory, for scripts and tests without hardware.

Joints follow commands with a first-order lag (time constant ``tau_s``) so interpolated moves and "wait until
there" code behave as on a real hand; motor currents follow the position error and temperatures rise with current
and cool at rest, so diagnostics code has real numbers to read.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from typing import Any

import numpy as np

from orca.core.hand import BaseHand
from orca.core.hand_model import HandModel
from orca.core.joints import JOINT_NAMES, Side


class MockOrcaHand(BaseHand):
    """An in-memory Orcahand: same calls as :class:`orca.OrcaHand`, no serial port."""

    AMBIENT_C = 25.0

    def __init__(
        self, model: HandModel | None = None, *, hand: str = "dynamixel", side: Side = "right", tau_s: float = 0.0
    ) -> None:
        super().__init__(model, hand=hand, side=side)
        self.tau_s = tau_s
        self._q = self.model.neutral.copy()
        self._target = self._q.copy()
        self._temp = np.full(len(JOINT_NAMES), self.AMBIENT_C)
        self._last = time.monotonic()
        self._calibrated = False
        self.commands_sent = 0
        self._calibration: Any = None
        self._mode = "current_based_position"
        self._max_current: np.ndarray = np.full(len(JOINT_NAMES), float(self.model.max_current_ma))

    def _connect(self) -> None:
        self._last = time.monotonic()

    def _disconnect(self) -> None:
        pass

    def _advance(self) -> None:
        now = time.monotonic()
        dt, self._last = now - self._last, now
        if not self._torque:
            return
        alpha = 1.0 if self.tau_s <= 0 else 1.0 - np.exp(-dt / self.tau_s)
        self._q = self._q + alpha * (self._target - self._q)
        current = self.get_motor_current_array()
        heat = 2e-5 * current**2 * dt  # °C per mA² s
        cool = (self._temp - self.AMBIENT_C) * (1 - np.exp(-dt / 60.0))
        self._temp = self._temp + heat - cool

    def _read_positions(self) -> np.ndarray:
        self._advance()
        return self._q.copy()

    def _write_positions(self, q: np.ndarray) -> None:
        self._advance()
        self._target = np.clip(np.asarray(q, dtype=np.float64), self.model.lower, self.model.upper)
        self.commands_sent += 1
        if self.tau_s <= 0 and self._torque:
            self._q = self._target.copy()

    def _set_torque(self, enabled: bool) -> None:
        self._advance()
        if enabled:
            self._target = self._q.copy()

    # --- the diagnostics of the real hand ------------------------------------------------------------------
    def get_motor_current_array(self) -> np.ndarray:
        """Motor currents (mA) in canonical joint order: proportional to position error, capped at the limit."""
        if not self._torque:
            return np.zeros(len(JOINT_NAMES))
        return np.minimum(np.abs(self._target - self._q) * 2000.0, self._max_current)

    def get_motor_current(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        cur = self.get_motor_current_array()
        return dict(zip(self.model.motor_ids, cur.tolist(), strict=True)) if as_dict else cur

    def get_motor_temp(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor temperatures (°C), by motor id with ``as_dict=True``."""
        self._require_connected()
        self._advance()
        t = self._temp.copy()
        return dict(zip(self.model.motor_ids, t.tolist(), strict=True)) if as_dict else t

    def is_calibrated(self) -> bool:
        return self._calibrated

    def calibrate(self, **kwargs: Any) -> dict[str, tuple[float, float]]:
        """Mock calibration: the hard stops are the model's ROM; returns {joint: (lower, upper)} in radians."""
        self._require_connected()
        self._calibrated = True
        return {j: (float(lo), float(hi)) for j, (lo, hi) in zip(JOINT_NAMES, self.model.rom, strict=True)}

    def tension(self, **kwargs: Any) -> None:
        """Mock tensioning: winds every finger to its upper stop and back, as the routine does, then holds."""
        self._require_connected()
        self.enable_torque()
        start = self._read_positions()
        self.set_joint_positions(self.model.upper, num_steps=5, step_size=0.0)
        self.set_joint_positions(start, num_steps=5, step_size=0.0)

    def init_joints(self, move_to_neutral: bool = True, force_calibrate: bool = False) -> None:
        self.connect()
        if force_calibrate or not self._calibrated:
            self.calibrate()
        super().init_joints(move_to_neutral=move_to_neutral)

    def _sleep(self, seconds: float) -> None:
        if seconds > 0:
            time.sleep(seconds)

    # --- the rest of OrcaHand's calls (motor frame = joint angles in memory) ------------------------------------
    def _ids(self, motor_ids: Sequence[int]) -> list[int]:
        ids = list(self.model.motor_ids)
        try:
            return [ids.index(int(i)) for i in motor_ids]
        except ValueError:
            from orca.errors import OrcaError

            raise OrcaError(f"motor ids {list(motor_ids)} are not all this hand's ({ids})") from None

    def enable_torque(self, motor_ids: Sequence[int] | None = None) -> list[int]:  # type: ignore[override]
        """Torque on (the mock switches all motors together; ``motor_ids`` are checked); no id fails to confirm."""
        if motor_ids is not None:
            self._ids(motor_ids)
        super().enable_torque()
        return []

    def disable_torque(self, motor_ids: Sequence[int] | None = None) -> list[int]:  # type: ignore[override]
        if motor_ids is not None:
            self._ids(motor_ids)
        super().disable_torque()
        return []

    def set_calibration(self, data: Any) -> None:
        self._calibration = data
        self._calibrated = data is not None

    def set_max_current(self, current_ma: float | Sequence[float]) -> None:
        """Effort cap per motor (mA): caps the mock's currents."""
        self._max_current = np.broadcast_to(np.asarray(current_ma, dtype=np.float64), (len(JOINT_NAMES),)).copy()

    def set_control_mode(self, mode: str) -> None:
        if mode not in ("current_based_position", "position"):
            from orca.errors import OrcaError

            raise OrcaError(f"control mode must be current_based_position or position, not {mode!r}")
        self._mode = mode

    def read_state(self, goals_rad: np.ndarray | None = None) -> Any:
        """One read of every motor as :class:`orca.hardware.motors.MotorState` (after writing ``goals_rad``)."""
        from orca.core.motor_state import MotorState

        if goals_rad is not None:
            self._write_positions(np.asarray(goals_rad, dtype=np.float64))
        self._advance()
        n = len(JOINT_NAMES)
        cur = self.get_motor_current_array()
        return MotorState(time.monotonic(), self._q.copy(), np.zeros(n), cur, cur / np.maximum(self._max_current, 1),
                          self._temp.copy(), np.full(n, 12.0), np.zeros(n, dtype=np.int64), np.ones(n, dtype=bool),
                          np.zeros(n))  # fmt: skip

    def _by_id(self, arr: np.ndarray, as_dict: bool) -> np.ndarray | dict[int, float]:
        return dict(zip(self.model.motor_ids, (float(v) for v in arr), strict=True)) if as_dict else arr.copy()

    def get_motor_pos(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        return self._by_id(self.read_state().position, as_dict)

    def get_motor_load(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        return self._by_id(self.read_state().load, as_dict)

    def write_motor_pos(self, motor_ids: Sequence[int], positions_rad: Sequence[float]) -> None:
        target = self._target.copy()
        target[self._ids(motor_ids)] = np.asarray(positions_rad, dtype=np.float64)
        self._write_positions(target)

    def command(self, pose: Any, *, overlap: bool = False) -> Any:
        """Command ``pose`` and read the joints back (OrcaJointPositions).

        ``overlap`` is the real hand's split-phase bus tick; with no bus here it changes nothing."""
        from orca.core.types import OrcaJointPositions

        if pose is not None:
            self._write_positions(self._target_array(pose))
        return OrcaJointPositions.from_array(self._read_positions(), model=self.model, rom="clamp")

    def wait_until_cool(self, timeout_s: float = 600.0, poll_s: float = 0.5) -> None:
        """Returns at once: the mock has no thermal hold."""

    def stats(self) -> dict[str, float]:
        return {
            "commands_sent": float(self.commands_sent),
            "thermal_trips": 0.0,
            "fault_recoveries": 0.0,
            "commands_held": 0.0,
        }
