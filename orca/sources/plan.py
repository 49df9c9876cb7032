"""Source ``plan``: a demonstrator that plays one joint-target plan, the same way from every episode's reset.

Behaviour cloning from a handful of demonstrations works when the demonstrator is consistent: the same strategy,
the same timing, smooth targets from similar states.  A sampling-based planner (``source=expert``) explores with
noise and finds a different strategy every episode; this source instead plays a plan that was optimised offline,
once, to succeed from the task's whole reset distribution (``experiments/cube_plan.py``: predictive sampling on
the knots of a piecewise-linear plan, scored over batches of seeded resets).  Every demonstration is then the same
motion, as a practised human operator's would be, and a policy only has to learn one trajectory and its phase.

A plan file (``.npz``, see :class:`JointPlan`) holds knots of 17 joint targets (radians, canonical joint order)
``knot_period_s`` apart; targets are linear between knots and hold the last knot after the end.  The plan's clock
starts on the first tick after an episode's reset (``reset_episode``, wired by ``orca record`` / the episode
service), so recorded episodes are aligned.  The shipped plans live in ``models/plans/<task>_<side>.npz``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from pydantic import Field

from orca.core.joints import JOINT_NAMES, NUM_JOINTS
from orca.core.types import Observation, OrcaJointPositions
from orca.errors import ConfigError
from orca.pipeline.component import ComponentConfig, Inputs, Port, RunContext, Source
from orca.pipeline.registry import register


@dataclass(frozen=True)
class JointPlan:
    """Knots of joint targets (K, 17; rad, canonical order) ``knot_period_s`` apart, linear in between."""

    knots: np.ndarray
    knot_period_s: float
    meta: dict[str, Any] = field(default_factory=dict)

    def __post_init__(self) -> None:
        k = np.asarray(self.knots, dtype=np.float64)
        if k.ndim != 2 or k.shape[1] != NUM_JOINTS or k.shape[0] < 2:
            raise ConfigError(f"a joint plan needs at least 2 knots of {NUM_JOINTS} joint targets, got {k.shape}")
        if not np.all(np.isfinite(k)):
            raise ConfigError("a joint plan's knots must be finite joint targets (rad)")
        if not (self.knot_period_s > 0 and math.isfinite(self.knot_period_s)):
            raise ConfigError(f"a joint plan's knot_period_s must be > 0 s, got {self.knot_period_s}")
        object.__setattr__(self, "knots", k)

    @property
    def duration_s(self) -> float:
        """Time of the last knot (s); targets hold it afterwards."""
        return (len(self.knots) - 1) * self.knot_period_s

    def at(self, elapsed_s: float) -> np.ndarray:
        """Targets (17,) ``elapsed_s`` seconds into the plan (the first knot before 0, the last after the end)."""
        u = min(max(elapsed_s / self.knot_period_s, 0.0), len(self.knots) - 1.0)
        i = min(int(u), len(self.knots) - 2)
        w = u - i
        return (1.0 - w) * self.knots[i] + w * self.knots[i + 1]

    def sample(self, n_ticks: int, rate_hz: float) -> np.ndarray:
        """Targets (n_ticks, 17) at ticks ``0, 1/rate_hz, ...`` (what the source sends tick by tick)."""
        return np.stack([self.at(k / rate_hz) for k in range(n_ticks)])

    def save(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        meta: dict[str, Any] = {k: np.asarray(v) for k, v in self.meta.items()}  # (savez's own kwargs are not arrays)
        np.savez(path, knots=self.knots, knot_period_s=np.float64(self.knot_period_s),
                 joint_names=np.asarray(JOINT_NAMES), **meta)  # fmt: skip

    @classmethod
    def load(cls, path: Path) -> JointPlan:
        if not path.is_file():
            raise ConfigError(
                f"source.plan: no plan file at {path}: give the path of a .npz made by experiments/cube_plan.py"
            )
        try:
            with np.load(path, allow_pickle=False) as f:
                names = tuple(str(n) for n in f["joint_names"])
                knots, period = f["knots"], float(f["knot_period_s"])
                meta = {k: f[k].item() if f[k].ndim == 0 else f[k].tolist() for k in f.files
                        if k not in ("knots", "knot_period_s", "joint_names")}  # fmt: skip
        except (OSError, ValueError, KeyError) as e:
            raise ConfigError(
                f"source.plan: {path} is not a joint plan (.npz with knots, knot_period_s, joint_names): {e}"
            ) from None
        if names != JOINT_NAMES:
            raise ConfigError(f"source.plan: {path} orders its joints {names[:3]}...; plans use orca's canonical order")
        return cls(knots=knots, knot_period_s=period, meta=meta)


def shipped_plan_path(task: str, side: str) -> Path:
    """Where the package keeps the plan of ``task`` for a ``side`` hand (``models/plans/<task>_<side>.npz``)."""
    from orca.paths import models_dir

    return models_dir() / "plans" / f"{task}_{side}.npz"


class PlanConfig(ComponentConfig):
    plan: str | None = Field(None, description="plan file (.npz); None = the task's shipped plan (models/plans/)")
    time_scale: float = Field(
        1.0, gt=0.1, le=10, description="plays the plan this many times faster (1 = as optimised)"
    )


@register("source", "plan")
class PlanSource(Source):
    """Plays a joint-target plan from each episode's reset (see the module docstring)."""

    Config = PlanConfig
    config: PlanConfig
    inputs = {"observation": Port(Observation, optional=True, feedback=True, doc="the sink's last observation")}
    outputs = {"joints": OrcaJointPositions}
    #: a scripted demonstrator: `orca record` may run it in simulated time and keep successful episodes only
    demonstrator = True

    def __init__(self, config: PlanConfig, context: RunContext) -> None:
        super().__init__(config, context)
        task = dict(context.task or {})
        if config.plan is not None:
            path = Path(config.plan).expanduser()
        else:
            name = task.get("name")
            if not name:
                raise ConfigError("source=plan needs a task (task=cube) or a plan file (source.plan=PATH.npz)")
            path = shipped_plan_path(str(name), str(task.get("side") or context.hand.side))
            if not path.is_file():
                raise ConfigError(f"source=plan: task={name} ships no plan ({path}): give source.plan=PATH.npz")
        self.path = path
        self.plan = JointPlan.load(path)
        self._reset_t = -math.inf
        self._t0: float | None = None
        self.episodes = 0

    def reset_episode(self, seed: int, t: float = 0.0) -> None:
        """A new episode: the plan starts again on the first tick that observes the reset scene."""
        self._reset_t = t
        self._t0 = None
        self.episodes += 1

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        obs = inputs.get("observation")
        if self._t0 is None:
            if obs is not None and obs.time <= self._reset_t + 1e-9:
                return None  # the sink has not shown the reset scene yet: it holds the reset pose
            self._t0 = t
        q = self.plan.at((t - self._t0) * self.config.time_scale)
        return {"joints": OrcaJointPositions.from_array(q, model=self.ctx.hand, rom="clamp")}

    def stats(self) -> dict[str, float]:
        return {"episodes": float(self.episodes)}
