"""Dynamixel Protocol 2.0 packets: CRC-16, byte stuffing, building and parsing (no I/O here).

Shared by the driver (builds instructions, parses status packets) and the emulator (the reverse), so both sides
agree byte for byte; the official ``dynamixel_sdk`` is the independent check in the tests.

Packet: ``FF FF FD 00 | ID | LEN_L LEN_H | INST | PARAMS | CRC_L CRC_H``; LEN counts INST, PARAMS and the CRC.
Status packets have INST 0x55 and an ERR byte before the params.  After any ``FF FF FD`` inside the body an extra
``FD`` is inserted (LEN counts it); FAST_SYNC_READ status packets are not stuffed.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from functools import cache

HEADER = b"\xff\xff\xfd\x00"
BROADCAST_ID = 0xFE
MAX_ID = 252

PING = 0x01
READ = 0x02
WRITE = 0x03
REG_WRITE = 0x04
ACTION = 0x05
FACTORY_RESET = 0x06
REBOOT = 0x08
CLEAR = 0x10
STATUS = 0x55
SYNC_READ = 0x82
SYNC_WRITE = 0x83
FAST_SYNC_READ = 0x8A
BULK_READ = 0x92
BULK_WRITE = 0x93
FAST_BULK_READ = 0x9A

#: ERR byte: bit 7 is the hardware Alert; the low 7 bits an error number.
ERR_ALERT = 0x80
ERR_RESULT_FAIL = 1
ERR_INSTRUCTION = 2
ERR_CRC = 3
ERR_DATA_RANGE = 4
ERR_DATA_LENGTH = 5
ERR_DATA_LIMIT = 6
ERR_ACCESS = 7

ERROR_NAMES = {
    ERR_RESULT_FAIL: "result fail",
    ERR_INSTRUCTION: "instruction error",
    ERR_CRC: "CRC error",
    ERR_DATA_RANGE: "data range error",
    ERR_DATA_LENGTH: "data length error",
    ERR_DATA_LIMIT: "data limit error",
    ERR_ACCESS: "access error",
}


def _table() -> list[int]:
    tbl = []
    for i in range(256):
        c = i << 8
        for _ in range(8):
            c = ((c << 1) ^ 0x8005) if c & 0x8000 else (c << 1)
        tbl.append(c & 0xFFFF)
    return tbl


_T1 = _table()


@cache
def _t2() -> list[int]:
    """CRC of every 16-bit word from state 0: two bytes per lookup (the register is exactly 16 bits wide)."""
    t1 = _T1
    return [((t1[x >> 8] << 8) & 0xFFFF) ^ t1[(t1[x >> 8] >> 8) ^ (x & 0xFF)] for x in range(65536)]


def warm_up() -> None:
    """Build the two-byte CRC table (about 40 ms) ahead of the first time-critical packet."""
    _t2()


def crc16(data: bytes | bytearray | memoryview, crc: int = 0) -> int:
    """CRC-16 (poly 0x8005, init 0, MSB first, unreflected) as Protocol 2.0 uses it; ``crc`` continues a
    running CRC (``crc16(a + b) == crc16(b, crc16(a))``)."""
    n = len(data)
    c = crc
    if n >= 16:
        t2 = _t2()
        even = n & ~1
        for w in struct.unpack_from(f">{even >> 1}H", data):
            c = t2[c ^ w]
        if n & 1:
            c = ((c << 8) & 0xFFFF) ^ _T1[(c >> 8) ^ data[n - 1]]
        return c
    t1 = _T1
    for b in data:
        c = ((c << 8) & 0xFFFF) ^ t1[(c >> 8) ^ b]
    return c


def stuff(body: bytes) -> bytes:
    """Insert ``FD`` after every ``FF FF FD`` so the body can never look like a header."""
    return body.replace(b"\xff\xff\xfd", b"\xff\xff\xfd\xfd") if b"\xff\xff\xfd" in body else body


def unstuff(body: bytes) -> bytes:
    return body.replace(b"\xff\xff\xfd\xfd", b"\xff\xff\xfd") if b"\xff\xff\xfd\xfd" in body else body


def _packet(dxl_id: int, body: bytes) -> bytes:
    """Header + ID + LEN + body (already stuffed) + CRC."""
    head = HEADER + bytes((dxl_id, (len(body) + 2) & 0xFF, (len(body) + 2) >> 8))
    pkt = head + body
    c = crc16(pkt)
    return pkt + bytes((c & 0xFF, c >> 8))


def instruction(dxl_id: int, inst: int, params: bytes = b"") -> bytes:
    """An instruction packet, stuffed and CRC'd."""
    return _packet(dxl_id, stuff(bytes((inst,)) + bytes(params)))


