"""Range-of-motion calibration: drive each joint into its hard stops under a current limit and record where they are.

For every step of the hand model's ``calibration.sequence`` (thumb joints one at a time, then all abductions, all
MCPs, all PIPs, then the wrist):

1. torque off everywhere, effort cap (``current_ma``; the wrist its own) on the step's motors, torque on there;
2. keep each motor's goal ``step_size_rad`` ahead of where it is, in the flex or extend direction (inverted joints
   turn the other way), so it runs until the tendon stalls at the stop with the capped current;
3. a motor has stalled when its reads have stayed within ``threshold_rad`` for ``num_stable`` reads and at least
   ``stable_time_s``; then its torque is released, the tendon relaxes onto the stop, and the position read after
   ``release_s`` is the limit (a tension-free reading);
4. once both limits of a motor exist they are validated against the hand model's travel baseline (too little
   travel -> re-drive with more current, ``retries`` times, then a clear rejection; far too much -> rejection);
5. the calibration file is written atomically after every step, so an interrupted run keeps every finished step
   and the next run resumes after it.  While a *complete* calibration exists, the steps go to
   ``<name>.partial.yaml`` instead and replace it only once the new calibration is finished: an interrupted
   ``--force`` run keeps the old file working.

Feetech motors count one turn (0..4095) only, so before a motor is driven its Homing_Offset is set to make the
present position read mid-range, and afterwards the calibrated range is centred: no limit sits near the wrap.
"""

from __future__ import annotations

import copy
import math
import time
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from orca.core.joints import JOINT_INDEX, JOINT_NAMES
from orca.errors import OrcaError
from orca.hardware.calibration_store import CalibrationData, CalibrationFileError, progress_path
from orca.hardware.link import PortLostError

if TYPE_CHECKING:
    from orca.hardware.hand import OrcaHand

TWO_PI = 2 * math.pi


class CalibrationError(OrcaError):
    """A calibration step could not finish (no stop reached, motor lost)."""


class CalibrationRejected(CalibrationError):
    """The measured limits are implausible for this hand."""


@dataclass(frozen=True)
class CalibrationEvent:
    kind: str  # started, step_started, step_skipped, limit_recorded, joint_calibrated, retry, step_done, done, aborted
    step: int = 0
    total: int = 0
    joint: str = ""
    motor_id: int = 0
    value: float = float("nan")
    message: str = ""


Progress = Callable[[CalibrationEvent], None]


def _center_feetech(hand, ids: list[int]) -> dict[int, int]:
    """Set Homing_Offset so each motor reads 2048 where it is now; returns the offsets written."""
    chain = hand.chain
    chain.set_torque(False, ids)
    state = chain.read_state(ids)
    current = chain.read_register("Homing_Offset", ids)
    offsets = {}
    for i in ids:
        raw = chain.raw_ticks(i, float(state.position[chain.index[i]]))
        actual = raw + current.get(i, 0)  # Present = actual - offset
        off = ((actual - 2048 + 2048) % 4096) - 2048
        offsets[i] = max(-2047, min(2047, off))
    chain.write_register("Lock", 0, ids)
    chain.write_register("Homing_Offset", offsets, ids)
    chain.write_register("Lock", 1, ids)
    for i in ids:
        chain.reset_frame(i)
    chain.read_state(ids)
    return offsets


def _recentre_feetech(hand, motor_id: int, data: CalibrationData) -> None:
    """Shift a fully calibrated Feetech motor's frame so its range is centred on 2048 (far from the wrap)."""
    chain = hand.chain
    lim = data.motors[motor_id]
    step = chain.models[chain.index[motor_id]].rad_per_step
    shift = chain.raw_ticks(motor_id, (lim.lower + lim.upper) / 2) - 2048  # type: ignore[operator]
    if shift == 0:
        return
    old = lim.homing_offset or 0
    new = max(-2047, min(2047, ((old + shift + 2048) % 4096) - 2048))
    applied = new - old
    chain.set_torque(False, [motor_id])
    chain.write_register("Lock", 0, [motor_id])
    chain.write_register("Homing_Offset", new, [motor_id])
    chain.write_register("Lock", 1, [motor_id])
    lim.lower -= applied * step
    lim.upper -= applied * step
    lim.homing_offset = new
    chain.reset_frame(motor_id)
    chain.set_window(motor_id, lim.lower - 0.2, lim.upper + 0.2)
    chain.read_state([motor_id])


