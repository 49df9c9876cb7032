"""Wrist control: the operator's wrist pose (``HandFrame.wrist_pose``) → arm joint targets, through the IK.

Teleoperation is *relative*: when the controller anchors, it pairs the operator's wrist pose with the robot's
current flange pose; afterwards the flange moves by the operator's displacement (scaled) and turns by the
operator's rotation, both expressed in the robot's world frame.  So the operator may stand anywhere and hold the
hand however is comfortable, and re-anchoring (the clutch) lets them walk the arm across a workspace larger than
their reach or fix a drifted posture:

* **clutch** — released, the arm holds still whatever the operator does; engaged again, it re-anchors at the
  current poses, so nothing jumps.  Losing tracking for longer than ``lost_timeout_s`` releases the clutch
  automatically; a frame after that re-engages it.
* **recentre** — a source bumps ``HandFrame.epoch`` (the Quest's recentre gesture) or code calls
  :meth:`WristController.recentre`: re-anchor now; ``home=True`` first drives the arm back to its home posture.

Each tick the target is clamped into the workspace (an axis-aligned box and a reach sphere about the shoulder),
solved by :class:`orca.arm.ik.DLSIK` from the last command (warm start), and the step towards the solution is
scaled so no joint exceeds ``speed_fraction`` of its published speed limit.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import numpy.typing as npt
from pydantic import BaseModel, ConfigDict, Field, field_validator

from orca.arm.ik import DLSIK, IKConfig
from orca.core.types import Pose

#: Operator world (OpenXR: x right, y up, z backwards) → robot world (x forward, y left, z up), for an operator
#: who stands behind the robot facing the way it faces.
OPENXR_TO_ROBOT = np.array([[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, 1.0, 0.0]])


class WristControlConfig(BaseModel):
    """How the operator's wrist drives one arm."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    scale: float = Field(1.0, gt=0, le=5.0, description="robot metres per operator metre")
    follow_orientation: bool = Field(True, description="turn the flange with the wrist (False: position only)")
    speed_fraction: float = Field(0.5, gt=0, le=1.0, description="fraction of the published joint speeds to use")
    lost_timeout_s: float = Field(0.5, gt=0, description="release the clutch after this long without a wrist pose")
    operator_yaw_deg: float = Field(
        0.0, description="where the operator faces, about the vertical, relative to the robot (0: the same way)"
    )
    workspace_min: tuple[float, float, float] | None = Field(None, description="world box lower corner (m)")
    workspace_max: tuple[float, float, float] | None = Field(None, description="world box upper corner (m)")
    reach: float | None = Field(None, gt=0, description="max flange distance from the shoulder (m)")
    ik_iters: int = Field(8, ge=1, description="IK iterations per tick (warm-started from the last command)")
    ik: IKConfig = Field(default_factory=IKConfig)

    @field_validator("workspace_max")
    @classmethod
    def _box(cls, v, info):
        lo = info.data.get("workspace_min")
        if v is not None and lo is not None and not all(h > low for h, low in zip(v, lo, strict=True)):
            raise ValueError(f"workspace_max {v} must exceed workspace_min {lo} on every axis")
        return v

    def operator_to_robot(self) -> np.ndarray:
        c, s = np.cos(np.radians(self.operator_yaw_deg)), np.sin(np.radians(self.operator_yaw_deg))
        yaw = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return yaw @ OPENXR_TO_ROBOT


def _quat_to_mat(q: np.ndarray) -> np.ndarray:
    import mujoco

    m = np.empty(9)
    mujoco.mju_quat2Mat(m, np.asarray(q, dtype=np.float64))
    return m.reshape(3, 3)


def _mat_to_quat(r: np.ndarray) -> np.ndarray:
    import mujoco

    q = np.empty(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(r, dtype=np.float64).reshape(9))
    return q


@dataclass
class _Anchor:
    op_pos: np.ndarray
    op_rot: np.ndarray
    robot_pos: np.ndarray
    robot_rot: np.ndarray


