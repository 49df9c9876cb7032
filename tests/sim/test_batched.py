"""The batched MJX cube env against the CPU Gymnasium env it is built from (needs the ``rl`` extra; skipped without).

Same initial state (the CPU env's seeded reset, copied with ``mjx.put_data``), same actions, float64 on CPU JAX:
the two trajectories must agree to a stated tolerance over N steps, and so must observation, reward and
termination.  One jit compile of the env step (about a minute on 2 shared cores), hence slow.
"""

from __future__ import annotations

import numpy as np
import pytest

jax = pytest.importorskip(
    "jax", reason="the rl extra is not installed (pip install orca[rl]; it needs mujoco 4.1, so the lock leaves it out)"
)
pytest.importorskip(
    "mujoco.mjx",
    reason="the rl extra is not installed (pip install orca[rl]; it needs mujoco 4.1, so the lock leaves it out)",
)

#: env steps (10 ms each) compared
N_STEPS = 30
#: largest |qpos| difference allowed over them (rad for the hand, m / unit quaternion for the cube): MJX's contact
#: generation for capsule-box and box-box pairs is its own (not MuJoCo C's), so contact-rich steps differ slightly
QPOS_TOL = 5e-3


@pytest.fixture(scope="module")
def batched():
    from orca.sim.batched.cube import MjxCubeOrientation

    with jax.enable_x64(True):
        yield MjxCubeOrientation()


def _actions(env, n):
    base = env.cpu.nominal_hand_pose()
    k = np.arange(n)[:, None]
    return base + 0.25 * np.sin(0.15 * k + np.arange(17)[None, :])


@pytest.mark.slow
def test_batched_env_follows_the_cpu_env(batched):
    cpu = batched.cpu
    with jax.enable_x64(True):
        obs0, _ = cpu.reset(seed=7)
        state = batched.state_from_data(batched.data_from_cpu(cpu.data))
        np.testing.assert_allclose(np.asarray(state.obs), obs0, atol=1e-12)
        step = jax.jit(batched.step)
        worst = 0.0
        for a in _actions(batched, N_STEPS):
            obs, reward, terminated, _, info = cpu.step(a)
            state = step(state, a)
            worst = max(worst, float(np.abs(np.asarray(state.data.qpos) - cpu.data.qpos).max()))
            np.testing.assert_allclose(np.asarray(state.obs)[47:], obs[47:], atol=10 * QPOS_TOL)
            assert float(state.reward) == pytest.approx(reward, abs=0.05)
            assert bool(state.done) == terminated
            assert float(state.metrics["alignment"]) == pytest.approx(info["alignment"], abs=10 * QPOS_TOL)
        assert worst < QPOS_TOL, f"batched and CPU trajectories differ by {worst:.2e} > {QPOS_TOL:g}"


@pytest.mark.slow
def test_batched_resets_follow_the_task_randomisation(batched):
    """A batch of resets: distinct seeds give distinct starts within the task's reset block, red face down."""
    spec = batched.task.reset
    reset, _ = batched.batch()
    with jax.enable_x64(True):
        s = reset(jax.random.split(jax.random.PRNGKey(0), 3))
    qpos = np.asarray(s.data.qpos)
    assert qpos.shape == (3, 24) and np.asarray(s.obs).shape == (3, 51)
    hand = qpos[:, :17]
    assert not np.allclose(hand[0], hand[1])
    assert np.abs(hand - np.asarray(batched.nominal)).max() < 6 * spec.hand_noise_rad + 0.05  # noise, then settling
    assert np.all(np.asarray(s.metrics["alignment"]) < -0.9)  # red face still down after settling
    assert not np.any(np.asarray(s.done))
    assert np.all(np.asarray(s.data.time) == 0.0)


@pytest.mark.slow
def test_batched_hand_env_follows_the_cpu_hand_env():
    """``MjxHandRight`` (the hand alone, fingers colliding with each other) against ``OrcaHandRight-v1``."""
    from orca.sim.batched import MjxHandRight

    with jax.enable_x64(True):
        env = MjxHandRight()
        cpu = env.cpu
        obs0, _ = cpu.reset(seed=1, options={"hand_noise_rad": 0.05})
        state = env.state_from_data(env.data_from_cpu(cpu.data))
        np.testing.assert_allclose(np.asarray(state.obs), obs0, atol=1e-12)
        step = jax.jit(env.step)
        fist = np.clip(cpu.nominal_hand_pose() + 1.0, cpu._lo64, cpu._hi64)  # drive towards a fist: finger contacts
        for k in range(N_STEPS):
            a = fist if k < N_STEPS // 2 else cpu.nominal_hand_pose()
            obs, reward, terminated, _, _ = cpu.step(a)
            state = step(state, a)
            assert float(state.reward) == reward == 0.0 and not bool(state.done) and not terminated
        np.testing.assert_allclose(np.asarray(state.obs)[:17], obs[:17], atol=QPOS_TOL)
