"""Landmark normalisation: the canonical wrist frame, bad-frame rejection and online bone-length calibration.

Every human hand is first put in the wrist frame of :mod:`orca.core.frames` (wrist at the origin, +y towards the
middle knuckle, +z out of the palm), which makes the retargeter invariant to where the camera or headset was.
Re-normalising a :class:`~orca.core.types.HandFrame` that is already in that frame is a no-op (the frame is a
function of the landmarks alone), so raw ``(21, 3)`` arrays in any frame and HandFrames go the same way, and the
degenerate-palm check runs for both.

Scale: people's hands differ from the Orcahand (and from each other) by ±15 %.  Rather than one global factor,
the retargeter rescales each human bone to the robot's bone (per-segment scaling), so it needs the human bone
lengths.  Bone lengths do not depend on the pose, which is why calibration can run online on whatever the user
does during the first frames: :class:`BoneCalibrator` keeps the median over ``frames`` good frames.

Frame of the real data in the tests (``tests/data/human_hand_right_landmarks.npz``, MIT), measured over its 621 frames:
z = wrist → middle MCP exactly, x = the normal of the (wrist, index MCP, middle MCP) plane, out of the palm,
y = z × x (thumb side).  Our wrist frame takes its normal from the (wrist, index MCP, pinky MCP) plane, so
``to_wrist_frame`` turns that data about its z axis by 17° (median; 13-22° p5-p95) and relabels the axes
(ours x, y, z ≈ theirs y, z, x); the tests and benchmarks feed the arrays raw and let it do so.
"""

from __future__ import annotations

import numpy as np

from orca.core.frames import DegeneratePalmError, wrist_frame_rotation
from orca.core.types import LANDMARK_NAMES

__all__ = ["HUMAN_BONES", "BadFrameError", "BoneCalibrator", "bone_lengths", "normalise_landmarks", "palm_side_score"]


class BadFrameError(ValueError):
    """A landmark frame the retargeter cannot use (NaN, wrong shape, degenerate palm)."""


#: (parent, child) landmark pairs of the human skeleton whose lengths the calibration estimates.
HUMAN_BONES: tuple[tuple[int, int], ...] = (
    (1, 2), (2, 3), (3, 4),  # thumb CMC-MCP, MCP-IP, IP-TIP
    (5, 6), (6, 7), (7, 8),  # index MCP-PIP, PIP-DIP, DIP-TIP
    (9, 10), (10, 11), (11, 12),
    (13, 14), (14, 15), (15, 16),
    (17, 18), (18, 19), (19, 20),
    (0, 9),  # the palm: wrist to middle MCP (the global scale's hand length starts with it)
)  # fmt: skip
_MIN_PALM_AREA = 1e-5  # m², orca.core.frames' default
#: shortest and longest plausible human bone (m): a frame with a bone outside is not used to calibrate
BONE_MIN_M, BONE_MAX_M = 0.005, 0.12
#: the finger and thumb joints past the knuckles, whose mean height above the palm tells a hand's side
_FLEXING = np.array([2, 3, 4, 6, 7, 8, 10, 11, 12, 14, 15, 16, 18, 19, 20])
_BONE_A = np.array([a for a, _ in HUMAN_BONES])
_BONE_B = np.array([b for _, b in HUMAN_BONES])


def normalise_landmarks(points: np.ndarray, handedness: str = "right") -> tuple[np.ndarray, np.ndarray]:
    """``points`` (21, 3) in any frame → (landmarks in the wrist frame, R) with ``points = wrist + local @ R.T``.

    The frame of :func:`orca.core.frames.wrist_frame_rotation` (scalar arithmetic on the palm points: this runs
    once per frame in the teleop loop, where numpy's per-call overhead on 3-vectors would cost several times the
    work), with the checks a frame from outside needs first.  Raises :class:`BadFrameError` naming
    what is wrong (shape, NaN/inf, degenerate palm).
    """
    p = np.asarray(points, dtype=np.float64)
    if p.shape != (21, 3):
        raise BadFrameError(f"landmarks must be a (21, 3) array in metres, got shape {p.shape}")
    if not np.isfinite(p).all():
        rows = sorted({int(i) for i in np.argwhere(~np.isfinite(p))[:, 0]})
        raise BadFrameError(f"landmarks hold NaN or inf at {', '.join(LANDMARK_NAMES[i] for i in rows)}")
    try:  # the scalar-arithmetic frame of orca.core.frames (one implementation), its errors in this module's type
        r = wrist_frame_rotation(p, handedness, min_area_m2=_MIN_PALM_AREA)
    except DegeneratePalmError as e:
        raise BadFrameError(str(e)) from None
    return (p - p[0]) @ r, r


