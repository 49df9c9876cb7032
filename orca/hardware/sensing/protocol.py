"""The sensing board's wire format: register frames, auto-stream frames, the identity line (no I/O here).

Shared by the driver (builds requests, parses replies and streams) and the emulator (the reverse), so both sides
agree byte for byte.  Facts from orca_core 0.12.0 (MIT) and the sensor vendor's register map:

* every frame ends in an LRC: the two's complement of the low byte of the sum of all bytes before it;
* request ``55 AA | 00 | FUNC | ADDR_L ADDR_H | LEN_L LEN_H | DATA | LRC`` (FUNC 0x03 read: LEN = bytes wanted,
  no data; 0x10 write: LEN = len(DATA));
* reply ``AA 55 | 00 | FUNC | ADDR | LEN | DATA | LRC`` (a write reply carries one status byte, 0 = done);
* auto-stream ``AA 56 | 00 | N_L N_H | ERR | FORCES | LRC`` (tactile; N counts ERR and FORCES) and
  ``AA A9 | 00 | 35 00 | ERR | 17 x u16 | LRC`` (joint encoders, about 466 frames/s, always on);
* identity: the host writes ``ORCA_INFO?\\n``, the controller board answers ``ORCA:SENSOR;SIDE=R;HW=..;FW=..;
  SN=..;BID=..;CFG=2500\\n`` where CFG is the sensing configuration provisioned at the factory.

Forces are 0.1 N per count: fx, fy signed bytes (shear), fz an unsigned byte (normal, so at most 25.5 N).  A
resultant occupies 6 bytes (each axis a low data byte and a sign-extension byte), a taxel 3 bytes.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np

from orca.core.joints import FINGERS

REQUEST = b"\x55\xaa"
RESPONSE = b"\xaa\x55"
AUTO_TACTILE = b"\xaa\x56"
AUTO_ENCODER = b"\xaa\xa9"
FUNC_READ = 0x03
FUNC_WRITE = 0x10

# --- registers (connector board / sensor vendor map) -------------------------------------------------------
ADDR_VERSION = 0x0000
VERSION_LENGTH = 16
ADDR_CONNECTED = 0x0010
CONNECTED_LENGTH = 4
ADDR_AUTO_DATA_TYPE = 0x0016
ADDR_AUTO_ENABLE = 0x0017
ADDR_NUM_TAXELS = 0x0030
NUM_TAXELS_LENGTH = 56
ADDR_RESULTANT = 0x0500
RESULTANT_BLOCK = 168
AUTO_RESULTANT = 0x01
AUTO_TAXELS = 0x02

#: (byte, bit) of each sensor slot (0..4) in the connected-sensors register
SLOT_CONNECTED_BITS: tuple[tuple[int, int], ...] = ((0, 2), (0, 6), (1, 2), (1, 6), (2, 2))
#: register address of each slot's distal-phalanx taxel count (u16) in the taxel-count block
SLOT_TAXEL_COUNT_ADDR: tuple[int, ...] = (0x0034, 0x003C, 0x0044, 0x004C, 0x0054)
#: the resultant block packs 4 modules per slot (proximal, middle, distal, nail); fingertips are the distal one
MODULES_PER_SLOT = 4
DISTAL_MODULE = 2
#: the default slot of each finger's sensor (thumb 0 ... pinky 4)
DEFAULT_SLOTS: dict[str, int] = {f: i for i, f in enumerate(FINGERS)}
#: taxels per fingertip model (thumb and pinky pads are smaller)
TAXEL_COUNTS: dict[str, int] = {"thumb": 51, "index": 87, "middle": 87, "ring": 87, "pinky": 51}

NEWTON_PER_COUNT = 0.1
FZ_MAX_N = 25.5
BYTES_PER_RESULTANT = 6
BYTES_PER_TAXEL = 3

# --- joint encoders ----------------------------------------------------------------------------------------
ENCODER_SLOTS = 17
ENCODER_EFFECTIVE_LENGTH = 1 + 2 * ENCODER_SLOTS
ENCODER_FRAME_SIZE = 2 + 1 + 2 + ENCODER_EFFECTIVE_LENGTH + 1
ENCODER_COUNTS_PER_REV = 16384
PARITY_BIT = 1 << 15
ANGLE_ERROR_BIT = 1 << 14
ANGLE_MASK = 0x3FFF

# --- identity and provisioning ------------------------------------------------------------------------------
INFO_QUERY = b"ORCA_INFO?\n"
ID_QUERY = b"ORCA_ID?\n"
#: provisioned sensing-config code -> variant (``none`` = motors only)
SENSING_CONFIGS: dict[int, str] = {1000: "none", 1500: "joint", 2000: "touch", 2500: "full"}
VARIANT_CAPS: dict[str, tuple[bool, bool]] = {
    "none": (False, False),
    "joint": (False, True),
    "touch": (True, False),
    "full": (True, True),
}  # fmt: skip  (tactile, encoders)
CONFIG_OF_VARIANT: dict[str, int] = {v: k for k, v in SENSING_CONFIGS.items()}

#: baud rates: the tactile sensor on its own adapter, and the controller board's sensing link (encoders, and
#: tactile too when both share it)
TACTILE_BAUDRATE = 921_600
SENSING_BAUDRATE = 2_000_000
#: the rate the identity query is sent at (a USB CDC ignores it)
PROBE_BAUDRATE = 921_600

MAX_FRAME_BODY = 8192


class FrameError(ValueError):
    """A frame that fails its checks (size, header, LRC, declared length): the message says which."""


def lrc(data: bytes | bytearray | memoryview) -> int:
    """Two's complement of the low byte of the byte sum."""
    return (-sum(data)) & 0xFF


