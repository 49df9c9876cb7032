"""``orca train-rl``: brax's PPO on the batched MJX twin of a sim task (the ``rl`` extra: JAX, MJX, brax).

A run folder holds ``config.yaml`` (the composed settings), ``checkpoints/<step>/`` (brax's orbax checkpoints of
the observation normaliser, policy and value networks, one per evaluation), ``progress.jsonl`` (one line per
evaluation: env steps, wall time, mean episode reward, success rate), ``curve.png`` and ``policy/`` (the newest
policy exported to NumPy for ``orca eval``: :mod:`orca.learn.rl_policy`).

``resume=true`` continues the run in ``output_dir`` from its newest checkpoint: the networks and normaliser are
restored (brax's ``restore_checkpoint_path``) and training runs the remaining steps; the optimiser's moments start
afresh (brax does not checkpoint them).
"""

from __future__ import annotations

import json
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from orca.errors import ConfigError, OrcaError

CHECKPOINTS = "checkpoints"
PROGRESS = "progress.jsonl"


@dataclass
class RLSettings:
    """``conf/train_rl.yaml`` after overrides."""

    task: dict[str, Any]
    num_timesteps: int = 50_000_000
    num_envs: int = 4096
    episode_length: int | None = None
    action_scale: float = 0.5
    unroll_length: int = 20
    batch_size: int = 256
    num_minibatches: int = 32
    num_updates_per_batch: int = 4
    learning_rate: float = 3e-4
    entropy_cost: float = 1e-2
    discounting: float = 0.97
    reward_scaling: float = 1.0
    clipping_epsilon: float = 0.3
    max_grad_norm: float = 1.0
    normalize_observations: bool = True
    policy_hidden: list[int] = field(default_factory=lambda: [256, 256, 128])
    value_hidden: list[int] = field(default_factory=lambda: [256, 256, 256])
    activation: str = "swish"
    num_evals: int = 20
    num_eval_envs: int = 128
    seed: int = 0
    x64: bool = False
    output_dir: str | None = None
    resume: bool = False

    @classmethod
    def from_config(cls, cfg: Any) -> RLSettings:
        from dataclasses import fields

        from orca.config import to_dict

        raw = to_dict(cfg)
        names = {f.name for f in fields(cls)}
        bad = sorted(set(raw) - names)
        if bad:
            raise ConfigError(f"{bad[0]}: unknown train-rl setting; valid: {', '.join(sorted(names))}")
        s = cls(**raw)
        s.check()
        return s

    def check(self) -> None:
        if not str(self.task.get("entry_point", "")).startswith("orca.sim.envs.cube:"):
            raise ConfigError(f"task={self.task.get('name')}: train-rl has a batched env for task=cube only")
        if self.num_envs < 1 or self.num_timesteps < 1 or self.num_eval_envs < 1:
            raise ConfigError("num_envs, num_timesteps and num_eval_envs must be >= 1")
        if (self.batch_size * self.num_minibatches) % self.num_envs:
            raise ConfigError(
                f"batch_size x num_minibatches ({self.batch_size * self.num_minibatches}) must be a multiple of "
                f"num_envs ({self.num_envs}) (brax's PPO splits the envs' rollouts into minibatches)"
            )
        if self.activation not in ("swish", "silu", "relu", "tanh"):
            raise ConfigError(f"activation={self.activation}: choose swish, silu, relu or tanh")

    @property
    def out(self) -> Path:
        if self.output_dir:
            return Path(self.output_dir)
        return Path("outputs/train_rl") / time.strftime("%Y-%m-%d") / f"{time.strftime('%H-%M-%S')}_{self.task['name']}"


def newest_checkpoint(out: Path) -> tuple[Path, int] | None:
    """(folder, env steps) of the newest brax checkpoint under ``out/checkpoints``."""
    d = out / CHECKPOINTS
    steps = sorted((int(p.name), p) for p in d.glob("[0-9]" * 12) if p.is_dir()) if d.is_dir() else []
    return (steps[-1][1], steps[-1][0]) if steps else None


def read_progress(out: Path) -> list[dict[str, float]]:
    f = out / PROGRESS
    if not f.is_file():
        return []
    return [json.loads(line) for line in f.read_text().splitlines() if line.strip()]


