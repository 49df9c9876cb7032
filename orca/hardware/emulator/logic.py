"""What the motors on an emulated bus answer to each instruction (no I/O, no timing).

The rules real firmware follows and the SDKs rely on: answer only when addressed and allowed by the Status Return
Level; stay silent on a bad CRC/checksum; answer sync and bulk reads one motor after another in the order of the
request, skipping motors that are absent; never answer a broadcast except PING; refuse EEPROM writes while torque
is on (Dynamixel access error 7).
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass, field

from orca.hardware.emulator.motor import EmulatedMotor
from orca.hardware.protocol import dynamixel as dxl
from orca.hardware.protocol import feetech as ft


@dataclass
class Reply:
    """One status packet to put on the wire ``delay_s`` after the previous one ends (or after the request)."""

    data: bytes
    delay_s: float
    motor_ids: tuple[int, ...] = ()
    #: extra gaps inside the packet (fast sync read: each motor's own return delay)
    inner_delay_s: float = 0.0


@dataclass
class Outcome:
    replies: list[Reply] = field(default_factory=list)
    #: run after the replies are on the wire (baud change, reboot)
    after: list[Callable[[], None]] = field(default_factory=list)


MotorLookup = Callable[[int], "EmulatedMotor | None"]


def _u16(b: bytes, i: int) -> int:
    return b[i] | (b[i + 1] << 8)


class _Logic:
    """What both families' firmware does alike: writes (an id or baud change takes effect after the reply) and
    REG_WRITE/ACTION."""

    def __init__(self, lookup: MotorLookup, ids: Callable[[], list[int]], on_reboot: Callable[[EmulatedMotor], None]):
        self.lookup = lookup
        self.ids = ids
        self.on_reboot = on_reboot

    def _write(self, m: EmulatedMotor, address: int, data: bytes, out: Outcome) -> int:
        old_id, old_baud = m.id, m.get("Baud_Rate")
        err = m.write(address, data)
        if err == 0 and (m.id != old_id or m.get("Baud_Rate") != old_baud):
            new_id, new_baud = m.id, m.get("Baud_Rate")
            # the status still leaves under the old id and baud; the change takes effect after it
            m._set("ID", old_id)
            m._set("Baud_Rate", old_baud)

            def apply(m: EmulatedMotor = m, i: int = new_id, b: int = new_baud) -> None:
                m._set("ID", i)
                m._set("Baud_Rate", b)

            out.after.append(apply)
        return err

    def _action(self, m: EmulatedMotor, out: Outcome) -> None:
        if m.pending is not None:
            address, data = m.pending
            m.pending = None
            if m.model.has("Registered_Instruction"):
                m._set("Registered_Instruction", 0)
            self._write(m, address, data, out)

    def _each(self) -> list[EmulatedMotor]:
        return [m for m in (self.lookup(i) for i in self.ids()) if m is not None]


class DynamixelLogic(_Logic):
    """Protocol 2.0 instruction handling for a set of motors."""

    family = "dynamixel"
    parse = staticmethod(dxl.parse)

    def _status(self, m: EmulatedMotor, err: int, params: bytes = b"") -> Reply:
        if m.hw_error:
            err |= dxl.ERR_ALERT
        return Reply(dxl.status(m.id, err, params), m.return_delay_s, (m.id,))

    def _may_reply(self, m: EmulatedMotor, inst: int) -> bool:
        level = m.status_return_level
        if inst == dxl.PING:
            return True
        if inst in (dxl.READ, dxl.SYNC_READ, dxl.FAST_SYNC_READ, dxl.BULK_READ, dxl.FAST_BULK_READ):
            return level >= 1
        return level >= 2

    def handle(self, pkt: dxl.Packet) -> Outcome:
        out = Outcome()
        inst, p = pkt.inst, pkt.params
        if pkt.id == dxl.BROADCAST_ID:
            self._broadcast(inst, p, out)
            return out
        m = self.lookup(pkt.id)
        if m is None:
            return out
        if inst == dxl.PING:
            out.replies.append(
                self._status(
                    m, 0, bytes((m.model.model_number & 0xFF, m.model.model_number >> 8, m.get("Firmware_Version")))
                )
            )
        elif inst == dxl.READ:
            if len(p) != 4:
                err, data = dxl.ERR_DATA_LENGTH, b""
            else:
                data = m.read(_u16(p, 0), _u16(p, 2)) or b""
                err = 0 if data else dxl.ERR_DATA_LENGTH
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, err, data))
        elif inst in (dxl.WRITE, dxl.REG_WRITE):
            if len(p) < 3:
                err = dxl.ERR_DATA_LENGTH
            elif inst == dxl.REG_WRITE:
                m.pending = (_u16(p, 0), bytes(p[2:]))
                m._set("Registered_Instruction", 1)
                err = 0
            else:
                err = self._write(m, _u16(p, 0), bytes(p[2:]), out)
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, err))
        elif inst == dxl.ACTION:
            self._action(m, out)
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, 0))
        elif inst == dxl.REBOOT:
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, 0))
            out.after.append(functools.partial(self.on_reboot, m))
        elif inst == dxl.FACTORY_RESET:
            option = p[0] if p else 0xFF
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, 0))
            out.after.append(functools.partial(m.factory_reset, option))
        elif inst == dxl.CLEAR:
            ok = len(p) == 5 and p[0] == 0x01 and bytes(p[1:]) == b"\x44\x58\x4c\x22"
            if ok and not m.torque:
                m.turn_base = (m._ticks() + m.get("Homing_Offset")) // m.model.steps_per_rev * m.model.steps_per_rev
                err = 0
            else:
                err = dxl.ERR_RESULT_FAIL if ok else dxl.ERR_DATA_RANGE
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, err))
        else:
            if self._may_reply(m, inst):
                out.replies.append(self._status(m, dxl.ERR_INSTRUCTION))
        return out

    def _broadcast(self, inst: int, p: bytes, out: Outcome) -> None:
        if inst == dxl.PING:
            for i in sorted(self.ids()):
                m = self.lookup(i)
                if m is not None:
                    out.replies.append(
                        self._status(
                            m,
                            0,
                            bytes((m.model.model_number & 0xFF, m.model.model_number >> 8, m.get("Firmware_Version"))),
                        )
                    )
        elif inst in (dxl.SYNC_READ, dxl.FAST_SYNC_READ):
            if len(p) < 5:
                return
            address, length, ids = _u16(p, 0), _u16(p, 2), list(p[4:])
            self._sync_read([(i, address, length) for i in ids], out, fast=inst == dxl.FAST_SYNC_READ)
        elif inst in (dxl.BULK_READ, dxl.FAST_BULK_READ):
            items = [(p[k], _u16(p, k + 1), _u16(p, k + 3)) for k in range(0, len(p) - 4, 5)]
            self._sync_read(items, out, fast=inst == dxl.FAST_BULK_READ)
        elif inst == dxl.SYNC_WRITE:
            if len(p) < 4:
                return
            address, length = _u16(p, 0), _u16(p, 2)
            body = p[4:]
            for k in range(0, len(body) - length, length + 1):
                m = self.lookup(body[k])
                if m is not None:
                    self._write(m, address, bytes(body[k + 1 : k + 1 + length]), out)
        elif inst == dxl.BULK_WRITE:
            k = 0
            while k + 5 <= len(p):
                i, address, length = p[k], _u16(p, k + 1), _u16(p, k + 3)
                m = self.lookup(i)
                if m is not None:
                    self._write(m, address, bytes(p[k + 5 : k + 5 + length]), out)
                k += 5 + length
        elif inst == dxl.ACTION:
            for m in self._each():
                self._action(m, out)
        elif inst == dxl.WRITE and len(p) >= 3:
            for m in self._each():
                self._write(m, _u16(p, 0), bytes(p[2:]), out)
        elif inst == dxl.REBOOT:
            for m in self._each():
                out.after.append(functools.partial(self.on_reboot, m))

    def _sync_read(self, items: list[tuple[int, int, int]], out: Outcome, *, fast: bool) -> None:
        if not fast:
            for i, address, length in items:
                m = self.lookup(i)
                if m is None or not self._may_reply(m, dxl.SYNC_READ):
                    continue  # an absent motor stays silent; the others still answer in order
                data = m.read(address, length)
                out.replies.append(self._status(m, 0 if data else dxl.ERR_DATA_LENGTH, data or b""))
            return
        entries: list[tuple[int, int, bytes]] = []
        delay = 0.0
        first_delay = None
        for i, address, length in items:
            m = self.lookup(i)
            if m is None or m.get("Firmware_Version") < _fast_min(m):
                break  # the chain breaks: later motors wait for a slot that never comes
            data = m.read(address, length) or bytes(length)
            err = dxl.ERR_ALERT if m.hw_error else 0
            entries.append((err, m.id, data))
            if first_delay is None:
                first_delay = m.return_delay_s
            else:
                delay += m.return_delay_s
        if not entries:
            return
        pkt = dxl.fast_status(entries)
        if len(entries) < len(items):
            pkt = pkt[:-2]  # incomplete: no final CRC ever arrives
        out.replies.append(Reply(pkt, first_delay or 0.0, tuple(e[1] for e in entries), inner_delay_s=delay))


def _fast_min(m: EmulatedMotor) -> int:
    from orca.hardware.control_table import FAST_SYNC_MIN_FIRMWARE

    return FAST_SYNC_MIN_FIRMWARE.get(m.model.name, 255)


class FeetechLogic(_Logic):
    """Feetech STS/HLS instruction handling."""

    family = "feetech"
    parse = staticmethod(ft.parse)

    def _status(self, m: EmulatedMotor, params: bytes = b"") -> Reply:
        return Reply(ft.status(m.id, m.hw_error & 0x7F, params), m.return_delay_s, (m.id,))

    def handle(self, pkt: ft.Packet) -> Outcome:
        out = Outcome()
        inst, p = pkt.inst, pkt.params
        if pkt.id == ft.BROADCAST_ID:
            self._broadcast(inst, p, out)
            return out
        m = self.lookup(pkt.id)
        if m is None:
            return out
        level = m.status_return_level
        if inst == ft.PING:
            out.replies.append(self._status(m))
        elif inst == ft.READ and len(p) == 2:
            data = m.read(p[0], p[1])
            if data is not None:
                out.replies.append(self._status(m, data))
        elif inst in (ft.WRITE, ft.REG_WRITE) and len(p) >= 2:
            if inst == ft.REG_WRITE:
                m.pending = (p[0], bytes(p[1:]))
            else:
                self._write(m, p[0], bytes(p[1:]), out)
            if level >= 1:
                out.replies.append(self._status(m))
        elif inst == ft.ACTION:
            self._action(m, out)
            if level >= 1:
                out.replies.append(self._status(m))
        elif inst == ft.RESET:
            if level >= 1:
                out.replies.append(self._status(m))
            out.after.append(functools.partial(m.factory_reset, 0x02))
        elif inst == ft.REBOOT:
            out.after.append(functools.partial(self.on_reboot, m))  # no status packet: the servo just restarts
        elif inst == ft.OFSCAL and len(p) == 2:
            m.offset_calibrate(_u16(p, 0))
            if level >= 1:
                out.replies.append(self._status(m))
        return out

    def _broadcast(self, inst: int, p: bytes, out: Outcome) -> None:
        if inst == ft.PING:
            for i in sorted(self.ids()):
                m = self.lookup(i)
                if m is not None:
                    out.replies.append(self._status(m))
        elif inst == ft.SYNC_READ and len(p) >= 3:
            address, length = p[0], p[1]
            for i in p[2:]:
                m = self.lookup(i)
                if m is None:
                    continue
                data = m.read(address, length)
                if data is not None:
                    out.replies.append(self._status(m, data))
        elif inst == ft.SYNC_WRITE and len(p) >= 2:
            address, length = p[0], p[1]
            body = p[2:]
            for k in range(0, len(body) - length, length + 1):
                m = self.lookup(body[k])
                if m is not None:
                    self._write(m, address, bytes(body[k + 1 : k + 1 + length]), out)
        elif inst == ft.WRITE and len(p) >= 2:
            for m in self._each():
                self._write(m, p[0], bytes(p[1:]), out)
        elif inst == ft.ACTION:
            for m in self._each():
                self._action(m, out)
        elif inst == ft.REBOOT:
            for m in self._each():
                out.after.append(functools.partial(self.on_reboot, m))
