"""Safety policies of the real hand, each a small state machine fed by every state read.

* :class:`ThermalPolicy`: at ``limit_c`` (default 70 °C), read ``confirm_reads`` times in a row, the hand holds with
  torque off (all motors by default, so a hot finger does not leave the others fighting an object), latched until
  every motor is ``hysteresis_c`` below.
* :class:`OverloadPolicy`: a motor that reports overload / electrical shock is rebooted (Dynamixel) or re-armed
  (Feetech), then its mode, effort cap, goal and torque are restored; rate-limited, and it gives up after a few.
* :class:`StaleReadGuard`: a motor whose last good read is older than ``max_age_s`` must not be commanded from
  stale numbers: the hand stops with a message naming it.
* :class:`CommandWatchdog`: no fresh command for ``timeout_s`` -> the sink holds where the hand is.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from orca.errors import OrcaError


class MotorsNotRespondingError(OrcaError):
    """Motors stopped answering (power lost, cable pulled, id changed)."""


class MotorFaultError(OrcaError):
    """A motor keeps faulting after recovery attempts."""


@dataclass
class ThermalPolicy:
    limit_c: float = 70.0
    hysteresis_c: float = 10.0
    hold_all: bool = True
    latched: bool = False
    hot_ids: list[int] = field(default_factory=list)
    trips: int = 0
    #: trip only on this many fresh readings in a row at the limit (one reading can be a read error)
    confirm_reads: int = 3
    _hot_reads: dict[int, int] = field(default_factory=dict)

    @property
    def resume_below_c(self) -> float:
        return self.limit_c - self.hysteresis_c

    def update(self, ids: Sequence[int], temperatures: np.ndarray, fresh: np.ndarray | None = None) -> str | None:
        """Returns ``"trip"`` when the hold starts, ``"clear"`` when it ends, else None.  ``fresh`` says which
        temperatures came from this read (a stale one never counts towards a trip)."""
        temps = np.asarray(temperatures, dtype=np.float64)
        if not self.latched and not (temps >= self.limit_c).any():
            if self._hot_reads:
                self._hot_reads.clear()
            return None  # the common case, kept cheap: it runs on every tick
        valid = ~np.isnan(temps)
        if not valid.any():
            return None
        if not self.latched:
            new = np.ones(len(temps), dtype=bool) if fresh is None else np.asarray(fresh, dtype=bool)
            for i, t, v, f in zip(ids, temps, valid, new, strict=True):
                if v and t >= self.limit_c:
                    if f:
                        self._hot_reads[i] = self._hot_reads.get(i, 0) + 1
                else:
                    self._hot_reads.pop(i, None)
            hot = [i for i in ids if self._hot_reads.get(i, 0) >= self.confirm_reads]
            if hot:
                self.latched = True
                self.hot_ids = hot
                self.trips += 1
                self._hot_reads.clear()
                return "trip"
            return None
        if float(np.nanmax(temps)) <= self.resume_below_c:
            self.latched = False
            self.hot_ids = []
            return "clear"
        self.hot_ids = [i for i, t, v in zip(ids, temps, valid, strict=True) if v and t > self.resume_below_c]
        return None

    def message(self, temps_by_id: dict[int, float]) -> str:
        hot = ", ".join(f"motor {i} at {temps_by_id.get(i, float('nan')):.0f} °C" for i in self.hot_ids)
        return (
            f"thermal hold: {hot} reached the {self.limit_c:.0f} °C limit; torque is off until every motor is "
            f"below {self.resume_below_c:.0f} °C (lower the effort or give the hand rest)"
        )


@dataclass
class OverloadPolicy:
    min_interval_s: float = 2.0
    report_after: int = 3
    give_up_after: int = 5
    reboots: dict[int, int] = field(default_factory=dict)
    last: dict[int, float] = field(default_factory=dict)

    def may_recover(self, motor_id: int, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        if self.reboots.get(motor_id, 0) >= self.give_up_after:
            raise MotorFaultError(
                f"motor {motor_id} overloaded {self.reboots[motor_id]} times and was rebooted each time: "
                "something blocks the finger or the tendon is too tight; free it, check `orca tension`, reconnect"
            )
        return now - self.last.get(motor_id, -1e9) >= self.min_interval_s

    def record(self, motor_id: int, now: float | None = None) -> int:
        self.reboots[motor_id] = self.reboots.get(motor_id, 0) + 1
        self.last[motor_id] = time.monotonic() if now is None else now
        return self.reboots[motor_id]

    @property
    def total(self) -> int:
        return sum(self.reboots.values())


@dataclass
class StaleReadGuard:
    max_age_s: float = 0.25

    def stale(self, ids: Sequence[int], ages: np.ndarray) -> list[int]:
        return [i for i, a in zip(ids, ages, strict=True) if a > self.max_age_s]


@dataclass
class CommandWatchdog:
    timeout_s: float = 0.5
    last_command: float = field(default_factory=time.monotonic)
    trips: int = 0
    holding: bool = False

    def feed(self, now: float | None = None) -> None:
        self.last_command = time.monotonic() if now is None else now
        self.holding = False

    def expired(self, now: float | None = None) -> bool:
        now = time.monotonic() if now is None else now
        if self.timeout_s > 0 and not self.holding and now - self.last_command > self.timeout_s:
            self.holding = True
            self.trips += 1
            return True
        return False
