"""``OrcaHumanHand`` as a LeRobot ``Teleoperator``: a tracked human hand, retargeted to Orcahand joint targets.

The source is the very component ``orca run source=<name>`` runs (same config, same validation: webcam, Quest,
Manus, a video, the synthetic hand); it runs on a thread of its own and the newest HandFrame is retargeted by
orca's key-vector retargeter when LeRobot asks for an action.  While the retargeter calibrates the operator's hand
size (its first frames) or before any frame arrived, the action is the hand's neutral pose.
"""

from __future__ import annotations

import threading
from typing import Any

import numpy as np
from lerobot.teleoperators.teleoperator import Teleoperator
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError

from lerobot_robot_orca.config_orca_human_hand import OrcaHumanHandConfig
from lerobot_robot_orca.features import JOINT_KEYS
from orca.core.types import HandFrame


class OrcaHumanHand(Teleoperator):
    """``--teleop.type=orca_human_hand --teleop.source=webcam|quest|manus|video|synthetic``."""

    config_class = OrcaHumanHandConfig
    name = "orca_human_hand"

    def __init__(self, config: OrcaHumanHandConfig) -> None:
        super().__init__(config)
        self.config = config
        self._source: Any = None
        self._retargeter: Any = None
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._lock = threading.Lock()
        self._frame: HandFrame | None = None
        self._fresh = False
        self._error: BaseException | None = None
        self._action: np.ndarray | None = None
        self.frames = 0

    @property
    def action_features(self) -> dict:
        return {k: float for k in JOINT_KEYS}  # the robot's action keys: <joint>.pos

    @property
    def feedback_features(self) -> dict:
        return {}

    @property
    def is_connected(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    @property
    def is_calibrated(self) -> bool:
        return True  # the retargeter calibrates to the operator's hand online, from its first frames

    def calibrate(self) -> None:
        """Nothing to do ahead of time: the operator's hand size is measured online."""

    def configure(self) -> None:
        """No device settings to apply."""

    def connect(self, calibrate: bool = True) -> None:
        if self._thread is not None:
            raise DeviceAlreadyConnectedError(f"{self} is already connected")
        from orca.api.publish import make_source
        from orca.core.hand_model import load_hand_model
        from orca.retarget import Retargeter

        overrides = [o if o.startswith("source.") else f"source.{o}" for o in self.config.source_overrides]
        self._source = make_source(self.config.source, overrides)
        model = load_hand_model(self.config.hand, side=self.config.side)
        self._retargeter = Retargeter.from_config(hand=model)
        self._action = model.neutral.copy()
        self._source.start()
        self._stop.clear()
        self._thread = threading.Thread(target=self._pump, name=f"orca-{self.config.source}", daemon=True)
        self._thread.start()

    def _pump(self) -> None:
        from orca.api.publish import paced_frames

        try:
            for frame in paced_frames(self._source, self._stop):
                if frame is not None:
                    with self._lock:
                        self._frame, self._fresh = frame, True
                        self.frames += 1
        except BaseException as e:  # noqa: BLE001 - handed to the caller's thread by get_action
            self._error = e

    def get_action(self) -> dict[str, float]:
        if self._thread is None:
            raise DeviceNotConnectedError(f"{self} is not connected: call connect() first")
        if self._error is not None:
            raise RuntimeError(f"orca_human_hand: source={self.config.source} failed: {self._error}") from self._error
        with self._lock:
            frame, fresh, self._fresh = self._frame, self._fresh, False
        if frame is not None and fresh:
            joints = self._retargeter.retarget_array(frame)
            if joints is not None:
                self._action = np.asarray(joints, dtype=np.float64)
        return dict(zip(JOINT_KEYS, self._action.tolist(), strict=True))

    def send_feedback(self, feedback: dict[str, Any]) -> None:
        """The hand trackers take no feedback."""

    def disconnect(self) -> None:
        if self._thread is None:
            raise DeviceNotConnectedError(f"{self} is not connected")
        self._stop.set()
        self._thread.join(timeout=1.0)
        try:
            self._source.stop()  # also unblocks a blocking source's read
        finally:
            self._thread.join(timeout=2.0)
            self._thread = None
