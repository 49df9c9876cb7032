"""Source ``expert``: demonstrations without a headset, by planning on the simulator's own physics.

For the cube task the expert is a sampling-based model-predictive controller (predictive sampling): every tick it
reads the privileged simulator state from the sink's observation (``extras['qpos']``/``extras['qvel']``: hand
joints, cube pose and velocities), rolls ``samples`` perturbed copies of its current joint-target plan forward
``horizon_s`` seconds in a private copy of the same MuJoCo scene (``mujoco.rollout``, threaded C), and sends the
first targets of the cheapest plan.  The cost is the task itself: the red face's misalignment with world up, the
cube's distance from the palm centre, a large penalty for dropping it, and a small one for jerky targets.

The commands it produces are ordinary 17-joint targets at the pipeline rate, so a recorder stores them exactly like
teleoperated ones, and the sink executes them exactly like a policy's.  The planner is slower than real time on
small machines (about 0.15 s per tick on 2 cores with the defaults); ``orca record source=expert`` therefore runs
the pipeline in deterministic (simulated-time) mode.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from pydantic import Field

from orca.core.types import Observation, OrcaJointPositions
from orca.errors import ConfigError, OrcaError
from orca.pipeline.component import ComponentConfig, Inputs, Port, RunContext, Source
from orca.pipeline.registry import register


class ExpertConfig(ComponentConfig):
    samples: int = Field(32, ge=2, description="plans rolled out per tick (the current one included)")
    horizon_s: float = Field(0.4, gt=0, description="how far ahead each plan is simulated (s)")
    noise_rad: float = Field(0.35, gt=0, description="std of the perturbation of each plan knot (rad)")
    threads: int = Field(2, ge=1, description="rollout threads")
    stuck_s: float = Field(
        1.5, gt=0, description="no progress for this long: explore harder (noise x stuck_gain) until progress"
    )
    stuck_gain: float = Field(2.0, ge=1, description="noise multiplier while stuck (1 = off)")
    knot_every: int = Field(
        3, ge=1, description="ticks between plan knots (linear in between): smoother targets than 1 knot per tick"
    )
    plan_timestep_s: float | None = Field(
        None, gt=0, description="physics step of the planning copy (s); coarser = faster plans; None = the scene's"
    )
    scene: str | None = Field(None, description="MuJoCo scene to plan in; None = the task's scene")
    w_align: float = Field(1.0, ge=0, description="weight of 1 - cos(red face to up)")
    w_position: float = Field(2000.0, ge=0, description="weight of the squared xy distance from the palm centre")
    w_drop: float = Field(50.0, ge=0, description="cost per step with the cube below drop_height_m")
    w_smooth: float = Field(0.01, ge=0, description="weight of squared target changes between knots")
    drop_height_m: float = Field(0.13, description="below this cube height the plan counts as a drop (m)")


@register("source", "expert")
class ExpertSource(Source):
    """Predictive-sampling expert for in-hand cube reorientation (privileged sim state; see module docstring)."""

    Config = ExpertConfig
    config: ExpertConfig
    inputs = {"observation": Port(Observation, feedback=True, doc="the sink's last observation (privileged extras)")}
    outputs = {"joints": OrcaJointPositions}
    #: a scripted demonstrator: `orca record` runs it in simulated time and keeps successful episodes only
    demonstrator = True

    def __init__(self, config: ExpertConfig, context: RunContext) -> None:
        super().__init__(config, context)
        task = dict(context.task or {})
        name = task.get("name")
        if name not in ("cube",) and config.scene is None:
            raise ConfigError(
                f"source=expert knows the cube task only (task={name or 'none'}): run with task=cube, or give "
                "source.scene for a cube scene"
            )
        self.scene = config.scene or str(task.get("scene") or "cube_right")
        self.planner: CubePlanner | None = None
        self._reset_t = -math.inf
        self._rng = np.random.default_rng(context.seed)
        self.plans = 0
        #: ``() -> (qpos, qvel)`` reading the simulator directly (wired by `orca record`); else the observation's
        #: extras are used
        self.state_provider: Any = None

    def start(self) -> None:
        try:
            from orca.sim.physics import load_model
        except ImportError as e:
            raise OrcaError(f"source=expert needs orca.sim (the simulator) to plan: {e}") from None
        model = load_model(self.scene)
        self.planner = CubePlanner.for_rate(model, self.config, self.ctx.rate_hz)

    def reset_episode(self, seed: int, t: float = 0.0) -> None:
        """A new episode: forget the plan, reseed, and ignore observations from before the reset."""
        self._rng = np.random.default_rng(seed)
        self._reset_t = t
        if self.planner is not None:
            self.planner.plan = None

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        obs = inputs.get("observation")
        if obs is None or obs.time <= self._reset_t + 1e-9:
            return None  # nothing observed since the reset yet: the sink holds its last command
        assert self.planner is not None
        if self.state_provider is not None:
            qpos, qvel = self.state_provider()
        else:
            qpos, qvel = privileged_state(obs, self.planner.model)
        ctrl = self.planner.step(qpos, qvel, obs.state.as_array(), self._rng)
        self.plans += 1
        return {"joints": OrcaJointPositions.from_array(ctrl, model=self.ctx.hand, rom="clamp")}

    def stats(self) -> dict[str, float]:
        p = self.planner
        return {"plans": float(self.plans), "plan_ms": float(p.last_ms) if p else 0.0}


def privileged_state(obs: Observation, model: Any) -> tuple[np.ndarray, np.ndarray]:
    """(qpos, qvel) of the whole scene from an observation's extras (``qpos``/``qvel``, or a 51-d ``env_obs``)."""
    ex = obs.extras
    if "qpos" in ex and "qvel" in ex:
        qpos, qvel = np.asarray(ex["qpos"]), np.asarray(ex["qvel"])
    else:
        flat = next((np.asarray(ex[k]) for k in ("env_obs", "obs", "state") if k in ex), None)
        if flat is None or flat.shape[0] < model.nq + model.nv:
            raise OrcaError(
                "source=expert needs the simulator's privileged state in the observation (extras 'qpos' and "
                f"'qvel'; got {', '.join(ex) or 'no extras'}): run it with sink=sim"
            )
        qpos, qvel = flat[: model.nq], flat[model.nq : model.nq + model.nv]
    if qpos.shape[0] != model.nq or qvel.shape[0] != model.nv:
        raise OrcaError(
            f"the observation's state has {qpos.shape[0]} positions / {qvel.shape[0]} velocities but the expert's "
            f"scene has {model.nq}/{model.nv}: give source.scene the scene the sink simulates"
        )
    return qpos, qvel


