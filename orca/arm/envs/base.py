"""The common part of the arm tasks: a platform model plus task objects, joint-target actions, rendering.

A task subclasses :class:`ArmTaskEnv` and says what to add to the scene (:meth:`ArmTaskEnv.build_task`, on
MuJoCo's own ``MjSpec``, which edits the composed platform file as it is), how to place things on reset, and how
to score a state.  The base class owns the rest, so every arm task behaves the same way:

* **action**: joint position targets (rad), for each arm of the platform in its order (``platform.sides``): the
  arm's 7 joints then the hand's 17 (:data:`orca.core.joints.JOINT_NAMES` order); a Box over the servo ranges,
  clipped.
* **observation**: float32, the robot's joint positions and velocities (same order as the action), each palm's
  position, then the task's object features (:meth:`ArmTaskEnv.task_observation`).
* **time**: ``frame_skip`` physics steps of 2 ms per env step; ``max_episode_steps`` truncates.
* **render**: ``rgb_array`` (headless, EGL on Linux) or ``human`` (MuJoCo's passive viewer).
"""

from __future__ import annotations

from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

import orca.sim  # noqa: F401 - chooses the headless GL backend before mujoco loads
from orca.arm.platforms import Platform, get_platform
from orca.arm.robot import ArmRobot, platform_mjcf_path
from orca.sim.viewer import has_display, open_passive_viewer

#: ``human`` is offered only where a window can open, so a headless checker never tries it
RENDER_MODES = (["human"] if has_display() else []) + ["rgb_array"]


