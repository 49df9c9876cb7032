"""The WebXR telemetry protocol (version 1) and its decoder: one JSON text message per XR frame → HandFrames.

Messages the page sends (``orca/teleop/web/app.js``)::

    {"type": "hello", "v": 1, "user_agent": "...", "secure": true, "xr": true}
    {"type": "telemetry", "v": 1, "seq": 41, "session_epoch": 2841, "timestamp_ms": 12345.6,
     "client_wall_ms": 1765700000123.4, "head": [16 floats],
     "hands": {"right": {"wrist": [16 floats], "joints": [[x, y, z] × 25]}, "left": {...}}}
    {"type": "event", "v": 1, "event": "session_start" | "session_end" | "recenter", "session_epoch": 2841,
     "client_wall_ms": ...}

Matrices are ``XRRigidTransform.matrix`` (4×4, column-major, metres) in the page's ``local`` reference space
(x right, y up, z backwards); joints follow the WebXR ``XRHand`` order.  A hand that is not tracked is absent.

The decoder drops (and counts) anything it cannot trust: malformed JSON, NaN/Infinity, wrong lengths, an unknown
version, frames out of order within a session, frames that arrive late (age estimated against the fastest
recent arrival, since the headset's clock is not the host's), and floods above ``max_rate_hz``.  It maps the
headset's wall clock onto the host's ``time.time()`` for ``source_time``, and bumps ``epoch`` on every new XR
session and every recentre, so consumers re-anchor relative motion.
"""

from __future__ import annotations

import json
import math
import threading
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from orca.core.types import HandFrame, Pose
from orca.teleop._runtime import Counters
from orca.teleop.landmarks import hand_frame, is_rigid_column_major, pose_from_column_major, webxr_to_mediapipe

PROTOCOL_VERSION = 1
SIDES = ("right", "left")


class _Drop(Exception):
    def __init__(self, reason: str) -> None:
        self.reason = reason


def _reject_constant(name: str) -> float:
    raise _Drop("nan")  # JSON's NaN / Infinity / -Infinity literals


#: one decoder for every message (``json.loads`` with a keyword builds a new ``JSONDecoder`` per call)
_JSON = json.JSONDecoder(parse_constant=_reject_constant)


#: the exact types ``json.loads`` gives numbers (``bool`` is a subclass of ``int``, so ``isinstance`` would let
#: ``true`` through); one set lookup per value keeps the check at C speed (``map``) on the ~110 numbers a message holds
_NUMBER_TYPES = frozenset((int, float))


def _finite_number(value: object) -> float:
    """A finite JSON number, or a drop: ``malformed`` for null, strings and booleans, ``nan`` if not finite."""
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise _Drop("malformed")
    if not math.isfinite(value):
        raise _Drop("nan")
    return float(value)


def _numbers(value: object, n: int) -> np.ndarray:
    """``n`` finite numbers (a JSON list), or a drop: ``shape`` for a wrong length, ``malformed`` for non-numbers
    (null, strings, booleans, nested lists), ``nan`` for values that are not finite."""
    if not isinstance(value, list) or len(value) != n:
        raise _Drop("shape")
    if not all(map(_NUMBER_TYPES.__contains__, map(type, value))):
        raise _Drop("malformed")
    try:
        arr = np.array(value, dtype=np.float64)
    except OverflowError:  # an integer beyond float range (json reads 1e999 as inf, but 1 and 400 zeros as an int)
        raise _Drop("nan") from None
    if not np.isfinite(arr).all():
        raise _Drop("nan")
    return arr


def _joints(value: object) -> np.ndarray:
    if not isinstance(value, list) or len(value) != 25:
        raise _Drop("shape")
    if not all(type(j) is list and len(j) == 3 for j in value):
        raise _Drop("shape")
    return _numbers([v for j in value for v in j], 75).reshape(25, 3)


