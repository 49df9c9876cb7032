"""The hand interface: one set of calls for the mock, the simulated and the real hand.

Code written against :class:`BaseHand` (a teleop sink, a policy rollout, a calibration check) runs unchanged on
all three.  Subclasses implement four primitives (``_connect``, ``_disconnect``, ``_read_positions``,
``_write_positions``); everything users call — ROM clamping, interpolated moves, named poses, neutral — lives
here once, so no backend can forget to clamp.
"""

from __future__ import annotations

import abc
import time
from collections.abc import Mapping, Sequence

import numpy as np

from orca.core.hand_model import HandModel, load_hand_model
from orca.core.joints import JOINT_INDEX, JOINT_NAMES, Side, unknown_joint_message
from orca.core.types import OrcaJointPositions

PoseLike = OrcaJointPositions | Mapping[str, float] | np.ndarray | Sequence[float]


class HandNotConnectedError(RuntimeError):
    """A call that needs the hand was made before ``connect()``."""


class BaseHand(abc.ABC):
    """Common behaviour of every Orcahand backend (radians, canonical joint order)."""

    def __init__(self, model: HandModel | None = None, *, hand: str = "dynamixel", side: Side = "right") -> None:
        self.model: HandModel = model if model is not None else load_hand_model(hand, side=side)
        self._connected = False
        self._torque = False
        self._named: dict[str, np.ndarray] = {
            name: self.model.named_pose(name) for name in ("neutral", *self.model.named_poses_deg)
        }

    # --- primitives a backend implements ------------------------------------------------------------------
    @abc.abstractmethod
    def _connect(self) -> None: ...

    @abc.abstractmethod
    def _disconnect(self) -> None: ...

    @abc.abstractmethod
    def _read_positions(self) -> np.ndarray:
        """(17,) measured joint positions, radians, canonical order."""

    @abc.abstractmethod
    def _write_positions(self, q: np.ndarray) -> None:
        """Command (17,) joint targets (already clamped into the ROM)."""

    def _set_torque(self, enabled: bool) -> None:  # noqa: B027 - backends without torque control keep this
        """Switch motor torque; the default backend has nothing to switch."""

    # --- lifecycle ----------------------------------------------------------------------------------------
    def connect(self) -> tuple[bool, str]:
        """Open the link to the hand.  Idempotent, and never stiffens the hand (torque stays as it was)."""
        if not self._connected:
            self._connect()
            self._connected = True
        return True, f"{type(self).__name__} connected"

    def disconnect(self) -> None:
        """Torque off, then close.  Safe to call twice."""
        if self._connected:
            try:
                self.disable_torque()
            finally:
                self._disconnect()
                self._connected = False

    def is_connected(self) -> bool:
        return self._connected

    def __enter__(self) -> BaseHand:
        self.connect()
        return self

    def __exit__(self, *exc: object) -> None:
        self.disconnect()

    def _require_connected(self) -> None:
        if not self._connected:
            raise HandNotConnectedError(f"{type(self).__name__} is not connected: call connect() first")

    # --- torque -----------------------------------------------------------------------------------------
    def enable_torque(self) -> None:
        self._require_connected()
        self._set_torque(True)
        self._torque = True

    def disable_torque(self) -> None:
        if self._connected:
            self._set_torque(False)
        self._torque = False

    @property
    def torque_enabled(self) -> bool:
        return self._torque

    def init_joints(self, move_to_neutral: bool = True) -> None:
        """Torque on and (by default) move to neutral: the usual first call after ``connect()``."""
        self.connect()
        self.enable_torque()
        if move_to_neutral:
            self.set_neutral_position()

    # --- state ------------------------------------------------------------------------------------------
    def get_joint_position(self) -> OrcaJointPositions:
        """Measured joint positions (radians)."""
        self._require_connected()
        return OrcaJointPositions.from_array(self._read_positions(), model=self.model, rom="clamp")

    def get_joint_positions_array(self) -> np.ndarray:
        self._require_connected()
        return np.asarray(self._read_positions(), dtype=np.float64).copy()

    # --- commands ---------------------------------------------------------------------------------------
    def _target_array(self, pose: PoseLike) -> np.ndarray:
        """A full (17,) target from any pose-like input: missing joints keep their current value; ROM clamp."""
        if isinstance(pose, OrcaJointPositions):
            arr = pose.as_array()
        elif isinstance(pose, Mapping):
            bad = [k for k in pose if k not in JOINT_INDEX]
            if bad:
                raise ValueError(unknown_joint_message(bad))
            arr = np.full(len(JOINT_NAMES), np.nan)
            for k, v in pose.items():
                arr[JOINT_INDEX[k]] = np.nan if v is None else float(v)
        else:
            arr = np.asarray(pose, dtype=np.float64).reshape(-1)
            if arr.shape[0] != len(JOINT_NAMES):
                raise ValueError(
                    f"a joint array needs {len(JOINT_NAMES)} values in canonical order, got {arr.shape[0]}"
                )
            arr = arr.copy()
        if np.any(np.isinf(arr)):
            raise ValueError("joint targets must be finite")
        missing = np.isnan(arr)
        if missing.any():
            arr[missing] = self._read_positions()[missing]
        return np.clip(arr, self.model.lower, self.model.upper)

    def set_joint_positions(self, pose: PoseLike, num_steps: int = 1, step_size: float = 0.01) -> None:
        """Move to ``pose`` (ROM-clamped), linearly interpolated over ``num_steps`` steps ``step_size`` s apart."""
        self._require_connected()
        target = self._target_array(pose)
        if num_steps <= 1:
            self._write_positions(target)
            return
        start = np.clip(self._read_positions(), self.model.lower, self.model.upper)
        for k in range(1, num_steps + 1):
            self._write_positions(start + (target - start) * (k / num_steps))
            if k < num_steps:
                self._sleep(step_size)

    def _sleep(self, seconds: float) -> None:
        """Wait between interpolation steps; the simulated hand advances physics instead."""
        time.sleep(seconds)

    def pose_from_fractions(self, fractions: Mapping[str, float]) -> OrcaJointPositions:
        """A pose from 0..1 fractions of each joint's range of motion (0 = lower limit, 1 = upper)."""
        bad = [k for k in fractions if k not in JOINT_INDEX]
        if bad:
            raise ValueError(unknown_joint_message(bad))
        out = {}
        for j, f in fractions.items():
            if not 0.0 <= f <= 1.0:
                raise ValueError(f"fraction for {j} must lie in [0, 1], got {f}")
            lo, hi = self.model.rom[JOINT_INDEX[j]]
            out[j] = lo + f * (hi - lo)
        return OrcaJointPositions.from_dict(out, model=self.model)

    # --- named poses ------------------------------------------------------------------------------------
    @property
    def named_positions(self) -> tuple[str, ...]:
        return tuple(self._named)

    def register_position(self, name: str, pose: PoseLike) -> None:
        if isinstance(pose, OrcaJointPositions) and not pose.is_complete:
            pose = pose.filled_from(self.model.neutral)
        arr = pose.as_array() if isinstance(pose, OrcaJointPositions) else self._full_from(pose)
        self._named[name] = np.clip(arr, self.model.lower, self.model.upper)

    def _full_from(self, pose: PoseLike) -> np.ndarray:
        if isinstance(pose, Mapping):
            return (
                OrcaJointPositions.from_dict(pose, model=self.model, rom="clamp")
                .filled_from(self.model.neutral)
                .as_array()
            )
        return np.asarray(pose, dtype=np.float64).reshape(len(JOINT_NAMES))

    def remove_position(self, name: str) -> None:
        if name == "neutral":
            raise ValueError("the neutral pose cannot be removed")
        self._named.pop(name, None)

    def set_named_position(self, name: str, num_steps: int = 50, step_size: float = 0.01) -> None:
        if name not in self._named:
            raise KeyError(f"unknown pose '{name}': known poses are {', '.join(self._named)}")
        self.set_joint_positions(self._named[name], num_steps=num_steps, step_size=step_size)

    def play_named_positions(
        self,
        names: Sequence[str],
        cycles: int = 1,
        num_steps: int = 50,
        step_size: float = 0.01,
        return_to_neutral: bool = True,
    ) -> None:
        for _ in range(cycles):
            for name in names:
                self.set_named_position(name, num_steps=num_steps, step_size=step_size)
        if return_to_neutral:
            self.set_neutral_position(num_steps=num_steps, step_size=step_size)

    def set_neutral_position(self, num_steps: int = 50, step_size: float = 0.01) -> None:
        """Move to neutral in position control, clamped into the ROM on every step (never overruns a stop)."""
        self.set_joint_positions(self._named["neutral"], num_steps=num_steps, step_size=step_size)

    def set_zero_position(self, num_steps: int = 50, step_size: float = 0.01) -> None:
        self.set_joint_positions(np.zeros(len(JOINT_NAMES)), num_steps=num_steps, step_size=step_size)

    # --- safe state ---------------------------------------------------------------------------------------
    def hold(self) -> None:
        """Hold the current measured position (used by watchdogs and on pipeline shutdown)."""
        if self._connected:
            self._write_positions(np.clip(self._read_positions(), self.model.lower, self.model.upper))
