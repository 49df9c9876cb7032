"""The old path of the operator-side publishers (``from orca.teleop.sources import MediaPipePublisher``, the old
stack's ``orca_teleop.sources``); they live in :mod:`orca.api.publishers`."""

from orca.api.publishers import MediaPipePublisher, VideoPublisher

__all__ = ["MediaPipePublisher", "VideoPublisher"]