def plot_curve(rows: list[dict[str, float]], path: Path, title: str) -> Path:
    """Reward and success rate against env steps (one picture, two axes)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    steps = [r["steps"] for r in rows]
    fig, ax = plt.subplots(figsize=(7, 3.6), dpi=110)
    ax.plot(steps, [r["reward"] for r in rows], color="tab:blue", marker="o", ms=3, label="episode reward")
    ax.set_xlabel("env steps")
    ax.set_ylabel("mean episode reward", color="tab:blue")
    ax2 = ax.twinx()
    ax2.plot(steps, [r["success"] for r in rows], color="tab:green", marker="s", ms=3, label="success rate")
    ax2.set_ylabel("success rate", color="tab:green")
    ax2.set_ylim(-0.02, 1.02)
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


@dataclass
class RLResult:
    out: Path
    policy: Path
    steps: int
    progress: list[dict[str, float]]


def train_rl(s: RLSettings, *, echo: Callable[[str], None] = print) -> RLResult:
    """Train (or resume), checkpoint at every evaluation, export the policy, draw the curve."""
    from orca.sim.batched.env import require_mjx

    jax, _ = require_mjx()
    try:
        from brax.training.agents.ppo import networks as ppo_networks
        from brax.training.agents.ppo import train as ppo
    except ImportError:
        raise OrcaError("orca train-rl needs brax: install orca's rl extra, `uv pip install -e '.[rl]'`") from None
    import functools

    from flax import linen
    from omegaconf import OmegaConf

    from orca.learn.rl_policy import export_policy
    from orca.rl.brax_env import BraxOrcaEnv
    from orca.sim.batched.cube import MjxCubeOrientation
    from orca.sim.tasks import parse_task

    jax.config.update("jax_enable_x64", bool(s.x64))
    out = s.out
    total = int(s.num_timesteps)
    restore = None
    done_steps = 0
    if s.resume:
        found = newest_checkpoint(out)
        if found is None:
            raise OrcaError(
                f"resume=true but {out / CHECKPOINTS} holds no checkpoint: set output_dir to a train-rl run"
            )
        restore, done_steps = found
        if done_steps >= total:
            echo(f"{out}: already trained {done_steps} of {total} steps; exporting only")
    out.mkdir(parents=True, exist_ok=True)
    cfg_dump = {k: v for k, v in s.__dict__.items()}
    (out / "config.yaml").write_text(OmegaConf.to_yaml(OmegaConf.create(cfg_dump)))

    spec = parse_task(s.task, f"task={s.task.get('name')}")
    batched = MjxCubeOrientation(task=spec)
    env = BraxOrcaEnv(batched, s.action_scale)
    episode_length = int(s.episode_length or spec.max_episode_steps or 200)
    activation = getattr(linen, s.activation) if s.activation != "tanh" else linen.tanh
    network_factory = functools.partial(
        ppo_networks.make_ppo_networks, policy_hidden_layer_sizes=tuple(s.policy_hidden),
        value_hidden_layer_sizes=tuple(s.value_hidden), activation=activation,
    )  # fmt: skip
    rows = read_progress(out) if s.resume else []
    if not s.resume and (out / PROGRESS).exists():
        (out / PROGRESS).unlink()
    started = time.perf_counter()
    meta = {
        "task": spec.text, "task_name": spec.name, "env_id": spec.env_id, "fps": int(round(1.0 / batched.dt)),
        "observation": "cube_observation(qpos, qvel, cube xmat) (orca/sim/envs/cube_terms.py)",
        "action_map": env.action_map.to_dict(), "activation": s.activation, "trained_with": "brax ppo (mjx)",
    }  # fmt: skip

    def progress(step: int, metrics: dict[str, Any]) -> None:
        if "eval/episode_reward" not in metrics or (restore is not None and step == 0):  # resumed: row exists
            return
        row = {
            "steps": int(step) + done_steps, "wall_s": round(time.perf_counter() - started, 2),
            "reward": float(metrics["eval/episode_reward"]), "success": float(metrics.get("eval/episode_success", 0.0)),
            "episode_length": float(metrics.get("eval/avg_episode_length", float("nan"))),
        }  # fmt: skip
        rows.append(row)
        with (out / PROGRESS).open("a") as f:
            f.write(json.dumps(row) + "\n")
        echo(f"  {row['steps']:>10d} steps  reward {row['reward']:8.2f}  success {row['success']:.2f}  "
             f"({row['wall_s']:.0f} s)")  # fmt: skip

    import jax.numpy as jnp
    from brax.training.acme import specs
    from brax.training.agents.ppo import checkpoint as ppo_checkpoint

    ckpt_config = ppo_checkpoint.network_config(
        observation_size=specs.Array((batched.observation_size,), jnp.dtype("float32")),
        action_size=batched.action_size, normalize_observations=s.normalize_observations,
        network_factory=network_factory,
    )  # fmt: skip

    def keep(step: int, make_policy: Any, params: Any) -> None:
        """At every evaluation: a checkpoint named by the run's total env steps, and the NumPy export."""
        if step == 0:  # brax's call before training: random weights, or the checkpoint just restored
            return
        ppo_checkpoint.save(str((out / CHECKPOINTS).resolve()), int(step) + done_steps, params, ckpt_config)
        export_policy(out / "policy", params, meta=meta)

    remaining = max(0, total - done_steps)
    echo(f"train-rl: PPO on {s.num_envs} batched {spec.env_id} envs ({jax.devices()[0].platform}), "
         f"{remaining} env steps{f' (resuming at {done_steps})' if restore else ''}; run folder {out}")  # fmt: skip
    _, params, _ = ppo.train(
        environment=env, num_timesteps=remaining, num_envs=s.num_envs, episode_length=episode_length,
        unroll_length=s.unroll_length, batch_size=s.batch_size, num_minibatches=s.num_minibatches,
        num_updates_per_batch=s.num_updates_per_batch, learning_rate=s.learning_rate, entropy_cost=s.entropy_cost,
        discounting=s.discounting, reward_scaling=s.reward_scaling, clipping_epsilon=s.clipping_epsilon,
        max_grad_norm=s.max_grad_norm, normalize_observations=s.normalize_observations, network_factory=network_factory,
        num_evals=max(2, s.num_evals), num_eval_envs=s.num_eval_envs, seed=s.seed + done_steps,
        progress_fn=progress, policy_params_fn=keep, restore_checkpoint_path=str(restore.resolve()) if restore else None,
    )  # fmt: skip
    policy = export_policy(out / "policy", params, meta=meta)
    if rows:
        plot_curve(rows, out / "curve.png", f"PPO (brax, MJX) on {spec.env_id}: {s.num_envs} envs")
    echo(f"policy exported to {policy}; evaluate on the CPU env with "
         f"`orca eval task={spec.name} policy.path={out}`")  # fmt: skip
    return RLResult(out, policy, done_steps + remaining, rows)
