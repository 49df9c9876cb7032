"""Joint-encoder facts and the counts -> radians conversion, in the canonical joint order (no I/O here).

Each joint carries a 14-bit absolute magnetic encoder (16384 counts a turn).  The board streams 17 slots in its own
order (:data:`ENCODER_SLOT`); the sign of each encoder depends on how it is mounted, and the left hand, a mirror
image, flips the abduction-type axes (:func:`polarity`, measured on hardware by the orca_core team).

An encoder is absolute over one turn but not over the joint: its zero is wherever the magnet was glued.  So every
joint is *anchored* once: its count is sampled with the joint at a known angle (the flexion stop, ROM upper), and::

    q = polarity * wrap(count - anchor_count) * 2*pi/16384 + anchor_angle
"""

from __future__ import annotations

import math

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.hardware.sensing.protocol import ENCODER_COUNTS_PER_REV

#: encoder slot (position in the AA A9 frame) of each joint
ENCODER_SLOT: dict[str, int] = {
    "thumb_dip": 0, "thumb_mcp": 1, "thumb_abd": 2, "thumb_cmc": 3,
    "index_pip": 4, "index_mcp": 5, "index_abd": 6,
    "middle_pip": 7, "middle_mcp": 8, "middle_abd": 9,
    "ring_pip": 10, "ring_mcp": 11, "ring_abd": 12,
    "pinky_pip": 13, "pinky_mcp": 14, "pinky_abd": 15,
    "wrist": 16,
}  # fmt: skip
#: slot index per canonical joint: ``frame.counts[SLOTS]`` is in JOINT_NAMES order
SLOTS: np.ndarray = np.array([ENCODER_SLOT[j] for j in JOINT_NAMES], dtype=np.intp)

_RIGHT: dict[str, int] = {
    "thumb_cmc": -1, "thumb_abd": -1, "thumb_mcp": 1, "thumb_dip": -1,
    "index_abd": 1, "index_mcp": 1, "index_pip": -1,
    "middle_abd": 1, "middle_mcp": 1, "middle_pip": -1,
    "ring_abd": 1, "ring_mcp": 1, "ring_pip": -1,
    "pinky_abd": 1, "pinky_mcp": 1, "pinky_pip": -1,
    "wrist": -1,
}  # fmt: skip
_MIRRORED = {"thumb_cmc", "thumb_abd", "index_abd", "middle_abd", "ring_abd", "pinky_abd"}

RAD_PER_COUNT = 2 * math.pi / ENCODER_COUNTS_PER_REV


def polarity(side: str) -> np.ndarray:
    """+1 where counts rise as the joint flexes (towards ROM upper), per joint in JOINT_NAMES order."""
    if side not in ("right", "left"):
        raise ValueError(f"no encoder polarity for hand side {side!r}: use right or left")
    return np.array([(-_RIGHT[j] if side == "left" and j in _MIRRORED else _RIGHT[j]) for j in JOINT_NAMES],
                    dtype=np.float64)  # fmt: skip


def wrap_counts(delta: np.ndarray) -> np.ndarray:
    """Count differences folded into (-half a turn, +half a turn]."""
    half = ENCODER_COUNTS_PER_REV // 2
    d = (np.asarray(delta, dtype=np.int64) + half) % ENCODER_COUNTS_PER_REV - half
    return np.where(d == -half, half, d)


def counts_to_rad(counts: np.ndarray, anchor_counts: np.ndarray, pol: np.ndarray, anchor_rad: np.ndarray) -> np.ndarray:
    """Joint angles (rad) from counts (both in JOINT_NAMES order)."""
    return pol * wrap_counts(np.asarray(counts) - np.asarray(anchor_counts)) * RAD_PER_COUNT + anchor_rad


def rad_to_counts(q: np.ndarray, anchor_counts: np.ndarray, pol: np.ndarray, anchor_rad: np.ndarray) -> np.ndarray:
    """The inverse (what an encoder reads at ``q``), used by the emulator and for re-anchoring."""
    delta = np.rint(pol * (np.asarray(q) - anchor_rad) / RAD_PER_COUNT).astype(np.int64)
    return (np.asarray(anchor_counts, dtype=np.int64) + delta) % ENCODER_COUNTS_PER_REV


def mean_counts(samples: np.ndarray) -> np.ndarray:
    """Per-joint circular mean of count samples ``(n, 17)`` (a joint near the wrap point must not average to
    half a turn away)."""
    a = np.asarray(samples, dtype=np.float64) * (2 * math.pi / ENCODER_COUNTS_PER_REV)
    mean = np.arctan2(np.sin(a).mean(axis=0), np.cos(a).mean(axis=0))
    return np.rint(mean / (2 * math.pi) * ENCODER_COUNTS_PER_REV).astype(np.int64) % ENCODER_COUNTS_PER_REV
