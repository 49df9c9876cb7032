"""Tendon tensioning: wind every finger tendon against its stops, relax, then hold while the operator ratchets.

1. Current-based position mode with the calibration current on every finger motor (the wrist is left alone).
2. Wind: each motor's goal stays ``wind_step_rad`` ahead in the negative direction, updated every
   ``wind_period_s``, until it stalls (moves less than ``stall_threshold_rad`` for ``stall_window_s``) or
   ``wind_timeout_s`` passes; then the same in the positive direction.  The travel between the two stalls,
   compared with the hand model's baseline, says which tendons are slack (too much travel) or snagged (too little).
3. Ramp the effort cap from ``max_current_ma`` down to zero in ``ramp_steps`` over ``ramp_s``; torque off.
4. Hold with torque on at ``max_current_ma`` while the operator turns each spool's ratchet until its tendon is
   firm (``prompt`` blocks until they confirm); then torque off and the effort cap restored.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError
from orca.hardware.link import PortLostError

if TYPE_CHECKING:
    from orca.hardware.hand import OrcaHand


@dataclass(frozen=True)
class TensionEvent:
    phase: str  # winding, ramp, holding, released
    message: str = ""
    fraction: float = 0.0


@dataclass
class JointTension:
    joint: str
    motor_id: int
    travel_rad: float
    baseline_rad: float
    verdict: str  # ok, slack, tight, not_stalled

    @property
    def ratio(self) -> float:
        return self.travel_rad / self.baseline_rad if self.baseline_rad else math.nan


@dataclass
class TensionReport:
    joints: list[JointTension] = field(default_factory=list)
    held: bool = False

    def problems(self) -> list[JointTension]:
        return [j for j in self.joints if j.verdict != "ok"]

    def summary(self) -> str:
        bad = self.problems()
        if not bad:
            return f"{len(self.joints)} tendons wound to both stops; travel within 25 % of the baseline (stretch under the winding current included)"
        return "; ".join(f"{j.joint}: {j.verdict} ({j.travel_rad:.2f} rad, baseline {j.baseline_rad:.2f})" for j in bad)


def _wind(hand, ids: list[int], direction: int, *, step: float, period: float, window: float, threshold: float,
          timeout: float) -> dict[int, float | None]:  # fmt: skip
    chain = hand.chain
    mask = np.array([i in ids for i in chain.ids])
    history: dict[int, list[tuple[float, float]]] = {i: [] for i in ids}
    stalled: dict[int, float | None] = {}
    t0 = time.monotonic()
    while len(stalled) < len(ids):
        now = time.monotonic()
        state = chain.read_state(ids)
        target = state.position.copy()
        for i in ids:
            if i in stalled:
                continue
            k = chain.index[i]
            if not state.fresh[k]:
                continue
            h = history[i]
            h.append((now, float(state.position[k])))
            while len(h) > 2 and now - h[1][0] >= window:
                h.pop(0)
            if now - h[0][0] >= window and max(abs(x - h[0][1]) for _, x in h) < threshold:
                stalled[i] = float(np.mean([x for _, x in h]))
                continue
            target[k] = state.position[k] + direction * step
        if now - t0 > timeout:
            for i in ids:
                stalled.setdefault(i, None)
            break
        moving = mask & np.array([i not in stalled for i in chain.ids])
        if moving.any():
            chain.write_goal_positions(target, moving)
        time.sleep(period)
    return stalled


def tension_hand(
    hand: OrcaHand,
    *,
    prompt: Callable[[str], object] | None = None,
    progress: Callable[[TensionEvent], None] | None = None,
    hold: bool = True,
    wind_step_rad: float = 0.1,
    wind_period_s: float = 0.1,
    stall_window_s: float = 1.0,
    stall_threshold_rad: float = 0.01,
    wind_timeout_s: float = 20.0,
    ramp_steps: int = 20,
    ramp_s: float = 1.0,
) -> TensionReport:
    """Run the tensioning routine on a connected hand; returns what the winding measured."""
    notify = progress or (lambda e: None)
    chain = hand._require_chain()
    model = hand.model
    fingers = [(j, i) for j, i in zip(JOINT_NAMES, model.motor_ids, strict=True) if j != "wrist"]
    ids = [i for _, i in fingers]
    calib = model.calibration
    report = TensionReport()
    try:
        chain.set_torque(False)
        hand._clear_old_overheat()  # a flag latched by an earlier run would refuse torque-on
        chain.set_mode("current_based_position", ids)
        chain.set_effort_limit(calib.current_ma, ids)
        state = chain.read_state(ids)
        chain.write_goal_positions(state.position, np.array([i in ids for i in chain.ids]))
        chain.set_torque(True, ids)
        ends = {}
        for n, direction in enumerate((-1, +1)):
            notify(TensionEvent("winding", f"winding every finger tendon {'in' if direction < 0 else 'out'}", n / 2))
            ends[direction] = _wind(
                hand, ids, direction, step=wind_step_rad, period=wind_period_s, window=stall_window_s,
                threshold=stall_threshold_rad, timeout=wind_timeout_s,
            )  # fmt: skip
        for j, i in fingers:
            lo, hi = ends[-1].get(i), ends[+1].get(i)
            base = math.radians(model.motor_travel_deg.get(j, 0.0))
            if lo is None or hi is None:
                report.joints.append(JointTension(j, i, math.nan, base, "not_stalled"))
                continue
            travel = hi - lo
            verdict = "ok"
            if base and travel > 1.25 * base:
                verdict = "slack"
            elif base and travel < 0.75 * base:
                verdict = "tight"
            report.joints.append(JointTension(j, i, travel, base, verdict))
        notify(TensionEvent("ramp", "relaxing the tendons", 0.8))
        for s in range(ramp_steps, -1, -1):
            chain.set_effort_limit(max(1.0, model.max_current_ma * s / ramp_steps), ids)
            time.sleep(ramp_s / max(ramp_steps, 1))
        chain.set_torque(False, ids)
        if hold:
            state = chain.read_state(ids)
            chain.set_effort_limit(model.max_current_ma, ids)
            chain.write_goal_positions(state.position, np.array([i in ids for i in chain.ids]))
            chain.set_torque(True, ids)
            notify(TensionEvent("holding", "holding: turn each spool's ratchet until its tendon is firm", 0.9))
            if prompt is not None:
                prompt(
                    "The motors now hold the tendons. Turn each finger's top spool ratchet clockwise, click by "
                    "click, until its tendon is firm (not so tight that the finger bends), then press Enter"
                )
            report.held = True
    except (KeyboardInterrupt, OrcaError, PortLostError):
        _restore(hand, ids)
        raise
    _restore(hand, ids)
    notify(TensionEvent("released", report.summary(), 1.0))
    return report


def _restore(hand, ids: list[int]) -> None:
    try:
        if hand.chain is not None and not hand._lost:
            hand.chain.set_torque(False, ids)
            hand.chain.set_effort_limit(list(hand._effort_ma))
    except (OrcaError, OSError):
        pass
    hand._torque = False