class CubePlanner:
    """Predictive sampling over joint-target plans: knots every ``knot_every`` ticks, linear in between.

    The first knot is pinned to the target sent last, so consecutive commands differ by about
    ``noise_rad / knot_every`` at most: demonstrations stay smooth enough to learn from.
    """

    def __init__(self, model: Any, config: ExpertConfig, substeps: int) -> None:
        import mujoco

        self.model = model
        self.config = config
        self.substeps = substeps
        self.ticks = max(2, round(config.horizon_s / (substeps * model.opt.timestep)))
        self.every = int(config.knot_every)
        # knot j sits at tick -1 + j * every (tick -1: the target sent last; tick 0: the one sent now)
        self.n_knots = int(np.ceil((self.ticks + 1) / self.every)) + 1
        self.knot_t = -1.0 + self.every * np.arange(self.n_knots)
        self.tick_t = np.arange(self.ticks, dtype=np.float64)
        i = np.clip(np.searchsorted(self.knot_t, self.tick_t, side="right") - 1, 0, self.n_knots - 2)
        w = (self.tick_t - self.knot_t[i]) / self.every
        # per-tick targets = interp @ knots: (ticks, n_knots) linear-interpolation weights
        self.interp = np.zeros((self.ticks, self.n_knots))
        self.interp[np.arange(self.ticks), i] = 1.0 - w
        self.interp[np.arange(self.ticks), i + 1] = w
        self.lo = model.actuator_ctrlrange[:, 0].copy()
        self.hi = model.actuator_ctrlrange[:, 1].copy()
        self.datas = [mujoco.MjData(model) for _ in range(config.threads)]
        self._data = mujoco.MjData(model)
        self.spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
        self.nstate = mujoco.mj_stateSize(model, self.spec)
        try:
            jid = model.joint("cube").id
        except KeyError:
            raise OrcaError(
                "the expert's scene has no free joint named 'cube': give source.scene a cube scene"
            ) from None
        self.cube_adr = int(model.jnt_qposadr[jid])
        self.palm_xy = np.zeros(2)
        #: the best per-tick targets of the last plan (ticks, nu); None before the first tick of an episode
        self.plan: np.ndarray | None = None
        self._best_cost = np.inf  # lowest per-step task cost seen this episode
        self._since_progress = 0  # ticks since it last improved
        self.stuck_ticks = max(1, round(config.stuck_s / (substeps * model.opt.timestep)))
        self.weights = np.linspace(0.5, 1.5, self.ticks * substeps)
        self.last_ms = 0.0

    @classmethod
    def for_rate(cls, model: Any, config: ExpertConfig, rate_hz: float) -> CubePlanner:
        """A planner whose knots last one tick of a pipeline running at ``rate_hz``."""
        if config.plan_timestep_s is not None:
            model.opt.timestep = config.plan_timestep_s  # a private copy: the sink's simulation is untouched
        substeps = max(1, round(1.0 / (rate_hz * model.opt.timestep)))
        return cls(model, config, substeps=substeps)

    def cost(self, states: np.ndarray) -> np.ndarray:
        """Per-step cost (N, T) of rolled-out states (N, T, nstate; FULLPHYSICS: time, qpos, ...)."""
        c = self.config
        qp = states[..., 1 : 1 + self.model.nq]
        pos = qp[..., self.cube_adr : self.cube_adr + 3]
        quat = qp[..., self.cube_adr + 3 : self.cube_adr + 7]
        x, y = quat[..., 1], quat[..., 2]
        align = 1.0 - 2.0 * (x * x + y * y)  # world z of the cube's local +z (the red face's normal)
        dxy = pos[..., :2] - self.palm_xy
        return (
            c.w_align * (1.0 - align)
            + c.w_position * np.sum(dxy * dxy, axis=-1)
            + c.w_drop * (pos[..., 2] < c.drop_height_m)
        )

    @property
    def stuck(self) -> bool:
        """No progress on the task cost for ``stuck_s``: the plan sits in a local minimum."""
        return self._since_progress >= self.stuck_ticks

    def step(self, qpos: np.ndarray, qvel: np.ndarray, current: np.ndarray, rng: np.random.Generator) -> np.ndarray:
        import time

        import mujoco
        from mujoco import rollout

        started = time.perf_counter()
        m, d = self.model, self._data
        d.qpos[:] = qpos
        d.qvel[:] = qvel
        if self.plan is None:
            self._best_cost, self._since_progress = np.inf, 0
            start = np.clip(np.where(np.isnan(current), 0.0, current), self.lo, self.hi)
            self.plan = np.tile(start, (self.ticks + 1, 1))  # tick -1 .. ticks-1: hold still
        # the nominal: last plan shifted one tick (tick -1 = the target sent last), sampled at the knots
        nominal = self.plan
        idx = np.clip(np.round(self.knot_t).astype(int) + 1, 0, nominal.shape[0] - 1)
        knots = nominal[idx]
        state = np.empty(self.nstate)
        mujoco.mj_getState(m, d, state, self.spec)
        n = self.config.samples
        sigma = self.config.noise_rad * (self.config.stuck_gain if self.stuck else 1.0)
        noise = rng.normal(0.0, sigma, (n, self.n_knots, m.nu))
        noise[0] = 0.0  # the current plan competes too
        noise[:, 0] = 0.0  # the first knot is the target already sent
        cand_knots = np.clip(knots[None] + noise, self.lo, self.hi)
        cand = np.einsum("tk,nku->ntu", self.interp, cand_knots)  # (n, ticks, nu) per-tick targets
        ctrl = np.repeat(cand, self.substeps, axis=1)
        states, _ = rollout.rollout([m] * n, self.datas, np.tile(state, (n, 1)), ctrl)
        costs = self.cost(states)
        now = float(costs[0, 0])  # the task cost right after this tick, on the current plan
        if now < self._best_cost - 0.02:
            self._best_cost, self._since_progress = now, 0
        else:
            self._since_progress += 1
        total = (costs * self.weights).sum(axis=1)
        total += self.config.w_smooth * np.sum(np.diff(cand, axis=1) ** 2, axis=(1, 2))
        best = cand[int(np.argmin(total))]
        self.plan = np.vstack([best, best[-1:]])  # next tick: row 0 (this target) becomes tick -1
        self.last_ms = (time.perf_counter() - started) * 1e3
        return best[0].copy()