_BONE_DIFF = np.zeros((len(HUMAN_BONES), 21))
_BONE_DIFF[np.arange(len(HUMAN_BONES)), _BONE_B] = 1.0
_BONE_DIFF[np.arange(len(HUMAN_BONES)), _BONE_A] = -1.0


def bone_name(k: int) -> str:
    a, b = HUMAN_BONES[k]
    return f"{LANDMARK_NAMES[a]}-{LANDMARK_NAMES[b]}"


def palm_side_score(local: np.ndarray) -> float:
    """Mean height (m) of the finger joints over the palm, +z out of it, in the wrist frame of the side given.

    Fingers bend towards the palm: over the 621 real right-hand frames this is 2-33 mm (median 21), and the
    Orcahand posed anywhere in its range of motion gives at least -1.7 mm.  The other hand's landmarks put
    through the same side's frame flip it exactly (-33 to -2 mm), so a clearly negative median means the wrong
    hand (or a mirrored camera).
    """
    return float(local[_FLEXING, 2].mean())


def bone_lengths(local: np.ndarray) -> np.ndarray:
    """Lengths (m) of :data:`HUMAN_BONES` for landmarks ``(..., 21, 3)``."""
    d = _BONE_DIFF @ local
    return np.sqrt(np.einsum("...ij,...ij->...i", d, d))


class BoneCalibrator:
    """Median human bone lengths over the first ``frames`` good frames (0 = use ``default`` at once), then
    optionally refined: every ``refine_every`` good frames the median over the last ``refine_window`` replaces
    them (0 = keep the first estimate).

    Why a median: a tracker's worst frames (a finger occluded and guessed) produce bones 30 % off; the median of
    even 10 frames ignores them.  Why refine: MediaPipe's world landmarks drift in scale (over the 621 real frames
    the wrist → middle-tip length spans 178-200 mm, p5-p95, and its first-second median is 3 % below the overall
    one), so a longer window estimates the operator's hand better than the first half second can.  Frames whose
    bones are implausible (any bone < 5 mm or > 120 mm) do not count.  :attr:`version` increases whenever
    :attr:`lengths` change.
    """

    def __init__(
        self,
        frames: int = 15,
        default: np.ndarray | None = None,
        refine_window: int = 0,
        refine_every: int = 30,
    ) -> None:
        if frames < 0 or refine_window < 0 or refine_every < 1:
            raise ValueError("calibration frames and refine_window must be ≥ 0, refine_every ≥ 1")
        self.frames = int(frames)
        self.refine_window = int(refine_window)
        self.refine_every = int(refine_every)
        self._default = None if default is None else np.asarray(default, dtype=np.float64)
        self.version = 0
        self.reset()

    def reset(self) -> None:
        """Forget what was measured: the next ``frames`` good frames calibrate again."""
        from collections import deque

        self._samples: deque[np.ndarray] = deque(maxlen=max(self.refine_window, self.frames, 1))
        self._since = 0
        self.refused = 0  # frames whose bones were implausible, since the last reset
        self.last_refusal: str | None = None  # why the latest of them was (the bone, its length, the range)
        self.lengths: np.ndarray | None = None
        if self.frames == 0:
            if self._default is None:
                raise ValueError("calibration frames = 0 needs default bone lengths")
            self.lengths = self._default.copy()
        self.version += 1

    @property
    def ready(self) -> bool:
        return self.lengths is not None

    @property
    def progress(self) -> tuple[int, int]:
        """(frames collected, frames needed)."""
        return (self.frames if self.ready else len(self._samples)), self.frames

    def add(self, local: np.ndarray) -> bool:
        """Add one normalised frame; returns whether calibration is complete."""
        if self.frames == 0 or (self.ready and self.refine_window == 0):
            return True
        b = bone_lengths(local)
        bad = ~((b > BONE_MIN_M) & (b < BONE_MAX_M))
        if bad.any():
            k = int(np.argmax(np.abs(b - np.clip(b, BONE_MIN_M, BONE_MAX_M))))
            self.refused += 1
            self.last_refusal = (
                f"bone {bone_name(k)} = {b[k] * 1e3:.0f} mm is outside the {BONE_MIN_M * 1e3:.0f}-"
                f"{BONE_MAX_M * 1e3:.0f} mm of a human hand"
            )
            return self.ready
        self._samples.append(b)
        self._since += 1
        if (not self.ready and len(self._samples) >= self.frames) or (self.ready and self._since >= self.refine_every):
            self.lengths = np.median(np.array(self._samples), axis=0)
            self._since = 0
            self.version += 1
        return self.ready
