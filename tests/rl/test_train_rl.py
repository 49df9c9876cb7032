"""``orca train-rl`` end to end on CPU JAX with two envs (needs the ``rl`` extra; skipped without it).

A few PPO updates (the sizes mean nothing: this checks the plumbing): brax trains on the batched MJX cube env,
checkpoints at each evaluation, writes the progress log and curve, exports the policy to NumPy (which must act
exactly like brax's own inference function), and a resumed run continues from the newest checkpoint.
"""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip(
    "brax",
    reason="the rl extra is not installed (pip install orca[rl]; it needs mujoco 4.1, so the lock leaves it out)",
)
jax = pytest.importorskip(
    "jax", reason="the rl extra is not installed (pip install orca[rl]; it needs mujoco 4.1, so the lock leaves it out)"
)

TINY = ["num_envs=2", "batch_size=2", "num_minibatches=1", "unroll_length=4", "num_updates_per_batch=1",
        "episode_length=8", "num_evals=2", "num_eval_envs=2", "policy_hidden=[16]", "value_hidden=[16]"]  # fmt: skip


def _settings(*overrides):
    from orca.config import compose
    from orca.rl.train import RLSettings

    return RLSettings.from_config(compose([*TINY, *overrides], config_name="train_rl"))


def test_settings_mistakes_are_one_line():
    from orca.errors import ConfigError

    with pytest.raises(ConfigError, match="multiple of num_envs"):
        _settings("num_envs=3")
    with pytest.raises(ConfigError, match="task=hand: train-rl has a batched env for task=cube only"):
        _settings("task=hand")


@pytest.mark.slow
def test_tiny_training_checkpoints_exports_and_resumes(tmp_path):
    from brax.training.acme import running_statistics
    from brax.training.agents.ppo import checkpoint as ppo_checkpoint
    from brax.training.agents.ppo import networks as ppo_networks

    from orca.learn.rl_policy import RLPolicy
    from orca.rl.train import newest_checkpoint, train_rl

    out = tmp_path / "run"
    lines: list[str] = []
    first = train_rl(_settings("num_timesteps=16", f"output_dir={out}"), echo=lines.append)
    ckpt, step = newest_checkpoint(out)
    assert step >= 16 and first.steps >= 16
    rows = [json.loads(x) for x in (out / "progress.jsonl").read_text().splitlines()]
    assert len(rows) >= 2 and all(np.isfinite(r["reward"]) and 0.0 <= r["success"] <= 1.0 for r in rows)
    assert (out / "curve.png").stat().st_size > 1000 and (out / "config.yaml").is_file()

    policy = RLPolicy(out)  # the NumPy export acts like brax's inference function on the same checkpoint
    net = ppo_networks.make_ppo_networks(51, 17, preprocess_observations_fn=running_statistics.normalize,
                                         policy_hidden_layer_sizes=(16,), value_hidden_layer_sizes=(16,))  # fmt: skip
    brax_policy = ppo_networks.make_inference_fn(net)(tuple(ppo_checkpoint.load(ckpt)), deterministic=True)
    for obs in np.random.default_rng(0).normal(size=(3, 51)):
        want, _ = brax_policy(jax.numpy.asarray(obs, dtype=jax.numpy.float32), jax.random.PRNGKey(0))
        np.testing.assert_allclose(policy.action(obs), np.asarray(want), atol=1e-4)
    assert policy.fps == 100 and policy.observation_size == 51

    again = train_rl(_settings("num_timesteps=32", f"output_dir={out}", "resume=true"), echo=lines.append)
    _, step2 = newest_checkpoint(out)
    assert step2 > step and again.steps >= 32
    assert any("resuming at" in x for x in lines)
    assert len([json.loads(x) for x in (out / "progress.jsonl").read_text().splitlines()]) > len(rows)
