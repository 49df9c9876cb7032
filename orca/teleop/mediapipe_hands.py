"""MediaPipe Tasks HandLandmarker on RGB frames → HandFrames, shared by the webcam and the video sources.

The tracker runs in VIDEO mode (synchronous, tracking between frames, timestamps strictly increasing) on the
source's read thread.  It uses the *world* landmarks (metres, centred on the hand) and hands them to
:func:`orca.teleop.landmarks.hand_frame`, which puts them in the wrist frame.  Handedness follows MediaPipe's
label on un-mirrored input; ``swap_handedness`` flips it for cameras that mirror in hardware.  A mirrored image
also mirrors the world landmarks, so the label and the geometry stay consistent either way.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from orca.core.joints import Side

#: bones drawn in the preview (MediaPipe 21-point order)
HAND_BONES: tuple[tuple[int, int], ...] = (
    (0, 1), (1, 2), (2, 3), (3, 4), (0, 5), (5, 6), (6, 7), (7, 8), (5, 9), (9, 10), (10, 11), (11, 12),
    (9, 13), (13, 14), (14, 15), (15, 16), (13, 17), (0, 17), (17, 18), (18, 19), (19, 20),
)  # fmt: skip


@dataclass(frozen=True)
class Detection:
    """One detected hand: world landmarks (21, 3) m, image landmarks (21, 3) normalised, label and score."""

    world: np.ndarray
    image: np.ndarray
    handedness: Side
    score: float


class HandTracker:
    """A MediaPipe HandLandmarker (VIDEO mode).  Construct in ``start()``; call :meth:`close` in ``stop()``."""

    def __init__(
        self,
        model_path: Path,
        *,
        num_hands: int = 1,
        min_detection_confidence: float = 0.5,
        min_presence_confidence: float = 0.5,
        min_tracking_confidence: float = 0.5,
        swap_handedness: bool = False,
    ) -> None:
        from orca.verbosity import native_stderr_silenced, quiet_native_logs

        quiet_native_logs()  # before MediaPipe loads: its glog/TFLite start-up lines only with `orca -v`
        from mediapipe.tasks.python import BaseOptions, vision

        options = vision.HandLandmarkerOptions(
            base_options=BaseOptions(model_asset_path=str(model_path)),
            running_mode=vision.RunningMode.VIDEO,
            num_hands=num_hands,
            min_hand_detection_confidence=min_detection_confidence,
            min_hand_presence_confidence=min_presence_confidence,
            min_tracking_confidence=min_tracking_confidence,
        )
        with native_stderr_silenced():  # ~15 lines of TFLite/XNNPACK start-up; replayed if creation fails
            self._landmarker = vision.HandLandmarker.create_from_options(options)
        self._quiet_first = True  # the first inference logs its feedback-manager warnings too
        self._swap = swap_handedness
        self._last_ms = -1

    def detect(self, rgb: np.ndarray, timestamp_s: float) -> list[Detection]:
        """Hands in one HxWx3 uint8 RGB frame; ``timestamp_s`` must increase (it is forced to by ≥ 1 ms)."""
        import mediapipe as mp

        ms = max(int(round(timestamp_s * 1000.0)), self._last_ms + 1)
        self._last_ms = ms
        image = mp.Image(image_format=mp.ImageFormat.SRGB, data=np.ascontiguousarray(rgb))
        if self._quiet_first:
            from orca.verbosity import native_stderr_silenced

            self._quiet_first = False
            with native_stderr_silenced():
                result = self._landmarker.detect_for_video(image, ms)
        else:
            result = self._landmarker.detect_for_video(image, ms)
        out = []
        for world, img, cats in zip(result.hand_world_landmarks, result.hand_landmarks, result.handedness, strict=True):
            label = cats[0].category_name.lower()
            side: Side = "right" if label == "right" else "left"
            if self._swap:
                side = "left" if side == "right" else "right"
            out.append(
                Detection(
                    world=np.array([[p.x, p.y, p.z] for p in world], dtype=np.float64),
                    image=np.array([[p.x, p.y, p.z] for p in img], dtype=np.float64),
                    handedness=side,
                    score=float(cats[0].score),
                )
            )
        return out

    def close(self) -> None:
        lm, self._landmarker = getattr(self, "_landmarker", None), None
        if lm is not None:
            from orca.verbosity import native_stderr_silenced

            with native_stderr_silenced():  # its accelerators say goodbye on fd 2
                lm.close()


def draw_landmarks(bgr: np.ndarray, detections: list[Detection], *, mirror: bool = False) -> np.ndarray:
    """A copy of ``bgr`` with each detected hand drawn (bones, joints, label); mirrored for a selfie view."""
    import cv2

    img = cv2.flip(bgr, 1) if mirror else bgr.copy()
    h, w = img.shape[:2]
    for det in detections:
        xy = det.image[:, :2] * [w, h]
        if mirror:
            xy[:, 0] = w - 1 - xy[:, 0]
        pts = [(int(x), int(y)) for x, y in xy]
        colour = (80, 200, 255) if det.handedness == "right" else (255, 160, 80)
        for a, b in HAND_BONES:
            cv2.line(img, pts[a], pts[b], colour, 2, cv2.LINE_AA)
        for p in pts:
            cv2.circle(img, p, 4, (255, 255, 255), -1, cv2.LINE_AA)
        cv2.putText(img, f"{det.handedness} {det.score:.2f}", (pts[0][0] + 8, pts[0][1] + 20),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.6, colour, 2, cv2.LINE_AA)  # fmt: skip
    return img
