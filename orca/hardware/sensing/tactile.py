"""The tactile client: which fingertips are plugged in, the auto-stream, and readings as :class:`Tactile` (N).

Connecting reads the connected-sensors and taxel-count registers (they decide the frame layout: fingers in slot
order, each a resultant and/or its taxels), then switches the board's auto-stream on.  Frames carry no slot ids, so
a frame of the wrong size means a fingertip came or went: the client re-reads the layout on the next read.

Zeroing is a host baseline: the mean of the next frames, subtracted from later ones, with fz clamped at zero (a
pad cannot pull).  The pads must be unloaded while it runs.
"""

from __future__ import annotations

import threading
import time

import numpy as np

from orca.core.joints import FINGERS
from orca.core.types import Tactile
from orca.errors import OrcaError
from orca.hardware.sensing import protocol as p
from orca.hardware.sensing.link import SensingError, SensingLink


class NoFingertipsError(OrcaError):
    """The board answers but reports no fingertip sensor."""


class TactileClient:
    """Fingertip sensors behind a :class:`SensingLink` (``slots``: finger -> sensor slot, the default 0..4)."""

    def __init__(self, link: SensingLink, slots: dict[str, int] | None = None) -> None:
        self.link = link
        self.slots = dict(slots or p.DEFAULT_SLOTS)
        bad = [f for f in self.slots if f not in FINGERS]
        if bad or sorted(self.slots.values()) != sorted(set(self.slots.values())):
            raise OrcaError(f"sensors.finger_to_sensor_id {self.slots} must map fingers ({', '.join(FINGERS)}) to "
                            "distinct slots 0..4")  # fmt: skip
        self.fingers: list[str] = []
        self.taxel_counts: dict[str, int] = {}
        self.resultant = True
        self.taxels = False
        self._lock = threading.Lock()
        self._latest: Tactile | None = None
        self._first = threading.Event()
        self._seq = 0
        self._running = False
        self._layout_stale = False
        self._rereading = False
        self._last_reread = 0.0
        self._offsets: np.ndarray | None = None
        self._taxel_offsets: dict[str, np.ndarray] = {}
        self.frames_ok = 0
        self.frames_bad = 0
        self._t_first = 0.0

    # --- configuration ---------------------------------------------------------------------------------------
    def read_layout(self) -> list[str]:
        """Which fingertips are plugged in (slot order, as on the wire) and their taxel counts."""
        slots = p.decode_connected(self.link.read_register(p.ADDR_CONNECTED, p.CONNECTED_LENGTH))
        counts = p.decode_taxel_counts(self.link.read_register(p.ADDR_NUM_TAXELS, p.NUM_TAXELS_LENGTH))
        by_slot = {s: f for f, s in self.slots.items()}
        fingers = sorted((by_slot[s] for s in slots if s in by_slot), key=lambda f: self.slots[f])
        with self._lock:
            self.fingers = fingers
            self.taxel_counts = {f: counts[self.slots[f]] for f in fingers}
            self._layout_stale = False
        return fingers

    def version(self) -> str:
        """The board's version string (register 0x0000; empty on connector firmware before 1.0)."""
        raw = self.link.read_register(p.ADDR_VERSION, p.VERSION_LENGTH)
        return raw.split(b"\x00", 1)[0].decode("ascii", "replace")

    def read_resultants(self) -> Tactile:
        """One polled reading (the resultant register block), without the stream."""
        if not self.fingers:
            self.read_layout()
        data = self.link.read_register(p.ADDR_RESULTANT, p.RESULTANT_BLOCK)
        forces = {f: p.unpack_resultant(data, p.distal_module(self.slots[f]) * p.BYTES_PER_RESULTANT)
                  for f in self.fingers}  # fmt: skip
        return self._reading(forces, {}, time.monotonic(), 0)

    # --- stream ----------------------------------------------------------------------------------------------
    def start(self, *, resultant: bool = True, taxels: bool = False, min_fingers: int = 1) -> None:
        if not (resultant or taxels):
            raise ValueError("stream at least one of resultant and taxels")
        self._running = False
        try:
            self.link.write_register(p.ADDR_AUTO_ENABLE, b"\x00", attempts=2)
        except SensingError:
            pass  # best effort: a stream left on by another session; the layout read below fails loudly instead
        fingers = self.read_layout()
        if len(fingers) < min_fingers:
            raise NoFingertipsError(
                f"the sensing board on {self.link.port} reports {len(fingers)} fingertip sensor(s), at least "
                f"{min_fingers} needed: check the fingertip cables (`orca doctor` lists what the board sees)"
            )
        self.resultant, self.taxels = resultant, taxels
        mode = (p.AUTO_RESULTANT if resultant else 0) | (p.AUTO_TAXELS if taxels else 0)
        self.link.write_register(p.ADDR_AUTO_DATA_TYPE, bytes((mode,)))
        with self._lock:
            self._latest, self._seq = None, 0
            self._first.clear()
            self._t_first = 0.0
            self.frames_ok = self.frames_bad = 0
        self.link.on_frame(p.AUTO_TACTILE, self._on_frame)
        self._running = True
        self.link.write_register(p.ADDR_AUTO_ENABLE, b"\x01")

    def stop(self) -> None:
        was = self._running
        self._running = False
        self.link.on_frame(p.AUTO_TACTILE, None)
        if was and self.link.is_open:
            try:
                self.link.write_register(p.ADDR_AUTO_ENABLE, b"\x00", attempts=2)
            except (SensingError, OSError):
                pass

    def _on_frame(self, frame: bytes, t: float) -> None:
        if not self._running:
            return
        with self._lock:
            fingers, counts = list(self.fingers), dict(self.taxel_counts)
        try:
            _err, data = p.auto_payload(frame)
            res, tax = p.decode_tactile_payload(data, fingers, counts, resultant=self.resultant, taxels=self.taxels)
        except p.FrameError:
            with self._lock:
                self.frames_bad += 1
                self._layout_stale = True
            return
        with self._lock:
            self._seq += 1
            self.frames_ok += 1
            if not self._t_first:
                self._t_first = t
            self._latest = self._reading(res, tax, t, self._seq)
        self._first.set()

    def _reading(self, res: dict[str, np.ndarray], tax: dict[str, np.ndarray], t: float, seq: int) -> Tactile:
        forces = np.full((len(FINGERS), 3), np.nan)
        for f, v in res.items():
            forces[FINGERS.index(f)] = v
        saturated = frozenset(f for f, v in res.items() if v[2] >= p.FZ_MAX_N - 1e-9)
        if self._offsets is not None:
            forces = forces - np.nan_to_num(self._offsets)
        taxels = {}
        for f, v in tax.items():
            off = self._taxel_offsets.get(f)
            taxels[f] = v - off if off is not None and off.shape == v.shape else v
            taxels[f][:, 2] = np.maximum(taxels[f][:, 2], 0.0)
        forces[:, 2] = np.where(np.isnan(forces[:, 2]), np.nan, np.maximum(forces[:, 2], 0.0))
        return Tactile(forces, taxels, time=t, seq=seq, saturated=saturated, source="tactile")

    def latest(self) -> Tactile | None:
        """The newest frame's forces, or None before the first frame.  Never blocks: after a layout change the
        layout is re-read on a thread of its own (at most once a second), so a control tick that reads the
        fingertips never waits on a register round trip."""
        if self._layout_stale and self._running:
            self._reread_soon()
        with self._lock:
            return self._latest

    def _reread_soon(self) -> None:
        now = time.monotonic()
        with self._lock:
            if self._rereading or now - self._last_reread < 1.0:
                return
            self._rereading, self._last_reread = True, now

        def reread() -> None:
            try:
                self.read_layout()
            except (SensingError, OSError):
                pass  # the board is busy or gone: the next stale frame asks again
            finally:
                with self._lock:
                    self._rereading = False

        threading.Thread(target=reread, name="orca-tactile-layout", daemon=True).start()

    def wait_first(self, timeout_s: float = 2.0) -> Tactile:
        if not self._first.wait(timeout_s):
            raise SensingError(
                f"no tactile frame from {self.link.port} within {timeout_s:g} s of switching the stream on: check "
                "the sensing cable and that this is the tactile port (`orca doctor`)"
            )
        reading = self.latest()
        assert reading is not None
        return reading

    def rate_hz(self) -> float:
        """Frames per second received since the stream started."""
        with self._lock:
            if self.frames_ok < 2 or not self._latest:
                return 0.0
            return (self.frames_ok - 1) / max(1e-9, self._latest.time - self._t_first)

    # --- zeroing -----------------------------------------------------------------------------------------------
    def zero(self, num_samples: int = 50, timeout_s: float | None = None) -> np.ndarray:
        """Capture the mean of the next ``num_samples`` frames as the zero of each pad (unloaded!); returns the
        (5, 3) offsets in N."""
        if not self._running:
            raise OrcaError("start the tactile stream before zeroing it")
        self.clear_zero()
        deadline = time.monotonic() + (timeout_s if timeout_s is not None else 0.2 + 0.05 * num_samples)
        seen: list[Tactile] = []
        last = -1
        while len(seen) < num_samples and time.monotonic() < deadline:
            r = self.latest()
            if r is not None and r.seq != last:
                seen.append(r)
                last = r.seq
            time.sleep(0.002)
        if len(seen) < max(1, num_samples // 4):
            raise SensingError(f"only {len(seen)} tactile frames arrived while zeroing: the stream is stalled")
        offsets = np.mean([r.forces for r in seen], axis=0)
        tax = {f: np.mean([r.taxels[f] for r in seen if f in r.taxels], axis=0) for f in seen[-1].taxels}
        with self._lock:
            self._offsets, self._taxel_offsets = offsets, tax
        return offsets

    def clear_zero(self) -> None:
        with self._lock:
            self._offsets, self._taxel_offsets = None, {}
