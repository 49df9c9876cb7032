"""``OrcaHand`` as a LeRobot ``Robot``: the real, simulated or mock Orcahand behind LeRobot's robot interface.

Features are ``<joint>.pos`` for orca's joints (radians, canonical order; see :mod:`lerobot_robot_orca.features`)
and the camera names, so ``lerobot-record`` writes a 17-d ``observation.state``/``action`` in the same order as
``orca record`` and ``observation.images.<camera>`` images (the ``wrist`` camera no longer shadows the ``wrist``
joint).  The simulated hand advances its
physics by the wall-clock time between observations (capped), so LeRobot's fixed-rate loops see a hand that moves
in real time whatever their fps.
"""

from __future__ import annotations

import time
from functools import cached_property
from pathlib import Path
from typing import Any

import numpy as np
from lerobot.cameras.utils import make_cameras_from_configs
from lerobot.robots.robot import Robot
from lerobot.robots.utils import ensure_safe_goal_position
from lerobot.utils.errors import DeviceAlreadyConnectedError, DeviceNotConnectedError

from lerobot_robot_orca.config_orca_hand import OrcaHandConfig
from lerobot_robot_orca.features import JOINT_KEYS, joint_of
from orca.core.joints import JOINT_NAMES

#: the longest stretch of simulated time one observation catches up on (s): a paused loop does not fast-forward
MAX_SIM_CATCH_UP_S = 0.1


def _port_label(config: OrcaHandConfig) -> str:
    return config.port if config.port != "auto" else "the detected port"


