"""Real cameras through OpenCV: opening a device with one-line errors, and a threaded latest-frame reader.

``open_capture`` is shared by the webcam source and the real hand's sink.  :class:`CameraStream` is what the real
sink records from: one thread per camera reads frames as the device delivers them and keeps only the newest, so a
pipeline tick never waits for a camera and never sees a backlog.  Frames are converted to RGB and brought to the
size the dataset stores (centre crop to its aspect ratio, then resize), because a policy must see at rollout the
exact image size it was trained on, whatever resolution a webcam offers.  A video file works as a device too
(played at ``fps`` and looped), which is how the tests exercise this without a camera.
"""

from __future__ import annotations

import threading
import time
from pathlib import Path
from typing import Any

import numpy as np

from orca.core.types import Image
from orca.errors import OrcaError


def _is_index(device: int | str) -> bool:
    return isinstance(device, int) or str(device).isdigit()


def open_capture(device: int | str, width: int, height: int, fps: float, *, key: str = "source.camera") -> Any:
    """A ``cv2.VideoCapture`` on ``device`` (an index, a /dev/video path, a URL or a video file) at the requested
    size and rate; a missing or busy device is an :class:`OrcaError` naming ``key``, the option to fix."""
    import cv2
    from cv2.utils import logging as cv_log

    is_path = not (_is_index(device) or "://" in str(device))
    if is_path and not Path(str(device)).exists():
        raise OrcaError(
            f"cannot open camera {device!r}: no such device; set {key}= to an index (0, 1, …) or a path from "
            "`ls /dev/video*`"
        )
    level = cv_log.getLogLevel()
    cv_log.setLogLevel(cv_log.LOG_LEVEL_SILENT)  # a missing camera is our one-line error, not OpenCV's log
    try:
        cap = cv2.VideoCapture(int(device) if _is_index(device) else str(device))
    finally:
        cv_log.setLogLevel(level)
    if not cap.isOpened():
        cap.release()
        raise OrcaError(
            f"cannot open camera {device!r}: check {key}= (an index, or a path from `ls /dev/video*`) and that no "
            "other program holds it"
        )
    cap.set(cv2.CAP_PROP_FRAME_WIDTH, width)
    cap.set(cv2.CAP_PROP_FRAME_HEIGHT, height)
    cap.set(cv2.CAP_PROP_FPS, fps)
    cap.set(cv2.CAP_PROP_BUFFERSIZE, 1)
    return cap


def fit_image(rgb: np.ndarray, width: int, height: int) -> np.ndarray:
    """``rgb`` centre-cropped to the aspect ratio of ``width``×``height`` and resized to it (area filter)."""
    import cv2

    h, w = rgb.shape[:2]
    if (w, h) == (width, height):
        return rgb
    target = width / height
    if w / h > target:  # too wide: crop the sides
        cw = max(1, round(h * target))
        x0 = (w - cw) // 2
        rgb = rgb[:, x0 : x0 + cw]
    elif w / h < target:  # too tall: crop top and bottom
        ch = max(1, round(w / target))
        y0 = (h - ch) // 2
        rgb = rgb[y0 : y0 + ch]
    return np.ascontiguousarray(cv2.resize(rgb, (width, height), interpolation=cv2.INTER_AREA))


class CameraStream:
    """One camera read on a thread of its own; :meth:`latest` is the newest frame as an :class:`Image`."""

    #: seconds without a frame after which the camera counts as lost
    STALL_S = 2.0

    def __init__(
        self,
        name: str,
        device: int | str,
        *,
        width: int,
        height: int,
        capture_width: int = 640,
        capture_height: int = 480,
        fps: float = 30.0,
        key: str | None = None,
    ) -> None:
        self.name = name
        self.device = device
        self.width, self.height = int(width), int(height)
        self.capture = (int(capture_width), int(capture_height))
        self.fps = float(fps)
        self.key = key or f"sink.cameras.{name}"
        self.frames = 0
        self.failures = 0
        self._file = not (_is_index(device) or "://" in str(device)) and Path(str(device)).is_file()
        self._cap: Any = None
        self._lock = threading.Lock()
        self._latest: Image | None = None
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None
        self._error: str | None = None

    def start(self, first_frame_timeout_s: float = 5.0) -> None:
        """Open the device and wait for its first frame (a camera that never delivers is an error now)."""
        self._cap = open_capture(self.device, *self.capture, self.fps, key=self.key)
        self._thread = threading.Thread(target=self._run, name=f"camera-{self.name}", daemon=True)
        self._thread.start()
        end = time.monotonic() + first_frame_timeout_s
        while self._latest is None and self._error is None and time.monotonic() < end:
            time.sleep(0.005)
        if self._latest is None:
            self.stop()
            raise OrcaError(
                self._error
                or f"camera '{self.name}' ({self.device!r}) delivered no frame in {first_frame_timeout_s:.0f} s: "
                f"check {self.key}= and the camera's cable"
            )

    def _run(self) -> None:
        import cv2

        period = 1.0 / self.fps
        next_t = time.monotonic()
        while not self._stop.is_set():
            if self._file:  # a video file reads instantly: play it at the camera's rate, looping
                now = time.monotonic()
                if now < next_t:
                    time.sleep(next_t - now)
                next_t = max(next_t + period, time.monotonic() - period)
            ok, bgr = self._cap.read()
            if not ok and self._file:
                self._cap.set(cv2.CAP_PROP_POS_FRAMES, 0)
                ok, bgr = self._cap.read()
            if not ok or bgr is None:
                self.failures += 1
                time.sleep(period)
                continue
            rgb = fit_image(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), self.width, self.height)
            with self._lock:
                self._latest = Image(camera=self.name, pixels=rgb, time=time.monotonic())
                self.frames += 1

    def latest(self) -> Image:
        """The newest frame; a camera silent for :attr:`STALL_S` is an :class:`OrcaError` (cable, driver)."""
        with self._lock:
            img = self._latest
        if img is None or time.monotonic() - img.time > self.STALL_S:
            raise OrcaError(
                f"camera '{self.name}' ({self.device!r}) stopped delivering frames: check its cable or driver "
                f"({self.key})"
            )
        return img

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=2.0)
            self._thread = None
        if self._cap is not None:
            self._cap.release()
            self._cap = None
