"""The joint-encoder client: the always-on AA A9 stream as joint angles (rad, JOINT_NAMES order).

The board streams about 466 frames a second without being asked; the client keeps the newest frame and its
receive time, so a reader can tell a live value from a stale one (:attr:`EncoderReading.age_s`).  Angles need
the per-joint anchors of an :class:`~orca.hardware.sensing.encoder_calibration.EncoderCalibration`; raw counts
are available without one (for anchoring).
"""

from __future__ import annotations

import threading
import time
from dataclasses import dataclass

import numpy as np

from orca.hardware.sensing import joint_encoders as je
from orca.hardware.sensing import protocol as p
from orca.hardware.sensing.encoder_calibration import EncoderCalibration
from orca.hardware.sensing.link import SensingError, SensingLink


@dataclass(frozen=True)
class EncoderReading:
    """One frame: counts and validity per joint (JOINT_NAMES order) and the monotonic receive time."""

    counts: np.ndarray
    valid: np.ndarray
    time: float
    seq: int

    @property
    def age_s(self) -> float:
        return time.monotonic() - self.time


class EncoderClient:
    """Joint encoders behind a :class:`SensingLink`."""

    def __init__(self, link: SensingLink, calibration: EncoderCalibration | None = None) -> None:
        self.link = link
        self._calibration = calibration
        self._cal_version = 0
        self._lock = threading.Lock()
        self._latest: EncoderReading | None = None
        self._raw: tuple[bytes, float, int] | None = None
        self._angles: tuple[tuple[int, int], np.ndarray, np.ndarray] | None = None
        self._first = threading.Event()
        self.frames_ok = 0
        self.frames_bad = 0
        self._t_first = 0.0

    @property
    def calibration(self) -> EncoderCalibration | None:
        return self._calibration

    @calibration.setter
    def calibration(self, value: EncoderCalibration | None) -> None:
        self._calibration = value
        self._cal_version += 1  # cached angles were decoded with the old anchors

    def start(self) -> None:
        self.link.on_frame(p.AUTO_ENCODER, self._on_frame)

    def stop(self) -> None:
        self.link.on_frame(p.AUTO_ENCODER, None)

    def _on_frame(self, frame: bytes, t: float) -> None:
        # The reader thread only keeps the newest frame (its LRC and length were checked by the scanner); decoding
        # happens on demand, once per frame that is actually read, so 466 frames/s cost the control tick nothing.
        with self._lock:
            if len(frame) != p.ENCODER_FRAME_SIZE:
                self.frames_bad += 1
                return
            self.frames_ok += 1
            if not self._t_first:
                self._t_first = t
            self._raw = (frame, t, self.frames_ok)
        self._first.set()

    def latest(self) -> EncoderReading | None:
        with self._lock:
            raw = self._raw
            if raw is None:
                return None
            if self._latest is None or self._latest.seq != raw[2]:
                f = p.decode_encoder_frame(raw[0])
                self._latest = EncoderReading(f.counts[je.SLOTS], f.valid[je.SLOTS], raw[1], raw[2])
            return self._latest

    def wait_first(self, timeout_s: float = 0.5) -> EncoderReading:
        if not self._first.wait(timeout_s):
            raise SensingError(
                f"no joint-encoder frame from {self.link.port} within {timeout_s:g} s: check the sensing cable and "
                "that this is the controller board's sensing port (`orca doctor` lists it)"
            )
        r = self.latest()
        assert r is not None
        return r

    def rate_hz(self) -> float:
        with self._lock:
            if self.frames_ok < 2 or self._latest is None:
                return 0.0
            return (self.frames_ok - 1) / max(1e-9, self._latest.time - self._t_first)

    def joint_positions(self, reading: EncoderReading | None = None) -> tuple[np.ndarray, np.ndarray]:
        """``(q, valid)``: angles in rad (NaN where a slot reads invalid) from the newest (or the given) frame."""
        if self._calibration is None:
            raise SensingError(
                "the joint encoders are not anchored: run hand.anchor_encoders() once (needs calibrated motors)"
            )
        r = reading or self.latest()
        if r is None:
            raise SensingError(f"no joint-encoder frame has arrived from {self.link.port}")
        key = (r.seq, self._cal_version)
        cached = self._angles
        if cached is not None and cached[0] == key and r.seq > 0:
            return cached[1].copy(), cached[2].copy()
        q = np.where(r.valid, self._calibration.to_rad(r.counts), np.nan)
        self._angles = (key, q, r.valid.copy())
        return q.copy(), r.valid.copy()

    def sample_counts(self, duration_s: float = 0.1) -> np.ndarray:
        """Circular mean counts over ``duration_s`` of valid frames (for anchoring)."""
        samples: list[np.ndarray] = []
        last = -1
        end = time.monotonic() + duration_s
        while time.monotonic() < end or not samples:
            r = self.latest()
            if r is not None and r.seq != last and r.valid.all():
                samples.append(r.counts)
                last = r.seq
            if time.monotonic() > end + 1.0:
                raise SensingError("the joint encoders read no valid frame with all slots live while anchoring")
            time.sleep(0.002)
        return je.mean_counts(np.array(samples))
