"""Sink ``arm``: a full platform in simulation — the operator's wrist drives the arm(s), the retargeter the hand(s).

Pick the platform with the ``platform`` group (``orca run source=quest retargeter=keyvector sink=arm
platform=panda``); without one it runs the Panda with the right hand.  Inputs: ``command`` (the retargeter's
joints) and ``hand`` (the source's :class:`~orca.core.types.HandFrame`, whose ``wrist_pose`` moves the arm); both
optional, so a joint-space source alone moves just the fingers and a wrist-only source just the arm.  Output: an
:class:`~orca.core.types.Observation` whose ``state`` is the commanded hand's joints and whose ``extras`` carry each
arm's joints, targets, flange pose and the pose of the hand's wrist pivot the operator drives (``right_arm.q``,
``right_arm.target``, ``right_arm.flange``, ``right_arm.wrist``: position + quaternion), plus camera
images when ``cameras`` lists any.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from pydantic import Field

from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions
from orca.pipeline.component import ComponentConfig, Inputs, Port, RunContext, Sink
from orca.pipeline.registry import register

if TYPE_CHECKING:
    from orca.arm.envs.base import ArmTaskEnv
    from orca.core.joints import Side


class ArmSinkConfig(ComponentConfig):
    platform: Any = Field(
        None, description="the platform group's settings (name, wrist, workspace) or a platform name; None: panda"
    )
    cameras: list[str] = Field(default_factory=list, description="model cameras to render each tick (front, top...)")
    width: int | None = Field(None, ge=16, le=1920, description="image width (px); None: the task's, else 320")
    height: int | None = Field(None, ge=16, le=1080, description="image height (px); None: the task's, else 240")
    viewer: bool = Field(False, description="open MuJoCo's interactive viewer (needs a display)")


@register("sink", "arm")
class ArmSink(Sink):
    """A Panda or OpenArm platform with Orcahands, simulated, under teleoperation."""

    Config = ArmSinkConfig
    config: ArmSinkConfig
    inputs = {
        "command": Port(OrcaJointPositions, optional=True, doc="hand joint targets (rad), from the retargeter"),
        "hand": Port(HandFrame, optional=True, doc="operator hand frames; their wrist_pose drives the arm"),
    }

    def __init__(self, config: ArmSinkConfig, context: RunContext) -> None:
        super().__init__(config, context)
        from orca.arm.platforms import get_platform
        from orca.arm.teleop import PlatformOptions
        from orca.errors import ConfigError

        raw = config.platform
        if raw is None:
            raw = {}
        elif isinstance(raw, str):
            raw = {"name": raw}
        try:
            self.options = PlatformOptions.model_validate(raw)
            self.platform = get_platform(self.options.name)
        except KeyError as e:
            raise ConfigError(f"platform.name: {e.args[0]}") from None
        except ValueError as e:  # pydantic's ValidationError
            from orca.config import validation_message

            raise ConfigError(validation_message("platform", e, PlatformOptions)) from None

    def output_ports(self) -> dict[str, type]:
        """The observation, and one Image port per camera (as the ``sim`` sink publishes them)."""
        return {"observation": Observation, **{cam: Image for cam in self.config.cameras}}

    def _image_size(self) -> tuple[int, int]:
        task = dict(self.ctx.task or {})
        w = self.config.width or int(task.get("camera_width") or 320)
        h = self.config.height or int(task.get("camera_height") or 240)
        return w, h

    def _task_env(self) -> ArmTaskEnv | None:
        """The arm task named by the ``task`` group (``task=panda_stack``), whose scene the platform then runs in."""
        import importlib

        from orca.errors import ConfigError

        task = dict(self.ctx.task or {})
        entry = str(task.get("entry_point") or "")
        if not entry.startswith("orca.arm.envs."):
            return None
        module, _, cls_name = entry.partition(":")
        cls = getattr(importlib.import_module(module), cls_name)
        if self.config.platform is not None and self.platform.name != cls.platform_name:
            raise ConfigError(
                f"task={task.get('name')} runs on the {cls.platform_name} platform but platform.name is "
                f"{self.platform.name}: drop the platform override or choose {cls.platform_name}"
            )
        return cls(task=task.get("name"))

    def start(self) -> None:
        from orca.arm.platforms import get_platform
        from orca.arm.teleop import PlatformTeleop

        self.env = self._task_env()
        if self.env is not None:
            self.platform = get_platform(self.env.platform_name)
            options = self.options.model_copy(update={"name": self.platform.name})
            self.teleop = PlatformTeleop(options, control_dt=1.0 / self.ctx.rate_hz, robot=self.env.robot)
            self.env.reset(seed=self.ctx.seed)
        else:
            self.teleop = PlatformTeleop(self.options, control_dt=1.0 / self.ctx.rate_hz)
        self._renderer = None
        if self.config.cameras:
            import mujoco

            from orca.errors import ConfigError

            m = self.teleop.robot.model
            bad = [c for c in self.config.cameras if mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_CAMERA, c) < 0]
            if bad:
                have = [m.camera(i).name for i in range(m.ncam)]
                raise ConfigError(
                    f"sink.cameras: no camera {', '.join(bad)} on {self.platform.name}; it has {', '.join(have)}"
                )
            w, h = self._image_size()
            self._renderer = mujoco.Renderer(m, h, w)
        self._viewer = None
        if self.config.viewer:
            from orca.sim.viewer import open_passive_viewer

            self._viewer = open_passive_viewer(self.teleop.robot.model, self.teleop.robot.data)
        self.last_command: OrcaJointPositions | None = None
        self.commands = 0
        self.frames = 0

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        frame = inputs.new("hand")
        cmd = inputs.new("command")
        if frame is not None:
            self.frames += 1
        if cmd is not None:
            self.last_command = cmd
            self.commands += 1
        self.teleop.tick(frame=frame, hand_command=cmd, t=t, hand_side=self.hand_side)
        if self._viewer is not None:
            self._viewer.sync()
        obs = self.observe(t)
        return {"observation": obs, **obs.images}

    @property
    def hand_side(self) -> Side:
        return self.options.hand_side or (
            self.ctx.hand.side if self.ctx.hand.side in self.platform.sides else self.teleop.hand_side
        )

    def observe(self, t: float) -> Observation:
        import numpy as np

        robot = self.teleop.robot
        side = self.hand_side
        arm = robot.arm(side)
        state = (
            OrcaJointPositions.from_array(robot.hand_q(side), model=self.ctx.hand, rom="clamp")
            if arm.has_hand
            else OrcaJointPositions({})
        )
        extras: dict[str, np.ndarray] = {}
        for s, ctrl in self.teleop.controllers.items():
            pos, quat = robot.flange_pose(s)
            extras[f"{s}_arm.q"] = robot.arm_q(s)
            extras[f"{s}_arm.target"] = ctrl.q_cmd.copy()
            extras[f"{s}_arm.flange"] = np.concatenate([pos, quat])
            wpos, wquat = robot.control_pose(s)
            extras[f"{s}_arm.wrist"] = np.concatenate([wpos, wquat])
            if s != side and robot.arm(s).has_hand:
                extras[f"{s}_hand.q"] = robot.hand_q(s)
        if self.env is not None:
            reward, success, _, _ = self.env.evaluate()
            extras["reward"] = np.array([reward])
            extras["success"] = np.array([float(success)])
        images: dict[str, Image] = {}
        if self._renderer is not None:
            for cam in self.config.cameras:
                self._renderer.update_scene(robot.data, camera=cam)
                images[cam] = Image(cam, self._renderer.render(), t)
        return Observation(
            state=state,
            action=self.last_command,
            time=t,
            images=images,
            extras=extras,
            task=str(self.ctx.task.get("text", "")),
        )

    def reset_episode(self, seed: int, t: float = 0.0) -> None:
        """A new episode: the task's seeded reset (objects placed, robot home) or, without a task, the robot home;
        the wrist controllers forget their anchors (the next frame re-anchors)."""
        if self.env is not None:
            self.env.reset(seed=int(seed))
        self.teleop.reset(robot=self.env is None)
        self.last_command = None
        self.episodes = getattr(self, "episodes", 0) + 1

    def safe_stop(self) -> None:
        teleop = getattr(self, "teleop", None)
        if teleop is not None:
            teleop.hold()

    def stop(self) -> None:
        viewer, renderer = getattr(self, "_viewer", None), getattr(self, "_renderer", None)  # None if start failed
        env = getattr(self, "env", None)
        if viewer is not None:
            viewer.close()
            self._viewer = None
        if renderer is not None:
            renderer.close()
            self._renderer = None
        if env is not None:
            env.close()

    def stats(self) -> dict[str, float]:
        out = {"commands": float(getattr(self, "commands", 0)), "frames": float(getattr(self, "frames", 0))}
        teleop = getattr(self, "teleop", None)
        if teleop is not None:
            for s, c in teleop.controllers.items():
                out[f"{s}_anchors"] = float(c.anchors)
                out[f"{s}_ik_error_mm"] = 1e3 * c.last_ik_error
        return out
