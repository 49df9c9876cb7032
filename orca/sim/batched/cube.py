"""``OrcaHandRightCubeOrientation-v1`` batched on MJX: the same scene, observation (51), reward, success and drop.

Observation, reward and termination are :mod:`orca.sim.envs.cube_terms`, the functions the CPU env calls.  A
reset draws from the task's ``reset`` block exactly as the CPU env's default reset does (cradle pose + Gaussian
hand noise, cube xy jitter, random or fixed yaw, red face down or a uniformly random orientation, then
``settle_steps`` physics steps holding still), with JAX's random numbers instead of NumPy's.
"""

from __future__ import annotations

from typing import Any

from orca.sim.batched.env import MjxSimEnv
from orca.sim.envs.cube_terms import cube_observation, yaw_red_down_quat


class MjxCubeOrientation(MjxSimEnv):
    """In-hand reorientation of the 36 mm cube, batched (twin of :class:`OrcaHandRightCubeOrientation`)."""

    cpu_env_class = "orca.sim.envs.cube:OrcaHandRightCubeOrientation"

    def _setup(self) -> None:
        jnp = self._jnp
        cpu = self.cpu
        self.terms = cpu.terms
        self.cube_body = int(cpu._cube_body)
        self.cube_qpos = int(cpu._cube_qpos)
        self.cube_rest = jnp.asarray(cpu._cube_rest)
        spec = self.task.reset
        self.xy_jitter = float(spec.cube_xy_jitter_m)
        self.random_yaw = spec.cube_yaw == "random"
        self.random_face = spec.initial_red_face == "random"

    def _settle_steps(self) -> int:
        return int(self.task.reset.settle_steps)

    def _initial_qpos(self, key: Any) -> tuple[Any, Any]:
        jax, jnp = self._jax, self._jnp
        k_hand, k_xy, k_rot = jax.random.split(key, 3)
        q, ctrl = super()._initial_qpos(k_hand)
        f = self.nominal.dtype
        xy = jax.random.uniform(k_xy, (2,), dtype=f, minval=-self.xy_jitter, maxval=self.xy_jitter)
        pos = self.cube_rest + jnp.concatenate((xy, jnp.zeros((1,), dtype=f)))
        if self.random_face:
            quat = jax.random.normal(k_rot, (4,), dtype=f)
            quat = quat / jnp.linalg.norm(quat)
        else:
            yaw = jax.random.uniform(k_rot, (), dtype=f, minval=-jnp.pi, maxval=jnp.pi) if self.random_yaw else 0.0
            quat = yaw_red_down_quat(jnp.asarray(yaw, dtype=f), jnp)
        return jnp.concatenate((q, pos, quat)), ctrl

    def observe(self, data: Any) -> Any:
        return cube_observation(data.qpos, data.qvel, data.xmat[self.cube_body].reshape(9), self._jnp)

    def evaluate(self, data: Any) -> tuple[Any, Any, dict[str, Any]]:
        jnp, t = self._jnp, self.terms
        alignment = data.xmat[self.cube_body, 2, 2]
        z = data.xpos[self.cube_body, 2]
        success, dropped = t.success(alignment), t.dropped(z)
        reward = t.reward(alignment, z, dropped.astype(alignment.dtype), jnp)
        metrics = {"alignment": alignment, "height": z, "success": success.astype(alignment.dtype),
                   "dropped": dropped.astype(alignment.dtype)}  # fmt: skip
        return reward, success | dropped, metrics
