"""Damped least-squares IK: reaches reachable targets within 5 mm, never leaves the joint limits."""

from __future__ import annotations

import numpy as np
import pytest

from orca.arm.ik import DLSIK, IKConfig, quat_error
from orca.arm.platforms import get_platform


def _ik(model, platform: str, side: str, **cfg) -> tuple[DLSIK, np.ndarray]:
    mount = get_platform(platform).mount(side)
    ik = DLSIK(model, mount.flange_site, mount.joint_names, IKConfig(**cfg), rest=mount.arm.home)
    return ik, np.array(mount.arm.home)


@pytest.mark.parametrize(("platform", "side", "fixture"), [
    ("panda_right", "right", "panda_model"), ("openarm_bimanual", "left", "openarm_model"),
    ("openarm_bimanual", "right", "openarm_model"),
])  # fmt: skip
def test_reaches_random_reachable_poses(platform, side, fixture, request):
    model = request.getfixturevalue(fixture)
    ik, home = _ik(model, platform, side)
    rng = np.random.default_rng(11)
    errors = []
    for _ in range(40):
        # a reachable target: the pose of a random configuration around the working posture
        q_goal = np.clip(home + rng.normal(0.0, 0.45, ik.dof), ik.lower, ik.upper)
        pos, quat = ik.forward(q_goal)
        res = ik.solve(pos, quat, home, max_iters=150)
        assert np.all(res.q >= ik.lower - 1e-12) and np.all(res.q <= ik.upper + 1e-12)
        p, q = ik.forward(res.q)
        errors.append(float(np.linalg.norm(p - pos)))
        assert np.linalg.norm(quat_error(quat, q)) < 0.02
    assert max(errors) < 0.005, f"worst position error {1e3 * max(errors):.2f} mm"
    assert np.median(errors) < 0.001


def test_unreachable_target_stays_within_limits_and_gets_as_close_as_it_can(panda_model):
    ik, home = _ik(panda_model, "panda_right", "right")
    far = np.array([2.0, 0.0, 0.5])  # 2 m away: beyond the Panda's 0.855 m reach
    res = ik.solve(far, None, home, max_iters=200)
    assert not res.converged
    assert np.all(res.q >= ik.lower) and np.all(res.q <= ik.upper)
    p, _ = ik.forward(res.q)
    shoulder = np.array([0.0, 0.0, 0.333])
    # stretched out towards the target: the flange is near full reach, in the target's direction
    assert np.linalg.norm(p - shoulder) > 0.8
    assert (
        np.dot((p - shoulder) / np.linalg.norm(p - shoulder), (far - shoulder) / np.linalg.norm(far - shoulder)) > 0.97
    )


def test_active_set_keeps_converging_when_a_joint_sits_on_its_limit(panda_model):
    ik, home = _ik(panda_model, "panda_right", "right", nullspace_gain=0.0)
    # a target whose solution has joint 4 (elbow) near its upper limit: the arm almost stretched
    q_goal = home.copy()
    q_goal[3] = ik.upper[3]
    pos, quat = ik.forward(q_goal)
    start = home.copy()
    start[3] = ik.upper[3]  # start pressed against the limit
    res = ik.solve(pos, quat, start, max_iters=200)
    assert res.pos_error < 0.002
    assert res.q[3] <= ik.upper[3]


def test_position_only_and_warm_start(panda_model):
    ik, home = _ik(panda_model, "panda_right", "right")
    p0, _ = ik.forward(home)
    res = ik.solve(p0 + np.array([0.05, -0.03, 0.04]), None, home)
    assert res.converged and res.pos_error < 5e-4
    # warm start from the answer: already there, no iterations needed
    again = ik.solve(p0 + np.array([0.05, -0.03, 0.04]), None, res.q)
    assert again.iterations == 0


def test_quat_error_is_the_rotation_vector():
    import mujoco

    target = np.empty(4)
    mujoco.mju_axisAngle2Quat(target, np.array([0.0, 0.0, 1.0]), 0.3)
    err = quat_error(target, np.array([1.0, 0.0, 0.0, 0.0]))
    np.testing.assert_allclose(err, [0, 0, 0.3], atol=1e-12)
    # the short way round for q and -q
    np.testing.assert_allclose(quat_error(-target, np.array([1.0, 0, 0, 0])), [0, 0, 0.3], atol=1e-12)


def test_bad_names_are_reported(panda_model):
    with pytest.raises(KeyError, match="no site 'nope'"):
        DLSIK(panda_model, "nope", ["right_arm/joint1"])
    with pytest.raises(KeyError, match="no joint 'joint9'"):
        DLSIK(panda_model, "right_arm/flange", ["joint9"])
