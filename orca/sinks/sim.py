"""Sink ``sim``: drives a MuJoCo-simulated Orcahand (:class:`~orca.sim.hand.SimOrcaHand`) from joint targets.

Every pipeline tick it applies the newest command and advances physics to the pipeline's clock (the simulated
clock in deterministic runs, so a run is repeatable), then publishes the observation and, when asked, camera
images on ports named after the cameras (``top``, ``wrist``) for recorders.  Headless by default; ``viewer: true``
opens MuJoCo's passive viewer where a display exists.

The scene is the task's when a sim task is selected (``task=cube`` loads the cube scene), else the hand alone.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from pydantic import Field, field_validator

from orca.core.hand import BaseHand
from orca.core.types import Image, Observation, Tactile
from orca.errors import ConfigError
from orca.pipeline.component import ComponentConfig, Inputs
from orca.pipeline.registry import register
from orca.sinks.hand_sink import HandSink

if TYPE_CHECKING:
    from orca.sim.hand import SimOrcaHand

CAMERAS = ("top", "wrist")


class SimSinkConfig(ComponentConfig):
    scene: str | None = Field(None, description="scene name or MJCF path; None = the task's scene, else hand_<side>")
    viewer: bool = Field(False, description="open MuJoCo's passive viewer (needs a display)")
    collision: str | None = Field(
        None,
        pattern="^(legacy|primitive|convex|mesh)$",
        description="the hand's collision set; None = the task's, else the scene's default",
    )
    cameras: list[str] = Field(default_factory=list, description="cameras published as Image ports: top, wrist")
    camera_width: int = Field(224, ge=16, le=1280, description="image width (px)")
    camera_height: int = Field(224, ge=16, le=960, description="image height (px)")
    camera_rate_hz: float | None = Field(30.0, gt=0, description="render at most this often (Hz); None = every tick")
    max_catchup_s: float = Field(0.1, gt=0, description="most simulated time one tick may advance (s)")
    tactile: bool = Field(False, description="fingertip touch sensors: Observation.tactile and a 'tactile' port (N)")
    episode_clock: bool = Field(
        False,
        description="restart the physics clock at every episode reset, so an episode depends on its seed "
        "alone, not on the episodes before it in the same run (sharded recording/evaluation turn it on)",
    )

    @field_validator("cameras")
    @classmethod
    def _known_cameras(cls, v: list[str]) -> list[str]:
        bad = [c for c in v if c not in CAMERAS]
        if bad:
            raise ValueError(f"unknown camera {bad[0]!r}: choose from {', '.join(CAMERAS)}")
        if len(set(v)) != len(v):
            raise ValueError("each camera may be listed once")
        return v


@register("sink", "sim")
class SimSink(HandSink):
    """Drives a SimOrcaHand in MuJoCo at the scheduler rate; publishes its observation and camera images."""

    Config = SimSinkConfig
    config: SimSinkConfig
    hand: SimOrcaHand  # what make_hand builds

    def output_ports(self) -> dict[str, type]:
        ports: dict[str, type] = {"observation": Observation}
        ports.update({cam: Image for cam in self.config.cameras})
        if self.config.tactile:
            ports["tactile"] = Tactile
        return ports

    def scene_name(self) -> str:
        if self.config.scene:
            return self.config.scene
        task = self.ctx.task or {}
        scene = task.get("scene")
        side = self.ctx.hand.side
        if scene and str(task.get("entry_point", "")).startswith("orca.sim."):
            if task.get("side", side) != side:
                raise ConfigError(
                    f"task={task.get('name')} is a {task.get('side')} hand task but hand.side={side}: "
                    f"set hand.side={task.get('side')} or pick another task"
                )
            return str(scene)
        return f"hand_{side}"

    def make_hand(self) -> BaseHand:
        from orca.sim.hand import SimOrcaHand

        collision = self.config.collision
        if collision is None and not self.config.scene:
            task = self.ctx.task or {}
            if str(task.get("entry_point", "")).startswith("orca.sim."):
                collision = task.get("collision")
        return SimOrcaHand(self.ctx.hand, scene=self.scene_name(), viewer=self.config.viewer, collision=collision,
                           tactile=self.config.tactile)  # fmt: skip

    def start(self) -> None:
        super().start()
        self._t0: float | None = None
        self._renderer: Any = None
        self._last_render = -float("inf")
        self._images: dict[str, Image] = {}
        self.physics_steps = 0
        self.renders = 0
        self.catchup_clipped = 0
        import mujoco

        self._cube_body = mujoco.mj_name2id(self.hand.mj_model, mujoco.mjtObj.mjOBJ_BODY, "cube")
        if self.config.cameras:
            self._renderer = self.hand.renderer(self.config.camera_width, self.config.camera_height)
            for cam in self.config.cameras:  # fail now, not on the first tick
                self._renderer.camera_id(cam)

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        cmd = inputs.new("command")
        if cmd is not None:
            self.hand.set_joint_positions(cmd)
            self.last_command = cmd
            self.commands += 1
        self._advance_to(t)
        out: dict[str, Any] = {}
        self._images = {}
        if self._renderer is not None:
            rate = self.config.camera_rate_hz
            if rate is None or t - self._last_render >= 1.0 / rate - 1e-9:
                self._last_render = t
                frames = self.hand.render_cameras(
                    tuple(self.config.cameras), self.config.camera_width, self.config.camera_height
                )
                self._images = {cam: Image(camera=cam, pixels=px, time=t) for cam, px in frames.items()}
                self.renders += 1
                out.update(self._images)
        out["observation"] = obs = self.observe(t)
        if obs.tactile is not None:
            out["tactile"] = obs.tactile
        return out

    def restart_clock(self) -> None:
        """Re-anchor simulated time to pipeline time at the next tick, dropping the sub-step remainder.

        With 2 ms physics steps and 30 fps frames a tick is 16.67 steps, so which ticks get 17 depends on how far
        the run has gone; after this, it depends only on ticks since the restart (an episode reset)."""
        self._t0 = None
        self.hand.reset_timing()

    def _advance_to(self, t: float) -> None:
        """Advance physics so that simulated time tracks pipeline time since the first tick."""
        if self._t0 is None:
            self._t0 = t
            self._sim_start = self.hand.sim_time
            return
        target = t - self._t0
        behind = target - (self.hand.sim_time - self._sim_start)
        if behind > self.config.max_catchup_s:  # a stalled tick must not freeze the loop with a burst of physics
            self._sim_start -= behind - self.config.max_catchup_s
            behind = self.config.max_catchup_s
            self.catchup_clipped += 1
        if behind > 0:
            self.physics_steps += self.hand.advance(behind)

    def observe(self, t: float) -> Observation:
        hand = self.hand
        extras = {"qvel": hand.get_joint_velocities()}
        cube = self._cube_body
        if cube >= 0:  # object pose (position m, quaternion w x y z) for datasets and metrics
            data = hand.mj_data
            extras["cube_pose"] = data.xpos[cube].tolist() + data.xquat[cube].tolist()
        return Observation(
            state=hand.get_joint_position(),
            action=self.last_command,
            time=t,
            task=str(self.ctx.task.get("text", "")),
            images=self._images,  # only the images rendered this tick
            extras=extras,
            tactile=hand.get_tactile_forces() if self.config.tactile else None,
        )

    def stop(self) -> None:
        self._renderer = None  # owned (and closed) by the hand
        super().stop()

    def stats(self) -> dict[str, float]:
        return {
            "commands": float(getattr(self, "commands", 0)),
            "physics_steps": float(getattr(self, "physics_steps", 0)),
            "renders": float(getattr(self, "renders", 0)),
            "sim_time_s": float(self.hand.sim_time) if getattr(self, "hand", None) is not None else 0.0,
        }