def _validate(hand, joint: str, motor_id: int, lower: float, upper: float) -> str | None:
    p = hand.model.calibration
    travel = upper - lower
    baseline = math.radians(hand.model.motor_travel_deg.get(joint, 0.0))
    if travel < p.min_travel_rad or (baseline and travel < 0.1 * baseline):
        exp = f", expected about {baseline:.2f}" if baseline else ""
        return f"only {travel:.3f} rad between its hard stops{exp}"
    if baseline and travel > 1.5 * baseline:
        return f"{travel:.2f} rad between its stops, over 1.5x the expected {baseline:.2f} (slack or broken tendon?)"
    return None


def _torque_off(chain, motor_id: int) -> None:
    """Release one motor, insisting: a lost acknowledgement would leave it pressing on the stop."""
    for _ in range(5):
        if not chain.set_torque(False, [motor_id]):
            return
    raise CalibrationError(f"motor {motor_id} does not confirm torque off: check power and cables")


def _drive(
    hand,
    motors: dict[int, int],
    current_ma: dict[int, float],
    *,
    release_s: float,
) -> dict[int, float]:
    """Drive ``{motor_id: direction}`` into their stops; returns the released (tension-free) stop positions."""
    chain = hand.chain
    p = hand.model.calibration
    ids = list(motors)
    chain.set_torque(False)
    chain.set_mode("current_based_position", ids)
    chain.set_effort_limit([current_ma[i] for i in ids], ids)
    state = chain.read_state(ids)
    target = state.position.copy()
    mask = np.zeros(chain.n, dtype=bool)
    for i in ids:
        mask[chain.index[i]] = True
    chain.write_goal_positions(target, mask)
    failed = list(ids)
    for _ in range(3):
        failed = chain.set_torque(True, failed)
        if not failed:
            break
    if failed:
        raise CalibrationError(f"motors {', '.join(map(str, failed))} did not confirm torque on: check power")
    buffers: dict[int, deque[tuple[float, float]]] = {i: deque() for i in ids}
    start_pos = {i: float(state.position[chain.index[i]]) for i in ids}
    pending = set(ids)
    t0 = time.monotonic()
    while pending:
        now = time.monotonic()
        if now - t0 > p.step_timeout_s:
            names = ", ".join(f"{JOINT_NAMES[chain.index[i]]} (motor {i})" for i in sorted(pending))
            raise CalibrationError(
                f"{names} did not reach a hard stop within {p.step_timeout_s:.0f} s: check that the tendon is "
                "attached and the motor turns, then run `orca calibrate` again (finished steps are kept)"
            )
        state = chain.read_state(sorted(pending))
        hot = [(i, float(state.temperature_c[chain.index[i]])) for i in pending
               if state.temperature_c[chain.index[i]] >= hand.thermal.limit_c]  # fmt: skip
        if hot:
            i, temp = hot[0]
            raise CalibrationError(
                f"{JOINT_NAMES[chain.index[i]]} (motor {i}) reached {temp:.0f} °C while pressing on its stop "
                f"(limit {hand.thermal.limit_c:.0f} °C): let the hand cool, then run `orca calibrate` again "
                "(finished steps are kept)"
            )
        for i in list(pending):
            k = chain.index[i]
            if not state.fresh[k]:
                continue
            pos = float(state.position[k])
            if abs(pos - start_pos[i]) > 2 * TWO_PI:
                raise CalibrationError(
                    f"{JOINT_NAMES[k]} (motor {i}) turned two full turns without meeting a stop: the tendon is slack "
                    "or broken; fix it and tension the hand (`orca tension`)"
                )
            buf = buffers[i]
            buf.append((now, pos))
            # the window: the last stable_time_s of reads, and never fewer than num_stable of them
            while len(buf) > p.num_stable and now - buf[1][0] >= p.stable_time_s:
                buf.popleft()
            if len(buf) >= p.num_stable and now - buf[0][0] >= p.stable_time_s:
                first = buf[0][1]
                if all(abs(x - first) < p.threshold_rad for _, x in buf):
                    pending.discard(i)
                    _torque_off(chain, i)
                    continue
            target[k] = pos + motors[i] * p.step_size_rad
        if pending:
            chain.write_goal_positions(target, np.array([chain.ids[k] in pending for k in range(chain.n)]))
        if p.step_period_s > 0:
            time.sleep(p.step_period_s)
    time.sleep(release_s)  # released tendons relax onto the stops
    # average three fresh reads per motor (a missed read must not bring back the pressed position)
    samples: dict[int, list[float]] = {i: [] for i in ids}
    deadline = time.monotonic() + 2.0
    while any(len(v) < 3 for v in samples.values()):
        if time.monotonic() > deadline:
            lost = [i for i, v in samples.items() if not v]
            if lost:
                raise CalibrationError(f"motors {', '.join(map(str, lost))} stopped answering: check power and cables")
            break
        state = chain.read_state([i for i, v in samples.items() if len(v) < 3])
        for i in ids:
            k = chain.index[i]
            if state.fresh[k] and len(samples[i]) < 3:
                samples[i].append(float(state.position[k]))
    stops = {i: float(np.mean(v)) for i, v in samples.items()}
    return stops


