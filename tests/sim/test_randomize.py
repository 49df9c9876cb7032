"""Domain randomisation: off by default (nothing drawn, nominal physics), seeded, within its ranges, applied."""

from __future__ import annotations

import gymnasium as gym
import numpy as np
import pytest

from orca.errors import OrcaError


def _physics(env):
    m = env.model
    return (
        m.geom_friction.copy(),
        m.actuator_gainprm[:17, 0].copy(),
        m.actuator_forcerange[:17].copy(),
        m.dof_damping[:17].copy(),
        m.body_mass.copy(),
    )


def test_off_by_default_changes_nothing():
    plain = gym.make("OrcaHandRightCubeOrientation-v1").unwrapped
    assert not plain.randomize_spec.enabled and plain.randomization is None
    nominal = _physics(plain)
    obs_a, _ = plain.reset(seed=3)
    for a, b in zip(_physics(plain), nominal, strict=True):
        np.testing.assert_array_equal(a, b)
    off = gym.make("OrcaHandRightCubeOrientation-v1", randomize=False).unwrapped
    obs_b, _ = off.reset(seed=3)
    np.testing.assert_array_equal(obs_a, obs_b)


def test_seeded_within_ranges_and_applied():
    spec = {"action_latency_steps": [2, 2], "object_size": [1.05, 1.05]}
    env = gym.make("OrcaHandRightCubeOrientation-v1", randomize=spec).unwrapped
    nominal = gym.make("OrcaHandRightCubeOrientation-v1").unwrapped
    env.reset(seed=1)
    d1 = env.randomization
    env.reset(seed=1)
    assert env.randomization.friction == d1.friction and env.randomization.light == d1.light  # seeded
    env.reset(seed=2)
    d2 = env.randomization
    assert d2.friction != d1.friction
    s = env.randomize_spec
    for name in ("friction", "object_mass", "actuator_gain", "actuator_force", "joint_damping", "light"):
        lo, hi = getattr(s, name)
        assert lo <= getattr(d2, name) <= hi, name
    m, n = env.model, nominal.model
    np.testing.assert_allclose(m.geom_friction[:, 0], n.geom_friction[:, 0] * d2.friction)
    np.testing.assert_allclose(m.actuator_gainprm[:17, 0], n.actuator_gainprm[:17, 0] * d2.actuator_gain)
    np.testing.assert_allclose(m.actuator_biasprm[:17, 1], n.actuator_biasprm[:17, 1] * d2.actuator_gain)
    np.testing.assert_allclose(m.actuator_forcerange[:17], n.actuator_forcerange[:17] * d2.actuator_force)
    np.testing.assert_allclose(m.dof_damping[:17], n.dof_damping[:17] * d2.joint_damping)
    cube = env._cube_body
    assert m.body_mass[cube] == pytest.approx(n.body_mass[cube] * d2.object_mass)
    g = int(np.flatnonzero(m.geom_bodyid == cube)[0])
    np.testing.assert_allclose(m.geom_size[g], n.geom_size[g] * 1.05)
    # cameras jitter and lights change in the render model only
    top = env.render_model.camera("top").id
    nom_top = nominal.render_model.camera("top").id
    assert 0 < np.abs(env.render_model.cam_pos[top] - nominal.render_model.cam_pos[nom_top]).max() <= s.camera_pos_m
    assert env.render_camera("top").shape == (224, 224, 3)


def test_action_latency_delays_the_servo_targets():
    env = gym.make("OrcaHandRight-v1", randomize={"action_latency_steps": [2, 2]}).unwrapped
    env.reset(seed=0)
    start = env.data.ctrl[:17].copy()
    target = env.nominal_hand_pose() + 0.2
    target = np.clip(target, env.index.lower, env.index.upper)
    env.step(target)
    np.testing.assert_array_equal(env.data.ctrl[:17], start)
    env.step(target)
    np.testing.assert_array_equal(env.data.ctrl[:17], start)
    env.step(target)
    np.testing.assert_allclose(env.data.ctrl[:17], target)


def test_bad_randomize_option_is_one_clear_error():
    with pytest.raises(OrcaError, match="randomize"):
        gym.make("OrcaHandRight-v1", randomize={"friction": [1.3, 0.7]})
    with pytest.raises(OrcaError, match="randomize"):
        gym.make("OrcaHandRight-v1", randomize={"gravity": 2})
