"""Cube task logic on scripted states: success, drop, reward, truncation, seeded reset options."""

from __future__ import annotations

import math

import numpy as np
import pytest

from orca.errors import OrcaError
from orca.sim import OrcaHandRightCubeOrientation


@pytest.fixture(scope="module")
def env():
    e = OrcaHandRightCubeOrientation()
    yield e
    e.close()


def _place(env, pos, quat):
    import mujoco

    a = env._cube_qpos
    env.data.qpos[a : a + 3] = pos
    env.data.qpos[a + 3 : a + 7] = quat
    env.data.qvel[:] = 0
    mujoco.mj_forward(env.model, env.data)


def _tilt(angle: float) -> np.ndarray:
    """Quaternion rotating the cube by ``angle`` about x, from red-up."""
    return np.array([math.cos(angle / 2), math.sin(angle / 2), 0.0, 0.0])


def test_observation_layout(env):
    obs, _ = env.reset(seed=0, options=env.nominal_reset_options())
    assert obs.shape == (51,)
    np.testing.assert_array_equal(obs[:24], env.data.qpos)
    np.testing.assert_array_equal(obs[24:47], env.data.qvel)
    np.testing.assert_allclose(obs[47:50], env.red_normal())
    assert obs[50] == pytest.approx(obs[49])
    # a nominal reset leaves the red face down, resting on the palm
    np.testing.assert_allclose(env.red_normal(), [0, 0, -1], atol=0.05)
    assert env.evaluate()["dropped"] is False


@pytest.mark.parametrize(
    "angle_deg,success", [(0, True), (10, True), (14.5, True), (16, False), (90, False), (180, False)]
)
def test_success_threshold(env, angle_deg, success):
    env.reset(seed=0)
    _place(env, [0.0, 0.0, 0.2], _tilt(math.radians(angle_deg)))
    e = env.evaluate()
    assert e["angle"] == pytest.approx(math.radians(angle_deg), abs=1e-9)
    assert e["success"] is success
    _, terminated, info = env._reward_done()
    assert terminated is success and info["is_success"] is success


def test_drop_terminates_with_a_penalty(env):
    env.reset(seed=0)
    _place(env, [0.0, 0.0, 0.2], _tilt(math.pi))
    r_held, term_held, _ = env._reward_done()
    _place(env, [0.0, 0.0, 0.05], _tilt(math.pi))
    r_drop, term_drop, info = env._reward_done()
    assert not term_held and term_drop and info["dropped"]
    w = env.task.reward
    assert r_held == pytest.approx(w.alignment * 0 + w.height * 1.0)  # red down: alignment -1; high enough: full
    assert r_drop == pytest.approx(-w.drop)


def test_reward_rises_with_alignment(env):
    env.reset(seed=0)
    rewards = []
    for deg in (180, 120, 60, 20):
        _place(env, [0.0, 0.0, 0.2], _tilt(math.radians(deg)))
        rewards.append(env._reward_done()[0])
    assert rewards == sorted(rewards)
    assert env.reward_of(1.0, 0.2, False) == pytest.approx(env.task.reward.alignment * 2 + env.task.reward.height)


def test_episode_truncates_at_200_steps():
    env = OrcaHandRightCubeOrientation()
    env.reset(seed=0, options=env.nominal_reset_options())
    hold = env.nominal_hand_pose().astype(np.float32)
    steps, truncated, terminated = 0, False, False
    while not (terminated or truncated):
        _, _, terminated, truncated, info = env.step(hold)
        steps += 1
    assert truncated and not terminated and steps == 200  # a held cube neither turns up nor drops
    assert not info["dropped"]


def test_seeded_resets_are_reproducible_and_options_apply(env):
    a, _ = env.reset(seed=11)
    b, _ = env.reset(seed=11)
    c, _ = env.reset(seed=12)
    np.testing.assert_array_equal(a, b)
    assert not np.array_equal(a, c)
    opts = env.sample_randomized_reset_options(np.random.default_rng(5))
    d1, _ = env.reset(seed=0, options={**opts, "settle_steps": 0})
    np.testing.assert_allclose(d1[17:20], opts["cube_pos"])
    np.testing.assert_allclose(np.abs(d1[20:24] @ opts["cube_quat"]), 1.0, atol=1e-9)
    np.testing.assert_allclose(d1[:17], opts["hand_qpos"])


def test_random_red_face_and_explicit_pose(env):
    env.reset(seed=0, options={"initial_red_face": "random", "settle_steps": 0})
    assert not np.allclose(env.red_normal(), [0, 0, -1], atol=0.05)
    env.reset(seed=0, options={"cube_quat": [1, 0, 0, 0], "cube_pos": [0.0, 0.0, 0.2], "settle_steps": 0})
    assert env.evaluate()["success"]


def test_bad_reset_options(env):
    with pytest.raises(OrcaError, match="initial_red_face"):
        env.reset(options={"initial_red_face": "sideways"})
    with pytest.raises(OrcaError, match="unit quaternion"):
        env.reset(options={"cube_quat": [0, 0, 0, 0]})
    with pytest.raises(OrcaError, match="cube_yaw"):
        env.reset(options={"cube_yaw": "spin"})
    with pytest.raises(OrcaError, match="unknown reset option 'gravity'"):
        env.reset(options={"gravity": 0})


def test_task_config_is_the_source():
    from orca.sim.tasks import load_task

    task = load_task("cube")
    assert task.env_id == "OrcaHandRightCubeOrientation-v1"
    assert task.max_episode_steps == 200 and task.frame_skip == 5 and task.success_angle_deg == 15
    assert task.fps == pytest.approx(1 / (0.002 * task.frame_skip))


def test_left_cube_task_is_the_mirror_of_the_right():
    """OrcaHandLeftCubeOrientation-v1: same joint targets, the cube moves as the right task's mirror (y -> -y)."""
    import gymnasium as gym

    right, left = (
        gym.make("OrcaHandRightCubeOrientation-v1").unwrapped,
        gym.make("OrcaHandLeftCubeOrientation-v1").unwrapped,
    )
    assert left.task.side == "left" and left.observation_space.shape == (51,)
    traj = {}
    for name, env in (("right", right), ("left", left)):
        env.reset(seed=0, options=env.nominal_reset_options())
        q = env.nominal_hand_pose()
        out = []
        for k in range(60):
            a = q.copy()
            a[5:8] += 0.4 * np.sin(k / 10)  # the index finger rocks the cube
            env.step(a)
            out.append(np.concatenate([env.data.xpos[env._cube_body], [env.evaluate()["alignment"]]]))
        traj[name] = np.array(out)
    mirrored = traj["left"] * np.array([1.0, -1.0, 1.0, 1.0])
    np.testing.assert_allclose(mirrored, traj["right"], atol=2e-4)
    assert np.abs(traj["right"][-1, :3] - traj["right"][0, :3]).max() > 1e-3  # the cube did move
