"""The Hand Tracking Streamer (HTS) Quest app's CSV lines → HandFrames.

HTS sends, per tracked hand and frame, UTF-8 lines such as::

    Right wrist:, x, y, z, qx, qy, qz, qw
    Right landmarks:, x0, y0, z0, …, x20, y20, z20

(UDP: both lines in one datagram; TCP: newline-framed).  Newer versions may add ``| f = <frame> | t = <ns>``
before the colon and ``Head pose:`` lines.  Positions are metres in Unity's left-handed axes (x right, y up,
z forward); the landmarks are wrist-relative, already in MediaPipe order.  The parser mirrors z to get OpenXR's
right-handed axes before the wrist-frame conversion, so the palm normal points the right way.
"""

from __future__ import annotations

import re

import numpy as np

from orca.core.types import HandFrame, Pose
from orca.teleop._runtime import Counters
from orca.teleop.landmarks import hand_frame, unity_to_openxr_points, unity_to_openxr_quat
from orca.teleop.webxr import ClockMap

_LABEL = re.compile(
    r"^\s*(?P<side>right|left)\s+(?P<kind>wrist|landmarks)\s*"
    r"(?:\|\s*f\s*=\s*(?P<f>\d+)\s*)?(?:\|\s*t\s*=\s*(?P<t>\d+)\s*)?:\s*$",
    re.IGNORECASE,
)
_HEAD = re.compile(r"^\s*head\s+pose\s*(?:\|[^:]*)?:\s*$", re.IGNORECASE)


class HTSParser:
    """Feeds lines, returns HandFrames.  One parser per stream (it pairs each side's wrist line with its landmarks)."""

    def __init__(self, counters: Counters, *, source: str = "quest_hts", max_line_bytes: int = 4096) -> None:
        self.counters = counters
        self.source = source
        self.max_line_bytes = max_line_bytes
        self._wrist: dict[str, Pose | None] = {"right": None, "left": None}
        self.clock = ClockMap()

    def feed_line(self, line: str | bytes, host_wall_s: float, receive_time: float) -> HandFrame | None:
        if len(line) > self.max_line_bytes:
            self.counters.drop("oversize")
            return None
        if isinstance(line, bytes):
            try:
                line = line.decode("utf-8")
            except UnicodeDecodeError:
                self.counters.drop("malformed")
                return None
        line = line.strip()
        if not line:
            return None
        label, sep, rest = line.partition(":,")
        if not sep:
            label, sep, rest = line.partition(":")
        m = _LABEL.match(label + ":") if sep else None
        if m is None:
            if sep and _HEAD.match(label + ":"):
                self.counters.add("head_poses")
                return None
            self.counters.drop("malformed")
            return None
        try:
            values = np.array([float(v) for v in rest.split(",") if v.strip() != ""], dtype=np.float64)
        except ValueError:
            self.counters.drop("malformed")
            return None
        if not np.all(np.isfinite(values)):
            self.counters.drop("nan")
            return None
        side = m["side"].lower()
        if m["kind"].lower() == "wrist":
            if values.shape != (7,):
                self.counters.drop("shape")
                return None
            try:
                self._wrist[side] = Pose(
                    position=unity_to_openxr_points(values[:3]),
                    quaternion=unity_to_openxr_quat(values[3:]),
                    frame="operator",
                )
            except ValueError:
                self.counters.drop("bad_pose")
                self._wrist[side] = None
            return None
        if values.shape != (63,):
            self.counters.drop("shape")
            return None
        source_time = host_wall_s
        if m["t"] is not None:
            source_time, _ = self.clock.update(int(m["t"]) * 1e-9, host_wall_s)
        # the wrist root pose belongs to the landmarks that follow it; they are relative to it (its axes, its origin)
        wrist, self._wrist[side] = self._wrist[side], None
        try:
            frame = hand_frame(
                unity_to_openxr_points(values.reshape(21, 3)), side,  # type: ignore[arg-type]
                source=self.source, source_time=source_time, receive_time=receive_time,
                world=wrist if wrist is not None else False,
            )  # fmt: skip
        except ValueError:
            self.counters.drop("degenerate")
            return None
        self.counters.add("frames")
        return frame
