"""A brax PPO policy exported to plain NumPy, and its adapter for ``orca eval`` (the LeRobot policies' path).

Training writes ``<run>/policy/``: ``orca_rl_policy.json`` (task, fps, observation definition, action mapping,
network layout) and ``weights.npz`` (observation normaliser and the policy MLP).  Evaluation needs neither JAX nor
brax: :class:`RLPolicy` runs the MLP in NumPy on the 51-d privileged observation of the CPU Gymnasium env
(:func:`orca.sim.envs.cube_terms.cube_observation`), so a policy trained on batched MJX envs is checked on the
reference simulator.  The deterministic action is brax's: ``tanh`` of the Gaussian's mean.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from orca.errors import OrcaError
from orca.learn.rl_actions import ActionMap

META_FILE = "orca_rl_policy.json"
WEIGHTS_FILE = "weights.npz"

_ACTIVATIONS: dict[str, Callable[[np.ndarray], np.ndarray]] = {
    "swish": lambda x: x / (1.0 + np.exp(-x)),
    "silu": lambda x: x / (1.0 + np.exp(-x)),
    "relu": lambda x: np.maximum(x, 0.0),
    "tanh": np.tanh,
}


def policy_dir(path: str | Path) -> Path | None:
    """The exported RL policy folder of a ``train-rl`` run (or the folder itself), or None if there is none."""
    p = Path(path).expanduser()
    for cand in (p, p / "policy"):
        if (cand / META_FILE).is_file():
            return cand
    return None


def export_policy(out: Path, params: Any, *, meta: Mapping[str, Any]) -> Path:
    """Write brax PPO ``params`` (normaliser, policy, value) as NumPy; ``meta`` adds the task and action map."""
    normalizer, policy = params[0], params[1]
    layers = policy["params"]
    names = sorted(layers, key=lambda n: int(n.rsplit("_", 1)[1]))
    arrays: dict[str, np.ndarray] = {
        "obs_mean": np.asarray(normalizer.mean, dtype=np.float64),
        "obs_std": np.asarray(normalizer.std, dtype=np.float64),
    }
    for i, n in enumerate(names):
        arrays[f"w{i}"] = np.asarray(layers[n]["kernel"], dtype=np.float64)
        arrays[f"b{i}"] = np.asarray(layers[n]["bias"], dtype=np.float64)
    out.mkdir(parents=True, exist_ok=True)
    tmp = out / (WEIGHTS_FILE + ".tmp.npz")
    np.savez(tmp, **arrays)  # type: ignore[arg-type]  # numpy's stub reads the first keyword as allow_pickle
    tmp.replace(out / WEIGHTS_FILE)
    (out / META_FILE).write_text(json.dumps({**meta, "layers": len(names)}, indent=2))
    return out


class RLPolicy:
    """The exported MLP: normalised observation in, action in [-1, 1] and joint targets (rad) out."""

    def __init__(self, path: str | Path) -> None:
        d = policy_dir(path)
        if d is None:
            raise OrcaError(f"policy.path: {path} holds no RL policy ({META_FILE}): give an `orca train-rl` run folder")
        self.path = d
        self.meta = json.loads((d / META_FILE).read_text())
        try:
            w = np.load(d / WEIGHTS_FILE)
        except OSError as e:
            raise OrcaError(
                f"policy.path: cannot read {d / WEIGHTS_FILE} ({e}): re-export with `orca train-rl`"
            ) from None
        self.mean, self.std = w["obs_mean"], w["obs_std"]
        self.layers = [(w[f"w{i}"], w[f"b{i}"]) for i in range(int(self.meta["layers"]))]
        act = self.meta.get("activation", "swish")
        if act not in _ACTIVATIONS:
            raise OrcaError(f"{d / META_FILE}: unknown activation {act!r}; known: {', '.join(_ACTIVATIONS)}")
        self._act = _ACTIVATIONS[act]
        self.action_map = ActionMap.from_dict(self.meta["action_map"])
        self.fps = int(self.meta["fps"])
        self.task = str(self.meta.get("task", ""))
        self.observation_size = int(self.mean.shape[0])

    def action(self, obs: np.ndarray) -> np.ndarray:
        """Deterministic action in [-1, 1]^17 for one observation."""
        x = (np.asarray(obs, dtype=np.float64) - self.mean) / self.std
        if self.meta.get("clip_obs") is not None:
            c = float(self.meta["clip_obs"])
            x = np.clip(x, -c, c)
        for i, (w, b) in enumerate(self.layers):
            x = x @ w + b
            if i < len(self.layers) - 1:
                x = self._act(x)
        loc = x[: x.shape[-1] // 2]  # the policy head is (mean, scale) of a Gaussian squashed by tanh
        return np.tanh(loc)

    def targets(self, obs: np.ndarray) -> np.ndarray:
        """Joint targets (17, rad) for one observation."""
        return np.asarray(self.action_map.targets(self.action(obs)))


class RLPolicyAdapter:
    """An :class:`RLPolicy` behind the interface ``orca eval``'s rollout calls (``reset``, ``select_action``).

    The policy acts on privileged simulator state (the task env's observation), so it reads the sink's scene
    through ``state()`` (``(qpos, qvel)`` of the whole scene: :func:`orca.learn.tasks.privileged_state_of`) and
    rebuilds the observation with the CPU env's own function.
    """

    type = "ppo"

    def __init__(self, policy: RLPolicy, *, device: str = "cpu") -> None:
        from orca.learn.contract import ObservationContract

        self.rl = policy
        self.path = policy.path
        self.device = device
        self.contract = ObservationContract(fps=policy.fps, task=policy.task)
        self.calls = 0
        self._state: Any = None
        self._observe: Any = None

    @classmethod
    def from_pretrained(cls, path: str | Path, **_: Any) -> RLPolicyAdapter:
        return cls(RLPolicy(path))

    def bind(self, sink: Any, task: Mapping[str, Any]) -> None:
        """Read observations from ``sink``'s simulation (called once the sink has started)."""
        from orca.learn.tasks import privileged_state_of

        state = privileged_state_of(sink)
        if state is None:
            raise OrcaError(f"an RL policy acts on simulator state: evaluate it with sink=sim, not sink={sink.name}")
        import mujoco

        from orca.sim.envs.cube_terms import cube_observation

        hand = sink.hand
        model, data = hand.mj_model, hand.mj_data
        body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "cube")
        if body < 0 or self.rl.observation_size != model.nq + model.nv + 4:
            raise OrcaError(
                f"the RL policy takes a {self.rl.observation_size}-d observation but task={task.get('name')}'s scene "
                f"gives {model.nq + model.nv + 4 if body >= 0 else 'no cube'}: evaluate it on the task it was trained on"
            )
        self._observe = lambda: cube_observation(data.qpos, data.qvel, data.xmat[body])

    def reset(self) -> None:
        self.calls = 0

    def select_action(self, observation: Any, task: str | None = None, images: Any = None,
                      model: object | None = None) -> Any:  # fmt: skip
        from orca.core.types import OrcaJointPositions

        if self._observe is None:
            raise OrcaError("RLPolicyAdapter.bind(sink, task) must be called before the rollout")
        self.calls += 1
        q = self.rl.targets(self._observe())
        return OrcaJointPositions.from_array(q, model=model, rom="clamp")

    __call__ = select_action
