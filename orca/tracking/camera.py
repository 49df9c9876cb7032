"""The part of ``source=webcam`` and ``source=video`` that is the same: frames in, MediaPipe, HandFrames out.

A subclass says only where frames come from (:meth:`MediaPipeSource._open`, :meth:`MediaPipeSource._grab`,
:meth:`MediaPipeSource._close`).  Everything else — model lookup and sha256 check, the tracker, picking the
requested hand, the wrist-frame conversion, drop counters, the preview window — is here once.
"""

from __future__ import annotations

import threading
import time
from collections import deque
from collections.abc import Mapping
from typing import Any, ClassVar, Literal

import numpy as np
from pydantic import Field

from orca.core.types import HandFrame
from orca.pipeline.component import ComponentConfig, Source
from orca.teleop._runtime import Counters
from orca.teleop.mediapipe_hands import Detection, HandTracker, draw_landmarks


class MediaPipeSourceConfig(ComponentConfig):
    hand: Literal["right", "left", "any"] = Field(
        "right", description="which hand to publish; 'any' = the most confident one"
    )
    swap_handedness: bool = Field(False, description="swap MediaPipe's left/right label (mirroring cameras)")
    num_hands: int = Field(1, ge=1, le=2, description="hands MediaPipe looks for")
    min_detection_confidence: float = Field(0.5, ge=0, le=1)
    min_presence_confidence: float = Field(0.5, ge=0, le=1)
    min_tracking_confidence: float = Field(0.5, ge=0, le=1)
    model_path: str | None = Field(None, description="a hand_landmarker.task of your own (default: the built one)")
    model_sha256: str | None = Field(None, description="sha256 your model_path must have")
    preview: bool = Field(False, description="show the frames with the landmarks drawn (needs a display)")
    mirror_preview: bool = Field(True, description="mirror the preview like a selfie (inference never mirrors)")


class MediaPipeSource(Source):
    """Base of the MediaPipe sources: a blocking source whose ``read()`` runs one frame through the tracker."""

    Config: ClassVar[type[MediaPipeSourceConfig]] = MediaPipeSourceConfig  # (subclassed: not a type alias)
    config: MediaPipeSourceConfig
    outputs = {"hand": HandFrame}
    blocking = True

    # --- what a subclass provides ---------------------------------------------------------------------------
    def _open(self) -> None:
        raise TypeError(f"{type(self).__name__} must say where its frames come from (_open)")

    def _grab(self) -> tuple[np.ndarray, float] | None:
        """The next BGR frame and its capture time (host ``time.time()``), or None when there is none."""
        raise TypeError(f"{type(self).__name__} must say where its frames come from (_grab)")

    def _close(self) -> None:
        pass

    def _timestamp_s(self, capture_time: float) -> float:
        """The (increasing) timestamp given to MediaPipe's tracker."""
        return capture_time

    # --- lifecycle ------------------------------------------------------------------------------------------
    def start(self) -> None:
        from orca.teleop.assets import resolve_model

        self.counters = Counters()
        self._lock = threading.Lock()
        self._detect_ms: deque[float] = deque(maxlen=2000)
        self._exhausted = False
        self._preview = self.config.preview
        model = resolve_model(self.config.model_path, self.config.model_sha256)
        self._open()
        self._tracker: HandTracker | None = HandTracker(
            model,
            num_hands=self.config.num_hands,
            min_detection_confidence=self.config.min_detection_confidence,
            min_presence_confidence=self.config.min_presence_confidence,
            min_tracking_confidence=self.config.min_tracking_confidence,
            swap_handedness=self.config.swap_handedness,
        )

    def read(self) -> Mapping[str, Any] | None:
        with self._lock:
            tracker = getattr(self, "_tracker", None)  # None once stopped (or if __init__ failed)
            if tracker is None:
                return None
            grabbed = self._grab()
            if grabbed is None:
                return None
            bgr, capture_time = grabbed
            self.counters.add("frames")
            import cv2

            rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)  # contiguous, ~10x faster than a numpy channel flip
            t0 = time.perf_counter()
            detections = tracker.detect(rgb, self._timestamp_s(capture_time))
            self._detect_ms.append((time.perf_counter() - t0) * 1e3)
            if self._preview:
                self._show(bgr, detections)
            frame = self._to_frame(detections, capture_time)
        return {"hand": frame} if frame is not None else None

    def _pick(self, detections: list[Detection]) -> Detection | None:
        wanted = [d for d in detections if self.config.hand in ("any", d.handedness)]
        return max(wanted, key=lambda d: d.score) if wanted else None

    def _to_frame(self, detections: list[Detection], capture_time: float) -> HandFrame | None:
        from orca.teleop.landmarks import hand_frame

        if not detections:
            self.counters.add("no_hand")
            return None
        det = self._pick(detections)
        if det is None:
            self.counters.add("other_hand")
            return None
        try:
            frame = hand_frame(
                det.world, det.handedness, source=self.name, source_time=capture_time, receive_time=self.ctx.now()
            )
        except ValueError:
            self.counters.drop("degenerate")
            return None
        self.counters.add("published")
        return frame

    def _show(self, bgr: np.ndarray, detections: list[Detection]) -> None:
        import cv2

        try:
            cv2.imshow(f"orca {self.name}", draw_landmarks(bgr, detections, mirror=self.config.mirror_preview))
            cv2.waitKey(1)
        except cv2.error:
            self.counters.add("preview_unavailable")  # no display: keep tracking, stop trying to draw
            self._preview = False

    def finished(self) -> bool:
        return bool(getattr(self, "_exhausted", False))

    def stop(self) -> None:
        lock = getattr(self, "_lock", None)
        if lock is None:
            return
        with lock:
            tracker, self._tracker = getattr(self, "_tracker", None), None
            if tracker is not None:
                tracker.close()
            self._close()
            if self._preview:
                import cv2

                try:
                    cv2.destroyAllWindows()
                except cv2.error:
                    pass

    def stats(self) -> dict[str, float]:
        out = self.counters.snapshot() if hasattr(self, "counters") else {}
        if getattr(self, "_detect_ms", None):
            ms = np.asarray(self._detect_ms)
            out["mediapipe_ms_p50"] = float(np.percentile(ms, 50))
            out["mediapipe_ms_p99"] = float(np.percentile(ms, 99))
        return out