def _seal(body: bytes) -> bytes:
    return body + bytes((lrc(body),))


def _u16(v: int) -> bytes:
    if not 0 <= v <= 0xFFFF:
        raise ValueError(f"{v} does not fit a 16-bit field")
    return bytes((v & 0xFF, v >> 8))


# --- register frames ---------------------------------------------------------------------------------------
def register_frame(header: bytes, func: int, address: int, length: int, data: bytes = b"") -> bytes:
    return _seal(header + bytes((0, func)) + _u16(address) + _u16(length) + bytes(data))


def read_request(address: int, count: int) -> bytes:
    if count <= 0:
        raise ValueError(f"a register read needs a positive count, got {count}")
    return register_frame(REQUEST, FUNC_READ, address, count)


def write_request(address: int, data: bytes) -> bytes:
    if not data:
        raise ValueError("a register write needs data")
    return register_frame(REQUEST, FUNC_WRITE, address, len(data), data)


def read_reply(address: int, data: bytes) -> bytes:
    return register_frame(RESPONSE, FUNC_READ, address, len(data), data)


def write_reply(address: int, status: int = 0) -> bytes:
    return register_frame(RESPONSE, FUNC_WRITE, address, 1, bytes((status,)))


@dataclass(frozen=True, slots=True)
class RegisterFrame:
    """A parsed request or reply: which way, function, address, declared length and data."""

    header: bytes
    func: int
    address: int
    length: int
    data: bytes


def parse_register(frame: bytes) -> RegisterFrame:
    """Check a complete ``55 AA`` / ``AA 55`` frame (LRC, function, declared length) and split it."""
    if len(frame) < 9:
        raise FrameError(f"register frame too short ({len(frame)} bytes, at least 9)")
    if frame[:2] not in (REQUEST, RESPONSE):
        raise FrameError(f"not a register frame (header {frame[:2].hex(' ')})")
    if frame[-1] != lrc(frame[:-1]):
        raise FrameError("register frame LRC mismatch")
    func = frame[3]
    if func not in (FUNC_READ, FUNC_WRITE):
        raise FrameError(f"unknown register function 0x{func:02X}")
    address = frame[4] | frame[5] << 8
    length = frame[6] | frame[7] << 8
    data = bytes(frame[8:-1])
    is_read_request = frame[:2] == REQUEST and func == FUNC_READ
    if not is_read_request and len(data) != length:
        raise FrameError(f"register frame declares {length} data bytes but carries {len(data)}")
    if is_read_request and data:
        raise FrameError("a read request carries no data")
    return RegisterFrame(bytes(frame[:2]), func, address, length, data)


# --- auto-stream frames ------------------------------------------------------------------------------------
def auto_frame(header: bytes, payload: bytes, error: int = 0) -> bytes:
    body = bytes((error,)) + bytes(payload)
    return _seal(header + b"\x00" + _u16(len(body)) + body)


