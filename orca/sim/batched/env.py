"""Batched, jit-compiled versions of the Gymnasium envs on MuJoCo MJX (JAX): thousands of hands per call on a GPU.

Each batched env is built *from* its CPU twin (:mod:`orca.sim.envs`): it instantiates the Gymnasium env once and
hands that env's compiled MuJoCo model (the same ``models/mjcf`` scene, the same physics copy without the purely
visual geoms) to :func:`mujoco.mjx.put_model`, and takes the joint ranges, start pose and task constants from it.
There is no second hand model and no second copy of the task definitions.

The API is functional, one env at a time (``reset(key)``, ``step(state, action)``); :meth:`MjxSimEnv.batch` gives
the ``jit(vmap(...))`` forms.  Actions are the Gymnasium env's: 17 joint position targets (rad, canonical order),
clamped into the range of motion exactly like MuJoCo's actuator ctrlrange.  One step is ``frame_skip`` physics
steps of 2 ms.  Truncation (``max_episode_steps``) is left to the caller (brax's episode wrapper in training).

Needs the ``rl`` extra (``jax``, ``mujoco-mjx``); nothing on the CLI start-up path imports this module.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, NamedTuple

import numpy as np

from orca.errors import OrcaError
from orca.sim.tasks import TaskSpec


def require_mjx() -> tuple[Any, Any]:
    """``(jax, mujoco.mjx)``, or a one-line error naming the extra to install."""
    try:
        import jax
        from mujoco import mjx
    except ImportError as e:
        raise OrcaError(
            f"the batched (MJX) envs need JAX and MuJoCo MJX ({e.name} is missing): install orca's rl extra, "
            "`uv pip install -e '.[rl]'`"
        ) from None
    return jax, mjx


class BatchedState(NamedTuple):
    """One env's state (a leading batch axis when vmapped)."""

    data: Any  # mjx.Data
    obs: Any
    reward: Any
    done: Any  # terminated (success or drop); truncation is the caller's
    metrics: dict[str, Any]
    steps: Any


class MjxSimEnv:
    """The hand alone (``OrcaHandRight-v1``'s twin): observation hand qpos 17 + qvel 17, reward 0, never done."""

    #: the Gymnasium env class this batched env mirrors
    cpu_env_class: str = "orca.sim.envs.hand:OrcaHandRight"

    def __init__(self, task: str | TaskSpec | None = None) -> None:
        import importlib

        jax, mjx = require_mjx()
        import jax.numpy as jnp

        module, _, name = self.cpu_env_class.partition(":")
        cpu_cls = getattr(importlib.import_module(module), name)
        self.cpu = cpu_cls(task=task) if task is not None else cpu_cls()
        self.task: TaskSpec = self.cpu.task
        self.mj_model = self.cpu.model
        self._jax, self._mjx, self._jnp = jax, mjx, jnp
        self.mx = mjx.put_model(self.mj_model)
        self.frame_skip = int(self.cpu.frame_skip)
        self.dt = float(self.cpu.dt)
        self.nu = len(self.cpu._lo)
        self.lower = jnp.asarray(self.cpu._lo64)
        self.upper = jnp.asarray(self.cpu._hi64)
        self.nominal = jnp.asarray(self.cpu.nominal_hand_pose())
        self.hand_noise = float(self.cpu._default_hand_noise())
        self._setup()
        obs = self.cpu._obs()
        self.observation_size = int(obs.shape[0])
        self.action_size = self.nu

    def _setup(self) -> None:
        """Task constants (subclasses)."""

    # --- the pieces subclasses specialise ------------------------------------------------------------------
    def _initial_qpos(self, key: Any) -> tuple[Any, Any]:
        """(qpos of the whole scene, hand ctrl) of a fresh episode."""
        jnp = self._jnp
        q = self.nominal + self.hand_noise * self._jax.random.normal(key, (self.nu,), dtype=self.nominal.dtype)
        q = jnp.clip(q, self.lower, self.upper)
        return q, q

    def _settle_steps(self) -> int:
        return 0

    def observe(self, data: Any) -> Any:
        jnp = self._jnp
        return jnp.concatenate((data.qpos[: self.nu], data.qvel[: self.nu]))

    def evaluate(self, data: Any) -> tuple[Any, Any, dict[str, Any]]:
        """(reward, terminated, metrics) of a state."""
        zero = self._jnp.zeros((), dtype=data.qpos.dtype)
        return zero, zero > 1.0, {}

    # --- the functional API ----------------------------------------------------------------------------------
    def state_from_data(self, data: Any) -> BatchedState:
        """A state around ``data`` (for a given initial state: see :meth:`data_from_cpu`)."""
        reward, done, metrics = self.evaluate(data)
        return BatchedState(data, self.observe(data), reward, done, metrics, self._jnp.zeros((), dtype=np.int32))

    def reset(self, key: Any) -> BatchedState:
        """A fresh episode drawn from the task's reset randomisation (``conf/task/<name>.yaml`` ``reset``)."""
        mjx, jax = self._mjx, self._jax
        qpos, ctrl = self._initial_qpos(key)
        data = mjx.make_data(self.mx)
        data = data.replace(qpos=qpos.astype(data.qpos.dtype), ctrl=ctrl.astype(data.ctrl.dtype))
        data = mjx.forward(self.mx, data)
        settle = self._settle_steps()
        if settle > 0:
            data = jax.lax.fori_loop(0, settle, lambda _, d: mjx.step(self.mx, d), data)
            data = data.replace(time=self._jnp.zeros_like(data.time))
        return self.state_from_data(data)

    def step(self, state: BatchedState, action: Any) -> BatchedState:
        """Apply 17 joint targets (rad), run ``frame_skip`` physics steps, observe, score."""
        mjx, jax, jnp = self._mjx, self._jax, self._jnp
        data = state.data
        ctrl = jnp.clip(jnp.asarray(action, dtype=data.ctrl.dtype), self.lower, self.upper)
        data = data.replace(ctrl=data.ctrl.at[: self.nu].set(ctrl))
        data = jax.lax.fori_loop(0, self.frame_skip, lambda _, d: mjx.step(self.mx, d), data)
        reward, done, metrics = self.evaluate(data)
        return BatchedState(data, self.observe(data), reward, done, metrics, state.steps + 1)

    def batch(self) -> tuple[Callable[[Any], BatchedState], Callable[[BatchedState, Any], BatchedState]]:
        """``(reset(keys), step(states, actions))``: jit-compiled over a leading batch axis."""
        jax = self._jax
        return jax.jit(jax.vmap(self.reset)), jax.jit(jax.vmap(self.step))

    # --- CPU <-> batched --------------------------------------------------------------------------------------
    def data_from_cpu(self, cpu_data: Any) -> Any:
        """The MJX copy of a CPU ``MjData``, derived quantities included (poses, contacts, warm start).

        Leaves take :func:`mjx.make_data`'s dtypes (``put_data`` gives int32 contact ids where a step gives int64
        under x64), so a jitted step sees one input structure and compiles once.
        """
        jax, jnp = self._jax, self._jnp
        ref = self._mjx.make_data(self.mx)
        return jax.tree_util.tree_map(lambda x, r: jnp.asarray(x, dtype=r.dtype),
                                      self._mjx.put_data(self.mj_model, cpu_data), ref)  # fmt: skip


class MjxHandRight(MjxSimEnv):
    """``OrcaHandRight-v1`` batched."""
