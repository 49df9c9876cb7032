"""The motor emulator: a pseudo-terminal that answers like a hand's worth of real motors.

Anything that opens a serial port (our drivers, ``dynamixel_sdk``, ``scservo_sdk``, the peer ``orca_core``) can
open :attr:`Emulator.port` and talk to it.  Timing follows the wire: a request's last byte "arrives" when it would
have finished at the host's baud rate, each motor waits its Return_Delay_Time, and a status packet is delivered
only when its last byte would have crossed the wire (never early, so measured loop rates are honest).  The host's
baud rate is read from the pty's termios, so motors configured for another rate stay silent, like the real bus.

Faults for tests: :meth:`unplug` (the adapter disappears), :meth:`power_off`/:meth:`power_on`, corrupted and
dropped replies, injected overload, forced temperatures.
"""

from __future__ import annotations

import array
import errno
import fcntl
import math
import os
import random
import select
import termios
import threading
import time
import tty
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any

from orca.hardware import control_table as ct
from orca.hardware.emulator.logic import DynamixelLogic, FeetechLogic, Outcome
from orca.hardware.emulator.motor import EmulatedMotor, PhysicsParams

_BAUD_CONSTANTS = {getattr(termios, n): int(n[1:]) for n in dir(termios) if n.startswith("B") and n[1:].isdigit()}
_BOTHER = 0o010000
_TCGETS2 = 0x802C542A


def _host_baud(fd: int) -> int | None:
    """The baud rate the host configured on the pty (None if it cannot be read)."""
    try:
        attrs = termios.tcgetattr(fd)
    except (termios.error, OSError):
        return None
    speed = attrs[4]
    if speed in _BAUD_CONSTANTS and speed != _BOTHER:
        return _BAUD_CONSTANTS[speed]
    try:  # custom rate (BOTHER): struct termios2
        buf = array.array("i", [0] * 11)
        fcntl.ioctl(fd, _TCGETS2, buf)
        return int(buf[9])
    except OSError:
        return None


@dataclass
class EmulatorStats:
    packets: int = 0
    bad_packets: int = 0
    replies: int = 0
    replies_dropped: int = 0
    replies_corrupted: int = 0
    bytes_rx: int = 0
    bytes_tx: int = 0
    baud_mismatch: int = 0
    #: motors the bus watchdog stopped because the host went silent
    watchdog_trips: int = 0
    by_instruction: dict[int, int] = field(default_factory=dict)
    #: instruction -> [request bytes, reply bytes] on the wire (what a loop costs, for benchmarks)
    bytes_by_instruction: dict[int, list[int]] = field(default_factory=dict)

    def as_dict(self) -> dict[str, Any]:
        return dict(self.__dict__)


@dataclass
class MotorSpec:
    """What one emulated motor is: id, model, and where its hard stops are (actual frame, rad)."""

    motor_id: int
    model: str
    stop_lo: float
    stop_hi: float
    start: float | None = None
    joint: str = ""


def specs_from_hand(hand: Any, *, seed: int = 0, travel_jitter: float = 0.05) -> list[MotorSpec]:
    """Motors for a hand model: one per joint, travel from ``motor_travel_deg``, stops at random (seeded) angles."""
    from orca.core.joints import JOINT_NAMES

    rng = random.Random(seed)
    out = []
    for j, mid in zip(JOINT_NAMES, hand.motor_ids, strict=True):
        travel = math.radians(hand.motor_travel_deg.get(j, 120.0)) * (1 + rng.uniform(-travel_jitter, travel_jitter))
        lo = rng.uniform(-math.pi, math.pi)
        start = lo + travel * rng.uniform(0.3, 0.7)
        out.append(MotorSpec(mid, hand.motor_models.for_joint(j), lo, lo + travel, start, j))
    return out


