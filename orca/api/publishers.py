"""Operator-side publishers (the old stack's ``orca_teleop.sources``): run a tracker, stream to the robot.

>>> from orca.teleop.sources import MediaPipePublisher
>>> MediaPipePublisher(server_address="192.168.1.20:50051").run()
"""

from __future__ import annotations

from typing import Any


class MediaPipePublisher:
    """Webcam → MediaPipe → HandFrames → gRPC to ``server_address`` (the robot runs ``source=grpc``)."""

    source_name = "webcam"

    def __init__(
        self,
        server_address: str = "127.0.0.1:50051",
        *,
        camera: int | str = 0,
        show_video: bool = False,
        token: str | None = None,
        **source_params: Any,
    ) -> None:
        self.server_address = server_address
        self.token = token
        self.params = {"camera": camera, "preview": show_video, **source_params}
        self.publisher: Any = None  # the running Publisher (orca.teleop.publisher, imported on run)

    def run(self, duration_s: float | None = None, max_frames: int | None = None) -> dict[str, float]:
        """Publish until ``duration_s``/``max_frames`` or Ctrl-C; returns the publisher's counters."""
        from orca.api.publish import Publisher, make_source

        self.publisher = publisher = Publisher(make_source(self.source_name, params=self.params), self.server_address,
                                               token=self.token)  # fmt: skip
        return publisher.run(duration_s=duration_s, max_frames=max_frames)

    def stop(self) -> None:
        if self.publisher is not None:
            self.publisher.stop()


class VideoPublisher(MediaPipePublisher):
    """A video file → MediaPipe → the robot (``VideoPublisher(path="clip.mp4", server_address=...)``)."""

    source_name = "video"

    def __init__(self, path: str, server_address: str = "127.0.0.1:50051", *, token: str | None = None,
                 **source_params: Any) -> None:  # fmt: skip
        super().__init__(server_address, token=token, **source_params)
        self.params = {"path": path, **source_params}
