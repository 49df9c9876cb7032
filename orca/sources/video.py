"""Source ``video``: a video file through MediaPipe, paced at the file's frame rate or as fast as possible.

The same tracker and conversion as ``source=webcam``, so a recorded clip reproduces a live session.  The pipeline
stops when the file ends (``finished()``), unless ``loop=true``.  ``every_nth`` processes one frame in n (the
tracker still sees increasing timestamps from the file's own clock).
"""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from pydantic import Field

from orca.errors import OrcaError
from orca.pipeline.registry import register
from orca.tracking.camera import MediaPipeSource, MediaPipeSourceConfig


class VideoConfig(MediaPipeSourceConfig):
    path: str = Field(..., description="the video file (mp4, avi, …)")
    realtime: bool = Field(True, description="pace frames at the file's fps; false = as fast as MediaPipe runs")
    loop: bool = Field(False, description="start again at the end instead of finishing")
    every_nth: int = Field(1, ge=1, description="process one frame in n")
    max_frames: int | None = Field(None, ge=1, description="stop after this many processed frames")
    mirror_preview: bool = False


@register("source", "video")
class VideoSource(MediaPipeSource):
    """A video file → MediaPipe → HandFrames."""

    Config = VideoConfig
    config: VideoConfig

    def _open(self) -> None:
        import cv2

        path = Path(self.config.path).expanduser()
        if not path.is_file():
            raise OrcaError(f"source.path={self.config.path} does not exist: pass a video file")
        self._cap = cv2.VideoCapture(str(path))
        if not self._cap.isOpened():
            raise OrcaError(f"cannot decode {path}: pass a video OpenCV reads (mp4/H.264, avi, …)")
        fps = self._cap.get(cv2.CAP_PROP_FPS)
        self._fps = fps if fps and np.isfinite(fps) and fps > 0 else 30.0
        self._index = -1  # index of the last frame decoded
        self._processed = 0
        self._t0: float | None = None

    def _grab(self) -> tuple[np.ndarray, float] | None:
        if self._exhausted:
            time.sleep(0.01)
            return None
        if self.config.max_frames is not None and self._processed >= self.config.max_frames:
            self._exhausted = True
            return None
        bgr = None
        while True:
            ok, frame = self._cap.read()
            if not ok:
                if self.config.loop and self._index >= 0:
                    import cv2

                    self._cap.set(cv2.CAP_PROP_POS_FRAMES, 0)
                    self._loop_offset = getattr(self, "_loop_offset", 0) + self._index + 1
                    self._index = -1
                    continue
                self._exhausted = True
                return None
            self._index += 1
            if self._index % self.config.every_nth == 0:
                bgr = frame
                break
        self._processed += 1
        file_time = (getattr(self, "_loop_offset", 0) + self._index) / self._fps
        if self._t0 is None:
            self._t0 = time.time() - file_time
        if self.config.realtime and not self.ctx.deterministic:
            delay = self._t0 + file_time - time.time()
            if delay > 0:
                time.sleep(delay)
        return bgr, self._t0 + file_time if self.config.realtime else time.time()

    def _timestamp_s(self, capture_time: float) -> float:
        # The tracker follows the file's clock, so tracking behaves the same paced or not.
        return (getattr(self, "_loop_offset", 0) + self._index) / self._fps

    @property
    def frame_index(self) -> int:
        """Index (in the file) of the frame last processed."""
        return self._index

    def _close(self) -> None:
        cap = getattr(self, "_cap", None)
        if cap is not None:
            cap.release()
