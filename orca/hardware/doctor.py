"""``orca doctor``: what is plugged in, what answers, and what is wrong, each with its fix.

Read-only by default: it pings and reads, never enables torque or writes EEPROM.  ``fix_return_delay=True`` sets
Return_Delay_Time to 0 on motors whose torque is off (the factory 500 µs per motor is most of a 17-motor sync
read's time).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError
from orca.hardware import control_table as ct


@dataclass
class Finding:
    level: str  # ok, warn, error
    message: str


@dataclass
class MotorInfo:
    motor_id: int
    joint: str
    model: str
    firmware: int | None = None
    temperature_c: float | None = None
    voltage_v: float | None = None
    hardware_error: int = 0
    return_delay_us: float | None = None
    status_return_level: int | None = None
    torque: bool | None = None
    mode: int | None = None


@dataclass
class DoctorReport:
    port: str = ""
    port_reason: str = ""
    ports: list[str] = field(default_factory=list)
    family: str = ""
    baudrate: int = 0
    motors: list[MotorInfo] = field(default_factory=list)
    findings: list[Finding] = field(default_factory=list)
    bus_stats: dict[str, int] = field(default_factory=dict)

    def add(self, level: str, message: str) -> None:
        self.findings.append(Finding(level, message))

    @property
    def problems(self) -> list[Finding]:
        return [f for f in self.findings if f.level != "ok"]

    @property
    def errors(self) -> list[Finding]:
        return [f for f in self.findings if f.level == "error"]


def _error_names(family: str, bits: int) -> str:
    if family == "dynamixel":
        names = {ct.DXL_HW_VOLTAGE: "input voltage", ct.DXL_HW_OVERHEAT: "overheating", ct.DXL_HW_ENCODER: "encoder",
                 ct.DXL_HW_SHOCK: "electrical shock", ct.DXL_HW_OVERLOAD: "overload"}  # fmt: skip
    else:
        from orca.hardware.protocol.feetech import ERROR_NAMES as names
    return ", ".join(n for b, n in names.items() if bits & b) or f"0x{bits:02x}"


def diagnose(
    model: Any,
    *,
    port: str = "auto",
    baudrate: int | None = None,
    calibration_path: str | Path | None = None,
    scan_ids: range = range(0, 21),
    fix_return_delay: bool = False,
) -> DoctorReport:
    from orca.hardware.bus import make_bus
    from orca.hardware.calibration_store import CalibrationData, CalibrationFileError, default_calibration_path
    from orca.hardware.detect import (
        BAUD_CANDIDATES,
        BusNotFoundError,
        PortNotFoundError,
        choose_port,
        list_ports,
        probe_bus,
    )
    from orca.hardware.link import PortOpenError, latency_timer_ms

    rep = DoctorReport()
    ports = list_ports()
    rep.ports = [p.describe() for p in ports]
    if port in ("auto", ""):
        try:
            choice = choose_port(ports, model.family, option="--port <device>")  # `orca doctor --port`
        except PortNotFoundError as e:
            rep.add("error", str(e))
            return rep
        rep.port, rep.port_reason = choice.device, choice.reason
    else:
        rep.port, rep.port_reason = port, "given"
    rep.add("ok", f"port {rep.port} ({rep.port_reason})")
    timer = latency_timer_ms(rep.port)
    if timer is not None and timer > 1:
        rep.add("warn", f"the FTDI latency timer of {rep.port} is {timer} ms (caps the loop near 30 Hz): run "
                f"`echo 1 | sudo tee /sys/bus/usb-serial/devices/{Path(rep.port).name}/latency_timer`")  # fmt: skip

    # family and baud rate
    families = [model.family] + [f for f in ("dynamixel", "feetech") if f != model.family]
    bauds = {f: tuple(dict.fromkeys(([baudrate or model.baudrate] if f == model.family else []) + list(BAUD_CANDIDATES[f])))
             for f in families}  # fmt: skip
    try:
        found = probe_bus(rep.port, model.motor_ids, families, bauds)
    except (BusNotFoundError, PortOpenError) as e:
        rep.add("error", str(e))
        return rep
    rep.family, rep.baudrate = found.family, found.baudrate
    if found.family != model.family:
        rep.add("error", f"the motors speak {found.family}, the hand model is {model.family}: use hand={found.family}")
        return rep
    expected_baud = baudrate or model.baudrate
    if found.baudrate != expected_baud:
        said = f"--baudrate {baudrate}" if baudrate else "the hand model"
        rep.add("warn", f"the motors run at {found.baudrate} baud, {said} says {expected_baud}: pass "
                f"--baudrate {found.baudrate} (or set baudrate in the hand model)")  # fmt: skip
    else:
        rep.add("ok", f"{found.family} motors answer at {found.baudrate} baud")

    bus = make_bus(found.family, rep.port, found.baudrate, retries=1, timeout_margin_s=0.02)
    bus.open()
    try:
        expected = dict(zip(model.motor_ids, JOINT_NAMES, strict=True))
        answering: dict[int, tuple[int, int]] = {}
        for i in sorted(set(scan_ids) | set(expected)):
            r = bus.ping(i, retries=0 if i not in expected else 1)
            if r is not None:
                answering[i] = r
        missing = [i for i in expected if i not in answering]
        extra = [i for i in answering if i not in expected]
        if missing:
            rep.add("error", f"motors {', '.join(map(str, sorted(missing)))} "
                    f"({', '.join(expected[i] for i in sorted(missing))}) do not answer: check their cable and power, "
                    "and that each has its id (a new motor answers as id 1)")  # fmt: skip
        else:
            rep.add("ok", f"all {len(expected)} motors answer")
        if extra:
            rep.add("warn", f"unexpected motor ids on the bus: {', '.join(map(str, extra))}")
        bad_delay = []
        for i, (number, fw) in sorted(answering.items()):
            if i not in expected:
                continue
            joint = expected[i]
            want = ct.motor_model(model.motor_models.for_joint(joint))
            got = ct.model_by_number(found.family, number)  # type: ignore[arg-type]
            info = MotorInfo(i, joint, got.name if got else f"model {number}", fw)
            rep.motors.append(info)
            if got is None or got.name != want.name:
                rep.add("error", f"motor {i} ({joint}) is {info.model}, the hand model expects {want.name}")
                continue
            _read_motor(bus, got, info)
            if info.hardware_error:
                rep.add("error", f"motor {i} ({joint}) reports {_error_names(found.family, info.hardware_error)}: "
                        "free the finger, let it cool, then power-cycle or reconnect (orca reboots Dynamixels)")  # fmt: skip
            if info.temperature_c is not None and info.temperature_c >= 60:
                level = "error" if info.temperature_c >= 70 else "warn"
                rep.add(level, f"motor {i} ({joint}) is at {info.temperature_c:.0f} °C: let the hand rest")
            if info.voltage_v is not None and info.voltage_v < 10.5:
                rep.add("warn", f"motor {i} ({joint}) sees {info.voltage_v:.1f} V: check the 12 V supply")
            if info.return_delay_us:
                bad_delay.append(i)
            if found.family == "dynamixel" and fw < ct.FAST_SYNC_MIN_FIRMWARE.get(got.name, 0):
                rep.add("warn", f"motor {i} firmware v{fw} has no fast sync read (v{ct.FAST_SYNC_MIN_FIRMWARE[got.name]}+):"
                        " update it with Dynamixel Wizard for a faster loop")  # fmt: skip
        if bad_delay:
            if fix_return_delay:
                fixed = _fix_return_delay(bus, rep, bad_delay)
                rep.add("ok", f"return delay set to 0 on motors {', '.join(map(str, fixed))}")
            else:
                us = max(m.return_delay_us or 0 for m in rep.motors)
                rep.add("warn", f"{len(bad_delay)} motors wait {us:.0f} µs before answering (up to "
                        f"{us * len(bad_delay) / 1000:.1f} ms per sync read): `orca doctor --fix-return-delay` sets 0")  # fmt: skip
        rep.bus_stats = bus.stats.as_dict()
        if bus.stats.corrupt:
            rep.add("warn", f"{bus.stats.corrupt} corrupted replies while probing: check the cable and connectors")
    finally:
        bus.close()

    path = Path(calibration_path) if calibration_path else default_calibration_path(model)
    if not path.is_file():
        rep.add("warn", f"no calibration at {path}: run `orca calibrate hand={model.family}`")
    else:
        try:
            data = CalibrationData.load(path)
            why = data.matches(model)
            if why:
                rep.add("error", f"calibration {path} is for another hand ({why})")
            elif not data.is_complete_for(list(model.motor_ids)):
                rep.add("warn", f"calibration {path} is incomplete ({len(data.steps_done)} steps done): run "
                        f"`orca calibrate hand={model.family}` to finish it")  # fmt: skip
            else:
                rep.add("ok", f"calibration {path} is complete")
        except (CalibrationFileError, OrcaError) as e:
            rep.add("error", str(e))
    return rep


def _read_motor(bus: Any, model: ct.MotorModel, info: MotorInfo) -> None:
    def reg(name: str) -> int | None:
        if not model.has(name):
            return None
        r = model[name]
        data = bus.read(info.motor_id, r.address, r.size)
        return None if data is None else r.decode(data)

    if model.family == "dynamixel":
        info.hardware_error = reg("Hardware_Error_Status") or 0
        info.status_return_level = reg("Status_Return_Level")
        v = reg("Present_Input_Voltage")
    else:
        info.hardware_error = reg("Status") or 0
        info.status_return_level = reg("Response_Status_Level")
        v = reg("Present_Voltage")
    t = reg("Present_Temperature")
    d = reg("Return_Delay_Time")
    info.temperature_c = None if t is None else float(t)
    info.voltage_v = None if v is None else v * 0.1
    info.return_delay_us = None if d is None else 2.0 * d
    tq = reg("Torque_Enable")
    info.torque = None if tq is None else bool(tq)
    info.mode = reg("Operating_Mode")


def _fix_return_delay(bus: Any, rep: DoctorReport, ids: list[int]) -> list[int]:
    fixed = []
    for m in rep.motors:
        if m.motor_id not in ids:
            continue
        if m.torque:
            rep.add("warn", f"motor {m.motor_id} has torque on: its return delay was left alone")
            continue
        model = ct.motor_model(m.model)
        if model.family == "feetech":
            bus.write(m.motor_id, model["Lock"].address, b"\x00")
        ok = bus.write(m.motor_id, model["Return_Delay_Time"].address, b"\x00")
        if model.family == "feetech":
            bus.write(m.motor_id, model["Lock"].address, b"\x01")
        if ok:
            m.return_delay_us = 0.0
            fixed.append(m.motor_id)
    return fixed


def render(rep: DoctorReport) -> str:
    """The report as text, most important first."""
    lines = []
    lines.append("serial ports: " + ("; ".join(rep.ports) if rep.ports else "none listed by the OS"))
    if rep.motors:
        lines.append(
            f"{'id':>3} {'joint':<11} {'model':<13} {'fw':>3} {'°C':>4} {'V':>5} {'delay µs':>8} {'torque':>6} {'error':>6}"
        )
        for m in rep.motors:
            t = "-" if m.temperature_c is None else f"{m.temperature_c:.0f}"
            v = "-" if m.voltage_v is None else f"{m.voltage_v:.1f}"
            d = "-" if m.return_delay_us is None else f"{m.return_delay_us:.0f}"
            tq = "-" if m.torque is None else ("on" if m.torque else "off")
            lines.append(f"{m.motor_id:>3} {m.joint:<11} {m.model:<13} {m.firmware if m.firmware is not None else '-':>3} "
                         f"{t:>4} {v:>5} {d:>8} {tq:>6} {f'0x{m.hardware_error:02x}' if m.hardware_error else '-':>6}")  # fmt: skip
    mark = {"ok": "ok  ", "warn": "WARN", "error": "FAIL"}
    for f in rep.findings:
        lines.append(f"[{mark[f.level]}] {f.message}")
    if rep.bus_stats:
        s = rep.bus_stats
        lines.append(f"bus: {s.get('transactions', 0)} transactions, {s.get('timeouts', 0)} timeouts, "
                     f"{s.get('corrupt', 0)} corrupt, {s.get('retries', 0)} retries")  # fmt: skip
    verdict = (
        "no problems found"
        if not rep.problems
        else f"{len(rep.errors)} errors, {len(rep.problems) - len(rep.errors)} warnings"
    )
    lines.append(verdict)
    return "\n".join(lines)
