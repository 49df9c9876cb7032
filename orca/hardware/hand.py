"""``OrcaHand``: the real hand behind the same interface as the mock and the simulated hand.

What it adds to :class:`~orca.core.hand.BaseHand`:

* ``connect()`` finds the port (``port="auto"``), checks every motor answers with the expected model, loads the
  calibration, and never stiffens the hand;
* each state read is one sync read of positions, currents and temperatures for all 17 motors (fast sync read on
  Dynamixel firmware that has it), and runs the safety policies (:mod:`orca.hardware.safety`);
* every command is clamped into the ROM and into the calibrated motor limits, in every control mode; the neutral
  move never switches to single-turn position mode (the existing stack's neutral move can overrun a stop there);
* torque goes off on ``disconnect()``, at interpreter exit, and when the link is lost where it still can be sent.
"""

from __future__ import annotations

import atexit
import logging
import time
import weakref
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from orca.core.hand import BaseHand
from orca.core.hand_model import HandModel
from orca.core.joints import JOINT_NAMES, Side
from orca.errors import OrcaError
from orca.hardware import control_table as ct
from orca.hardware.bus import Bus, make_bus
from orca.hardware.calibration_store import CalibrationData, CalibrationFileError, default_calibration_path
from orca.hardware.link import PortLostError
from orca.hardware.mapping import JointMotorMap
from orca.hardware.motors import MotorChain, MotorsMissingError, MotorState
from orca.hardware.safety import (
    MotorFaultError,
    MotorsNotRespondingError,
    OverloadPolicy,
    StaleReadGuard,
    ThermalPolicy,
)

log = logging.getLogger("orca.hardware")

#: the bus watchdog of every command that streams to the hand (see HardwareOptions.bus_watchdog_s)
STREAMING_WATCHDOG_S = 0.1

#: how far outside its calibrated limits a relaxed motor may rest at connect (rad): tendon stretch and encoder noise
FIT_TOLERANCE_RAD = 0.2


class NotCalibratedError(OrcaError):
    """Joint-space calls need a calibration."""


@dataclass
class HardwareOptions:
    """Knobs of the real hand (all have safe defaults)."""

    thermal_limit_c: float = 70.0
    thermal_hysteresis_c: float = 10.0
    thermal_hold_all: bool = True
    stale_after_s: float = 0.25
    bus_retries: int = 2
    #: extra wait for a reply beyond its wire time (only a missing reply costs it)
    timeout_margin_s: float = 0.025
    fast_read: bool = True
    #: Dynamixel: read current, position and temperature through the indirect block (7 bytes per motor, one
    #: FAST_BULK_READ) instead of the 21-byte direct block; maps Indirect_Address_1..7 (EEPROM) at torque-on
    indirect_read: bool = True
    auto_recover: bool = True
    overload_min_interval_s: float = 2.0
    overload_give_up_after: int = 5
    #: while holding for heat, block in the command path until cool (True) or drop the commands (False)
    thermal_block: bool = False
    #: Dynamixel: with torque on, each motor stops by itself this long after the host's last packet (its Bus
    #: Watchdog, 20 ms steps), the protection that still works after kill -9 or a pulled cable.  Off (0) for
    #: scripts, which may send a goal and sleep while the hand gets there; the streaming commands (`orca run
    #: sink=real`, record, calibrate, tension, stress) use STREAMING_WATCHDOG_S
    bus_watchdog_s: float = 0.0


@dataclass(frozen=True)
class OptionNames:
    """How the caller spells the hand's settings, so a hint names what to type where the user is: the Python
    API's keywords by default; :data:`CLI_OPTIONS` for the hardware commands, :data:`SINK_OPTIONS` for sink=real."""

    port: str = "port=<device>"
    calibration: str = "calibration_path=<file>"


#: the hardware commands (`orca calibrate/doctor/tension/stress`)
CLI_OPTIONS = OptionNames(port="--port <device>", calibration="--calibration <file>")
#: `orca run/record sink=real`
SINK_OPTIONS = OptionNames(port="sink.port=<device>", calibration="sink.calibration_path=<file>")


_OPEN_HANDS: weakref.WeakSet[OrcaHand] = weakref.WeakSet()


