"""Every registered env: Gymnasium's checker, one smoke test, registration paths, vector envs."""

from __future__ import annotations

import warnings

import gymnasium as gym
import numpy as np
import pytest

import orca.sim
from orca.sim.viewer import has_display

ENV_IDS = orca.sim.ENV_IDS


def _all_env_ids() -> list[str]:
    """Every env orca knows: Gymnasium ids from conf/task and everything in the component registry (kind env)."""
    from orca.pipeline import registry

    return sorted(set(ENV_IDS) | set(registry.scan("env")))


def _make(env_id: str, **kw):
    from orca.pipeline import registry

    if env_id in gym.registry:
        return gym.make(env_id, **kw)
    return registry.get("env", env_id)(**kw)


EXPECTED = {
    "OrcaHandRight-v1": 34,
    "OrcaHandLeft-v1": 34,
    "OrcaHandRightCubeOrientation-v1": 51,
    "OrcaHandLeftCubeOrientation-v1": 51,
}


def test_the_issue_envs_are_registered():
    assert set(EXPECTED) <= set(ENV_IDS)
    for env_id in EXPECTED:
        assert env_id in gym.registry


@pytest.mark.parametrize("env_id", _all_env_ids())
def test_gymnasium_env_checker(env_id):
    from gymnasium.utils.env_checker import check_env

    env = _make(env_id)  # default arguments, and the checker's defaults: every declared render mode is made
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # the checker's advice about unbounded/unnormalised Boxes
        check_env(env.unwrapped)
    env.close()


def test_human_mode_without_a_display_is_one_clear_error(monkeypatch):
    from orca.errors import OrcaError

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    if has_display():  # macOS / Windows always have one
        pytest.skip("this platform always has a display")
    env = gym.make("OrcaHandRight-v1")
    assert env.unwrapped.metadata["render_modes"] == ["rgb_array"]
    with pytest.raises(OrcaError, match="needs a display"):
        gym.make("OrcaHandRight-v1", render_mode="human")


@pytest.mark.parametrize("env_id", _all_env_ids())
def test_smoke_reset_step_shapes_determinism(env_id):
    """Registry-wide: create, reset, step; shapes, dtypes, no NaN; the same seed gives the same trajectory."""

    def rollout(seed: int) -> np.ndarray:
        env = _make(env_id)
        obs, info = env.reset(seed=seed)
        assert isinstance(info, dict)
        env.action_space.seed(seed)
        traj = [obs]
        for _ in range(30):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            assert env.observation_space.contains(obs)
            assert np.isfinite(reward)
            traj.append(obs)
            if terminated or truncated:
                obs, _ = env.reset()
        env.close()
        return np.array(traj)

    a, b, c = rollout(7), rollout(7), rollout(8)
    assert a.shape[1] == EXPECTED.get(env_id, a.shape[1])
    assert np.all(np.isfinite(a))
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)


def test_action_is_clipped_into_the_rom(tmp_path, monkeypatch):
    """Targets beyond the ROM act exactly as the ROM limit (the same trajectory), NaN raises."""
    monkeypatch.chdir(tmp_path)  # MuJoCo logs the bad-control warning to ./MUJOCO_LOG.TXT

    def run(action):
        env = gym.make("OrcaHandRight-v1")
        env.reset(seed=0)
        return np.array([env.step(action)[0] for _ in range(20)])

    u = gym.make("OrcaHandRight-v1").unwrapped
    np.testing.assert_array_equal(run(np.full(17, 10.0, dtype=np.float32)), run(u.index.upper))
    np.testing.assert_array_equal(run(np.full(17, -10.0)), run(u.index.lower))
    env = gym.make("OrcaHandRight-v1")
    env.reset(seed=0)
    env.step(u.index.upper)
    before = (env.unwrapped.data.time, env.unwrapped.data.qpos.copy(), env.unwrapped.data.ctrl.copy())
    bad = np.zeros(17)
    bad[4] = np.nan
    with pytest.raises(Exception, match="NaN or inf"):
        env.step(bad)
    with pytest.raises(Exception, match="NaN or inf"):
        env.step(np.full(17, np.inf))
    # rejected before stepping: time, state and the servo targets are untouched
    assert env.unwrapped.data.time == before[0]
    np.testing.assert_array_equal(env.unwrapped.data.qpos, before[1])
    np.testing.assert_array_equal(env.unwrapped.data.ctrl, before[2])
    with pytest.raises(Exception, match="17 joint targets"):
        env.step(np.zeros(16))
    env.reset(seed=0)
    obs, *_ = env.step(u.index.upper)  # usable again after a reset
    assert np.all(np.isfinite(obs))


def test_hand_env_tracks_a_target():
    env = gym.make("OrcaHandRight-v1")
    env.reset(seed=0)
    target = np.asarray(env.unwrapped.hand_model.named_pose("open"), dtype=np.float32)
    for _ in range(150):
        obs, *_ = env.step(target)
    # fingers (not the wrist, which carries the hand against gravity at kp 2) reach the target closely
    np.testing.assert_allclose(obs[1:17], target[1:], atol=0.06)


def test_prefixed_make_and_classes():
    from orca.sim import OrcaHandLeft, OrcaHandRight, OrcaHandRightCubeOrientation

    env = gym.make("orca.sim:OrcaHandRight-v1")
    assert isinstance(env.unwrapped, OrcaHandRight)
    assert OrcaHandLeft().task.side == "left"
    cube = OrcaHandRightCubeOrientation()
    assert cube.observation_space.shape == (51,) and cube.action_space.shape == (17,)
    assert cube.dt == pytest.approx(0.01) and cube.max_episode_steps == 200


def test_pipeline_registry_lists_the_envs():
    from orca.pipeline import registry

    envs = registry.scan("env")
    for env_id in EXPECTED:
        assert env_id in envs
    assert registry.get("env", "OrcaHandRightCubeOrientation-v1").__name__ == "OrcaHandRightCubeOrientation"


def test_unknown_reset_option_is_one_clear_error():
    from orca.errors import OrcaError

    env = orca.sim.OrcaHandRight()
    with pytest.raises(OrcaError, match="unknown reset option 'cube_pos'"):
        env.reset(options={"cube_pos": [0, 0, 0]})
    with pytest.raises(OrcaError, match="hand_qpos needs 17"):
        env.reset(options={"hand_qpos": [0.0, 1.0]})


@pytest.mark.parametrize("mode", ["sync", "async"])
def test_vector_envs(mode):
    # forkserver: workers must not inherit this process's GL/renderer threads
    kwargs = {"vector_kwargs": {"context": "forkserver"}} if mode == "async" else {}
    envs = gym.make_vec("OrcaHandRight-v1", num_envs=2, vectorization_mode=mode, **kwargs)
    try:
        obs, _ = envs.reset(seed=3)
        assert obs.shape == (2, 34)
        for _ in range(5):
            obs, rew, _term, _trunc, _ = envs.step(envs.action_space.sample())
        assert obs.shape == (2, 34) and rew.shape == (2,) and np.all(np.isfinite(obs))
    finally:
        envs.close()


def test_cube_vector_env_sync():
    envs = gym.vector.SyncVectorEnv([lambda: gym.make("OrcaHandRightCubeOrientation-v1")] * 2)
    obs, _ = envs.reset(seed=[1, 2])
    assert obs.shape == (2, 51)
    assert not np.array_equal(obs[0], obs[1])  # different seeds, different cube poses
    envs.close()
