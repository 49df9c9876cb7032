"""Manus gloves: the orca bridge's versioned ZeroMQ frame (v1), the Bidex SDKClient CSV, and nodes → 21 landmarks.

Manus has no Python SDK, so a small C++ bridge (``bridges/manus/``, built by the user against their licensed SDK)
publishes the raw skeleton.  Its frame is documented here and in ``bridges/manus/README.md``; both sides check
the magic and the version, so a mismatched bridge fails with a clear count instead of garbage.

Frame v1, one ZeroMQ message, little-endian::

    offset  size  field
    0       4     magic b"ORMN"
    4       2     version (u16) = 1
    6       1     side (u8): 0 left, 1 right
    7       1     flags (u8): bit 0 = positions in world space, bit 1 = ergonomics present
    8       4     glove_id (u32)
    12      4     sequence (u32), +1 per frame of this glove
    16      8     t_publish_ns (u64): the bridge's CLOCK_REALTIME when it published
    24      2     n_nodes (u16)
    26      2     n_ergo (u16): 0 or 20
    28      4     reserved (0)
    32      40×n  nodes: node_id u32, parent_id u32, chain u8, joint u8, reserved u16,
                  position f32[3] (m), rotation f32[4] (w, x, y, z)
    …       4×e   ergonomics f32 (degrees; per finger thumb…pinky: MCP spread, MCP stretch, PIP stretch, DIP stretch)

Axes: right-handed, y up, z towards the viewer, metres (the bridge configures the SDK so).  Chain codes:
0 other, 1 hand, 2 thumb, 3 index, 4 middle, 5 ring, 6 pinky.  Joint codes: 0 none, 1 metacarpal, 2 proximal,
3 intermediate, 4 distal, 5 tip.  Node ids are opaque: landmarks are found by (chain, joint), never by position
in the array.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from orca.core.joints import Side

MAGIC = b"ORMN"
VERSION = 1
HEADER = struct.Struct("<4sHBBIIQHHI")
NODE = struct.Struct("<IIBBH3f4f")
FLAG_WORLD = 0x01
FLAG_ERGO = 0x02
MAX_NODES = 64

CHAINS = {"other": 0, "hand": 1, "thumb": 2, "index": 3, "middle": 4, "ring": 5, "pinky": 6}
JOINTS = {"none": 0, "metacarpal": 1, "proximal": 2, "intermediate": 3, "distal": 4, "tip": 5}
_C, _J = CHAINS, JOINTS


class FrameError(ValueError):
    """A frame that cannot be decoded; ``reason`` is the drop counter it goes to."""

    def __init__(self, reason: str, message: str) -> None:
        super().__init__(message)
        self.reason = reason


@dataclass(frozen=True)
class ManusFrame:
    side: Side
    glove_id: int
    sequence: int
    t_publish_ns: int
    world: bool
    node_ids: np.ndarray  # (n,) u32
    parent_ids: np.ndarray  # (n,) u32
    chains: np.ndarray  # (n,) u8
    joints: np.ndarray  # (n,) u8
    positions: np.ndarray  # (n, 3) m
    rotations: np.ndarray  # (n, 4) w, x, y, z
    ergonomics: np.ndarray  # (0,) or (20,) degrees


def encode_frame(
    side: Side,
    positions: np.ndarray,
    rotations: np.ndarray,
    chains: list[int] | np.ndarray,
    joints: list[int] | np.ndarray,
    *,
    node_ids: list[int] | np.ndarray | None = None,
    parent_ids: list[int] | np.ndarray | None = None,
    glove_id: int = 0,
    sequence: int = 0,
    t_publish_ns: int = 0,
    ergonomics: np.ndarray | None = None,
    world: bool = True,
    version: int = VERSION,
) -> bytes:
    """One v1 frame (what the C++ bridge writes; Python has it for the fake bridge in tests and for tools)."""
    pos = np.asarray(positions, dtype=np.float32).reshape(-1, 3)
    rot = np.asarray(rotations, dtype=np.float32).reshape(-1, 4)
    n = pos.shape[0]
    ids = np.arange(n) if node_ids is None else np.asarray(node_ids)
    parents = np.zeros(n, dtype=np.int64) if parent_ids is None else np.asarray(parent_ids)
    ergo = np.zeros(0, np.float32) if ergonomics is None else np.asarray(ergonomics, dtype=np.float32).reshape(-1)
    flags = (FLAG_WORLD if world else 0) | (FLAG_ERGO if ergo.size else 0)
    out = bytearray(HEADER.pack(MAGIC, version, 1 if side == "right" else 0, flags, glove_id, sequence & 0xFFFFFFFF,
                                t_publish_ns, n, ergo.size, 0))  # fmt: skip
    for i in range(n):
        out += NODE.pack(int(ids[i]), int(parents[i]), int(chains[i]), int(joints[i]), 0, *pos[i], *rot[i])
    out += ergo.astype("<f4").tobytes()
    return bytes(out)


def decode_frame(data: bytes) -> ManusFrame:
    """Decode one frame; :class:`FrameError` (with a drop reason) for anything that is not a valid v1 frame."""
    if len(data) < HEADER.size:
        raise FrameError("short", f"a frame needs at least {HEADER.size} bytes, got {len(data)}")
    magic, version, side, flags, glove_id, seq, t_ns, n, n_ergo, _ = HEADER.unpack_from(data)
    if magic != MAGIC:
        raise FrameError("magic", "not an orca Manus frame (bad magic)")
    if version != VERSION:
        raise FrameError("version", f"frame version {version}, this orca reads version {VERSION}: rebuild the bridge")
    if side not in (0, 1):
        raise FrameError("malformed", f"side must be 0 or 1, got {side}")
    if n > MAX_NODES or n_ergo not in (0, 20):
        raise FrameError("malformed", f"implausible counts: {n} nodes, {n_ergo} ergonomics values")
    want = HEADER.size + NODE.size * n + 4 * n_ergo
    if len(data) != want:
        raise FrameError("length", f"{n} nodes and {n_ergo} ergonomics values need {want} bytes, got {len(data)}")
    rec = np.frombuffer(data, dtype=np.dtype([("id", "<u4"), ("parent", "<u4"), ("chain", "u1"), ("joint", "u1"),
                                              ("pad", "<u2"), ("pos", "<f4", 3), ("rot", "<f4", 4)]),
                        count=n, offset=HEADER.size)  # fmt: skip
    ergo = np.frombuffer(data, dtype="<f4", count=n_ergo, offset=HEADER.size + NODE.size * n).astype(np.float64)
    pos = rec["pos"].astype(np.float64)
    rot = rec["rot"].astype(np.float64)
    if not (np.all(np.isfinite(pos)) and np.all(np.isfinite(rot)) and np.all(np.isfinite(ergo))):
        raise FrameError("nan", "the frame holds NaN or inf")
    return ManusFrame(
        side="right" if side == 1 else "left", glove_id=glove_id, sequence=seq, t_publish_ns=t_ns,
        world=bool(flags & FLAG_WORLD), node_ids=rec["id"].copy(), parent_ids=rec["parent"].copy(),
        chains=rec["chain"].copy(), joints=rec["joint"].copy(), positions=pos, rotations=rot, ergonomics=ergo,
    )  # fmt: skip


def landmarks_from_nodes(chains: np.ndarray, joints: np.ndarray, positions: np.ndarray) -> tuple[np.ndarray, int]:
    """(21, 3) MediaPipe landmarks from typed nodes, and the index of the wrist node.

    Wrist = the hand-chain node.  Thumb: metacarpal → CMC, proximal → MCP, distal (or intermediate, whichever the
    skeleton has) → IP, tip.  Other fingers: the metacarpal node is dropped; proximal → MCP, intermediate → PIP,
    distal → DIP, tip.
    """
    lookup: dict[tuple[int, int], int] = {}
    for i, (c, j) in enumerate(zip(chains.tolist(), joints.tolist(), strict=True)):
        lookup.setdefault((c, j), i)
    wrist = next((i for (c, _), i in lookup.items() if c == _C["hand"]), None)
    if wrist is None:
        raise FrameError("missing_nodes", "no hand (wrist) node in the skeleton")

    def need(chain: str, *names: str) -> int:
        for name in names:
            idx = lookup.get((_C[chain], _J[name]))
            if idx is not None:
                return idx
        raise FrameError("missing_nodes", f"no {chain} {'/'.join(names)} node in the skeleton")

    order = [wrist,
             need("thumb", "metacarpal"), need("thumb", "proximal"), need("thumb", "distal", "intermediate"),
             need("thumb", "tip")]  # fmt: skip
    for finger in ("index", "middle", "ring", "pinky"):
        order += [need(finger, "proximal"), need(finger, "intermediate"), need(finger, "distal"), need(finger, "tip")]
    return positions[order], wrist


# --- Bidex SDKClient CSV ----------------------------------------------------------------------------------------
#: Bidex's SDKClient sends, per glove, "<serial>,x,y,z,qx,qy,qz,qw × 25" (176 fields; 352 for two gloves).  The node
#: order is the SDK's raw-skeleton order, which differs by platform: these maps give MediaPipe 0..20 per layout.
BIDEX_LAYOUTS: dict[str, tuple[int, ...]] = {
    # wrist, thumb metacarpal…tip (1-4), then index, middle, ring, pinky with 5 nodes each (metacarpal first)
    "windows": (0, 1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14, 16, 17, 18, 19, 21, 22, 23, 24),
    # wrist, index 1-5, middle 6-10, pinky 11-15, ring 16-20, thumb 21-24 (Bidex's note on the Linux SDK)
    "linux": (0, 21, 22, 23, 24, 2, 3, 4, 5, 7, 8, 9, 10, 17, 18, 19, 20, 12, 13, 14, 15),
}
BIDEX_FIELDS = 1 + 25 * 7


def parse_bidex(text: str) -> list[tuple[str, np.ndarray]]:
    """[(glove serial, (25, 7) x, y, z, qx, qy, qz, qw)] from one Bidex message (one or two gloves)."""
    fields = [f.strip() for f in text.strip().split(",")]
    if len(fields) % BIDEX_FIELDS != 0 or not 1 <= len(fields) // BIDEX_FIELDS <= 2:
        raise FrameError("shape", f"a Bidex message has {BIDEX_FIELDS} or {2 * BIDEX_FIELDS} fields, got {len(fields)}")
    out = []
    for g in range(len(fields) // BIDEX_FIELDS):
        chunk = fields[g * BIDEX_FIELDS : (g + 1) * BIDEX_FIELDS]
        try:
            values = np.array([float(v) for v in chunk[1:]], dtype=np.float64).reshape(25, 7)
        except ValueError:
            raise FrameError("malformed", "a Bidex node value is not a number") from None
        if not np.all(np.isfinite(values)):
            raise FrameError("nan", "the message holds NaN or inf")
        out.append((chunk[0].lower(), values))
    return out