def auto_payload(frame: bytes) -> tuple[int, bytes]:
    """``(error byte, data)`` of a complete auto-stream frame (LRC and declared length checked)."""
    if len(frame) < 7:
        raise FrameError(f"auto-stream frame too short ({len(frame)} bytes)")
    if frame[-1] != lrc(frame[:-1]):
        raise FrameError("auto-stream frame LRC mismatch")
    n = frame[3] | frame[4] << 8
    if n != len(frame) - 6:
        raise FrameError(f"auto-stream frame declares {n} bytes but carries {len(frame) - 6}")
    return frame[5], bytes(frame[6:-1])


# --- scanning a byte stream --------------------------------------------------------------------------------
_HEADERS = (REQUEST, RESPONSE, AUTO_TACTILE, AUTO_ENCODER)


def scan(buf: bytes | bytearray, start: int = 0) -> tuple[bytes | None, int, bool]:
    """Find the next complete, LRC-valid frame or identity line in ``buf[start:]``.

    Returns ``(frame, next_start, skipped)``: the frame (None if more bytes are needed) and where to continue;
    ``skipped`` says bytes were dropped to resynchronise (noise, a corrupted frame).  A frame whose LRC fails is
    skipped one byte at a time, as a demultiplexer must: its length field cannot be trusted either.
    """
    skipped = False
    n = len(buf)
    i = start
    while i < n:
        b = buf[i]
        if b == 0x4F and buf[i : i + 5] == b"ORCA:"[: min(5, n - i)]:  # an identity line 'ORCA:...\n'
            end = buf.find(b"\n", i)
            if end < 0:
                if n - i > 256:
                    i += 1
                    skipped = True
                    continue
                return None, i, skipped
            return bytes(buf[i : end + 1]), end + 1, skipped
        if b in (0x55, 0xAA):
            if n - i < 2:
                return None, i, skipped
            head = bytes(buf[i : i + 2])
            if head in _HEADERS:
                if n - i < 5:
                    return None, i, skipped
                if head in (REQUEST, RESPONSE):
                    if n - i < 8:
                        return None, i, skipped
                    length = buf[i + 6] | buf[i + 7] << 8
                    size = 9 if head == REQUEST and buf[i + 3] == FUNC_READ else 9 + length
                    ok = length <= MAX_FRAME_BODY
                else:
                    length = buf[i + 3] | buf[i + 4] << 8
                    size = 6 + length
                    ok = 0 < length <= MAX_FRAME_BODY
                if ok:
                    if n - i < size:
                        return None, i, skipped
                    frame = bytes(buf[i : i + size])
                    if frame[-1] == lrc(frame[:-1]):
                        return frame, i + size, skipped
        i += 1
        skipped = True
    return None, n, skipped


# --- tactile payloads --------------------------------------------------------------------------------------
def _s8(b: int) -> int:
    return b - 256 if b > 127 else b


def pack_resultant(force_n: np.ndarray) -> bytes:
    """One resultant [fx, fy, fz] (N) as its 6 wire bytes (each axis: data byte, sign-extension byte)."""
    out = bytearray()
    for axis, v in enumerate(np.asarray(force_n, dtype=np.float64)):
        c = int(round(float(v) / NEWTON_PER_COUNT))
        c = max(0, min(255, c)) if axis == 2 else max(-128, min(127, c))
        lo = c & 0xFF
        out += bytes((lo, 0xFF if lo > 127 else 0x00))
    return bytes(out)


def pack_taxels(forces_n: np.ndarray) -> bytes:
    """``(n, 3)`` taxel forces (N) as 3 bytes each (int8 fx, int8 fy, uint8 fz)."""
    f = np.rint(np.asarray(forces_n, dtype=np.float64).reshape(-1, 3) / NEWTON_PER_COUNT).astype(np.int64)
    f[:, :2] = np.clip(f[:, :2], -128, 127)
    f[:, 2] = np.clip(f[:, 2], 0, 255)
    return (f & 0xFF).astype(np.uint8).tobytes()


