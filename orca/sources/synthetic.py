"""Source ``synthetic``: a procedural human hand that needs no camera, headset or data file.

A small kinematic model of a human right hand (bone lengths and knuckle positions measured from real MediaPipe
world landmarks of an adult hand) plays a scripted, seeded programme: open/close, each finger alone, the thumb
pinching each fingertip (solved so the tips really meet), and a wrist that moves and turns.  It emits
:class:`~orca.core.types.HandFrame` values exactly like a camera source would, so retargeting, teleop sinks and
recorders can be exercised anywhere, CI included.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from functools import cache
from typing import Any, Literal

import numpy as np
from pydantic import Field

from orca.core.frames import to_wrist_frame
from orca.core.types import HandFrame, Pose
from orca.pipeline.component import ComponentConfig, Inputs, RunContext, Source
from orca.pipeline.registry import register

# Right hand at rest, wrist frame (m): knuckle (MCP) positions and the thumb's CMC, from real landmarks.
_CMC_THUMB = np.array([0.0181, 0.0292, 0.0080])
_MCP = {
    "index": np.array([0.0197, 0.1113, 0.0]),
    "middle": np.array([0.0, 0.1074, -0.0046]),
    "ring": np.array([-0.0203, 0.0960, -0.0019]),
    "pinky": np.array([-0.0374, 0.0746, 0.0]),
}
#: phalanx lengths (m), proximal → distal (medians over 621 frames of a real hand)
_BONES = {
    "thumb": (0.0337, 0.0356, 0.0295),
    "index": (0.0291, 0.0207, 0.0296),
    "middle": (0.0387, 0.0265, 0.0278),
    "ring": (0.0321, 0.0245, 0.0249),
    "pinky": (0.0222, 0.0227, 0.0199),
}
#: resting splay of each finger about the palm normal (rad, + towards the thumb)
_SPLAY = {"index": 0.08, "middle": 0.0, "ring": -0.10, "pinky": -0.22}
FINGERS4 = ("index", "middle", "ring", "pinky")
_THUMB_OPEN = np.array([1.05, 0.2, 0.1, 0.1])


def _rot(axis: np.ndarray, angle: float) -> np.ndarray:
    a = axis / np.linalg.norm(axis)
    x, y, z = a
    c, s, C = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return np.array(
        [
            [c + x * x * C, x * y * C - z * s, x * z * C + y * s],
            [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C],
        ]
    )


@dataclass
class HandPose:
    """Human joint angles (rad): per finger (abduction, mcp, pip, dip); thumb (azimuth, elevation, mcp, ip)."""

    fingers: dict[str, np.ndarray]
    thumb: np.ndarray

    @staticmethod
    def open() -> HandPose:
        return HandPose({f: np.zeros(4) for f in FINGERS4}, _THUMB_OPEN.copy())

    def lerp(self, other: HandPose, w: float) -> HandPose:
        return HandPose(
            {f: self.fingers[f] + (other.fingers[f] - self.fingers[f]) * w for f in FINGERS4},
            self.thumb + (other.thumb - self.thumb) * w,
        )


def _chain(base: np.ndarray, direction: np.ndarray, bend_axis: np.ndarray, angles: list[float], bones) -> list:
    pts, d, p = [], direction.copy(), base.copy()
    for ang, length in zip(angles, bones, strict=True):
        d = _rot(bend_axis, ang) @ d
        p = p + d * length
        pts.append(p)
    return pts


def landmarks(pose: HandPose) -> np.ndarray:
    """21 landmarks (m) of a right hand in its wrist frame for ``pose``."""
    z = np.array([0.0, 0.0, 1.0])
    out = np.zeros((21, 3))
    for k, f in enumerate(FINGERS4):
        abd, mcp, pip, dip = pose.fingers[f]
        base = _MCP[f]
        d0 = _rot(z, _SPLAY[f] + abd) @ np.array([0.0, 1.0, 0.0])
        axis = np.cross(d0, z)  # flexion turns the finger towards +z (palm side)
        pts = _chain(base, d0, axis, [mcp, pip, dip], _BONES[f])
        i = 5 + 4 * k
        out[i] = base
        out[i + 1 : i + 4] = pts
    az, el, mcp, ip = pose.thumb
    # Thumb: the first bone leaves the CMC at azimuth ``az`` in the palm plane (0 = +x, thumb side; pi/2 = +y,
    # along the fingers) and elevation ``el`` towards the palm side; the MCP and IP joints curl towards the palm.
    d0 = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    bend = np.cross(d0, z)
    pts = _chain(_CMC_THUMB, d0, bend, [0.0, mcp, ip], _BONES["thumb"])
    out[1] = _CMC_THUMB
    out[2:5] = pts
    return out


def _solve_pinch(finger: str, nominal: np.ndarray) -> HandPose:
    """A pose where the thumb tip touches ``finger``'s tip: thumb and finger flexion solved together, the finger
    kept close to ``nominal`` (abduction, mcp, pip, dip)."""
    from scipy.optimize import least_squares

    pose = HandPose.open()
    tip = 8 + 4 * FINGERS4.index(finger)

    def unpack(x: np.ndarray) -> None:
        pose.thumb = x[:4]
        pose.fingers[finger] = np.array([nominal[0], x[4], x[5], 0.7 * x[5]])

    def residual(x: np.ndarray) -> np.ndarray:
        unpack(x)
        lm = landmarks(pose)
        return np.concatenate([lm[4] - lm[tip], 3e-3 * (x[4:] - nominal[1:3]), 1e-3 * x[2:4]])

    lo = [0.3, -0.2, -0.2, -0.2, 0.0, 0.0]
    hi = [2.6, 1.5, 1.4, 1.4, 1.6, 1.7]
    sol = least_squares(residual, x0=np.array([1.5, 0.5, 0.3, 0.2, *nominal[1:3]]), bounds=(lo, hi))
    unpack(sol.x)
    return pose


@cache
def _programme() -> list[tuple[str, HandPose]]:
    """Keyframes of one pass: (label, pose)."""
    open_ = HandPose.open()
    fist = HandPose({f: np.array([0.0, 1.45, 1.6, 1.1]) for f in FINGERS4}, np.array([1.6, 0.9, 0.5, 0.5]))
    frames: list[tuple[str, HandPose]] = [("open", open_), ("fist", fist), ("open", open_)]
    for f in FINGERS4:
        solo = HandPose.open()
        solo.fingers[f] = np.array([0.0, 1.3, 1.4, 0.9])
        frames += [(f"{f}_flex", solo), ("open", open_)]
    for f, bend in zip(FINGERS4, (0.7, 0.8, 0.9, 1.0), strict=True):
        frames += [(f"pinch_{f}", _solve_pinch(f, np.array([0.0, bend, 0.8, 0.55]))), ("open", open_)]
    frames += [("spread", HandPose({f: np.array([s * 2.0, 0.0, 0.0, 0.0]) for f, s in _SPLAY.items()},
                                   np.array([0.6, 0.0, 0.0, 0.0]))), ("open", open_)]  # fmt: skip
    return frames


class SyntheticConfig(ComponentConfig):
    rate_hz: float | None = Field(30.0, gt=0, description="frame rate (Hz), like a camera")
    handedness: Literal["right", "left"] = "right"
    seed: int = 0
    segment_s: float = Field(0.8, gt=0, description="time between keyframes (s)")
    hold_fraction: float = Field(0.35, ge=0, lt=1, description="share of each segment held still at the keyframe")
    noise_m: float = Field(0.0005, ge=0, description="landmark jitter (m, std), seeded")
    wrist_motion: bool = Field(True, description="move and turn the wrist (gives a wrist_pose)")
    wrist_amplitude_m: float = Field(0.05, ge=0, description="wrist translation swing (m), with wrist_motion")
    wrist_amplitude_rad: float = Field(0.35, ge=0, description="wrist rotation swing (rad), with wrist_motion")
    forearm: bool = Field(True, description="report the forearm direction (the wrist flexes against it)")
    wrist_flex_amplitude_rad: float = Field(0.4, ge=0, le=1.2, description="wrist flexion/extension swing (rad)")
    scale: float = Field(1.0, gt=0.3, lt=3.0, description="hand size relative to the measured adult hand")
    cycles: int | None = Field(None, ge=1, description="stop after this many passes; None = forever")


@register("source", "synthetic")
class SyntheticSource(Source):
    """A procedural human hand: open/close, single fingers, thumb pinches, wrist motion; seeded."""

    Config = SyntheticConfig
    config: SyntheticConfig
    outputs = {"hand": HandFrame}

    def __init__(self, config: SyntheticConfig, context: RunContext) -> None:
        super().__init__(config, context)
        self._rng = np.random.default_rng(config.seed)
        self._t0: float | None = None
        self._done = False
        self.frames = 0

    def start(self) -> None:
        self._keys = _programme()
        self._t0 = None

    @property
    def labels(self) -> list[str]:
        return [k for k, _ in _programme()]

    def pose_at(self, elapsed: float) -> tuple[HandPose, str, bool]:
        keys = _programme()
        seg = self.config.segment_s
        k = int(elapsed // seg)
        n = len(keys)
        if self.config.cycles is not None and k >= n * self.config.cycles:
            return keys[-1][1], keys[-1][0], True
        a, b = keys[k % n], keys[(k + 1) % n]
        s = (elapsed - k * seg) / seg
        h = self.config.hold_fraction
        w = 0.0 if s <= h else 0.5 - 0.5 * math.cos(math.pi * (s - h) / (1 - h))
        return a[1].lerp(b[1], w), (a[0] if w < 0.5 else b[0]), False

    def frame_at(self, elapsed: float, t: float) -> HandFrame:
        pose, label, self._done = self.pose_at(elapsed)
        lm = landmarks(pose) * self.config.scale
        if self.config.noise_m > 0:
            lm = lm + self._rng.normal(0.0, self.config.noise_m, lm.shape)
        local, _ = to_wrist_frame(lm, "right")  # noise moves the knuckles: re-express in the exact wrist frame
        if self.config.handedness == "left":
            local = local * np.array([-1.0, 1.0, 1.0])
        wrist = self._wrist_pose(elapsed) if self.config.wrist_motion else None
        return HandFrame(
            landmarks=local, handedness=self.config.handedness, source_time=t, receive_time=t, wrist_pose=wrist,
            source=f"synthetic:{label}", forearm=self.forearm_at(elapsed) if self.config.forearm else None,
        )  # fmt: skip

    def wrist_flexion_at(self, elapsed: float) -> float:
        """The human wrist's flexion (rad, + towards the palm) at ``elapsed``: a slow swing."""
        return self.config.wrist_flex_amplitude_rad * math.sin(2 * math.pi * elapsed / 5.0)

    def forearm_at(self, elapsed: float) -> np.ndarray:
        """Elbow → wrist direction in the wrist frame: +y when straight; flexing the hand by φ towards the palm
        (+z) turns the forearm, seen from the hand, by −φ about x."""
        return _rot(np.array([1.0, 0.0, 0.0]), -self.wrist_flexion_at(elapsed)) @ np.array([0.0, 1.0, 0.0])

    def _wrist_pose(self, elapsed: float) -> Pose:
        """Wrist in the operator's world frame (x right, y up, z back): a slow Lissajous in front of the chest."""
        a, r = self.config.wrist_amplitude_m, self.config.wrist_amplitude_rad
        w = 2 * math.pi / 6.0
        pos = np.array(
            [
                a * math.sin(w * elapsed),
                1.1 + 0.6 * a * math.sin(2 * w * elapsed),
                -0.35 + 0.5 * a * math.cos(w * elapsed),
            ]
        )
        # Palm down, fingers forward: frame x (thumb side) = world -x, y (fingers) = world -z, z (palm) = world -y.
        base = np.array([[-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]])
        rx = _rot(np.array([1.0, 0.0, 0.0]), r * math.sin(w * elapsed))
        ry = _rot(np.array([0.0, 1.0, 0.0]), 0.5 * r * math.sin(1.5 * w * elapsed))
        rot = rx @ ry @ base
        from scipy.spatial.transform import Rotation

        x, y, z, qw = Rotation.from_matrix(rot).as_quat()
        return Pose(position=pos, quaternion=np.array([qw, x, y, z]), frame="operator")

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        if self._t0 is None:
            self._t0 = t
        self.frames += 1
        return {"hand": self.frame_at(t - self._t0, t)}

    def finished(self) -> bool:
        return self._done

    def stats(self) -> dict[str, float]:
        return {"frames": float(self.frames)}
