"""Task descriptions (``conf/task/*.yaml``): the one place env ids, rates, cameras, lengths and task text live.

The Gymnasium ids ``orca.sim`` registers, the scene a ``sink=sim`` pipeline loads under ``task=cube``, and the
task text a recorder stores all come from these files, so they cannot disagree.
"""

from __future__ import annotations

import math
from functools import cache
from pathlib import Path
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from orca.core.joints import Side
from orca.errors import ConfigError


class RewardSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    alignment: float = 0.5
    height: float = 0.1
    height_span_m: float = Field(0.06, gt=0)
    drop: float = 1.0


class ResetSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    cube_xy_jitter_m: float = Field(0.004, ge=0)
    cube_yaw: str = Field("random", pattern="^(random|fixed)$")
    initial_red_face: str = Field("down", pattern="^(down|random)$")
    hand_noise_rad: float = Field(0.02, ge=0)
    settle_steps: int = Field(25, ge=0)


def _range(lo: float, hi: float):
    return Field((lo, hi), description="uniform range (lo, hi)")


class RandomizeSpec(BaseModel):
    """Domain randomisation, drawn at every reset from the env's seeded RNG (``reset(seed=...)``); off by default.

    Scales multiply the scene's nominal values; ranges are uniform.  See docs/sim.md."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    enabled: bool = False
    friction: tuple[float, float] = _range(0.7, 1.3)  # sliding friction of every geom
    object_mass: tuple[float, float] = _range(0.8, 1.2)  # the task object's mass (cube)
    object_size: tuple[float, float] = _range(0.95, 1.05)  # the task object's size (cube edge)
    actuator_gain: tuple[float, float] = _range(0.8, 1.2)  # servo position gain kp
    actuator_force: tuple[float, float] = _range(0.8, 1.2)  # servo force (torque) limit
    joint_damping: tuple[float, float] = _range(0.7, 1.3)
    action_latency_steps: tuple[int, int] = (0, 2)  # control periods an action waits (inclusive)
    camera_pos_m: float = Field(0.005, ge=0)  # ± per axis, every camera
    camera_rot_rad: float = Field(0.02, ge=0)  # ± about a random axis, every camera
    light: tuple[float, float] = _range(0.7, 1.3)  # brightness of the lights and the headlight

    @model_validator(mode="after")
    def _ranges(self) -> RandomizeSpec:
        for name in (
            "friction",
            "object_mass",
            "object_size",
            "actuator_gain",
            "actuator_force",
            "joint_damping",
            "light",
            "action_latency_steps",
        ):
            lo, hi = getattr(self, name)
            if not 0 <= lo <= hi:
                raise ValueError(f"{name} must be a range 0 <= lo <= hi, not {[lo, hi]}")
        return self


class TaskSpec(BaseModel):
    """One ``conf/task/<name>.yaml``.  Unknown keys are kept (other packages' tasks add their own)."""

    model_config = ConfigDict(extra="allow", frozen=True)

    name: str
    text: str = ""
    env_id: str | None = None
    entry_point: str | None = None
    side: Side = "right"
    scene: str | None = None
    #: the hand's collision set (legacy | primitive | convex | mesh); None: the scene's default (docs/sim.md)
    collision: str | None = Field(None, pattern="^(legacy|primitive|convex|mesh)$")
    fps: float = Field(100.0, gt=0)
    frame_skip: int = Field(5, ge=1)
    render_fps: float = Field(30.0, gt=0)
    cameras: tuple[str, ...] = ("top", "wrist")
    camera_width: int = Field(224, ge=16, le=1280)
    camera_height: int = Field(224, ge=16, le=960)
    max_episode_steps: int | None = Field(None, ge=1)
    success_angle_deg: float = Field(15.0, gt=0, lt=180)
    drop_height_m: float = 0.12
    reward: RewardSpec = RewardSpec()
    reset: ResetSpec = ResetSpec()
    randomize: RandomizeSpec = RandomizeSpec()

    @property
    def success_angle(self) -> float:
        """Success threshold in radians."""
        return math.radians(self.success_angle_deg)


def _task_dir() -> Path:
    from orca.paths import conf_dir

    return conf_dir() / "task"


def parse_task(raw: dict[str, Any], where: str) -> TaskSpec:
    try:
        return TaskSpec.model_validate(raw)
    except ValidationError as e:
        err = e.errors()[0]
        key = ".".join(str(p) for p in err["loc"])
        raise ConfigError(f"{where}: task.{key}: {err['msg']}") from None


@cache
def load_task(name: str) -> TaskSpec:
    """``conf/task/<name>.yaml`` as a validated :class:`TaskSpec`."""
    import yaml

    path = _task_dir() / f"{name}.yaml"
    if not path.is_file():
        have = ", ".join(sorted(p.stem for p in _task_dir().glob("*.yaml")))
        raise ConfigError(f"no task '{name}': choose one of {have}")
    raw = yaml.safe_load(path.read_text()) or {}
    raw.setdefault("name", name)
    return parse_task(raw, str(path))


def sim_tasks() -> list[TaskSpec]:
    """Every task whose environment lives in ``orca.sim`` (those ``import orca.sim`` registers)."""
    out = []
    for path in sorted(_task_dir().glob("*.yaml")):
        task = load_task(path.stem)
        if task.env_id and task.entry_point and task.entry_point.startswith("orca.sim."):
            out.append(task)
    return out