@atexit.register
def _torque_off_at_exit() -> None:  # pragma: no cover - exercised at interpreter exit
    for hand in list(_OPEN_HANDS):
        try:
            hand.disconnect()
        except Exception:  # noqa: BLE001 - at interpreter exit every open hand gets its torque-off attempt
            pass


class OrcaHand(BaseHand):
    """The Orcahand on its motor bus.

    >>> hand = OrcaHand()            # doctest: +SKIP  (port, motor family and baud rate detected at connect)
    >>> hand.connect(); hand.init_joints()

    With neither ``model`` nor ``hand`` given, ``connect()`` finds the motor family (and loads the bundled model
    of that family); without ``baudrate`` it finds the baud rate, trying the model's first.
    """

    def __init__(
        self,
        model: HandModel | None = None,
        *,
        hand: str | None = None,
        side: Side = "right",
        port: str = "auto",
        baudrate: int | None = None,
        calibration_path: str | Path | None = None,
        options: HardwareOptions | None = None,
        option_names: OptionNames | None = None,
    ) -> None:
        super().__init__(model, hand=hand or "dynamixel", side=side)
        #: how hints name the port and calibration settings (the caller's spelling)
        self.option_names = option_names or OptionNames()
        self._detect_family = model is None and hand is None
        self._detect_baud = baudrate is None
        self._explicit_calibration = calibration_path is not None
        self.port = port
        self.baudrate = int(baudrate or self.model.baudrate)
        self.calibration_path = Path(calibration_path) if calibration_path else default_calibration_path(self.model)
        self.options = options or HardwareOptions()
        self._adopt_model(self.model)
        self.bus: Bus | None = None
        self.chain: MotorChain | None = None
        self.calibration: CalibrationData | None = None
        self.map: JointMotorMap | None = None
        self.thermal = ThermalPolicy(
            self.options.thermal_limit_c, self.options.thermal_hysteresis_c, self.options.thermal_hold_all
        )
        self.overload = OverloadPolicy(
            self.options.overload_min_interval_s, give_up_after=self.options.overload_give_up_after
        )
        self.stale = StaleReadGuard(self.options.stale_after_s)
        self.events: list[str] = []
        self.on_event: Callable[[str], None] | None = None
        self.commands_held = 0
        self._mode = self.model.control_mode
        self._effort_ma: np.ndarray = np.full(len(JOINT_NAMES), float(self.model.max_current_ma))
        self._last_state_t = 0.0
        self._lost = False
        self._bus_stats: dict[str, int] = {}
        #: why the calibration file does not fit the motors found at connect (None: it fits, or there is none)
        self.calibration_mismatch: str | None = None

    # --- events --------------------------------------------------------------------------------------------
    def _event(self, msg: str) -> None:
        self.events.append(msg)
        log.warning(msg)
        if self.on_event is not None:
            self.on_event(msg)

    # --- connection ----------------------------------------------------------------------------------------
    def _adopt_model(self, model: HandModel) -> None:
        self.model = model
        self.motor_models = [ct.motor_model(model.motor_models.for_joint(j)) for j in JOINT_NAMES]
        self.motor_ids: tuple[int, ...] = model.motor_ids
        self._named = {name: model.named_pose(name) for name in ("neutral", *model.named_poses_deg)}
        if not self._explicit_calibration:
            self.calibration_path = default_calibration_path(model)

    def _detect(self, port: str) -> None:
        """Motor family (unless given) and baud rate (unless given) by ping sweep; the model's values first."""
        if not (self._detect_family or self._detect_baud):
            return
        from orca.core.hand_model import load_hand_model
        from orca.hardware.detect import BAUD_CANDIDATES, probe_bus

        fams: list[str] = [self.model.family]
        if self._detect_family:
            fams += [f for f in ("dynamixel", "feetech") if f != self.model.family]
        bauds = {f: (tuple(dict.fromkeys([self.baudrate, *BAUD_CANDIDATES[f]])) if self._detect_baud else (self.baudrate,))
                 for f in fams}  # fmt: skip
        found = probe_bus(port, self.motor_ids, fams, bauds)
        if found.family != self.model.family:
            log.info("%s motors found on %s: using the bundled %s hand model", found.family, port, found.family)
            self._adopt_model(load_hand_model(found.family, side=self.model.side, version=self.model.version))
            self._mode = self.model.control_mode
            self._effort_ma = np.full(len(JOINT_NAMES), float(self.model.max_current_ma))
        if found.baudrate != self.baudrate:
            log.info("motors answer at %d baud on %s (the hand model says %d)", found.baudrate, port, self.baudrate)
        self.baudrate = found.baudrate

    def _resolve_port(self) -> str:
        if self.port not in ("auto", "", None):
            return self.port
        from orca.hardware.detect import choose_port, list_ports

        choice = choose_port(list_ports(), self.model.family, option=self.option_names.port)
        log.info("using %s (%s)", choice.device, choice.reason)
        return choice.device

    def _connect(self) -> None:
        port = self._resolve_port()
        self._detect(port)
        bus = make_bus(
            self.model.family, port, self.baudrate,
            retries=self.options.bus_retries, timeout_margin_s=self.options.timeout_margin_s,
        )  # fmt: skip
        bus.open()
        try:
            chain = MotorChain(bus, self.motor_ids, self.motor_models, fast_read=self.options.fast_read,
                               watchdog_s=self.options.bus_watchdog_s)  # fmt: skip
            problems = chain.check()
            if problems:
                raise MotorsMissingError(
                    f"the hand on {port} at {self.baudrate} baud is not as the hand model says: {'; '.join(problems)} "
                    "(check power and cables; `orca doctor` scans ids and baud rates)"
                )
            self.bus, self.chain = bus, chain
            self._load_calibration()
            if self.options.indirect_read:
                chain.probe_indirect()  # read-only; the mapping is written at the first torque-on if missing
            self._check_fit(chain.read_state())
        except BaseException:
            bus.close()
            self.bus = self.chain = None
            raise
        self._lost = False
        self.port = port
        _OPEN_HANDS.add(self)

    def _disconnect(self) -> None:
        if self.bus is not None:
            self._bus_stats = self.bus.stats.as_dict()
            self.bus.close()
        self.bus = self.chain = None
        _OPEN_HANDS.discard(self)

    def disconnect(self) -> None:
        """Torque off (where the link still works), then close.  Safe to call twice, and after an unplug."""
        if not self._connected:
            return
        try:
            if not self._lost:
                self.disable_torque()
        except (PortLostError, OrcaError) as e:
            log.warning("could not switch torque off on disconnect: %s", e)
        finally:
            self._disconnect()
            self._connected = False
            self._torque = False

    def _require_chain(self) -> MotorChain:
        self._require_connected()
        if self.chain is None or self._lost:
            raise PortLostError(f"the link to the hand on {self.port} is gone: reconnect")
        return self.chain

    # --- calibration state ---------------------------------------------------------------------------------
    def _load_calibration(self) -> None:
        self.calibration, self.map = None, None
        path = self.calibration_path
        if not path.is_file():
            return
        data = CalibrationData.load(path)
        why = data.matches(self.model)
        if why:
            raise CalibrationFileError(
                f"calibration file {path} does not belong to this hand: {why}; pass "
                f"{self.option_names.calibration} for this hand or run `orca calibrate`"
            )
        if self.model.family == "feetech" and self.chain is not None:
            self._check_homing_offsets(data)
        self.set_calibration(data)

    def _check_homing_offsets(self, data: CalibrationData) -> None:
        """Feetech limits hold only with the Homing_Offset they were measured with (a swapped or reset motor has
        another): such motors count as uncalibrated until `orca calibrate --joints ...` measures them again."""
        ids = [i for i, lim in data.motors.items() if lim.homing_offset is not None and i in self.motor_ids]
        now = self.chain.read_register("Homing_Offset", ids) if ids else {}  # type: ignore[union-attr]
        for i in ids:
            if i in now and now[i] != data.motors[i].homing_offset:
                joint = JOINT_NAMES[self.motor_ids.index(i)]
                was = data.motors.pop(i).homing_offset
                self._event(
                    f"motor {i} ({joint}) has Homing_Offset {now[i]}, not the calibrated {was}: it was replaced or "
                    f"reset; run `orca calibrate --joints {joint}`"
                )

    def _check_fit(self, state: MotorState) -> None:
        """The calibration belongs to this hand only if every motor sits inside its calibrated range now (torque
        is off at connect: a relaxed finger rests between its stops).  A file from another hand (same model, other
        motors) fails this for most motors: the hand then counts as uncalibrated, with the reason, so `orca run`
        refuses and `orca calibrate` can still measure it."""
        self.calibration_mismatch = None
        data = self.calibration
        if data is None:
            return
        off = []
        for k, (j, mid) in enumerate(zip(JOINT_NAMES, self.motor_ids, strict=True)):
            lim = data.motors.get(mid)
            p = float(state.position[k])
            if lim is None or not lim.complete or not state.fresh[k]:
                continue
            if not lim.lower - FIT_TOLERANCE_RAD <= p <= lim.upper + FIT_TOLERANCE_RAD:  # type: ignore[operator]
                off.append(f"{mid} ({j})")
        if not off:
            return
        whose = ("it was made on another hand" if len(off) > len(self.motor_ids) // 2
                 else "their tendons or motors changed since")  # fmt: skip
        self.calibration_mismatch = (
            f"calibration file {self.calibration_path} does not fit this hand: motors {', '.join(off)} rest outside "
            f"their calibrated range ({whose}); run `orca calibrate --force` (or pass the calibration file of this "
            "hand)"
        )
        self._event(self.calibration_mismatch)
        self.map = None

    def set_calibration(self, data: CalibrationData | None) -> None:
        """Adopt ``data`` (anchors the motor frames to the calibrated limits)."""
        self.calibration = data
        self.map = None
        self.calibration_mismatch = None
        if data is None:
            return
        chain = self.chain
        for j, mid in zip(JOINT_NAMES, self.motor_ids, strict=True):
            lim = data.motors.get(mid)
            if lim is None or chain is None:
                continue
            travel = np.deg2rad(self.model.motor_travel_deg.get(j, 120.0)) * 1.2
            if lim.complete:
                chain.set_window(mid, lim.lower - 0.2, lim.upper + 0.2)  # type: ignore[operator]
            elif lim.upper is not None:
                chain.set_window(mid, lim.upper - travel, lim.upper)
            elif lim.lower is not None:
                chain.set_window(mid, lim.lower, lim.lower + travel)
        if data.is_complete_for(list(self.motor_ids)):
            self.map = JointMotorMap(self.model, data)

    def is_calibrated(self) -> bool:
        return self.map is not None

    def _require_map(self) -> JointMotorMap:
        if self.map is None and getattr(self, "calibration_mismatch", None):
            raise CalibrationFileError(self.calibration_mismatch)
        if self.map is None:
            raise NotCalibratedError(
                f"the hand has no complete calibration ({self.calibration_path}): run `orca calibrate "
                f"hand={self.model.family}` or hand.calibrate() first"
            )
        return self.map

    # --- state and safety ----------------------------------------------------------------------------------
    def read_state(self, goals_rad: np.ndarray | None = None) -> MotorState:
        """One sync read of all motors (with ``goals_rad`` written in the same transfer), then the safety
        policies: stale reads, faults, temperature."""
        chain = self._require_chain()
        try:
            state = chain.exchange(goals_rad)
        except PortLostError:
            self._lost = True
            self._torque = False
            raise
        return self._checked(state)

    def _checked(self, state: MotorState) -> MotorState:
        """The safety policies on a fresh read: stale motors, faults, temperature."""
        self._last_state_t = time.monotonic()
        if (state.age_s > self.stale.max_age_s).any():
            self._on_motors_lost(self.stale.stale(self.motor_ids, state.age_s))
        if state.error.any() and self.options.auto_recover:
            self._recover([i for i, e in zip(self.motor_ids, state.error, strict=True) if e])
        event = self.thermal.update(self.motor_ids, state.temperature_c, state.fresh)
        if event == "trip":
            self._thermal_trip(state)
        elif event == "clear":
            self._thermal_clear()
        return state

    def _on_motors_lost(self, ids: list[int]) -> None:
        chain = self._require_chain()
        others = [i for i in self.motor_ids if i not in ids]
        failed = []
        try:
            failed = chain.set_torque(False, others)
        except PortLostError:
            self._lost = True
        self._torque = False
        where = f"on {self.port}"
        raise MotorsNotRespondingError(
            f"motors {', '.join(map(str, sorted(ids)))} stopped answering {where} (power lost or cable pulled): torque is "
            f"off on the others{'' if not failed else ' except ' + ', '.join(map(str, failed))}; restore power, "
            "check the daisy chain, then reconnect"
        )

    def _recover(self, ids: list[int]) -> None:
        """Overload / shock / encoder faults: reboot (Dynamixel) or re-arm (Feetech), then restore."""
        chain = self._require_chain()
        errors = chain.read_hardware_errors(ids)
        for i, bits in errors.items():
            if self.model.family == "dynamixel":
                if bits == 0:
                    continue
                if bits & ct.DXL_HW_OVERHEAT and not bits & ~ct.DXL_HW_OVERHEAT & 0xFF:
                    continue  # heat alone: the thermal policy holds; cleared by a reboot once cool
            else:
                if not bits & (ct.FT_ERR_OVERLOAD | ct.FT_ERR_OVERCURRENT):
                    continue
            if not self.overload.may_recover(i):
                continue
            n = self.overload.record(i)
            self._event(f"motor {i} reported fault 0x{bits:02x}: recovering (#{n})")
            self._restore_motor(i, reboot=self.model.family == "dynamixel")

    def _restore_motor(self, motor_id: int, *, reboot: bool) -> None:
        chain = self._require_chain()
        k = chain.index[motor_id]
        if reboot:
            if not chain.reboot(motor_id):
                self._event(f"motor {motor_id} did not come back after a reboot")
                return
        chain.set_torque(False, [motor_id])
        chain.set_mode(self._mode, [motor_id])
        chain.set_effort_limit(float(self._effort_ma[k]), [motor_id])
        state = chain.read_state([motor_id])
        if self._torque and not self.thermal.latched and not np.isnan(state.position[k]):
            target = np.array(state.position)
            mask = np.zeros(chain.n, dtype=bool)
            mask[k] = True
            chain.write_goal_positions(target, mask)
            chain.set_torque(True, [motor_id])

    def _thermal_trip(self, state: MotorState) -> None:
        chain = self._require_chain()
        temps = {i: float(t) for i, t in zip(self.motor_ids, state.temperature_c, strict=True)}
        ids = list(self.motor_ids) if self.thermal.hold_all else self.thermal.hot_ids
        chain.set_torque(False, ids)
        self._event(self.thermal.message(temps))

    def _thermal_clear(self) -> None:
        chain = self._require_chain()
        self._event(f"thermal hold released: every motor is below {self.thermal.resume_below_c:.0f} °C")
        if self.model.family == "dynamixel":
            errors = chain.read_hardware_errors(list(self.motor_ids))
            for i, bits in errors.items():
                if bits & ct.DXL_HW_OVERHEAT:
                    chain.reboot(i)  # the firmware latches its overheat flag until a reboot
                    k = chain.index[i]
                    chain.set_mode(self._mode, [i])
                    chain.set_effort_limit(float(self._effort_ma[k]), [i])
        if self._torque:
            self._engage()

    def wait_until_cool(self, timeout_s: float = 600.0, poll_s: float = 0.5) -> None:
        """Block while a thermal hold is latched (torque stays off), reading temperatures every ``poll_s``."""
        deadline = time.monotonic() + timeout_s
        while self.thermal.latched and time.monotonic() < deadline:
            time.sleep(poll_s)
            self.read_state()

    # --- BaseHand primitives -------------------------------------------------------------------------------
    def _read_positions(self) -> np.ndarray:
        state = self.read_state()
        return self._require_map().to_joint(state.position)

    def _write_positions(self, q: np.ndarray) -> None:
        chain = self._require_chain()
        if time.monotonic() - self._last_state_t > 0.5:
            self.read_state()  # keep the thermal policy fed when a script only writes
        if self.thermal.latched:
            if self.options.thermal_block:
                self.wait_until_cool()
            if self.thermal.latched:
                self.commands_held += 1
                return
        m = self._require_map().to_motor(q)
        try:
            chain.write_goal_positions(m)
        except PortLostError:
            self._lost = True
            self._torque = False
            raise

    def command(self, pose: Any, *, overlap: bool = False) -> Any:
        """The real-time tick: command ``pose`` (ROM- and limit-clamped) and read the hand back, in one bus
        transaction (SYNC_WRITE + sync read in a single write).  Returns the measured OrcaJointPositions.

        ``overlap`` (the real sink's default) splits the tick so that it never waits for the wire: it collects
        the reply to the request the previous tick sent (which crossed the wire while the rest of the pipeline
        ran and the loop slept), runs the safety policies on it, then sends this tick's goals with the next read
        request and returns.  The state returned was read just after the previous tick's goals went out (at
        100 Hz, about 6 ms old instead of fresh after a ~4 ms blocking wait at 1 Mbaud); the first tick, and any
        tick after another transaction used the wire, reads synchronously."""
        from orca.core.types import OrcaJointPositions

        chain = self._require_chain()
        jm = self._require_map()
        if not overlap:
            state = self.read_state(self._goals_for(pose, jm))
        else:
            try:
                if chain.exchange_in_flight:
                    state = self._checked(chain.finish_exchange())
                else:
                    state = self.read_state()
                goals = self._goals_for(pose, jm)  # after this tick's checks: a thermal trip holds these goals
                chain.begin_exchange(goals)
            except PortLostError:
                self._lost = True
                self._torque = False
                raise
        return OrcaJointPositions.from_array(jm.to_joint(state.position), model=self.model, rom="clamp")

    def _goals_for(self, pose: Any, jm: JointMotorMap) -> np.ndarray | None:
        """Motor goals for ``pose`` (None: no pose, or held while the thermal latch is set)."""
        if pose is None:
            return None
        q = self._target_array(pose)
        if self.thermal.latched:
            self.commands_held += 1
            return None
        return jm.to_motor(q)

    def _clear_old_overheat(self) -> None:
        """An overheat error latched by an earlier run (Dynamixel keeps it until a reboot, so every later torque-on
        would be refused until a power cycle): reboot the motors that have cooled below the resume threshold and
        say so; refuse, naming motor and temperature, while one is still hot."""
        if self.model.family != "dynamixel":
            return  # Feetech clears its overheat flag by itself once cool
        chain = self._require_chain()
        latched = [
            i for i, bits in chain.read_hardware_errors(list(self.motor_ids)).items() if bits & ct.DXL_HW_OVERHEAT
        ]
        if not latched:
            return
        state = chain.read_state()
        for i in latched:
            k = chain.index[i]
            temp = float(state.temperature_c[k])
            joint = JOINT_NAMES[k]
            if not temp <= self.thermal.resume_below_c:  # NaN (no reading) counts as hot
                raise MotorFaultError(
                    f"motor {i} ({joint}) overheated earlier and is still at {temp:.0f} °C: torque stays off until it "
                    f"is below {self.thermal.resume_below_c:.0f} °C (give the hand rest, then start again)"
                )
            if not chain.reboot(i):
                raise MotorsNotRespondingError(f"motor {i} ({joint}) did not come back after a reboot: check its cable")
            self._event(f"motor {i} ({joint}) had latched an overheat error from an earlier run; it has cooled to "
                        f"{temp:.0f} °C, so it was rebooted and is engaged again")  # fmt: skip
        chain.read_state()

    def _engage(self) -> None:
        """Mode and effort cap (torque off), goal = where each motor is, torque on: no jump."""
        chain = self._require_chain()
        chain.set_torque(False)
        self._clear_old_overheat()
        chain.set_mode(self._mode)
        if self.options.indirect_read:
            chain.ensure_indirect()
        chain.set_effort_limit(list(self._effort_ma))
        state = chain.read_state()
        if not state.fresh.all():
            missing = [i for i, f in zip(self.motor_ids, state.fresh, strict=True) if not f]
            self._on_motors_lost(missing)
        target = state.position.copy()
        if self.map is not None:
            target = np.clip(target, self.map.lower, self.map.upper)
        chain.write_goal_positions(target)
        failed = chain.set_torque(True)
        if failed:
            raise MotorsNotRespondingError(
                f"motors {', '.join(map(str, failed))} did not confirm torque on: check power and cables"
            )

    def _set_torque(self, enabled: bool) -> None:
        chain = self._require_chain()
        if enabled:
            if self.thermal.latched:
                self._torque = True  # wanted: engaged when the hold clears
                return
            self._engage()
        else:
            chain.set_torque(False)

    # --- the orca_core API ---------------------------------------------------------------------------------
    def enable_torque(self, motor_ids: Sequence[int] | None = None) -> list[int]:  # type: ignore[override]
        """Torque on (all motors, holding where they are); returns the ids that did not confirm."""
        if motor_ids is None:
            super().enable_torque()
            return []
        chain = self._require_chain()
        return chain.set_torque(True, motor_ids)

    def disable_torque(self, motor_ids: Sequence[int] | None = None) -> list[int]:  # type: ignore[override]
        if motor_ids is None:
            super().disable_torque()
            return []
        return self._require_chain().set_torque(False, motor_ids)

    def set_max_current(self, current_ma: float | Sequence[float]) -> None:
        """Effort cap per motor (mA; Dynamixel Goal_Current, HLS Goal_Torque, XC430 via its PWM limit)."""
        vals = np.broadcast_to(np.asarray(current_ma, dtype=np.float64), (len(JOINT_NAMES),)).copy()
        self._effort_ma = vals
        self._require_chain().set_effort_limit(list(vals))

    def set_control_mode(self, mode: str) -> None:
        """``current_based_position`` (default) or ``position`` (multi-turn; never single-turn mode 3)."""
        chain = self._require_chain()
        for k in range(chain.n):
            chain.mode_value(k, mode)  # validate first
        self._mode = mode  # type: ignore[assignment]
        if self._torque:
            self._engage()
        else:
            chain.set_mode(mode)

    def _by_id(self, arr: np.ndarray, as_dict: bool) -> np.ndarray | dict[int, float]:
        return dict(zip(self.motor_ids, (float(v) for v in arr), strict=True)) if as_dict else arr.copy()

    def get_motor_pos(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor positions (rad, the driver's continuous frame), canonical joint order or by motor id."""
        return self._by_id(self.read_state().position, as_dict)

    def get_motor_current(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor currents (mA); NaN for the XC430 wrist, which reports load instead (see get_motor_load)."""
        return self._by_id(self.read_state().current_ma, as_dict)

    def get_motor_load(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        return self._by_id(self.read_state().load, as_dict)

    def get_motor_temp(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor temperatures (°C)."""
        return self._by_id(self.read_state().temperature_c, as_dict)

    def write_motor_pos(self, motor_ids: Sequence[int], positions_rad: Sequence[float]) -> None:
        """Motor-space goals (rad), clamped into the calibrated motor limits when there are any."""
        chain = self._require_chain()
        state = chain.last
        target = state.position.copy()
        mask = np.zeros(chain.n, dtype=bool)
        for i, p in zip(motor_ids, positions_rad, strict=True):
            k = chain.index[i]
            target[k] = p
            mask[k] = True
        if self.map is not None:
            target = np.clip(target, self.map.lower, self.map.upper)
        if self.thermal.latched:
            self.commands_held += 1
            return
        chain.write_goal_positions(target, mask)

    def init_joints(self, move_to_neutral: bool = True, force_calibrate: bool = False) -> None:
        """Connect, calibrate if needed (or forced), torque on, then a clamped neutral move in the set mode."""
        self.connect()
        if force_calibrate or not self.is_calibrated():
            self.calibrate()
        self.enable_torque()
        if move_to_neutral:
            self.set_neutral_position()

    def calibrate(self, **kwargs: Any) -> CalibrationData:
        """Drive each joint into its hard stops (see :func:`orca.hardware.calibration.calibrate_hand`)."""
        from orca.hardware.calibration import calibrate_hand

        return calibrate_hand(self, **kwargs)

    def tension(self, **kwargs: Any) -> Any:
        """The tendon-tensioning routine (see :func:`orca.hardware.tension.tension_hand`)."""
        from orca.hardware.tension import tension_hand

        return tension_hand(self, **kwargs)

    def stats(self) -> dict[str, float]:
        out: dict[str, float] = {}
        bus_stats = self.bus.stats.as_dict() if self.bus is not None else self._bus_stats
        out.update({f"bus_{k}": float(v) for k, v in bus_stats.items() if k != "transactions"})
        out["thermal_trips"] = float(self.thermal.trips)
        out["fault_recoveries"] = float(self.overload.total)
        out["commands_held"] = float(self.commands_held)
        if self.chain is not None:
            self._implausible = self.chain.implausible
        out["implausible_reads"] = float(getattr(self, "_implausible", 0))
        return out


def __getattr__(name: str) -> Any:
    """``OrcaHandTouch`` lives in :mod:`orca.hardware.touch_hand` (it needs the sensing drivers); importing it from
    here keeps working."""
    if name == "OrcaHandTouch":
        from orca.hardware.touch_hand import OrcaHandTouch

        return OrcaHandTouch
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