def unpack_resultant(data: bytes, offset: int = 0) -> np.ndarray:
    """[fx, fy, fz] in N from a 6-byte module slot (the sign-extension bytes are ignored)."""
    return np.array(
        [_s8(data[offset]) * NEWTON_PER_COUNT, _s8(data[offset + 2]) * NEWTON_PER_COUNT,
         data[offset + 4] * NEWTON_PER_COUNT]
    )  # fmt: skip


def unpack_taxels(data: bytes, offset: int, count: int) -> np.ndarray:
    raw = np.frombuffer(data, dtype=np.uint8, count=3 * count, offset=offset).reshape(count, 3).astype(np.float64)
    raw[:, :2] = np.where(raw[:, :2] > 127, raw[:, :2] - 256, raw[:, :2])
    return raw * NEWTON_PER_COUNT


def payload_size(fingers: list[str], taxel_counts: dict[str, int], resultant: bool, taxels: bool) -> int:
    return sum((BYTES_PER_RESULTANT if resultant else 0) + (BYTES_PER_TAXEL * taxel_counts[f] if taxels else 0)
               for f in fingers)  # fmt: skip


def encode_tactile_payload(
    fingers: list[str],
    forces: dict[str, np.ndarray],
    taxel_forces: dict[str, np.ndarray] | None,
    *,
    resultant: bool,
    taxels: bool,
) -> bytes:
    """The AA 56 data for ``fingers`` in slot order: per finger its resultant, then its taxels (what is on)."""
    out = bytearray()
    for f in fingers:
        if resultant:
            out += pack_resultant(forces[f])
        if taxels:
            assert taxel_forces is not None
            out += pack_taxels(taxel_forces[f])
    return bytes(out)


def decode_tactile_payload(
    data: bytes,
    fingers: list[str],
    taxel_counts: dict[str, int],
    *,
    resultant: bool,
    taxels: bool,
) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """``({finger: (3,) N}, {finger: (n, 3) N})`` from an AA 56 data block (either dict empty if not streamed)."""
    want = payload_size(fingers, taxel_counts, resultant, taxels)
    if len(data) != want:
        raise FrameError(
            f"tactile frame carries {len(data)} force bytes, {want} expected for {', '.join(fingers) or 'no finger'} "
            "(a fingertip was plugged or unplugged: the client re-reads the configuration)"
        )
    res: dict[str, np.ndarray] = {}
    tax: dict[str, np.ndarray] = {}
    k = 0
    for f in fingers:
        if resultant:
            res[f] = unpack_resultant(data, k)
            k += BYTES_PER_RESULTANT
        if taxels:
            tax[f] = unpack_taxels(data, k, taxel_counts[f])
            k += BYTES_PER_TAXEL * taxel_counts[f]
    return res, tax


def encode_connected(slots: set[int]) -> bytes:
    out = bytearray(CONNECTED_LENGTH)
    for s in slots:
        byte, bit = SLOT_CONNECTED_BITS[s]
        out[byte] |= 1 << bit
    return bytes(out)


def decode_connected(data: bytes) -> set[int]:
    if len(data) < CONNECTED_LENGTH:
        raise FrameError(f"connected-sensors register is {len(data)} bytes, {CONNECTED_LENGTH} expected")
    return {s for s, (byte, bit) in enumerate(SLOT_CONNECTED_BITS) if data[byte] & (1 << bit)}


def encode_taxel_counts(counts: dict[int, int]) -> bytes:
    out = bytearray(NUM_TAXELS_LENGTH)
    for slot, n in counts.items():
        k = SLOT_TAXEL_COUNT_ADDR[slot] - ADDR_NUM_TAXELS
        out[k : k + 2] = _u16(n)
    return bytes(out)


def decode_taxel_counts(data: bytes) -> dict[int, int]:
    if len(data) != NUM_TAXELS_LENGTH:
        raise FrameError(f"taxel-count block is {len(data)} bytes, {NUM_TAXELS_LENGTH} expected")
    out = {}
    for slot, addr in enumerate(SLOT_TAXEL_COUNT_ADDR):
        k = addr - ADDR_NUM_TAXELS
        out[slot] = data[k] | data[k + 1] << 8
    return out


def distal_module(slot: int) -> int:
    return slot * MODULES_PER_SLOT + DISTAL_MODULE