class EpochCounter:
    """The host-side epoch shared by every connection: bumped on each new XR session and each recentre."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self.value = 0
        self._session: int | None = None

    def session(self, session_epoch: int) -> int:
        with self._lock:
            if self._session is None:
                self._session = session_epoch
            elif session_epoch != self._session:
                self._session = session_epoch
                self.value += 1
            return self.value

    def recenter(self) -> int:
        with self._lock:
            self.value += 1
            return self.value


@dataclass
class ClockMap:
    """Maps the sender's wall clock onto the host's: offset = the smallest (arrival − sent) seen, drifting up slowly.

    The smallest offset belongs to the message that travelled fastest, so ``offset_now − best`` is how late a
    message is.  ``drift_s_per_s`` lets ``best`` follow a clock that runs slow without being fooled by one burst.
    """

    drift_s_per_s: float = 1e-3
    best: float | None = None
    last_host: float = 0.0
    step_after_s: float = 0.5
    steps: int = 0
    _late_since: float | None = None

    def update(self, sent_s: float, host_s: float, late_limit_s: float | None = None) -> tuple[float, float]:
        """(source_time on the host clock, lateness in seconds) of a message sent at ``sent_s``.

        With ``late_limit_s``, lateness above it for every message over ``step_after_s`` of host time is taken
        for a step of the sender's clock (NTP, a user setting it), not a slow network: the map re-anchors on
        the newest message instead of drifting back at ``drift_s_per_s`` (which would take 1000 s per second
        of step, dropping every frame meanwhile).  A real burst of late messages re-anchors too, and the next
        fast message pulls ``best`` back down, so the cost of a false step is a moment of late frames passed.
        """
        offset = host_s - sent_s
        if self.best is None:
            self.best = offset
        else:
            self.best = min(self.best + self.drift_s_per_s * max(host_s - self.last_host, 0.0), offset)
        self.last_host = host_s
        late = offset - self.best
        if late_limit_s is not None and late > late_limit_s:
            if self._late_since is None:
                self._late_since = host_s
            elif host_s - self._late_since >= self.step_after_s:
                self.best, late, self._late_since = offset, 0.0, None
                self.steps += 1
        else:
            self._late_since = None
        return sent_s + self.best, late


@dataclass
class TokenBucket:
    rate_hz: float
    burst: float
    tokens: float = field(default=-1.0)
    last: float = 0.0

    def allow(self, now: float) -> bool:
        if self.tokens < 0:
            self.tokens, self.last = self.burst, now
        self.tokens = min(self.burst, self.tokens + (now - self.last) * self.rate_hz)
        self.last = now
        if self.tokens >= 1.0:
            self.tokens -= 1.0
            return True
        return False


class TelemetryDecoder:
    """Decodes one connection's messages.  Not thread-safe: one decoder per connection, fed in order."""

    def __init__(
        self,
        counters: Counters,
        epochs: EpochCounter,
        *,
        max_age_s: float = 0.1,
        max_rate_hz: float = 240.0,
        source: str = "quest",
        monotonic: Callable[[], float] | None = None,
    ) -> None:
        import time

        self.counters = counters
        self.epochs = epochs
        self.max_age_s = max_age_s
        self.source = source
        self.clock = ClockMap()
        self.bucket = TokenBucket(rate_hz=max_rate_hz, burst=max(8.0, max_rate_hz / 10))
        self.monotonic = monotonic or time.monotonic
        self.last_timestamp: dict[int, float] = {}
        self._head: list[float] | None = None  # the newest valid head matrix (column-major)
        self._head_pose: Pose | None = None
        self.hello: dict | None = None

    @property
    def head_pose(self) -> Pose | None:
        """The headset's pose in the newest telemetry that had one (built on demand: nothing per message reads it)."""
        if self._head_pose is None and self._head is not None:
            self._head_pose = pose_from_column_major(self._head)
        return self._head_pose

    def feed(self, text: str | bytes, host_wall_s: float, receive_time: float | None = None) -> list[HandFrame]:
        """The hand frames in one message (empty when it holds none or was dropped)."""
        now = self.monotonic() if receive_time is None else receive_time
        if not self.bucket.allow(now):
            self.counters.drop("flood")
            return []
        self.counters.add("messages")
        try:
            return self._decode(text, host_wall_s, now)
        except _Drop as d:
            self.counters.drop(d.reason)
            return []

    def _decode(self, text: str | bytes, host_wall_s: float, now: float) -> list[HandFrame]:
        try:
            if isinstance(text, bytes | bytearray):  # what json.loads does with bytes
                text = text.decode(json.detect_encoding(text), "surrogatepass")
            msg = _JSON.decode(text)
        except (ValueError, UnicodeDecodeError, RecursionError):
            raise _Drop("malformed") from None
        if not isinstance(msg, dict) or not isinstance(msg.get("type"), str):
            raise _Drop("malformed")
        if msg.get("v", PROTOCOL_VERSION) != PROTOCOL_VERSION:
            raise _Drop("version")
        kind = msg["type"]
        if kind == "telemetry":
            return self._telemetry(msg, host_wall_s, now)
        if kind == "event":
            self._event(msg)
            return []
        if kind == "hello":
            self.hello = msg
            self.counters.add("hellos")
            return []
        raise _Drop("unknown_type")

    def _event(self, msg: dict) -> None:
        event = msg.get("event")
        if event == "recenter":
            self.epochs.recenter()
        elif event in ("session_start", "session_end"):
            se = msg.get("session_epoch")
            if isinstance(se, int) and not isinstance(se, bool) and event == "session_start":
                self.epochs.session(se)
        else:
            raise _Drop("unknown_event")
        self.counters.add(f"event_{event}")

    def _telemetry(self, msg: dict, host_wall_s: float, now: float) -> list[HandFrame]:
        ts, wall = _finite_number(msg.get("timestamp_ms")), _finite_number(msg.get("client_wall_ms"))
        se = msg.get("session_epoch")
        if isinstance(se, bool) or not isinstance(se, int):
            raise _Drop("malformed")
        hands = msg.get("hands", {})
        if not isinstance(hands, dict) or any(k not in SIDES for k in hands):
            raise _Drop("malformed")
        parsed: dict[str, tuple[list[float], np.ndarray]] = {}
        for side, h in hands.items():
            if not isinstance(h, dict):
                raise _Drop("malformed")
            wrist = h.get("wrist")
            _numbers(wrist, 16)  # checked; the list itself feeds the scalar rigidity check below
            parsed[side] = (wrist, _joints(h.get("joints")))  # type: ignore[assignment]
        head = msg.get("head")
        if head is not None:
            _numbers(head, 16)

        last = self.last_timestamp.get(se)
        if last is not None and ts <= last:
            raise _Drop("out_of_order")
        source_time, late = self.clock.update(wall / 1000.0, host_wall_s)
        if late > self.max_age_s:
            raise _Drop("stale")
        self.last_timestamp = {se: float(ts)}  # a new session forgets the old one's clock
        epoch = self.epochs.session(se)
        if head is not None:
            if not is_rigid_column_major(head):
                raise _Drop("bad_pose")
            self._head, self._head_pose = head, None  # the Pose is built only if someone asks (head_pose)
        frames = []
        for side, (wrist_m, joints) in parsed.items():
            try:
                # part of the protocol: a wrist that is not a rigid pose is bad data
                if not is_rigid_column_major(wrist_m):
                    raise ValueError("the wrist matrix is not a rigid pose")
                frames.append(
                    hand_frame(
                        webxr_to_mediapipe(joints), side, source=self.source, source_time=source_time,  # type: ignore[arg-type]
                        receive_time=now, world=True, epoch=epoch,
                    )
                )  # fmt: skip
            except ValueError:
                self.counters.drop("degenerate")
        if frames:
            self.counters.add("frames", len(frames))
        elif not parsed:
            self.counters.add("no_hands")
        return frames