def calibrate_hand(
    hand: OrcaHand,
    *,
    force: bool = False,
    joints: list[str] | None = None,
    progress: Progress | None = None,
    release_s: float = 0.05,
) -> CalibrationData:
    """Calibrate ``hand`` (connected) and return the new calibration; resumes unless ``force``."""
    notify: Progress = progress or (lambda e: None)
    hand._require_connected()
    model = hand.model
    chain = hand._require_chain()
    if joints:
        bad = [j for j in joints if j not in JOINT_INDEX]
        if bad:
            from orca.core.joints import unknown_joint_message

            raise CalibrationError(unknown_joint_message(bad))
    main = Path(hand.calibration_path)
    partial = progress_path(main)
    data = None if force else _resume(partial, model)
    work = partial if data is not None or _complete_file(main, model) else main
    if data is None and not force and hand.calibration is not None:
        data = copy.deepcopy(hand.calibration)
    if data is None:
        data = CalibrationData.for_model(model)
    selected = set(joints) if joints else set(JOINT_NAMES)
    seq = sorted(model.calibration.sequence, key=lambda s: s.step)
    if joints:  # recalibrating some joints: forget their limits and the steps that measured them
        for j in selected:
            data.motors.pop(model.motor_ids[JOINT_INDEX[j]], None)
        data.steps_done = [s.step for s in seq if s.step in data.steps_done and not set(s.joints) & selected]
    if model.family == "feetech":
        _check_feetech_offsets(hand, data)
    steps = [s for s in seq if set(s.joints) & selected]
    total = len(steps)
    notify(CalibrationEvent("started", total=total, message=f"{total} steps, file {work}"))
    hand._torque = False
    chain.set_torque(False)
    hand._clear_old_overheat()  # a flag latched by an earlier run (or another program) would refuse torque-on
    try:
        if model.family == "feetech":
            fresh = [
                model.motor_ids[JOINT_INDEX[j]] for j in selected
                if model.motor_ids[JOINT_INDEX[j]] not in data.motors
                or (data.motors[model.motor_ids[JOINT_INDEX[j]]].lower is None
                    and data.motors[model.motor_ids[JOINT_INDEX[j]]].upper is None)
            ]  # fmt: skip
            if fresh:
                for i, off in _center_feetech(hand, sorted(fresh)).items():
                    data.limits(i).homing_offset = off
        for n, step in enumerate(steps, 1):
            if step.step in data.steps_done:
                notify(CalibrationEvent("step_skipped", n, total, message=f"step {step.step} done in an earlier run"))
                continue
            todo = {j: d for j, d in step.joints.items() if j in selected}
            notify(CalibrationEvent("step_started", n, total, message=", ".join(f"{j} {d}" for j, d in todo.items())))
            _run_step(hand, data, todo, n, total, notify, release_s, work)
            data.steps_done.append(step.step)
            data.complete = data.is_complete_for([model.motor_ids[JOINT_INDEX[j]] for j in JOINT_NAMES])
            _ratios(model, data)
            data.save(work)
            notify(CalibrationEvent("step_done", n, total))
    except (KeyboardInterrupt, OrcaError, PortLostError) as e:
        _release(hand)
        hand.set_calibration(data if data.motors else hand.calibration)
        notify(CalibrationEvent("aborted", message=str(e) or type(e).__name__))
        raise
    chain.set_effort_limit(list(hand._effort_ma))
    _release(hand)
    data.save(main)  # the finished run replaces the old calibration in one atomic rename
    if partial.exists():
        partial.unlink()
    hand.set_calibration(data)
    notify(CalibrationEvent("done", total, total, message=f"saved {main}"))
    return data


