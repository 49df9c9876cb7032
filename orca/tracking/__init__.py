"""The bases the hand-tracking sources subclass, one layer below ``orca/sources/``.

:class:`~orca.tracking.camera.MediaPipeSource` (frames in, MediaPipe, HandFrames out: ``source=webcam|video``) and
:class:`~orca.tracking.stream.StreamSource` (frames from a server thread through a latest-value slot:
``source=quest|quest_hts|manus|grpc``).  They build on ``orca/teleop/`` (trackers, wire formats, servers) and
``orca.pipeline.component``; a source module imports them, never the other way round.
"""
