"""A whole platform driven by an operator: wrist poses move the arms (IK), retargeted joints move the hands.

The operator's ``wrist_pose`` is the pose of their wrist with the palm's orientation, so the IK drives the robot
hand's matching frame (``<side>_hand/wrist_site``: the wrist pivot, turning with the palm) with the hand's own
wrist joint held at its commanded angle.  The robot palm then turns as the operator's does, whether the retargeter
also flexes the hand's wrist or not (no double counting), and the arm makes up the rest.

:class:`PlatformTeleop` is the piece the ``arm`` pipeline sink wraps, kept free of the pipeline so scripts and tests
can drive a platform directly::

    teleop = PlatformTeleop(PlatformOptions(name="panda"))
    teleop.tick(frame=hand_frame, hand_command=joints, t=t)      # one control period

Frames are routed by handedness: a right-hand frame drives the right arm.  A platform with one arm follows
whichever hand the operator uses.
"""

from __future__ import annotations

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from orca.arm.ik import DLSIK
from orca.arm.platforms import get_platform
from orca.arm.robot import ArmRobot
from orca.arm.wrist import WristControlConfig, WristController
from orca.core.joints import Side
from orca.core.types import HandFrame, OrcaJointPositions


class Workspace(BaseModel):
    """Where the wrist may go: a box about the arm's base (world axes, m) and a reach from its shoulder."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    min: tuple[float, float, float]
    max: tuple[float, float, float]
    reach: float = Field(gt=0)


class PlatformOptions(BaseModel):
    """The ``platform`` config group: which platform, and how the operator drives it."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    name: str = Field("panda_right", description="panda_right | panda_bimanual | openarm_bimanual (or an alias)")
    title: str = ""
    hand_side: Side | None = Field(None, description="the hand the retargeter's joints drive (default: hand.side)")
    wrist: WristControlConfig = Field(default_factory=WristControlConfig)
    workspace: Workspace | None = Field(None, description="flange limits; default: the arm's own")


class PlatformTeleop:
    """Runs a platform's simulation under operator control, one control period per :meth:`tick`."""

    def __init__(
        self, options: PlatformOptions | None = None, *, control_dt: float = 0.01, robot: ArmRobot | None = None
    ) -> None:
        self.options = options or PlatformOptions()
        platform = get_platform(self.options.name)
        fresh = robot is None
        self.robot = robot or ArmRobot(platform)
        self.platform = self.robot.platform
        self.control_dt = control_dt
        step = float(self.robot.model.opt.timestep)
        self.substeps = max(1, round(control_dt / step))
        if fresh:  # a robot handed in (a task's scene) is already placed by its owner
            self.robot.reset_home()
        self.controllers: dict[Side, WristController] = {}
        for side, arm in self.robot.arms.items():
            spec = arm.mount.arm
            ws = self.options.workspace or Workspace(min=spec.workspace_min, max=spec.workspace_max, reach=spec.reach)
            base = np.asarray(arm.mount.pos, dtype=np.float64)
            cfg = self.options.wrist.model_copy(
                update={
                    "workspace_min": tuple(base + ws.min),
                    "workspace_max": tuple(base + ws.max),
                    "reach": ws.reach,
                }
            )
            site = self.robot.model.site(arm.control_site).name
            ik = DLSIK(self.robot.model, site, arm.mount.joint_names, cfg.ik, rest=arm.home)
            ik.set_configuration(self.robot.data.qpos)
            shoulder = self._shoulder(side)
            self.controllers[side] = WristController(ik, arm.home, arm.mount.arm.velocity, cfg, shoulder=shoulder)
        self._hand_q: dict[Side, np.ndarray] = {s: a.hand_home.copy() for s, a in self.robot.arms.items()}
        self.ticks = 0

    def _shoulder(self, side: Side) -> np.ndarray:
        """World position of the first joint's link frame (it lies on joint 1's axis, so it never moves)."""
        import mujoco

        arm = self.robot.arm(side)
        body = mujoco.mj_name2id(self.robot.model, mujoco.mjtObj.mjOBJ_BODY, f"{arm.mount.prefix}/link1")
        return self.robot.data.xpos[body].copy()

    @property
    def hand_side(self) -> Side:
        side = self.options.hand_side
        if side is not None:
            return side
        return self.platform.sides[-1] if "right" not in self.platform.sides else "right"

    def controller_for(self, handedness: Side) -> WristController | None:
        if handedness in self.controllers:
            return self.controllers[handedness]
        if len(self.controllers) == 1:
            return next(iter(self.controllers.values()))
        return None

    def reset(self, robot: bool = True) -> None:
        """Arms home (``robot``: also reset the simulation), controllers unanchored, hands neutral."""
        if robot:
            self.robot.reset_home()
        for side, c in self.controllers.items():
            c.reset(self.robot.arm(side).home)
        self._hand_q = {s: a.hand_home.copy() for s, a in self.robot.arms.items()}
        self.ticks = 0

    def tick(
        self,
        frame: HandFrame | None = None,
        hand_command: OrcaJointPositions | None = None,
        t: float | None = None,
        hand_side: Side | None = None,
    ) -> None:
        """One control period: route the newest wrist pose to its arm, the newest joints to their hand, then step
        the physics for ``control_dt``."""
        now = self.ticks * self.control_dt if t is None else t
        target_ctrl = None
        if frame is not None and frame.wrist_pose is not None:
            target_ctrl = self.controller_for(frame.handedness)
        if hand_command is not None:
            side = hand_side or self.hand_side
            arm = self.robot.arm(side)
            if arm.has_hand:
                q = hand_command.filled_from(self._hand_q[side]).as_array()
                self._hand_q[side] = q
                self.robot.set_hand_targets(side, q)
        for side, ctrl in self.controllers.items():
            arm = self.robot.arm(side)
            if arm.has_hand:  # the IK sees the commanded hand wrist angle: the palm, not the flange, follows
                ctrl.ik.data.qpos[arm.hand_qadr] = self._hand_q[side]
            pose = frame.wrist_pose if (frame is not None and ctrl is target_ctrl) else None
            epoch = frame.epoch if frame is not None else 0
            q = ctrl.update(pose, now, self.control_dt, epoch)
            self.robot.set_arm_targets(side, q)
        self.robot.step(self.substeps)
        self.ticks += 1

    def hold(self) -> None:
        """Servo every joint to where it is now (a safe stop: nothing keeps moving)."""
        d = self.robot.data
        for side, arm in self.robot.arms.items():
            d.ctrl[arm.actuators] = d.qpos[arm.qadr]
            self.controllers[side].reset(d.qpos[arm.qadr])
            if arm.has_hand:
                d.ctrl[arm.hand_actuators] = d.qpos[arm.hand_qadr]
