"""The sensing board of a touch, joint or full Orcahand, emulated on its own pseudo-terminal.

It answers in the real formats (:mod:`orca.hardware.sensing.protocol`): ``ORCA_INFO?`` with the provisioned
sensing-config code, register reads and writes, the tactile auto-stream (50 frames/s, as connector firmware sends
it) and the always-on joint-encoder stream (about 466 frames/s).  The values come from the motor emulator's
physics, so they mean something:

* each joint's angle follows its motor through the tendon with some slack (a dead band the motor side cannot
  see: reversing the motor moves the joint only after the slack is taken up), and stays inside the joint's ROM;
  the encoders read that angle, counted from a magnet zero that is random per joint (seeded), with the side's
  polarity;
* an object in a finger's way (:meth:`SensingBoard.block`: the finger's flexion stops at the given joint angles)
  is a stop for its motors, so they stall against it, and the tendon stretch past it (the holding current) is the
  normal force on that fingertip; :meth:`SensingBoard.press` adds an external contact.  A finger resting on its
  own mechanical stops touches nothing and reads no force.

Like the motor bus, the board stays silent at a baud rate other than its own (921600 for the touch variant's
tactile adapter, 2 Mbaud for the controller board's sensing link); the identity line is answered at any rate
(a USB CDC ignores it).  Emulator tuning (slack, N per mA) is not a datasheet fact.
"""

from __future__ import annotations

import os
import random
import select
import termios
import threading
import time
import tty
from typing import Any

import numpy as np

from orca.core.joints import FINGERS, JOINT_INDEX, JOINT_NAMES
from orca.hardware.emulator.pty import Emulator, _host_baud
from orca.hardware.sensing import joint_encoders as je
from orca.hardware.sensing import protocol as p

VARIANTS = ("touch", "joint", "full")

#: the joints whose flexion presses each fingertip
FLEX_JOINTS: dict[str, tuple[str, ...]] = {
    "thumb": ("thumb_mcp", "thumb_dip"),
    **{f: (f"{f}_mcp", f"{f}_pip") for f in FINGERS[1:]},
}
ENCODER_PERIOD_S = 1 / 466.0
TACTILE_PERIOD_S = 1 / 50.0


