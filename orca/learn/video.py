"""Rollout videos: the cameras side by side with a status strip, H.264 MP4 through PyAV (plays everywhere)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np

STRIP_H = 18


def compose_frame(images: Sequence[np.ndarray], label: str = "", success: bool | None = None) -> np.ndarray:
    """Camera images side by side (padded to the tallest) over a strip: green once successful, grey before."""
    from PIL import Image as PILImage
    from PIL import ImageDraw

    if not images:
        raise ValueError("compose_frame needs at least one image")
    h = max(int(im.shape[0]) for im in images)
    row = np.concatenate([np.pad(im, ((0, h - im.shape[0]), (0, 0), (0, 0))) for im in images], axis=1)
    colour = (40, 160, 60) if success else (70, 70, 70)
    strip = np.empty((STRIP_H, row.shape[1], 3), np.uint8)
    strip[:] = colour
    frame = np.concatenate([row, strip], axis=0)
    if label:
        pil = PILImage.fromarray(frame)
        ImageDraw.Draw(pil).text((4, h + 3), label, fill=(255, 255, 255))
        frame = np.asarray(pil)
    # H.264 with yuv420p needs even sizes
    return np.ascontiguousarray(frame[: frame.shape[0] // 2 * 2, : frame.shape[1] // 2 * 2])


class VideoWriter:
    """Append RGB frames; ``close()`` finishes the file.  Frames of one file must share a size."""

    def __init__(self, path: Path | str, fps: int, crf: int = 23) -> None:
        self.path = Path(path)
        self.fps = int(fps)
        self.crf = crf
        self._container: Any = None  # av's OutputContainer and video stream, opened on the first frame
        self._stream: Any = None
        self.frames = 0

    def add(self, frame: np.ndarray) -> None:
        import av

        if self._container is None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._container = av.open(str(self.path), mode="w")
            self._stream = self._container.add_stream("libx264", rate=self.fps)
            self._stream.width = int(frame.shape[1])
            self._stream.height = int(frame.shape[0])
            self._stream.pix_fmt = "yuv420p"
            self._stream.options = {"crf": str(self.crf), "preset": "veryfast"}
        vf = av.VideoFrame.from_ndarray(np.ascontiguousarray(frame), format="rgb24")
        for packet in self._stream.encode(vf):
            self._container.mux(packet)
        self.frames += 1

    def close(self) -> None:
        if self._container is None:
            return
        for packet in self._stream.encode():
            self._container.mux(packet)
        self._container.close()
        self._container = None

    def __enter__(self) -> VideoWriter:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
