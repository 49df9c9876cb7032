from collections.abc import Iterable as _Iterable
from collections.abc import Mapping as _Mapping
from typing import ClassVar as _ClassVar

from google.protobuf import descriptor as _descriptor
from google.protobuf import message as _message
from google.protobuf.internal import containers as _containers

DESCRIPTOR: _descriptor.FileDescriptor

class Pose(_message.Message):
    __slots__ = ("frame", "px", "py", "pz", "qw", "qx", "qy", "qz")
    PX_FIELD_NUMBER: _ClassVar[int]
    PY_FIELD_NUMBER: _ClassVar[int]
    PZ_FIELD_NUMBER: _ClassVar[int]
    QW_FIELD_NUMBER: _ClassVar[int]
    QX_FIELD_NUMBER: _ClassVar[int]
    QY_FIELD_NUMBER: _ClassVar[int]
    QZ_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    px: float
    py: float
    pz: float
    qw: float
    qx: float
    qy: float
    qz: float
    frame: str
    def __init__(
        self,
        px: float | None = ...,
        py: float | None = ...,
        pz: float | None = ...,
        qw: float | None = ...,
        qx: float | None = ...,
        qy: float | None = ...,
        qz: float | None = ...,
        frame: str | None = ...,
    ) -> None: ...

class HandFrame(_message.Message):
    __slots__ = ("epoch", "handedness", "landmarks", "sequence", "source", "source_time_ns", "wrist_pose")
    LANDMARKS_FIELD_NUMBER: _ClassVar[int]
    HANDEDNESS_FIELD_NUMBER: _ClassVar[int]
    SOURCE_TIME_NS_FIELD_NUMBER: _ClassVar[int]
    WRIST_POSE_FIELD_NUMBER: _ClassVar[int]
    EPOCH_FIELD_NUMBER: _ClassVar[int]
    SOURCE_FIELD_NUMBER: _ClassVar[int]
    SEQUENCE_FIELD_NUMBER: _ClassVar[int]
    landmarks: _containers.RepeatedScalarFieldContainer[float]
    handedness: str
    source_time_ns: int
    wrist_pose: Pose
    epoch: int
    source: str
    sequence: int
    def __init__(
        self,
        landmarks: _Iterable[float] | None = ...,
        handedness: str | None = ...,
        source_time_ns: int | None = ...,
        wrist_pose: Pose | _Mapping | None = ...,
        epoch: int | None = ...,
        source: str | None = ...,
        sequence: int | None = ...,
    ) -> None: ...

class Heartbeat(_message.Message):
    __slots__ = ()
    def __init__(self) -> None: ...

class Envelope(_message.Message):
    __slots__ = ("frame", "heartbeat", "sent_time_ns")
    SENT_TIME_NS_FIELD_NUMBER: _ClassVar[int]
    FRAME_FIELD_NUMBER: _ClassVar[int]
    HEARTBEAT_FIELD_NUMBER: _ClassVar[int]
    sent_time_ns: int
    frame: HandFrame
    heartbeat: Heartbeat
    def __init__(
        self,
        sent_time_ns: int | None = ...,
        frame: HandFrame | _Mapping | None = ...,
        heartbeat: Heartbeat | _Mapping | None = ...,
    ) -> None: ...

class StreamSummary(_message.Message):
    __slots__ = ("frames_dropped", "frames_received")
    FRAMES_RECEIVED_FIELD_NUMBER: _ClassVar[int]
    FRAMES_DROPPED_FIELD_NUMBER: _ClassVar[int]
    frames_received: int
    frames_dropped: int
    def __init__(self, frames_received: int | None = ..., frames_dropped: int | None = ...) -> None: ...
