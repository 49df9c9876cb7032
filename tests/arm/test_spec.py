"""The arm descriptions reproduce the published kinematics, and the MJCF reproduces the descriptions."""

from __future__ import annotations

import math

import numpy as np
import pytest

from orca.arm.platforms import get_platform, platforms
from orca.arm.spec import PANDA_LIMITS, dh_craig_to_joint, openarm_spec, panda_spec


def _craig_fk(q: np.ndarray) -> np.ndarray:
    """Textbook Craig-convention FK of the Panda table, independent of the spec's own code path."""
    a = [0, 0, 0, 0.0825, -0.0825, 0, 0.088, 0]
    d = [0.333, 0, 0.316, 0, 0.384, 0, 0, 0.107]
    alpha = [0, -math.pi / 2, math.pi / 2, math.pi / 2, -math.pi / 2, math.pi / 2, math.pi / 2, 0]
    t = np.eye(4)
    for i, th in enumerate([*q, 0.0]):
        ct, st, ca, sa = math.cos(th), math.sin(th), math.cos(alpha[i]), math.sin(alpha[i])
        t = t @ np.array([
            [ct, -st, 0, a[i]],
            [st * ca, ct * ca, -sa, -d[i] * sa],
            [st * sa, ct * sa, ca, d[i] * ca],
            [0, 0, 0, 1],
        ])  # fmt: skip
    return t


def test_panda_zero_and_ready_pose_match_published_figures():
    spec = panda_spec()
    t0 = spec.forward(np.zeros(7))
    np.testing.assert_allclose(t0[:3, 3], [0.088, 0.0, 0.926], atol=1e-9)
    ready = spec.forward(np.array(spec.home))
    np.testing.assert_allclose(ready[:3, 3], [0.3069, 0.0, 0.5903], atol=2e-4)
    np.testing.assert_allclose(ready[:3, 2], [0, 0, -1], atol=1e-9)  # flange pointing down


def test_panda_spec_equals_craig_dh_at_random_configurations():
    spec = panda_spec()
    rng = np.random.default_rng(3)
    for _ in range(20):
        q = rng.uniform(spec.lower, spec.upper)
        np.testing.assert_allclose(spec.forward(q), _craig_fk(q), atol=1e-9)


def test_dh_row_conversion():
    pos, quat = dh_craig_to_joint(0.0825, 0.384, -math.pi / 2)
    assert pos == pytest.approx((0.0825, 0.384, 0.0))
    assert quat == pytest.approx((math.sqrt(0.5), -math.sqrt(0.5), 0.0, 0.0))


def test_published_limits():
    spec = panda_spec()
    assert [j.range for j in spec.joints] == list(PANDA_LIMITS)
    assert spec.velocity.tolist() == [2.175] * 4 + [2.61] * 3
    for side in ("right", "left"):
        arm = openarm_spec(side)
        assert arm.dof == 7
        assert np.all(arm.lower < arm.upper)
        assert np.all((arm.lower <= arm.home) & (arm.home <= arm.upper))
    # the left arm mirrors the right one's shoulder
    r, left = openarm_spec("right"), openarm_spec("left")
    assert left.joints[0].range == (-r.joints[0].range[1], -r.joints[0].range[0])
    assert left.joints[6].axis == (0.0, -1.0, 0.0)


@pytest.mark.parametrize("name", sorted(platforms()))
def test_mjcf_kinematics_equal_spec(name, request):
    """The shipped models place every flange where the spec's own FK says, at random joint positions."""
    import mujoco

    from orca.arm.robot import ArmRobot

    robot = ArmRobot(name)
    m, d = robot.model, robot.data
    rng = np.random.default_rng(7)
    for _ in range(5):
        for _side, arm in robot.arms.items():
            spec = arm.mount.arm
            q = rng.uniform(spec.lower, spec.upper)
            d.qpos[arm.qadr] = q
        mujoco.mj_kinematics(m, d)
        for _side, arm in robot.arms.items():
            base = np.eye(4)
            base[:3, :3] = np.array(_quat_mat(arm.mount.quat))
            base[:3, 3] = arm.mount.pos
            expected = base @ arm.mount.arm.forward(d.qpos[arm.qadr])
            np.testing.assert_allclose(d.site_xpos[arm.flange_site], expected[:3, 3], atol=1e-7)
            np.testing.assert_allclose(d.site_xmat[arm.flange_site].reshape(3, 3), expected[:3, :3], atol=1e-7)
        # joint limits in the model are the published ones
        for arm in robot.arms.values():
            for k, name_ in enumerate(arm.mount.joint_names):
                jid = m.joint(name_).id
                assert tuple(m.jnt_range[jid]) == pytest.approx(arm.mount.arm.joints[k].range)


def _quat_mat(q):
    from orca.arm.spec import quat_to_matrix

    return quat_to_matrix(q)


def test_unknown_platform_message():
    with pytest.raises(KeyError, match="choose one of openarm_bimanual, panda_bimanual, panda_right"):
        get_platform("ur5")
    assert get_platform("panda").name == "panda_right"
