"""Teleoperation's wire formats and servers: WebXR/HTS/Manus decoders, the gRPC operator→robot link, the Quest
page server, the MediaPipe tracker and the landmark conversions.

The sources built on them live in ``orca/sources/`` (``source=webcam|video|quest|quest_hts|manus|grpc``, with
their bases in ``orca/tracking/``); the Python API users of the old stack know lives in ``orca/api/`` and keeps
its old names here, resolved lazily so ``import orca.teleop`` stays cheap and imports nothing above this layer.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from orca._lazy import lazy_getattr

_EXPORTS = {
    "run": "orca.api.teleop",
    "run_local": "orca.api.teleop",
    "OrcaHandSink": "orca.api.teleop",
    "OrcaHandSimSink": "orca.api.teleop",
    "MockHandSink": "orca.api.teleop",
    "MediaPipePublisher": "orca.api.publishers",
}
__all__ = sorted(_EXPORTS)

if TYPE_CHECKING:  # pragma: no cover
    from orca.api.publishers import MediaPipePublisher
    from orca.api.teleop import MockHandSink, OrcaHandSimSink, OrcaHandSink, run, run_local


__getattr__ = lazy_getattr(__name__, _EXPORTS, globals())