class SensingBoard:
    """The sensing board of ``variant`` for the hand behind ``motors`` (an :class:`Emulator` of that hand)."""

    def __init__(
        self,
        motors: Emulator,
        model: Any,
        variant: str,
        *,
        seed: int = 0,
        provisioned: bool = True,
        slack_rad: float = 0.03,
        newton_per_ma: float = 0.02,
        baudrate: int | None = None,
    ) -> None:
        if variant not in VARIANTS:
            raise ValueError(f"unknown sensing variant '{variant}': use {', '.join(VARIANTS)}")
        self.motors_emu = motors
        self.model = model
        self.variant = variant
        self.has_tactile, self.has_encoders = p.VARIANT_CAPS[variant]
        self.baudrate = baudrate or (p.TACTILE_BAUDRATE if variant == "touch" else p.SENSING_BAUDRATE)
        self.provisioned = provisioned
        self.slack_rad = float(slack_rad)
        self.newton_per_ma = float(newton_per_ma)
        self.side = model.side
        rng = random.Random(seed + 1009)
        #: what each encoder reads with its joint at ROM upper (where the magnet happens to sit)
        self.anchor_counts = np.array([rng.randrange(p.ENCODER_COUNTS_PER_REV) for _ in JOINT_NAMES])
        self.rom_lo, self.rom_hi = np.asarray(model.lower, float), np.asarray(model.upper, float)
        self.inverted = np.array(model.motor_inverted, dtype=bool)
        self._motor = [motors.motor(i) for i in model.motor_ids]
        self._lo = np.array([m.p.stop_lo for m in self._motor])
        self._hi = np.array([m.p.stop_hi for m in self._motor])
        #: joint -> the motor angle of the object blocking its flexion (None: nothing in the way)
        self.blocked: dict[str, float] = {}
        #: the joint-side ceiling an object sets (rad, ROM upper where nothing is in the way)
        self._flex_limit = self.rom_hi.copy()
        self.q = self._motor_side_angles().clip(self.rom_lo, self.rom_hi)
        self.connected: set[str] = set(FINGERS) if self.has_tactile else set()
        self.external: dict[str, np.ndarray] = {}
        self.auto_enable = 0
        self.auto_mode = p.AUTO_RESULTANT
        self.encoder_error = np.zeros(len(JOINT_NAMES), dtype=bool)
        self.version = b"ORCA1.2-0e1f2a3"
        self.frames = {"tactile": 0, "encoder": 0, "replies": 0}
        self.host_baud: int | None = None
        self._lock = threading.RLock()
        self._master: int | None = None
        self._slave: int | None = None
        self.port = ""
        self._thread: threading.Thread | None = None
        self._running = False

    # --- physics -------------------------------------------------------------------------------------------
    def _motor_side_angles(self) -> np.ndarray:
        """Where each joint would be if the tendon had no slack (unclipped: tendon stretch passes the stop)."""
        theta = np.array([m.theta for m in self._motor])
        frac = (theta - self._lo) / (self._hi - self._lo)
        span = self.rom_hi - self.rom_lo
        return np.where(self.inverted, self.rom_hi - frac * span, self.rom_lo + frac * span)

    def _motor_angle(self, joint: str, q: float) -> float:
        i = JOINT_INDEX[joint]
        span = self.rom_hi[i] - self.rom_lo[i]
        frac = (self.rom_hi[i] - q) / span if self.inverted[i] else (q - self.rom_lo[i]) / span
        return float(self._lo[i] + frac * (self._hi[i] - self._lo[i]))

    def _contact_ma(self) -> np.ndarray:
        """Per joint: the holding current of the tendon stretched past an object in its way (mA, 0 elsewhere)."""
        out = np.zeros(len(JOINT_NAMES))
        for j, at in self.blocked.items():
            m = self._motor[JOINT_INDEX[j]]
            stretch = (at - m.theta) if self.inverted[JOINT_INDEX[j]] else (m.theta - at)
            out[JOINT_INDEX[j]] = max(stretch, 0.0) * m.p.stiffness_ma_per_rad
        return out

    def block(self, finger: str, angles: dict[str, float] | float) -> None:
        """Put an object in ``finger``'s way: its flexion joints stop at ``angles`` (rad; one value for all)."""
        joints = FLEX_JOINTS[finger]
        want = {j: float(angles) for j in joints} if np.isscalar(angles) else dict(angles)  # type: ignore[arg-type]
        with self.motors_emu._lock:
            for j, q in want.items():
                i = JOINT_INDEX[j]
                at = self._motor_angle(j, float(np.clip(q, self.rom_lo[i], self.rom_hi[i])))
                m = self._motor[i]
                if self.inverted[i]:
                    m.p.stop_lo = at
                else:
                    m.p.stop_hi = at
                self.blocked[j] = at
                self._flex_limit[i] = float(np.clip(q, self.rom_lo[i], self.rom_hi[i]))

    def unblock(self, finger: str | None = None) -> None:
        with self.motors_emu._lock:
            for j in list(self.blocked):
                if finger is None or j in FLEX_JOINTS[finger]:
                    i = JOINT_INDEX[j]
                    self._motor[i].p.stop_lo, self._motor[i].p.stop_hi = float(self._lo[i]), float(self._hi[i])
                    del self.blocked[j]
                    self._flex_limit[i] = self.rom_hi[i]

    def step(self) -> None:
        """Advance the joints through the slack (called before every frame)."""
        with self.motors_emu._lock:
            self.motors_emu._advance_physics()
            qm = self._motor_side_angles()
        s = self.slack_rad
        # the tendon stretches past an object, the joint does not
        self.q = np.clip(np.clip(self.q, qm - s, qm + s), self.rom_lo, self._flex_limit)

    def joint_angles(self) -> np.ndarray:
        """The true joint angles (rad, JOINT_NAMES order): what a perfect encoder would read."""
        with self._lock:
            self.step()
            return self.q.copy()

    def fingertip_forces(self) -> dict[str, np.ndarray]:
        """The contact force on each connected pad (N): flexion pressed into an object plus external presses."""
        with self.motors_emu._lock:
            ma = self._contact_ma()
        out = {}
        for f in FINGERS:
            if f not in self.connected:
                continue
            fz = self.newton_per_ma * sum(ma[JOINT_INDEX[j]] for j in FLEX_JOINTS[f])
            out[f] = np.array([0.0, 0.0, fz]) + self.external.get(f, np.zeros(3))
        return out

    def press(self, finger: str, force_n: Any) -> None:
        """An external contact on ``finger``'s pad: ``[fx, fy, fz]`` N (or fz alone), until :meth:`release`."""
        f = np.broadcast_to(np.asarray(force_n, dtype=float), (3,)) if np.ndim(force_n) else np.array([0, 0, force_n])
        with self._lock:
            self.external[finger] = np.asarray(f, dtype=float)

    def release(self, finger: str | None = None) -> None:
        with self._lock:
            if finger is None:
                self.external.clear()
            else:
                self.external.pop(finger, None)

    def unplug_fingertip(self, finger: str) -> None:
        with self._lock:
            self.connected.discard(finger)

    def plug_fingertip(self, finger: str) -> None:
        with self._lock:
            self.connected.add(finger)

    def taxel_forces(self, forces: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        """Each pad's resultant spread over its taxels (a bump in the middle of the pad, summing to the force)."""
        out = {}
        for f, v in forces.items():
            n = p.TAXEL_COUNTS[f]
            i = np.arange(n)
            w = np.exp(-0.5 * ((i - (n - 1) / 2) / (n / 8)) ** 2)
            out[f] = np.outer(w / w.sum(), v)
        return out

    # --- registers -----------------------------------------------------------------------------------------
    def _fingers_on_wire(self) -> list[str]:
        return sorted(self.connected, key=lambda f: p.DEFAULT_SLOTS[f])

    def read(self, address: int, count: int) -> bytes:
        mem = bytearray()
        if address == p.ADDR_CONNECTED:
            mem += p.encode_connected({p.DEFAULT_SLOTS[f] for f in self.connected})
        elif address == p.ADDR_NUM_TAXELS:
            mem += p.encode_taxel_counts({p.DEFAULT_SLOTS[f]: p.TAXEL_COUNTS[f] for f in self.connected})
        elif address == p.ADDR_VERSION:
            mem += self.version
        elif address == p.ADDR_AUTO_DATA_TYPE:
            mem += bytes((self.auto_mode, self.auto_enable))
        elif address == p.ADDR_AUTO_ENABLE:
            mem += bytes((self.auto_enable,))
        elif address == p.ADDR_RESULTANT:
            block = bytearray(p.RESULTANT_BLOCK)
            for f, v in self.fingertip_forces().items():
                k = p.distal_module(p.DEFAULT_SLOTS[f]) * p.BYTES_PER_RESULTANT
                block[k : k + 6] = p.pack_resultant(v)
            mem += block
        return bytes(mem[:count].ljust(count, b"\x00"))

    def write(self, address: int, data: bytes) -> int:
        if address == p.ADDR_AUTO_ENABLE:
            self.auto_enable = data[0] & 1
        elif address == p.ADDR_AUTO_DATA_TYPE:
            if not data[0] & (p.AUTO_RESULTANT | p.AUTO_TAXELS):
                return 1
            self.auto_mode = data[0] & (p.AUTO_RESULTANT | p.AUTO_TAXELS)
            if len(data) > 1:
                self.auto_enable = data[1] & 1
        return 0

    # --- frames ------------------------------------------------------------------------------------------------
    def encoder_frame(self) -> bytes:
        q = self.joint_angles()
        counts = je.rad_to_counts(q, self.anchor_counts, je.polarity(self.side), self.rom_hi)
        slots = np.zeros(p.ENCODER_SLOTS, dtype=np.int64)
        err = np.zeros(p.ENCODER_SLOTS, dtype=bool)
        slots[je.SLOTS] = counts
        err[je.SLOTS] = self.encoder_error
        return p.encode_encoder_frame(slots, angle_error=err)

    def tactile_frame(self) -> bytes:
        with self._lock:
            fingers = self._fingers_on_wire()
            forces = self.fingertip_forces()
            mode = self.auto_mode
        res, tax = bool(mode & p.AUTO_RESULTANT), bool(mode & p.AUTO_TAXELS)
        taxels = self.taxel_forces(forces) if tax else None
        return p.auto_frame(
            p.AUTO_TACTILE, p.encode_tactile_payload(fingers, forces, taxels, resultant=res, taxels=tax)
        )

    def info(self) -> p.BoardInfo:
        return p.BoardInfo("sensor", self.side, 2, 12, "EMU-0001", "e0e0e0e0", p.CONFIG_OF_VARIANT[self.variant])

    # --- pty ---------------------------------------------------------------------------------------------------
    def start(self) -> str:
        if self._running:
            return self.port
        master, slave = os.openpty()
        tty.setraw(slave)
        attrs = termios.tcgetattr(slave)
        attrs[3] &= ~termios.ECHO
        termios.tcsetattr(slave, termios.TCSANOW, attrs)
        os.set_blocking(master, False)
        self._master, self._slave = master, slave
        self.port = os.ttyname(slave)
        self._running = True
        self._thread = threading.Thread(target=self._loop, name="orca-emulator-sensing", daemon=True)
        self._thread.start()
        return self.port

    def stop(self) -> None:
        self._running = False
        if self._thread is not None:
            self._thread.join(timeout=2)
            self._thread = None
        for fd in (self._master, self._slave):
            if fd is not None:
                try:
                    os.close(fd)
                except OSError:
                    pass
        self._master = self._slave = None

    def __enter__(self) -> SensingBoard:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()

    def _send(self, data: bytes) -> None:
        try:
            os.write(self._master, data)  # type: ignore[arg-type]
        except (BlockingIOError, OSError):
            pass  # nobody reads (the port is closed or the host is slow): the board drops the frame, as on USB

    def _at_my_baud(self) -> bool:
        baud = _host_baud(self._master) if self._master is not None else None
        self.host_baud = baud
        return baud is None or baud == self.baudrate

    def _loop(self) -> None:
        buf = bytearray()
        now = time.perf_counter()
        next_enc, next_tac = now, now
        while self._running:
            now = time.perf_counter()
            wait = max(0.0, min(next_enc if self.has_encoders else now + 0.01,
                                next_tac if self.has_tactile else now + 0.01) - now)  # fmt: skip
            try:
                r, _, _ = select.select([-1 if self._master is None else self._master], [], [], min(wait, 0.01))
            except (OSError, ValueError):
                return
            if r:
                try:
                    chunk = os.read(self._master, 4096)  # type: ignore[arg-type]
                except (BlockingIOError, OSError):
                    chunk = b""
                    time.sleep(0.002)
                buf += chunk
                buf = self._handle(buf)
            now = time.perf_counter()
            live = self._at_my_baud()
            if self.has_encoders and now >= next_enc:
                if live:
                    self._send(self.encoder_frame())
                    self.frames["encoder"] += 1
                next_enc = max(next_enc + ENCODER_PERIOD_S, now - ENCODER_PERIOD_S)
            if self.has_tactile and now >= next_tac:
                if live and self.auto_enable:
                    self._send(self.tactile_frame())
                    self.frames["tactile"] += 1
                next_tac = max(next_tac + TACTILE_PERIOD_S, now - TACTILE_PERIOD_S)

    def _handle(self, buf: bytearray) -> bytearray:
        start = 0
        while True:
            # identity queries are plain text lines
            for query in (p.INFO_QUERY, p.ID_QUERY):
                k = buf.find(query, start)
                if k >= 0 and self.provisioned:
                    self._send(p.format_info(self.info()) if query == p.INFO_QUERY else b"ORCA:SENSOR\n")
                    del buf[k : k + len(query)]
            frame, start, _ = p.scan(buf, start)
            if frame is None:
                return buf[start:] if start < len(buf) and len(buf) - start < 4096 else bytearray()
            if frame[:2] != p.REQUEST or not self.has_tactile or not self._at_my_baud():
                continue
            try:
                req = p.parse_register(frame)
            except p.FrameError:
                continue
            with self._lock:
                if req.func == p.FUNC_READ:
                    reply = p.read_reply(req.address, self.read(req.address, req.length))
                else:
                    reply = p.write_reply(req.address, self.write(req.address, req.data))
            self.frames["replies"] += 1
            self._send(reply)


def attach_sensing(motors: Emulator, model: Any, variant: str, **kw: Any) -> SensingBoard:
    """A started sensing board for the hand behind ``motors``."""
    board = SensingBoard(motors, model, variant, **kw)
    board.start()
    return board


__all__ = ["FLEX_JOINTS", "VARIANTS", "SensingBoard", "attach_sensing"]
