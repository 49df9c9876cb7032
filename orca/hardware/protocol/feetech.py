"""Feetech STS/HLS packets: checksum, building and parsing (no I/O here).

Packet: ``FF FF | ID | LEN | INST | PARAMS | CHK`` with LEN = params + 2 and CHK = ``~(ID + LEN + INST + sum) & 0xFF``.
A status packet has the ERR byte where the instruction byte sits.  Multi-byte values are little-endian on
STS/HLS; signs are sign-magnitude (see :class:`orca.hardware.control_table.Register`).
"""

from __future__ import annotations

from dataclasses import dataclass

HEADER = b"\xff\xff"
BROADCAST_ID = 0xFE
MAX_ID = 0xFC

PING = 0x01
READ = 0x02
WRITE = 0x03
REG_WRITE = 0x04
ACTION = 0x05
REBOOT = 0x08  # restart (RAM reloaded from EEPROM); no status packet
RESET = 0x0A
OFSCAL = 0x0B
SYNC_READ = 0x82
SYNC_WRITE = 0x83

ERROR_NAMES = {
    0x01: "input voltage",
    0x02: "angle sensor",
    0x04: "overheating",
    0x08: "overcurrent",
    0x20: "overload",
}


def checksum(body: bytes | bytearray | memoryview) -> int:
    """``~sum & 0xFF`` over ID, LEN, INST/ERR and params."""
    return ~sum(body) & 0xFF


def _packet(scs_id: int, first: int, params: bytes) -> bytes:
    body = bytes((scs_id, len(params) + 2, first)) + bytes(params)
    return HEADER + body + bytes((checksum(body),))


def instruction(scs_id: int, inst: int, params: bytes = b"") -> bytes:
    return _packet(scs_id, inst, params)


def status(scs_id: int, error: int, params: bytes = b"") -> bytes:
    return _packet(scs_id, error, params)


def status_size(nparams: int) -> int:
    return 6 + nparams


@dataclass(frozen=True, slots=True)
class Packet:
    """A parsed packet: ``first`` is INST for instructions and ERR for status packets."""

    id: int
    first: int
    params: bytes
    raw_size: int = 0

    @property
    def inst(self) -> int:
        return self.first

    @property
    def error(self) -> int:
        return self.first


class ParseResult:
    NEED_MORE = 0
    PACKET = 1
    BAD_CRC = 2


def parse(buf: bytearray | bytes, start: int = 0) -> tuple[int, Packet | None, int]:
    """Find the next packet in ``buf[start:]`` (same contract as the Dynamixel parser)."""
    i = buf.find(HEADER, start)
    if i < 0:
        n = len(buf)
        return ParseResult.NEED_MORE, None, (n - 1 if n > start and buf[n - 1] == 0xFF else n)
    # FF FF FF ...: the real header starts one later
    while len(buf) > i + 2 and buf[i + 2] == 0xFF:
        i += 1
    if len(buf) < i + 4:
        return ParseResult.NEED_MORE, None, i
    length = buf[i + 3]
    if length < 2:
        return ParseResult.BAD_CRC, None, i + 2
    end = i + 4 + length
    if len(buf) < end:
        return ParseResult.NEED_MORE, None, i
    body = memoryview(buf)[i + 2 : end - 1]
    if checksum(body) != buf[end - 1]:
        return ParseResult.BAD_CRC, None, i + 2
    return ParseResult.PACKET, Packet(buf[i + 2], buf[i + 4], bytes(buf[i + 5 : end - 1]), end - i), end