# --- encoder frames ----------------------------------------------------------------------------------------
@cache
def _parity_table() -> np.ndarray:
    """Bit 15 that makes a 16-bit word's popcount even, for every 15-bit value (built once, 64 KiB)."""
    x = np.arange(1 << 15, dtype=np.uint32)
    ones: np.ndarray = np.zeros_like(x)
    for k in range(15):
        ones += (x >> k) & 1
    return (ones & 1).astype(np.uint16)


def _parity_bit(low15: np.ndarray) -> np.ndarray:
    return _parity_table()[np.asarray(low15, dtype=np.int64) & 0x7FFF]


def encode_encoder_frame(counts: np.ndarray, angle_error: np.ndarray | None = None, error: int = 0) -> bytes:
    """An AA A9 frame: 17 slots of ``parity | error | 14-bit angle``, little-endian."""
    a = np.asarray(counts, dtype=np.int64) & ANGLE_MASK
    words = a.astype(np.uint16)
    if angle_error is not None:
        words = words | np.where(np.asarray(angle_error, dtype=bool), ANGLE_ERROR_BIT, 0).astype(np.uint16)
    words = words | (_parity_bit(words) << 15).astype(np.uint16)
    return auto_frame(AUTO_ENCODER, words.astype("<u2").tobytes(), error)


@dataclass(frozen=True, slots=True)
class EncoderFrame:
    """One decoded AA A9 frame: 14-bit counts per slot and which slots read a valid angle."""

    counts: np.ndarray
    valid: np.ndarray
    error: int


def decode_encoder_frame(frame: bytes) -> EncoderFrame:
    if len(frame) != ENCODER_FRAME_SIZE:
        raise FrameError(f"encoder frame is {len(frame)} bytes, {ENCODER_FRAME_SIZE} expected")
    if frame[:2] != AUTO_ENCODER:
        raise FrameError(f"not an encoder frame (header {frame[:2].hex(' ')})")
    error, data = auto_payload(frame)
    words = np.frombuffer(data, dtype="<u2").astype(np.uint16)
    parity_ok = _parity_bit(words & 0x7FFF) == (words >> 15)
    valid = parity_ok & ((words & ANGLE_ERROR_BIT) == 0)
    return EncoderFrame((words & ANGLE_MASK).astype(np.int64), valid, error)


# --- identity ------------------------------------------------------------------------------------------------
@dataclass(frozen=True, slots=True)
class BoardInfo:
    """What a controller board's CDC says it is (``ORCA_INFO?``); None fields were not reported."""

    role: str
    side: str | None = None
    hw_version: int | None = None
    fw_version: int | None = None
    serial: str | None = None
    board_id: str | None = None
    config: int | None = None

    @property
    def variant(self) -> str | None:
        """The provisioned variant, or None when the board has no (known) sensing-config code."""
        return SENSING_CONFIGS.get(self.config) if self.config is not None else None


def format_info(info: BoardInfo) -> bytes:
    parts = [f"ORCA:{info.role.upper()}"]
    if info.side:
        parts.append(f"SIDE={info.side[0].upper()}")
    for key, v in (("HW", info.hw_version), ("FW", info.fw_version), ("SN", info.serial), ("BID", info.board_id),
                   ("CFG", info.config)):  # fmt: skip
        if v is not None:
            parts.append(f"{key}={v}")
    return (";".join(parts) + "\n").encode("ascii")


def parse_info(line: bytes) -> BoardInfo | None:
    """A ``ORCA:<ROLE>[;K=V...]`` line, or None if it is not one.  Unknown keys and bad values are ignored."""
    try:
        text = line.decode("ascii").strip()
    except UnicodeDecodeError:
        return None
    tokens = text.split(";")
    role = {"ORCA:MOTOR": "motor", "ORCA:SENSOR": "sensor"}.get(tokens[0])
    if role is None:
        return None
    fields = dict(t.partition("=")[::2] for t in tokens[1:] if "=" in t)

    def num(key: str) -> int | None:
        try:
            return int(fields[key])
        except (KeyError, ValueError):
            return None

    return BoardInfo(
        role=role, side={"L": "left", "R": "right"}.get(fields.get("SIDE", "")), hw_version=num("HW"),
        fw_version=num("FW"), serial=fields.get("SN") or None, board_id=fields.get("BID") or None,
        config=num("CFG") or None,  # 0 and absent both mean: not provisioned
    )  # fmt: skip
