"""The old path of the observation contract; it lives in :mod:`orca.schema.contract`, below both the recorders
and learning, which import it from there."""

from orca.schema.contract import (
    ACTION_KEY,
    DEFAULT_FPS,
    IMAGE_PREFIX,
    ROBOT_TYPE,
    STATE_KEY,
    TACTILE_KEY,
    CameraSpec,
    ObservationContract,
    task_fps,
)

__all__ = ["ACTION_KEY", "DEFAULT_FPS", "IMAGE_PREFIX", "ROBOT_TYPE", "STATE_KEY", "TACTILE_KEY", "CameraSpec",
           "ObservationContract", "task_fps"]  # fmt: skip
