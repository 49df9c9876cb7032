"""The arm tasks: Gymnasium's checker, registration, determinism, success/failure/truncation logic."""

from __future__ import annotations

import numpy as np
import pytest

import orca.arm  # noqa: F401 - registers the gym ids
from orca.arm.envs import arm_tasks

IDS = sorted(arm_tasks())


@pytest.mark.parametrize("env_id", IDS)
def test_gymnasium_env_checker(env_id):
    import gymnasium as gym
    from gymnasium.utils.env_checker import check_env

    env = gym.make(env_id, render_mode="rgb_array", width=96, height=72)
    try:
        check_env(env.unwrapped)  # includes the render check of every declared (headless-usable) mode
        obs, _info = env.reset(seed=0)
        assert env.observation_space.contains(obs)
        frame = env.render()
        assert frame.shape == (72, 96, 3) and frame.dtype == np.uint8 and frame.std() > 5  # a picture, not a blank
    finally:
        env.close()


@pytest.mark.parametrize("env_id", IDS)
def test_registered_with_orca_and_gym(env_id):
    import gymnasium as gym

    from orca.pipeline import registry

    assert env_id in registry.scan("env")
    spec = gym.spec(env_id)
    task = arm_tasks()[env_id]
    assert spec.max_episode_steps == task.max_episode_steps
    env = gym.make(env_id)
    assert env.unwrapped.task_text == task.text and env.unwrapped.frame_skip == task.frame_skip
    env.close()


def test_the_issue_tasks_exist():
    assert {"OrcaPandaCubeStacking-v1", "OrcaOpenArmBimanualLift-v1"} <= set(arm_tasks())


@pytest.mark.parametrize("env_id", IDS)
def test_seeded_resets_are_reproducible_and_differ_across_seeds(env_id):
    import gymnasium as gym

    env = gym.make(env_id)
    a, _ = env.reset(seed=5)
    b, _ = env.reset(seed=5)
    c, _ = env.reset(seed=6)
    np.testing.assert_array_equal(a, b)
    assert not np.allclose(a, c)
    env.close()


def test_stacking_success_failure_and_truncation():
    from orca.arm.envs.stacking import EDGE, PandaCubeStackingEnv

    env = PandaCubeStackingEnv(max_episode_steps=3)
    env.reset(seed=0)
    hold = env.home_action()
    # cubes apart: no success, and truncation at the step limit
    for _k in range(3):
        _, reward, terminated, truncated, info = env.step(hold)
        assert not terminated and not info["is_success"]
        assert 0.0 <= reward <= 1.0
    assert truncated
    # red cube placed on the blue one: success, terminated, and the bonus in the reward
    env.reset(seed=0)
    blue = env.data.xpos[env._blue].copy()
    env.set_free_body(env._red_joint, blue + np.array([0.0, 0.0, EDGE]), env.data.xquat[env._blue].copy())
    for _ in range(3):  # let it settle (it must also be still to count)
        _, reward, terminated, truncated, info = env.step(hold)
        if terminated:
            break
    assert info["is_success"] and terminated and not truncated and reward > 1.0
    # red cube pushed off the table area: failure
    env.reset(seed=0)
    env.set_free_body(env._red_joint, np.array([1.2, 0.0, EDGE / 2]), np.array([1.0, 0, 0, 0]))
    _, _, terminated, _, info = env.step(hold)
    assert terminated and not info["is_success"]
    env.close()


def test_bimanual_lift_success_and_failure():
    from orca.arm.envs.bimanual import BOX_HALF, TABLE_TOP, OpenArmBimanualLiftEnv

    env = OpenArmBimanualLiftEnv()
    obs, info = env.reset(seed=0)
    assert obs.shape == (118,) and not info["is_success"]
    hold = env.home_action()
    for _ in range(20):  # resting on the table, hands at home: nothing happens
        _, reward, terminated, _, info = env.step(hold)
    assert not terminated and info["rise"] == pytest.approx(0.0, abs=0.003)
    # lifted 10 cm and level: success (the check runs before the box falls back)
    p = env.data.xpos[env._box].copy()
    env.set_free_body(env._box_joint, p + np.array([0, 0, 0.10]), np.array([1.0, 0, 0, 0]))
    env._mj.mj_forward(env.model, env.data)
    reward, success, failed, _ = env.evaluate()
    assert success and not failed and reward > 1.0
    # knocked off the table: failure
    env.set_free_body(env._box_joint, np.array([0.6, 0.0, TABLE_TOP - 0.1 - BOX_HALF[2]]), np.array([1.0, 0, 0, 0]))
    env._mj.mj_forward(env.model, env.data)
    assert env.evaluate()[2]
    env.close()


def test_actions_are_clipped_and_bad_actions_rejected():
    from orca.arm.envs.stacking import PandaCubeStackingEnv

    env = PandaCubeStackingEnv()
    env.reset(seed=0)
    env.step(np.full(24, 100.0, dtype=np.float32))
    np.testing.assert_allclose(env.data.ctrl[env._act], env.action_space.high, rtol=1e-6)
    with pytest.raises(ValueError, match="shape"):
        env.step(np.zeros(5))
    with pytest.raises(ValueError, match="NaN"):
        env.step(np.full(24, np.nan))
    with pytest.raises(ValueError, match="needs a display|render_mode"):
        PandaCubeStackingEnv(render_mode="nope")
    env.close()


def test_task_objects_are_within_the_arms_reach():
    """Kinematic feasibility: over random resets, IK can put the palm just above each cube (stacking) and at each
    side face of the box (bimanual lift) within the joint limits."""
    from orca.arm.envs.bimanual import OpenArmBimanualLiftEnv
    from orca.arm.envs.stacking import EDGE, PandaCubeStackingEnv
    from orca.arm.ik import DLSIK

    env = PandaCubeStackingEnv()
    arm = env.robot.arm("right")
    ik = DLSIK(env.model, "right_hand/palm", arm.mount.joint_names, rest=arm.home)
    ik.set_configuration(env.data.qpos)
    for seed in range(3):
        env.reset(seed=seed)
        for body in (env._red, env._blue):
            goal = env.data.xpos[body] + np.array([0.0, 0.0, 2 * EDGE + 0.08])
            res = ik.solve(goal, None, arm.home, max_iters=200)
            assert res.pos_error < 0.005, (seed, body, res.pos_error)
    env.close()

    env = OpenArmBimanualLiftEnv()
    for seed in range(3):
        env.reset(seed=seed)
        sides = env._sides()
        for side in ("left", "right"):
            arm = env.robot.arm(side)
            ik = DLSIK(env.model, f"{side}_hand/palm", arm.mount.joint_names, rest=arm.home)
            ik.set_configuration(env.data.qpos)
            res = ik.solve(sides[side], None, arm.home, max_iters=200)
            assert res.pos_error < 0.005, (seed, side, res.pos_error)
    env.close()
