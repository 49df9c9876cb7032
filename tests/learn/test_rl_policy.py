"""An exported RL policy (NumPy, no JAX) evaluated by ``orca eval`` on the CPU cube env, like a LeRobot policy."""

from __future__ import annotations

import json
from types import SimpleNamespace

import numpy as np
import pytest

from orca.errors import OrcaError
from orca.learn.rl_actions import ActionMap
from orca.learn.rl_policy import META_FILE, RLPolicy, export_policy, policy_dir


def _export(tmp_path, out_bias: np.ndarray, *, hidden: int = 8):
    """A 51 -> hidden -> 34 MLP whose output is its last bias (zero last kernel): a known constant action."""
    from orca.sim import OrcaHandRightCubeOrientation

    env = OrcaHandRightCubeOrientation()
    amap = ActionMap(env.nominal_hand_pose(), env._lo64.copy(), env._hi64.copy(), 0.5)
    env.close()
    rng = np.random.default_rng(0)
    layers = {
        "hidden_0": {"kernel": rng.normal(size=(51, hidden)), "bias": np.zeros(hidden)},
        "hidden_1": {"kernel": np.zeros((hidden, 34)), "bias": out_bias},
    }
    norm = SimpleNamespace(mean=np.zeros(51), std=np.ones(51))
    meta = {"task": "rotate the cube so the red face points up", "task_name": "cube", "fps": 100,
            "action_map": amap.to_dict(), "activation": "swish"}  # fmt: skip
    return export_policy(tmp_path / "run" / "policy", (norm, {"params": layers}, None), meta=meta), amap


def test_exported_policy_maps_the_squashed_mean_to_joint_targets(tmp_path):
    bias = np.concatenate((np.full(17, np.arctanh(0.5)), np.full(17, 3.0)))  # loc then scale: only loc counts
    path, amap = _export(tmp_path, bias)
    assert policy_dir(tmp_path / "run") == path
    p = RLPolicy(tmp_path / "run")
    obs = np.random.default_rng(1).normal(size=51)
    np.testing.assert_allclose(p.action(obs), 0.5, atol=1e-12)
    want = np.clip(amap.nominal + 0.5 * 0.5 * (amap.upper - amap.lower) / 2, amap.lower, amap.upper)  # scale 0.5, a 0.5
    np.testing.assert_allclose(p.targets(obs), want, atol=1e-12)
    assert np.all(p.targets(obs) <= amap.upper) and not np.allclose(want, amap.nominal)


def test_a_folder_without_an_rl_policy_is_one_line(tmp_path):
    with pytest.raises(OrcaError, match="holds no RL policy"):
        RLPolicy(tmp_path)
    path, _ = _export(tmp_path, np.zeros(34))
    meta = json.loads((path / META_FILE).read_text())
    (path / META_FILE).write_text(json.dumps({**meta, "activation": "gelu2"}))
    with pytest.raises(OrcaError, match="unknown activation 'gelu2'"):
        RLPolicy(path)


@pytest.mark.slow
def test_orca_eval_runs_an_rl_policy_on_the_cpu_env(tmp_path):
    """The LeRobot path (``run_eval``): seeded task resets, 100 Hz ticks, success metrics; a zero action holds."""
    from orca.learn.evaluate import run_eval

    _export(tmp_path, np.zeros(34))
    out = tmp_path / "eval"
    report, where = run_eval(["task=cube", f"policy.path={tmp_path / 'run'}", "eval.episodes=2", "eval.episode_s=0.2",
                              "eval.video=false", f"eval.output_dir={out}", "eval.seed=3"],
                             echo=lambda m: None)  # fmt: skip
    assert where == out and (out / "report.json").is_file()
    rep = json.loads((out / "report.json").read_text())
    assert rep["policy"].startswith("ppo") and rep["fps"] == 100
    assert [e["seed"] for e in rep["per_episode"]] == [3, 4]
    assert all(e["steps"] == 20 for e in rep["per_episode"])  # 0.2 s at the env's 100 Hz, no success holding still
    assert all(-1.0 <= e["final"]["alignment"] < -0.8 for e in rep["per_episode"])  # red face still down
    assert report.successes == 0
