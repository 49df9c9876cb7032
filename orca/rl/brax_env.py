"""A batched orca env as a :class:`brax.envs.base.Env`, so brax's PPO (and its episode/auto-reset wrappers) drive it.

The policy acts in [-1, 1]^17 (:mod:`orca.learn.rl_actions` maps that to joint targets); everything else (physics,
observation, reward, termination, reset randomisation) is the batched env's, i.e. the Gymnasium env's definitions.
``metrics`` carry the task's per-step ``success``: an episode ends on success, so brax's per-episode sum of it
(``eval/episode_success``) is the success rate.
"""

from __future__ import annotations

from typing import Any

from brax.envs.base import Env, State

from orca.learn.rl_actions import ActionMap
from orca.sim.batched.env import MjxSimEnv


class BraxOrcaEnv(Env):
    """``batched`` (one env, brax vmaps it) with the policy's action mapping in front."""

    def __init__(self, batched: MjxSimEnv, action_scale: float) -> None:
        import numpy as np

        self.batched = batched
        cpu = batched.cpu
        self.action_map = ActionMap(np.asarray(cpu.nominal_hand_pose()), cpu._lo64.copy(), cpu._hi64.copy(),
                                    float(action_scale))  # fmt: skip

    @staticmethod
    def _fields(s: Any, reward: Any = None) -> dict[str, Any]:
        import jax.numpy as jnp

        return {
            "pipeline_state": s.data, "obs": s.obs.astype(jnp.float32),
            "reward": (s.reward if reward is None else reward).astype(jnp.float32),
            "done": s.done.astype(jnp.float32), "metrics": {k: v.astype(jnp.float32) for k, v in s.metrics.items()},
        }  # fmt: skip

    def reset(self, rng: Any) -> State:
        import jax.numpy as jnp

        s = self.batched.reset(rng)
        return State(**self._fields(s, reward=jnp.zeros_like(s.reward)), info={})

    def step(self, state: State, action: Any) -> State:
        """One env step; ``info`` and wrapper metrics (brax's episode counters) pass through untouched."""
        import jax.numpy as jnp

        prev = self.batched.state_from_data(state.pipeline_state)
        s = self.batched.step(prev, self.action_map.targets(action, jnp))
        fields = self._fields(s)
        fields["metrics"] = {**state.metrics, **fields["metrics"]}  # keep what wrappers added (brax's "reward")
        return state.replace(**fields)

    @property
    def observation_size(self) -> int:
        return self.batched.observation_size

    @property
    def action_size(self) -> int:
        return self.batched.action_size

    @property
    def backend(self) -> str:
        return "mjx"