class ArmTaskEnv(gym.Env):
    """Base of the arm-platform tasks."""

    metadata: dict[str, Any] = {"render_modes": RENDER_MODES, "render_fps": 50}  # render_fps set per instance
    #: platform name (orca.arm.platforms)
    platform_name: ClassVar[str] = "panda_right"
    #: instruction text (datasets and language-conditioned policies)
    task_text: str = ""
    default_camera: ClassVar[str] = "front"
    default_episode_steps: ClassVar[int] = 400

    def __init__(
        self,
        render_mode: str | None = None,
        frame_skip: int | None = None,
        max_episode_steps: int | None = None,
        width: int = 480,
        height: int = 360,
        camera: str | None = None,
        task: str | None = None,
    ) -> None:
        import mujoco

        # conf/task/<task>.yaml supplies the defaults (rates, length, text); explicit arguments win
        spec_task = None
        if task is not None:
            from orca.sim.tasks import load_task

            spec_task = load_task(task)
            self.task_text = spec_task.text or self.task_text
        frame_skip = frame_skip or (spec_task.frame_skip if spec_task else 10)
        if max_episode_steps is None:
            max_episode_steps = (spec_task.max_episode_steps if spec_task else None) or self.default_episode_steps

        if render_mode == "human" and not has_display():
            raise ValueError("render_mode='human' needs a display (none here): use render_mode='rgb_array'")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, not {render_mode!r}")
        if frame_skip < 1:
            raise ValueError(f"frame_skip must be at least 1, got {frame_skip}")
        self._mj = mujoco
        self.render_mode = render_mode
        self.frame_skip = int(frame_skip)
        self.max_episode_steps = int(max_episode_steps)
        self.width, self.height = int(width), int(height)
        self.camera = camera or self.default_camera
        self.platform: Platform = get_platform(self.platform_name)

        spec = mujoco.MjSpec.from_file(str(platform_mjcf_path(self.platform.name)))
        for key in list(spec.keys):  # task objects add free joints: the platform's home key no longer fits
            spec.delete(key)
        self.build_task(spec)
        self.model = spec.compile()
        self.data = mujoco.MjData(self.model)
        self.robot = ArmRobot(self.platform, self.model, self.data)
        self.dt = float(self.model.opt.timestep) * self.frame_skip
        self.metadata = {**self.metadata, "render_fps": int(round(1.0 / self.dt))}

        order = []
        for side in self.platform.sides:
            a = self.robot.arm(side)
            order += [*a.actuators, *a.hand_actuators]
        self._act = np.array(order, dtype=np.intp)
        rng = self.model.actuator_ctrlrange[self._act]
        self.action_space: spaces.Box = spaces.Box(
            rng[:, 0].astype(np.float32), rng[:, 1].astype(np.float32), dtype=np.float32
        )
        self._qadr = np.concatenate(
            [np.concatenate([self.robot.arm(s).qadr, self.robot.arm(s).hand_qadr]) for s in self.platform.sides]
        )
        self._dadr = np.concatenate(
            [np.concatenate([self.robot.arm(s).dadr, self.robot.arm(s).hand_dadr]) for s in self.platform.sides]
        )
        self._palms = [self.robot.arm(s).palm_site for s in self.platform.sides]
        self.bind_task()
        self.robot.reset_home()
        self.reset_task(np.random.default_rng(0))
        mujoco.mj_forward(self.model, self.data)
        n = self._observe().shape[0]
        self.observation_space = spaces.Box(-np.inf, np.inf, shape=(n,), dtype=np.float32)
        self._steps = 0
        self._renderer: Any = None
        self._viewer: Any = None

    # --- what a task provides ---------------------------------------------------------------------------------
    def build_task(self, spec: Any) -> None:
        """Add the task's bodies, sites and cameras to ``spec`` (a ``mujoco.MjSpec`` of the platform)."""

    def bind_task(self) -> None:
        """Look up the task's ids in the compiled model (``self.model``)."""

    def id(self, kind: str, name: str) -> int:
        """Id of a named body/joint/site/geom of the compiled model."""
        obj = getattr(self._mj.mjtObj, f"mjOBJ_{kind.upper()}")
        i = self._mj.mj_name2id(self.model, obj, name)
        if i < 0:
            raise KeyError(f"the task model has no {kind} '{name}'")
        return int(i)

    def reset_task(self, rng: np.random.Generator) -> None:
        """Place the task's objects (the robot is already at home)."""

    def task_observation(self) -> np.ndarray:
        return np.zeros(0)

    def evaluate(self) -> tuple[float, bool, bool, dict[str, Any]]:
        """``(reward, success, failed, info)`` for the current state."""
        return 0.0, False, False, {}

    # --- gymnasium API ------------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        self.robot.reset_home()
        self.reset_task(self.np_random)
        self._mj.mj_forward(self.model, self.data)
        self._steps = 0
        _, success, _, info = self.evaluate()
        if self.render_mode == "human":
            self.render()
        return self._observe(), {**info, "is_success": success}

    def step(self, action: np.ndarray):
        a: np.ndarray = np.asarray(action, dtype=np.float64).reshape(-1)
        if a.shape != self.action_space.shape:
            raise ValueError(f"action must have shape {self.action_space.shape}, got {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("action holds NaN or inf")
        a = np.clip(a, self.action_space.low, self.action_space.high)
        self.data.ctrl[self._act] = a
        self._mj.mj_step(self.model, self.data, nstep=self.frame_skip)
        self._steps += 1
        reward, success, failed, info = self.evaluate()
        terminated = bool(success or failed)
        truncated = bool(self._steps >= self.max_episode_steps and not terminated)
        if self.render_mode == "human":
            self.render()
        return self._observe(), float(reward), terminated, truncated, {**info, "is_success": success}

    def _observe(self) -> np.ndarray:
        d = self.data
        parts = [d.qpos[self._qadr], d.qvel[self._dadr]]
        parts += [d.site_xpos[s] for s in self._palms]
        parts.append(self.task_observation())
        return np.concatenate(parts).astype(np.float32)

    def home_action(self) -> np.ndarray:
        """The action that holds the robot at home (arms home, hands neutral)."""
        out = []
        for side in self.platform.sides:
            a = self.robot.arm(side)
            out += [a.home, a.hand_home]
        return np.concatenate(out).astype(np.float32)

    def render(self):
        if self.render_mode is None:
            gym.logger.warn("render() called without a render_mode; pass render_mode='rgb_array' or 'human'")
            return None
        if self.render_mode == "human":
            if self._viewer is None:
                self._viewer = open_passive_viewer(self.model, self.data)
            self._viewer.sync()
            return None
        if self._renderer is None:
            self._renderer = self._mj.Renderer(self.model, self.height, self.width)
        self._renderer.update_scene(self.data, camera=self.camera)
        return self._renderer.render()

    def close(self) -> None:
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None

    # --- helpers for tasks --------------------------------------------------------------------------------------
    def body_pose(self, body: int) -> tuple[np.ndarray, np.ndarray]:
        return self.data.xpos[body].copy(), self.data.xquat[body].copy()

    def set_free_body(self, joint: int, pos: np.ndarray, quat: np.ndarray) -> None:
        adr = self.model.jnt_qposadr[joint]
        self.data.qpos[adr : adr + 3] = pos
        self.data.qpos[adr + 3 : adr + 7] = quat
        dadr = self.model.jnt_dofadr[joint]
        self.data.qvel[dadr : dadr + 6] = 0.0


def yaw_quat(yaw: float) -> np.ndarray:
    return np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])


def tilt(quat: np.ndarray) -> float:
    """Angle (rad) between a body's z axis and the world's up."""
    _w, x, y, _z = quat
    zz = 1 - 2 * (x * x + y * y)
    return float(np.arccos(np.clip(zz, -1.0, 1.0)))