class WristController:
    """Drives one arm from a stream of operator wrist poses."""

    def __init__(
        self,
        ik: DLSIK,
        home: npt.ArrayLike,
        velocity_limits: npt.ArrayLike,
        config: WristControlConfig | None = None,
        shoulder: npt.ArrayLike | None = None,
    ) -> None:
        self.ik = ik
        self.config = config or WristControlConfig()
        self.home = np.clip(np.asarray(home, dtype=np.float64), ik.lower, ik.upper)
        self.vmax = np.asarray(velocity_limits, dtype=np.float64) * self.config.speed_fraction
        self.shoulder = None if shoulder is None else np.asarray(shoulder, dtype=np.float64)
        self.map = self.config.operator_to_robot()
        self.q_cmd = self.home.copy()
        self._anchor: _Anchor | None = None
        self._engaged = True
        self._going_home = False
        self._epoch: int | None = None
        self._last_seen: float | None = None
        self.anchors = 0
        self.last_target: np.ndarray | None = None
        self.last_ik_error = 0.0

    # --- operator controls ------------------------------------------------------------------------------
    def reset(self, q: npt.ArrayLike | None = None) -> None:
        """Start over from ``q`` (default: home): no anchor, clutch engaged."""
        self.q_cmd = np.clip(
            np.asarray(q if q is not None else self.home, dtype=np.float64), self.ik.lower, self.ik.upper
        )
        self._anchor = None
        self._engaged = True
        self._going_home = False
        self._epoch = None
        self._last_seen = None

    @property
    def engaged(self) -> bool:
        return self._engaged

    @property
    def anchored(self) -> bool:
        return self._anchor is not None

    def clutch(self, engaged: bool) -> None:
        """Release (False) to hold the arm still; engage (True) to follow again from where things are now."""
        if engaged and not self._engaged:
            self._anchor = None  # re-anchor on the next pose
        self._engaged = engaged

    def recentre(self, home: bool = False) -> None:
        """Re-anchor at the current poses; with ``home`` drive the arm back to its home posture first."""
        self._anchor = None
        self._going_home = home

    # --- the tick ---------------------------------------------------------------------------------------------
    def update(self, pose: Pose | None, t: float, dt: float, epoch: int = 0) -> np.ndarray:
        """Advance one tick of ``dt`` seconds at time ``t``; ``pose`` is the newest operator wrist pose (None when
        none arrived this tick).  Returns the arm joint targets (rad)."""
        cfg = self.config
        if pose is not None:
            if self._last_seen is not None and t - self._last_seen > cfg.lost_timeout_s:
                self._anchor = None  # tracking came back after a gap: re-anchor instead of jumping
            self._last_seen = t
            if self._epoch is not None and epoch != self._epoch:
                self._anchor = None
            self._epoch = epoch
        elif self._last_seen is not None and t - self._last_seen > cfg.lost_timeout_s:
            self._anchor = None

        if self._going_home:
            done = self._move_towards(self.home, dt)
            if done:
                self._going_home = False
            return self.q_cmd.copy()
        if pose is None or not self._engaged:
            return self.q_cmd.copy()

        op_pos = np.asarray(pose.position, dtype=np.float64)
        op_rot = _quat_to_mat(pose.quaternion)
        if self._anchor is None:
            pos, quat = self.ik.forward(self.q_cmd)
            self._anchor = _Anchor(op_pos, op_rot, pos, _quat_to_mat(quat))
            self.anchors += 1
        a = self._anchor
        target_pos = a.robot_pos + cfg.scale * (self.map @ (op_pos - a.op_pos))
        target_pos = self.clamp_workspace(target_pos)
        target_quat = None
        if cfg.follow_orientation:
            delta = self.map @ (op_rot @ a.op_rot.T) @ self.map.T
            target_quat = _mat_to_quat(delta @ a.robot_rot)
        self.last_target = target_pos
        res = self.ik.solve(target_pos, target_quat, self.q_cmd, max_iters=cfg.ik_iters)
        self.last_ik_error = res.pos_error
        self._move_towards(res.q, dt)
        return self.q_cmd.copy()

    def clamp_workspace(self, p: np.ndarray) -> np.ndarray:
        cfg = self.config
        out = np.asarray(p, dtype=np.float64)
        if cfg.workspace_min is not None:
            out = np.maximum(out, cfg.workspace_min)
        if cfg.workspace_max is not None:
            out = np.minimum(out, cfg.workspace_max)
        if cfg.reach is not None and self.shoulder is not None:
            d = out - self.shoulder
            n = float(np.linalg.norm(d))
            if n > cfg.reach:
                out = self.shoulder + d * (cfg.reach / n)
        return out

    def _move_towards(self, q_goal: np.ndarray, dt: float) -> bool:
        """Step the command towards ``q_goal`` under the speed limits (direction kept); True when there."""
        dq = np.clip(q_goal, self.ik.lower, self.ik.upper) - self.q_cmd
        limit = self.vmax * max(dt, 0.0)
        with np.errstate(divide="ignore", invalid="ignore"):
            ratio = np.where(np.abs(dq) > 0, limit / np.abs(dq), np.inf)
        s = min(1.0, float(np.min(ratio)))
        self.q_cmd = self.q_cmd + dq * s
        return s >= 1.0