def _complete_file(path: Path, model) -> bool:
    """Whether ``path`` holds a complete calibration of ``model`` (one worth keeping until a new one is done)."""
    try:
        data = CalibrationData.load(path)
    except (OSError, CalibrationFileError):
        return False
    return data.matches(model) is None and data.is_complete_for(list(model.motor_ids))


def _resume(partial: Path, model) -> CalibrationData | None:
    """The finished steps of an interrupted run that kept a complete calibration aside (None if there are none)."""
    try:
        data = CalibrationData.load(partial)
    except (OSError, CalibrationFileError):
        return None
    return data if data.matches(model) is None else None


def _ratios(model, data: CalibrationData) -> None:
    for j, (lo, hi) in zip(JOINT_NAMES, model.rom, strict=True):
        lim = data.motors.get(model.motor_ids[JOINT_INDEX[j]])
        if lim is not None and lim.complete:
            data.ratios[j] = (lim.upper - lim.lower) / (hi - lo)  # type: ignore[operator]
        else:
            data.ratios.pop(j, None)


def _release(hand) -> None:
    try:
        if hand.chain is not None and not hand._lost:
            hand.chain.set_torque(False)
    except (OrcaError, OSError):
        pass
    hand._torque = False


def _check_feetech_offsets(hand, data: CalibrationData) -> None:
    """A Feetech limit is only valid with the Homing_Offset it was measured with; drop motors whose offset moved."""
    ids = [i for i, lim in data.motors.items() if lim.homing_offset is not None]
    if not ids:
        return
    now = hand.chain.read_register("Homing_Offset", ids)
    seq = hand.model.calibration.sequence
    for i in ids:
        if i in now and now[i] != data.motors[i].homing_offset:
            j = JOINT_NAMES[hand.model.motor_ids.index(i)]
            data.motors.pop(i)
            data.steps_done = [s.step for s in seq if s.step in data.steps_done and j not in s.joints]


def _run_step(hand, data: CalibrationData, todo: Mapping[str, str], n: int, total: int, notify: Progress,
              release_s: float, work: Path) -> None:  # fmt: skip
    model = hand.model
    p = model.calibration
    attempt = 0
    directions: dict[int, int] = {}
    joints_of: dict[int, str] = {}
    for j, d in todo.items():
        k = JOINT_INDEX[j]
        sign = 1 if d == "flex" else -1
        if model.motor_inverted[k]:
            sign = -sign
        directions[model.motor_ids[k]] = sign
        joints_of[model.motor_ids[k]] = j
    base = {i: (p.wrist_current_ma if joints_of[i] == "wrist" else p.current_ma) for i in directions}
    remaining = dict(directions)
    while remaining:
        current = {i: min(model.max_current_ma if joints_of[i] != "wrist" else 10 * base[i],
                           base[i] + attempt * p.retry_current_step_ma) for i in remaining}  # fmt: skip
        stops = _drive(hand, remaining, current, release_s=release_s)
        retry: dict[int, int] = {}
        for i, value in stops.items():
            j = joints_of[i]
            lim = data.limits(i)
            if remaining[i] > 0:
                lim.upper = value
            else:
                lim.lower = value
            notify(
                CalibrationEvent(
                    "limit_recorded",
                    n,
                    total,
                    j,
                    i,
                    value,
                    f"{j} {'upper' if remaining[i] > 0 else 'lower'} stop at {value:+.4f} rad",
                )
            )
            if lim.complete:
                problem = _validate(hand, j, i, lim.lower, lim.upper)  # type: ignore[arg-type]
                if problem is None:
                    notify(CalibrationEvent("joint_calibrated", n, total, j, i, lim.upper - lim.lower))  # type: ignore[operator]
                    if model.family == "feetech":
                        _recentre_feetech(hand, i, data)
                elif attempt < p.retries:
                    notify(
                        CalibrationEvent("retry", n, total, j, i, message=f"{j}: {problem}; retrying with more current")
                    )
                    retry[i] = remaining[i]
                else:
                    if remaining[i] > 0:
                        lim.upper = None
                    else:
                        lim.lower = None
                    data.save(work)
                    raise CalibrationRejected(
                        f"{j} (motor {i}): {problem} after {p.retries} retries; check the tendon (it may be slack, "
                        "snagged or off its pulley), tension the hand with `orca tension`, and calibrate again"
                    )
        remaining = retry
        attempt += 1
