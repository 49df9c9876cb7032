"""A synthetic operator hand in every device's wire format: for tests, benchmarks and rehearsing without hardware.

One kinematic hand (palm, five fingers that curl, a wrist that moves on a Lissajous path and turns) is written out
as WebXR telemetry, Hand Tracking Streamer CSV, Manus raw-skeleton nodes or a plain (21, 3) array, so every
source is fed the same motion and the conformance tests can compare what comes out.  The hand is right-handed by
construction (fingers curl towards the palm normal); the left hand is its mirror image.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass

import numpy as np

from orca.teleop.landmarks import WEBXR_TO_MEDIAPIPE, quat_from_matrix

# Knuckle positions and phalanx lengths of a right hand in its wrist frame (x thumb side, y fingers, z palm normal).
_MCP = {"index": (0.022, 0.090, 0.0), "middle": (0.0, 0.095, 0.0), "ring": (-0.020, 0.088, 0.0),
        "pinky": (-0.038, 0.080, 0.0)}  # fmt: skip
_PHALANX = {"index": (0.040, 0.025, 0.020), "middle": (0.045, 0.028, 0.022), "ring": (0.042, 0.027, 0.021),
            "pinky": (0.032, 0.020, 0.018)}  # fmt: skip
_FLEX = (1.2, 1.4, 0.9)  # MCP, PIP, DIP flexion (rad) at full curl


def hand_local_25(curl: float = 0.3, spread: float = 0.0) -> np.ndarray:
    """(25, 3) WebXR-ordered joints of a right hand in its wrist frame, fingers curled by ``curl`` ∈ [0, 1]."""
    c = float(np.clip(curl, 0.0, 1.0))
    out = np.zeros((25, 3))
    # thumb: metacarpal (CMC), proximal (MCP), distal (IP), tip; curls across the palm towards +z and −x
    base = np.array([0.022, 0.028, 0.006])
    d = np.array([0.55, 0.8, 0.2 + 0.5 * c])
    d /= np.linalg.norm(d)
    out[1] = base
    lengths = (0.040, 0.032, 0.028)
    p = base
    for k, length in enumerate(lengths):
        bend = c * 0.6 * (k + 1)
        dk = np.array(
            [d[0] * math.cos(bend) - 0.6 * math.sin(bend), d[1] * math.cos(bend), d[2] + 0.5 * math.sin(bend)]
        )
        dk /= np.linalg.norm(dk)
        p = p + length * dk
        out[2 + k] = p
    for f_i, finger in enumerate(("index", "middle", "ring", "pinky")):
        start = 5 + 5 * f_i
        mcp = np.array(_MCP[finger]) + np.array([spread * (1.5 - f_i) * 0.004, 0.0, 0.0])
        out[start] = 0.35 * mcp  # the metacarpal joint sits near the wrist
        out[start + 1] = mcp
        angle, p = 0.0, mcp
        for k, length in enumerate(_PHALANX[finger]):
            angle += c * _FLEX[k]
            p = p + length * np.array([0.0, math.cos(angle), math.sin(angle)])
            out[start + 2 + k] = p
    return out


def mediapipe_local(curl: float = 0.3) -> np.ndarray:
    """(21, 3) MediaPipe-ordered landmarks of the synthetic right hand in its wrist frame."""
    return hand_local_25(curl)[list(WEBXR_TO_MEDIAPIPE)]


def _rot(axis: str, angle: float) -> np.ndarray:
    c, s = math.cos(angle), math.sin(angle)
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    r = np.eye(3)
    r[i, i], r[i, j], r[j, i], r[j, j] = c, -s, s, c
    return r


#: hand axes → WebXR axes for a right hand held in front, palm down, fingers forward (thumb points left)
PALM_DOWN = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]]).T
#: the WebXR wrist joint's own axes in hand axes: −z along the fingers, +y out of the back of the hand
_JOINT_AXES = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]]).T


@dataclass
class OperatorHand:
    """The synthetic operator: where the hand is at time ``t`` (s), in WebXR ``local`` space (m)."""

    side: str = "right"
    period_s: float = 2.0

    def state(self, t: float) -> tuple[np.ndarray, np.ndarray, float]:
        """(wrist position (3,), hand-axes→world rotation (3, 3), curl) at ``t``."""
        w = 2 * math.pi / self.period_s
        pos = np.array([0.2 * (1 if self.side == "right" else -1) + 0.05 * math.sin(w * t),
                        1.1 + 0.04 * math.sin(2 * w * t), -0.35 + 0.03 * math.cos(w * t)])  # fmt: skip
        rot = PALM_DOWN @ _rot("y", 0.5 * math.sin(w * t)) @ _rot("x", 0.3 * math.sin(0.5 * w * t))
        curl = 0.5 + 0.45 * math.sin(w * t)
        return pos, rot, curl

    def world_25(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """(25, 3) world joints and the 4×4 wrist joint matrix at ``t``."""
        pos, rot, curl = self.state(t)
        local = hand_local_25(curl)
        if self.side == "left":
            local = local * np.array([-1.0, 1.0, 1.0])  # the mirror image of the right hand
        joints = pos + local @ rot.T
        m = np.eye(4)
        m[:3, :3] = rot @ _JOINT_AXES
        m[:3, 3] = pos
        return joints, m

    def wrist_quaternion(self, t: float) -> np.ndarray:
        return quat_from_matrix(self.world_25(t)[1][:3, :3])


def webxr_message(
    t: float,
    *,
    sides: tuple[str, ...] = ("right",),
    seq: int = 0,
    session_epoch: int = 1,
    client_wall_ms: float | None = None,
    period_s: float = 2.0,
) -> str:
    """One telemetry message (protocol v1) as the page sends it."""
    import time

    hands = {}
    for side in sides:
        joints, m = OperatorHand(side, period_s).world_25(t)
        hands[side] = {"wrist": [round(float(v), 6) for v in m.flatten(order="F")],
                       "joints": [[round(float(v), 6) for v in j] for j in joints]}  # fmt: skip
    head = np.eye(4)
    head[:3, 3] = (0.0, 1.6, 0.0)
    return json.dumps({
        "type": "telemetry", "v": 1, "seq": seq, "session_epoch": session_epoch, "timestamp_ms": t * 1000.0,
        "client_wall_ms": time.time() * 1000.0 if client_wall_ms is None else client_wall_ms,
        "head": head.flatten(order="F").tolist(), "hands": hands,
    })  # fmt: skip


def hts_lines(t: float, side: str = "right", period_s: float = 2.0) -> str:
    """The Hand Tracking Streamer's two CSV lines for one frame, as the app writes them: the wrist root pose in
    Unity's world axes (left-handed, z forward) and the landmarks relative to the wrist, in the wrist's own axes."""
    joints, m = OperatorHand(side, period_s).world_25(t)
    flip = np.array([1.0, 1.0, -1.0])
    wrist_u = m[:3, 3] * flip
    w, x, y, z = quat_from_matrix(m[:3, :3])
    q_u = (-x, -y, z, w)  # OpenXR (w, x, y, z) → Unity (x, y, z, w) under the z mirror
    local = (joints[list(WEBXR_TO_MEDIAPIPE)] - joints[0]) @ m[:3, :3]  # in the wrist joint's axes (OpenXR)
    rel = local * flip
    label = "Right" if side == "right" else "Left"
    head = f"{label} wrist:, " + ", ".join(f"{v:.4f}" for v in wrist_u) + ", " + ", ".join(f"{v:.3f}" for v in q_u)
    lms = f"{label} landmarks:, " + ", ".join(f"{v:.4f}" for v in rel.reshape(-1))
    return head + "\n" + lms


#: Manus raw-skeleton nodes of one glove: (chain, joint) per node in a fixed physical meaning; the WebXR joint
#: each one sits at.  Node ids are opaque in the SDK, so the fake bridge shuffles them.
MANUS_NODES: tuple[tuple[str, str, int], ...] = (
    ("hand", "none", 0),
    ("thumb", "metacarpal", 1), ("thumb", "proximal", 2), ("thumb", "distal", 3), ("thumb", "tip", 4),
    *[(f, j, 5 + 5 * i + k) for i, f in enumerate(("index", "middle", "ring", "pinky"))
      for k, j in enumerate(("metacarpal", "proximal", "intermediate", "distal", "tip"))],
)  # fmt: skip


def manus_frame(t: float, *, side: str = "right", glove_id: int = 7, sequence: int = 0, seed: int = 0,
                t_publish_ns: int | None = None, period_s: float = 2.0) -> bytes:  # fmt: skip
    """One orca Manus v1 frame of the synthetic hand, with node ids and node order shuffled (ids are opaque)."""
    import time

    from orca.teleop.manus import CHAINS, JOINTS, encode_frame

    joints, m = OperatorHand(side, period_s).world_25(t)
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(MANUS_NODES))
    ids = rng.choice(10_000, size=len(MANUS_NODES), replace=False)
    nodes = [MANUS_NODES[i] for i in order]
    rot = np.tile(quat_from_matrix(m[:3, :3]), (len(nodes), 1))
    return encode_frame(
        side,  # type: ignore[arg-type]
        joints[[n[2] for n in nodes]], rot, [CHAINS[n[0]] for n in nodes], [JOINTS[n[1]] for n in nodes],
        node_ids=ids, glove_id=glove_id, sequence=sequence,
        t_publish_ns=time.time_ns() if t_publish_ns is None else t_publish_ns, ergonomics=np.zeros(20),
    )  # fmt: skip


def bidex_message(t: float, *, serial: str = "6bb82ce1", side: str = "right", layout: str = "windows",
                  period_s: float = 2.0) -> str:  # fmt: skip
    """One Bidex SDKClient CSV message of the synthetic hand in the given node layout."""
    from orca.teleop.manus import BIDEX_LAYOUTS

    joints, m = OperatorHand(side, period_s).world_25(t)
    w, x, y, z = quat_from_matrix(m[:3, :3])
    # place WebXR joints into the layout's 25 slots: slot BIDEX_LAYOUTS[layout][k] holds MediaPipe landmark k;
    # the four finger metacarpals fill the remaining slots in finger order
    mp = joints[list(WEBXR_TO_MEDIAPIPE)]
    slots = np.zeros((25, 3))
    layout_idx = BIDEX_LAYOUTS[layout]
    for k, slot in enumerate(layout_idx):
        slots[slot] = mp[k]
    free = [i for i in range(25) if i not in layout_idx]
    for slot, j in zip(free, (5, 10, 15, 20), strict=True):
        slots[slot] = joints[j]
    rows = [f"{v:.5f}" for row in slots for v in (*row, x, y, z, w)]
    return ",".join([serial, *rows])