class OrcaHand(Robot):
    """The Orcahand in LeRobot: ``--robot.type=orca_hand --robot.backend=sim|real|mock``."""

    config_class = OrcaHandConfig
    name = "orca_hand"

    def __init__(self, config: OrcaHandConfig) -> None:
        super().__init__(config)
        self.config = config
        self.cameras = make_cameras_from_configs(config.cameras) if config.backend == "real" else {}
        self.hand: Any = None  # the orca hand (OrcaHand, SimOrcaHand or MockOrcaHand) once connected
        self._goal: np.ndarray | None = None
        self._last_obs_t: float | None = None

    # --- schema (valid before connecting) --------------------------------------------------------------------
    @cached_property
    def _camera_shapes(self) -> dict[str, tuple[int, int, int]]:
        if self.config.backend == "sim":
            return {c: (self.config.camera_height, self.config.camera_width, 3) for c in self.config.sim_cameras}
        return {name: (cfg.height, cfg.width, 3) for name, cfg in self.config.cameras.items()}

    @property
    def observation_features(self) -> dict:
        return {**{k: float for k in JOINT_KEYS}, **self._camera_shapes}

    @property
    def action_features(self) -> dict:
        return {k: float for k in JOINT_KEYS}

    # --- lifecycle ---------------------------------------------------------------------------------------------
    @property
    def is_connected(self) -> bool:
        return self.hand is not None and self.hand.is_connected() and all(c.is_connected for c in self.cameras.values())

    def connect(self, calibrate: bool = True) -> None:
        if self.hand is not None:
            raise DeviceAlreadyConnectedError(f"{self} is already connected")
        hand = self._make_hand()
        ok, message = hand.connect()
        if not ok:
            raise ConnectionError(f"orca_hand: {message}")
        self.hand = hand
        if not self.is_calibrated and calibrate:
            self.calibrate()
        if self.is_calibrated:  # an uncalibrated real hand stays limp (lerobot-calibrate connects it that way)
            self.configure()
        for cam in self.cameras.values():
            cam.connect()

    def _make_hand(self) -> Any:
        cfg = self.config
        if cfg.backend == "sim":
            from orca.sim.hand import SimOrcaHand

            return SimOrcaHand(hand=cfg.hand, side=cfg.side, scene=f"{cfg.scene}_{cfg.side}")
        if cfg.backend == "mock":
            from orca.hands.mock import MockOrcaHand

            return MockOrcaHand(hand=cfg.hand, side=cfg.side)
        from orca.hardware.hand import OptionNames
        from orca.hardware.hand import OrcaHand as SerialOrcaHand

        names = OptionNames(port="--robot.port=<device>", calibration="--robot.calibration_dir=<folder>")
        return SerialOrcaHand(
            hand=cfg.hand,
            side=cfg.side,
            port=cfg.port,
            baudrate=cfg.baudrate,
            calibration_path=self._calibration_path,
            option_names=names,
        )

    @property
    def _calibration_path(self) -> Path | None:
        """An explicit ``--robot.calibration_dir`` holds ``<id>.yaml``; otherwise orca's own store, so that
        ``orca calibrate`` and ``lerobot-calibrate`` share one calibration."""
        if self.config.calibration_dir is None:
            return None
        return Path(self.config.calibration_dir) / f"{self.id or 'orca_hand'}.yaml"

    @property
    def is_calibrated(self) -> bool:
        if self.hand is None or self.config.backend != "real":
            return self.config.backend != "real"
        return bool(self.hand.is_calibrated())

    def calibrate(self) -> None:
        """Real hand: orca's range-of-motion calibration (drives each joint into its stops; saved atomically)."""
        if self.hand is None:
            raise DeviceNotConnectedError(f"{self} is not connected: call connect() first")
        if self.config.backend == "real":
            self.hand.calibrate()

    def configure(self) -> None:
        """Torque on, holding where the joints are (the simulated and mock hands start that way)."""
        self._require()
        self.hand.enable_torque()
        self._goal = self._present()

    def disconnect(self) -> None:
        if self.hand is None:
            raise DeviceNotConnectedError(f"{self} is not connected")
        try:
            for cam in self.cameras.values():
                if cam.is_connected:
                    cam.disconnect()
        finally:
            hand, self.hand = self.hand, None
            hand.disconnect()  # torque off first, then close

    # --- data ---------------------------------------------------------------------------------------------------
    def get_observation(self) -> dict[str, Any]:
        self._require()
        if self.config.backend == "sim":
            now = time.monotonic()
            if self._last_obs_t is not None:
                self.hand.advance(min(now - self._last_obs_t, MAX_SIM_CATCH_UP_S))
            self._last_obs_t = now
        obs: dict[str, Any] = dict(zip(JOINT_KEYS, self._present().tolist(), strict=True))
        if self.config.backend == "sim" and self.config.sim_cameras:
            obs.update(
                self.hand.render_cameras(
                    tuple(self.config.sim_cameras), width=self.config.camera_width, height=self.config.camera_height
                )
            )
        for name, cam in self.cameras.items():
            obs[name] = cam.async_read()
        return obs

    def send_action(self, action: dict[str, Any]) -> dict[str, Any]:
        """Joint targets (rad) by ``<joint>.pos`` key; joints left out keep their last target.  Returns what was
        sent: clamped to ``max_relative_target`` from the present position and into the joints' range of motion."""
        self._require()
        unknown = sorted(k for k in action if joint_of(k) is None)
        if unknown:
            hint = f" (write '{unknown[0]}.pos')" if unknown[0] in JOINT_NAMES else ""
            raise ValueError(
                f"orca_hand: action key '{unknown[0]}' is not an Orcahand joint{hint}; keys: {', '.join(JOINT_KEYS)}"
            )
        goal = self._goal.copy() if self._goal is not None else self._present()
        for i, key in enumerate(JOINT_KEYS):
            if key in action:
                goal[i] = float(action[key])
        if not np.all(np.isfinite(goal)):
            raise ValueError("orca_hand: the action holds a NaN or infinite joint target; nothing was sent")
        if self.config.max_relative_target is not None:
            present = self._present()
            safe = ensure_safe_goal_position(
                {j: (float(goal[i]), float(present[i])) for i, j in enumerate(JOINT_NAMES)},
                float(self.config.max_relative_target),
            )
            goal = np.array([safe[j] for j in JOINT_NAMES])
        model = self.hand.model
        goal = np.clip(goal, model.lower, model.upper)
        self.hand.set_joint_positions(goal)
        self._goal = goal
        return dict(zip(JOINT_KEYS, goal.tolist(), strict=True))

    def _present(self) -> np.ndarray:
        return np.asarray(self.hand.get_joint_positions_array(), dtype=np.float64)

    def _require(self) -> None:
        if self.hand is None:
            raise DeviceNotConnectedError(f"{self} is not connected: call connect() first")
        if not self.is_calibrated:
            raise ConnectionError(
                f"orca_hand: the hand on {_port_label(self.config)} has no calibration "
                f"({self.hand.calibration_path}): run `lerobot-calibrate --robot.type=orca_hand --robot.backend=real` "
                "or `orca calibrate` first"
            )