class Emulator:
    """A bus of emulated motors behind a pseudo-terminal.

    >>> with Emulator.for_hand("dynamixel") as emu:   # doctest: +SKIP
    ...     print(emu.port)                            # open this with any serial library
    """

    def __init__(
        self,
        family: str,
        motors: Iterable[MotorSpec],
        *,
        baudrate: int = 1_000_000,
        return_delay_us: float = 0.0,
        status_return_level: int | None = None,
        firmware: int | None = None,
        time_scale: float = 1.0,
        precise_timing: bool = False,
        seed: int = 0,
        physics: dict[str, Any] | None = None,
        reboot_s: float = 0.3,
    ) -> None:
        if family not in ("dynamixel", "feetech"):
            raise ValueError(f"unknown motor family '{family}': use dynamixel or feetech")
        self.family = family
        self.time_scale = float(time_scale)
        self.precise_timing = precise_timing
        self.reboot_s = reboot_s
        self.stats = EmulatorStats()
        self._rng = random.Random(seed)
        self._lock = threading.RLock()
        self.motors: list[EmulatedMotor] = []
        self.joint_of: dict[int, str] = {}
        for spec in motors:
            model = ct.motor_model(spec.model)
            if model.family != family:
                raise ValueError(f"motor {spec.motor_id} is a {model.family} model ({model.name}) on a {family} bus")
            pp = PhysicsParams(stop_lo=spec.stop_lo, stop_hi=spec.stop_hi, **(physics or {}))
            if model.name == "XC430-T240BB":
                pp.hw_max_ma = 1400.0
            m = EmulatedMotor(
                model, spec.motor_id, pp,
                theta=spec.start if spec.start is not None else (spec.stop_lo + spec.stop_hi) / 2,
                baud_code=model.baud_code(baudrate), return_delay=round(return_delay_us / 2),
                firmware=firmware, rng=random.Random(self._rng.random()),
            )  # fmt: skip
            if status_return_level is not None:
                m._set(m.r["srl"].name, status_return_level)
            m.saved_eeprom = bytes(m.mem)
            self.motors.append(m)
            self.joint_of[spec.motor_id] = spec.joint
        self._by_id: dict[int, EmulatedMotor] = {}
        self.logic = (DynamixelLogic if family == "dynamixel" else FeetechLogic)(self._lookup, self._ids, self._reboot)
        self._master: int | None = None
        self._slave: int | None = None
        self.port = ""
        self._thread: threading.Thread | None = None
        self._running = False
        self._wake_r, self._wake_w = os.pipe()
        self._wire_free = 0.0
        self._last_physics = time.perf_counter()
        self._drop: list[tuple[int, set[int] | None]] = []  # (count, ids)
        self._corrupt: list[tuple[int, set[int] | None]] = []
        self._late: list[tuple[int, set[int] | None]] = []
        self._late_s = 0.0
        self.drop_rate = 0.0
        self.corrupt_rate = 0.0
        self.host_baud: int | None = None

    # --- construction helpers --------------------------------------------------------------------------
    @classmethod
    def for_hand(cls, hand: Any = "dynamixel", *, seed: int = 0, side: str | None = None, **kw: Any) -> Emulator:
        """An emulator wired like the hand model ``hand`` (a name, a path or a HandModel)."""
        from orca.core.hand_model import HandModel, load_hand_model

        model = hand if isinstance(hand, HandModel) else load_hand_model(hand, side=side)  # type: ignore[arg-type]
        kw.setdefault("baudrate", model.baudrate)
        return cls(model.family, specs_from_hand(model, seed=seed), seed=seed, **kw)

    # --- lifecycle -------------------------------------------------------------------------------------
    def start(self) -> str:
        """Open the pty and start answering; returns the port path."""
        if self._running:
            return self.port
        from orca.hardware.protocol.dynamixel import warm_up

        warm_up()  # build the CRC table now, not inside the first request's timeout
        self._open_pty()
        self._running = True
        self._last_physics = time.perf_counter()
        self._thread = threading.Thread(target=self._loop, name="orca-emulator", daemon=True)
        self._thread.start()
        return self.port

    def _open_pty(self) -> None:
        master, slave = os.openpty()
        tty.setraw(slave)
        attrs = termios.tcgetattr(slave)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(slave, termios.TCSANOW, attrs)
        os.set_blocking(master, False)
        self._master, self._slave = master, slave
        self.port = os.ttyname(slave)

    def stop(self) -> None:
        self._running = False
        try:
            os.write(self._wake_w, b"x")
        except OSError:
            pass
        if self._thread is not None:
            self._thread.join(timeout=2)
            self._thread = None
        self._close_pty()

    def _close_pty(self) -> None:
        for fd in (self._master, self._slave):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self._master = self._slave = None

    def __enter__(self) -> Emulator:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
        for fd in (self._wake_r, self._wake_w):
            try:
                os.close(fd)
            except OSError:
                pass

    # --- motors ----------------------------------------------------------------------------------------
    def _ids(self) -> list[int]:
        return [m.id for m in self.motors]

    def _lookup(self, motor_id: int) -> EmulatedMotor | None:
        m = self._by_id.get(motor_id)
        if m is None or m.id != motor_id:  # ids change (ID writes, factory reset): rebuild the index
            self._by_id = {x.id: x for x in reversed(self.motors)}
            m = self._by_id.get(motor_id)
            if m is None:
                return None
        if not m.powered or m.offline_until > time.perf_counter():
            return None
        if self.host_baud is not None and m.baudrate != self.host_baud:
            self.stats.baud_mismatch += 1
            return None
        return m

    def _reboot(self, m: EmulatedMotor) -> None:
        m.reboot()
        m.offline_until = time.perf_counter() + self.reboot_s

    def motor(self, motor_id: int) -> EmulatedMotor:
        for m in self.motors:
            if m.id == motor_id:
                return m
        raise KeyError(f"no emulated motor with id {motor_id}")

    def stops_reported(self, motor_id: int) -> tuple[float, float]:
        """The hard stops of a motor in its Present_Position frame (rad), what calibration should find."""
        with self._lock:
            m = self.motor(motor_id)
            off = m.frame_offset_rad()
            return m.p.stop_lo - off, m.p.stop_hi - off

    def snapshot(self) -> dict[int, dict[str, float]]:
        """Physics state per motor id (for tests and plots)."""
        with self._lock:
            self._advance_physics()
            return {
                m.id: {"theta": m.theta, "current_ma": m.current_ma, "temperature": m.temperature,
                       "torque": float(m.torque), "hw_error": float(m.hw_error), "peak_current_ma": m.peak_current_ma}
                for m in self.motors
            }  # fmt: skip

    # --- faults ----------------------------------------------------------------------------------------
    def unplug(self) -> None:
        """The USB adapter disappears: the port hangs up; reads and writes on it fail."""
        with self._lock:
            self._close_pty()

    def replug(self) -> str:
        """A new adapter appears (a new port path); the motors kept their state."""
        with self._lock:
            self._open_pty()
            try:
                os.write(self._wake_w, b"x")
            except OSError:
                pass
            return self.port

    def power_off(self, ids: Iterable[int] | None = None) -> None:
        with self._lock:
            for m in self._select(ids):
                m.powered = False

    def power_on(self, ids: Iterable[int] | None = None) -> None:
        with self._lock:
            for m in self._select(ids):
                if not m.powered:
                    m.powered = True
                    m.power_cycle()

    def _select(self, ids: Iterable[int] | None) -> list[EmulatedMotor]:
        if ids is None:
            return list(self.motors)
        want = set(ids)
        return [m for m in self.motors if m.id in want]

    def corrupt_replies(self, count: int = 1, ids: Iterable[int] | None = None) -> None:
        """Flip one byte in each of the next ``count`` replies (from ``ids``, or any motor)."""
        with self._lock:
            self._corrupt.append((count, set(ids) if ids is not None else None))

    def drop_replies(self, count: int = 1, ids: Iterable[int] | None = None) -> None:
        """Swallow the next ``count`` replies (from ``ids``, or any motor)."""
        with self._lock:
            self._drop.append((count, set(ids) if ids is not None else None))

    def delay_replies(self, seconds: float, count: int = 1, ids: Iterable[int] | None = None) -> None:
        """Send the next ``count`` replies ``seconds`` late (after the host gave up on them: it then reads them as
        the answer to its next request unless it checks what they are)."""
        with self._lock:
            self._late_s = float(seconds)
            self._late.append((count, set(ids) if ids is not None else None))

    def inject_overload(self, motor_id: int) -> None:
        bit = ct.DXL_HW_OVERLOAD if self.family == "dynamixel" else ct.FT_ERR_OVERLOAD
        with self._lock:
            self.motor(motor_id).set_hw_error(bit)

    def set_temperature(self, motor_id: int, celsius: float) -> None:
        with self._lock:
            m = self.motor(motor_id)
            self._advance_physics()
            m.temperature = float(celsius)
            m.advance(1e-6)

    # --- the loop --------------------------------------------------------------------------------------
    def _advance_physics(self, now: float | None = None) -> None:
        now = time.perf_counter() if now is None else now
        dt = (now - self._last_physics) * self.time_scale
        if dt <= 0:
            return
        self._last_physics = now
        for m in self.motors:
            m.advance(dt)

    def _loop(self) -> None:
        if self.precise_timing:
            _fine_timer_slack()
        buf = bytearray()
        while self._running:
            master = self._master
            fds = [self._wake_r] + ([master] if master is not None else [])
            try:
                r, _, _ = select.select(fds, [], [], 0.01)
            except (OSError, ValueError):
                time.sleep(0.005)
                continue
            if self._wake_r in r:
                os.read(self._wake_r, 64)
            now = time.perf_counter()
            if master is not None and master in r:
                try:
                    chunk = os.read(master, 65536)
                except BlockingIOError:
                    chunk = b""
                except OSError as e:
                    if e.errno in (errno.EIO, errno.EBADF):
                        chunk = b""
                        time.sleep(0.002)  # nobody has the port open right now
                    else:
                        raise
                if chunk:
                    self.stats.bytes_rx += len(chunk)
                    buf += chunk
                    buf = self._process(buf, now)
            with self._lock:
                if time.perf_counter() - self._last_physics > 0.01:
                    self._advance_physics()
                self._check_watchdogs(time.perf_counter())

    def _process(self, buf: bytearray, t_arrival: float) -> bytearray:
        parse = self.logic.parse
        start = 0
        while True:
            result, pkt, nxt = parse(buf, start)
            if result == 0:  # need more
                return buf[nxt:]
            if result == 2:
                self.stats.bad_packets += 1
                start = nxt
                continue
            start = nxt
            assert pkt is not None
            self._transaction(pkt, t_arrival)

    def _transaction(self, pkt: Any, t_arrival: float) -> None:
        master = self._master
        if master is None:
            return
        baud = _host_baud(master) or 1_000_000
        self.host_baud = baud
        bit = 10.0 / baud  # 8N1
        self.stats.packets += 1
        self.stats.by_instruction[pkt.inst] = self.stats.by_instruction.get(pkt.inst, 0) + 1
        rx_end = max(t_arrival, self._wire_free) + pkt.raw_size * bit
        self._wire_free = rx_end
        with self._lock:
            self._advance_physics()
            self._contact(pkt.id, t_arrival)
            outcome: Outcome = self.logic.handle(pkt)
            scheduled = []
            t = rx_end
            for reply in outcome.replies:
                if self._take(self._drop, reply.motor_ids, self.drop_rate):
                    self.stats.replies_dropped += 1
                    continue
                data = reply.data
                if self._take(self._corrupt, reply.motor_ids, self.corrupt_rate):
                    k = self._rng.randrange(2, len(data))
                    data = data[:k] + bytes((data[k] ^ (1 << self._rng.randrange(8)),)) + data[k + 1 :]
                    self.stats.replies_corrupted += 1
                if self._late and self._take(self._late, reply.motor_ids, 0.0):
                    t += self._late_s
                t = t + reply.delay_s + reply.inner_delay_s + len(data) * bit
                scheduled.append((t, data))
        counts = self.stats.bytes_by_instruction.setdefault(pkt.inst, [0, 0])
        counts[0] += pkt.raw_size
        for deadline, data in scheduled:
            self._wait_until(deadline)
            try:
                os.write(master, data)
            except OSError:
                return
            self.stats.replies += 1
            self.stats.bytes_tx += len(data)
            counts[1] += len(data)
        if scheduled:
            self._wire_free = scheduled[-1][0]
        if outcome.after:
            with self._lock:
                for action in outcome.after:
                    action()

    def _contact(self, motor_id: int, t: float) -> None:
        """A packet for ``motor_id`` (or a broadcast) arrived: it feeds that motor's bus watchdog."""
        broadcast = 0xFE
        for m in self.motors:
            if motor_id == broadcast or m.id == motor_id:
                m.last_contact = t

    def _check_watchdogs(self, now: float) -> None:
        for m in self.motors:
            if m.check_watchdog(now):
                self.stats.watchdog_trips += 1

    def _take(self, queue: list[tuple[int, set[int] | None]], ids: tuple[int, ...], rate: float) -> bool:
        for i, (count, want) in enumerate(queue):
            if want is None or want.intersection(ids):
                if count <= 1:
                    queue.pop(i)
                else:
                    queue[i] = (count - 1, want)
                return True
        return rate > 0 and self._rng.random() < rate

    def _wait_until(self, deadline: float) -> None:
        while True:
            remaining = deadline - time.perf_counter()
            if remaining <= 0:
                return
            if self.precise_timing and remaining < 0.0003:
                continue  # spin the last fraction of a millisecond (own process only: it holds the GIL)
            time.sleep(remaining - 0.00025 if self.precise_timing else remaining)


def _fine_timer_slack() -> None:
    """Ask Linux for 1 µs timer slack so sleeps end when asked (the default 50 µs blurs wire timing)."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(29, 1, 0, 0, 0)  # PR_SET_TIMERSLACK
    except (OSError, AttributeError):
        pass  # not Linux (no libc, or no prctl): the default slack only blurs the emulated wire timing


__all__ = ["Emulator", "EmulatorStats", "MotorSpec", "specs_from_hand"]
