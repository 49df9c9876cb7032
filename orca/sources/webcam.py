"""Source ``webcam``: a camera (index or device path) through MediaPipe → HandFrames in the wrist frame."""

from __future__ import annotations

import time

import numpy as np
from pydantic import Field

from orca.errors import OrcaError
from orca.pipeline.registry import register
from orca.tracking.camera import MediaPipeSource, MediaPipeSourceConfig


class WebcamConfig(MediaPipeSourceConfig):
    camera: int | str = Field(0, description="camera index (0, 1, …) or device path (/dev/video2)")
    width: int = Field(640, gt=0, description="requested frame width (px)")
    height: int = Field(480, gt=0, description="requested frame height (px)")
    fps: float = Field(30.0, gt=0, description="requested camera frame rate")


@register("source", "webcam")
class WebcamSource(MediaPipeSource):
    """Live camera → MediaPipe.  The camera keeps one buffered frame, so a slow tracker never lags behind."""

    Config = WebcamConfig
    config: WebcamConfig

    def _open(self) -> None:
        from orca.hardware.cameras import open_capture

        c = self.config
        self._cap = open_capture(c.camera, c.width, c.height, c.fps, key="source.camera")
        self._failures = 0

    def _grab(self) -> tuple[np.ndarray, float] | None:
        ok, bgr = self._cap.read()
        t = time.time()
        if not ok or bgr is None:
            self._failures += 1
            self.counters.drop("camera_read")
            if self._failures > int(5 * self.config.fps):
                raise OrcaError(f"camera {self.config.camera!r} stopped delivering frames: check its cable or driver")
            time.sleep(1.0 / self.config.fps)
            return None
        self._failures = 0
        return bgr, t

    def _close(self) -> None:
        cap = getattr(self, "_cap", None)
        if cap is not None:
            cap.release()