def status(dxl_id: int, error: int, params: bytes = b"") -> bytes:
    """A status packet (what a motor answers)."""
    return _packet(dxl_id, stuff(bytes((STATUS, error)) + bytes(params)))


def status_size(nparams: int) -> int:
    """Bytes on the wire of an unstuffed status packet with ``nparams`` params."""
    return 11 + nparams


def fast_status(entries: list[tuple[int, int, bytes]]) -> bytes:
    """A FAST_SYNC_READ / FAST_BULK_READ reply: one packet from ID 0xFE carrying (err, id, data) per motor.

    Each motor appends ``ERR ID DATA CRC`` where CRC runs over everything on the wire so far (header included),
    so the last motor's CRC is the packet CRC.  The packet is not stuffed.
    """
    length = 1 + sum(4 + len(d) for _, _, d in entries) + 0  # INST + per motor ERR ID DATA CRC (last CRC = packet CRC)
    out = bytearray(HEADER + bytes((BROADCAST_ID, length & 0xFF, length >> 8, STATUS)))
    c = crc16(out)
    for err, dxl_id, data in entries:
        chunk = bytes((err, dxl_id)) + data
        c = crc16(chunk, c)
        out += chunk
        out += bytes((c & 0xFF, c >> 8))
        c = crc16(out[-2:], c)
    return bytes(out)


def fast_status_size(data_lengths: list[int]) -> int:
    return 8 + sum(4 + n for n in data_lengths)


@dataclass(frozen=True, slots=True)
class Packet:
    """A parsed packet.  For status packets ``inst`` is 0x55, ``error`` the ERR byte and ``params`` the data."""

    id: int
    inst: int
    params: bytes
    error: int = 0
    raw_size: int = 0


class ParseResult:
    NEED_MORE = 0
    PACKET = 1
    BAD_CRC = 2


def parse(buf: bytearray | bytes, start: int = 0, *, fast: bool = False) -> tuple[int, Packet | None, int]:
    """Find the next packet in ``buf[start:]``.

    Returns ``(result, packet, next_start)``: ``PACKET`` with the packet and the index after it; ``NEED_MORE``
    with the index of a possible header start (keep bytes from there, read more); ``BAD_CRC`` with the index just
    after the bad header (resynchronise from there).  ``fast=True`` leaves FAST_SYNC_READ bodies unstuffed.
    """
    i = buf.find(HEADER, start)
    if i < 0:
        # keep a trailing partial header
        n = len(buf)
        keep = n
        for k in (3, 2, 1):
            if n - start >= k and buf[n - k : n] == HEADER[:k]:
                keep = n - k
                break
        return ParseResult.NEED_MORE, None, keep
    if len(buf) < i + 7:
        return ParseResult.NEED_MORE, None, i
    length = buf[i + 5] | (buf[i + 6] << 8)
    end = i + 7 + length
    if length < 3 or length > 4096:
        return ParseResult.BAD_CRC, None, i + 1
    if len(buf) < end:
        return ParseResult.NEED_MORE, None, i
    crc = buf[end - 2] | (buf[end - 1] << 8)
    if crc16(memoryview(buf)[i : end - 2]) != crc:
        return ParseResult.BAD_CRC, None, i + 1
    dxl_id = buf[i + 4]
    body = bytes(buf[i + 7 : end - 2])
    if not fast:
        body = unstuff(body)
    inst = body[0]
    if inst == STATUS:
        if len(body) < 2:
            return ParseResult.BAD_CRC, None, i + 1
        return ParseResult.PACKET, Packet(dxl_id, inst, body[2:], body[1], end - i), end
    return ParseResult.PACKET, Packet(dxl_id, inst, body[1:], 0, end - i), end


def split_fast(params_with_err: bytes, data_length: int | list[int]) -> list[tuple[int, int, bytes]]:
    """Split a FAST_SYNC_READ body (after INST) into ``(err, id, data)`` per motor, checking each inner CRC slot's
    position only (the packet CRC already covered every byte)."""
    out = []
    k = 0
    lengths = data_length if isinstance(data_length, list) else None
    idx = 0
    n = len(params_with_err)
    while k < n:
        dl = lengths[idx] if lengths is not None else data_length
        assert isinstance(dl, int)
        if k + 2 + dl > n:
            break
        err, dxl_id = params_with_err[k], params_with_err[k + 1]
        out.append((err, dxl_id, bytes(params_with_err[k + 2 : k + 2 + dl])))
        k += 4 + dl
        idx += 1
    return out


def u16(v: int) -> bytes:
    return bytes((v & 0xFF, (v >> 8) & 0xFF))


def read_params(address: int, length: int) -> bytes:
    return u16(address) + u16(length)
