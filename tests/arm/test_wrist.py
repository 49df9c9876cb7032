"""Wrist control: relative motion in the robot frame, clutch, recentre, tracking loss, workspace, speed limits."""

from __future__ import annotations

import numpy as np
import pytest

from orca.arm.ik import DLSIK
from orca.arm.platforms import get_platform
from orca.arm.wrist import OPENXR_TO_ROBOT, WristControlConfig, WristController
from orca.core.types import Pose

DT = 0.01


def _controller(model, **cfg) -> WristController:
    mount = get_platform("panda_right").mount("right")
    ik = DLSIK(model, mount.flange_site, mount.joint_names, rest=mount.arm.home)
    return WristController(
        ik, mount.arm.home, mount.arm.velocity, WristControlConfig(**cfg), shoulder=np.array([0.0, 0.0, 0.333])
    )


def _pose(p, quat=(1.0, 0.0, 0.0, 0.0)) -> Pose:
    return Pose(position=np.asarray(p, dtype=float), quaternion=np.asarray(quat, dtype=float), frame="operator")


def _run(ctrl, poses, t0=0.0, epoch=0):
    t = t0
    for p in poses:
        ctrl.update(p, t, DT, epoch)
        t += DT
    return t


def test_operator_motion_maps_to_robot_frame(panda_model):
    ctrl = _controller(panda_model)
    start, _ = ctrl.ik.forward(ctrl.q_cmd)
    base = np.array([0.1, 1.2, -0.3])  # wherever the operator stands: only displacements count
    # OpenXR: +y is up, -z is forward.  Move up 4 cm and forward 3 cm over a second.
    steps = [_pose(base + np.array([0.0, 0.04, -0.03]) * min(1.0, k / 50)) for k in range(150)]
    _run(ctrl, steps)
    end, _ = ctrl.ik.forward(ctrl.q_cmd)
    np.testing.assert_allclose(end - start, [0.03, 0.0, 0.04], atol=0.002)
    assert ctrl.anchors == 1


def test_rotation_follows_and_can_be_switched_off(panda_model):
    import mujoco

    for follow in (True, False):
        ctrl = _controller(panda_model, follow_orientation=follow)
        _, q0 = ctrl.ik.forward(ctrl.q_cmd)
        quat = np.empty(4)
        mujoco.mju_axisAngle2Quat(quat, np.array([0.0, 1.0, 0.0]), 0.4)  # turn about the operator's vertical
        _run(ctrl, [_pose([0, 1, 0])] + [_pose([0, 1, 0], quat)] * 150)
        _, q1 = ctrl.ik.forward(ctrl.q_cmd)
        dq = np.empty(4)
        inv = np.empty(4)
        mujoco.mju_negQuat(inv, q0)
        mujoco.mju_mulQuat(dq, q1, inv)
        angle = 2 * np.arccos(min(1.0, abs(dq[0])))
        axis = dq[1:] / (np.linalg.norm(dq[1:]) + 1e-12) * np.sign(dq[0])
        if follow:
            assert angle == pytest.approx(0.4, abs=0.02)
            np.testing.assert_allclose(axis, OPENXR_TO_ROBOT @ [0, 1, 0], atol=0.05)  # robot z: vertical
        else:
            assert angle < 0.05


def test_clutch_holds_then_reanchors_without_a_jump(panda_model):
    ctrl = _controller(panda_model)
    t = _run(ctrl, [_pose([0, 1, 0])] * 5)
    ctrl.clutch(False)
    held = ctrl.q_cmd.copy()
    t = _run(ctrl, [_pose([0.3, 1.2, 0.1])] * 50, t)  # operator moves while released: nothing happens
    np.testing.assert_array_equal(ctrl.q_cmd, held)
    ctrl.clutch(True)
    t = _run(ctrl, [_pose([0.3, 1.2, 0.1])] * 20, t)  # engaged at the new place: still no motion
    np.testing.assert_allclose(ctrl.q_cmd, held, atol=1e-3)
    assert ctrl.anchors == 2
    start, _ = ctrl.ik.forward(ctrl.q_cmd)
    _run(ctrl, [_pose([0.3, 1.2, 0.1 - 0.02])] * 100, t)  # then moves 2 cm forward (OpenXR -z)
    end, _ = ctrl.ik.forward(ctrl.q_cmd)
    np.testing.assert_allclose(end - start, [0.02, 0, 0], atol=0.002)


def test_epoch_change_and_tracking_loss_reanchor(panda_model):
    ctrl = _controller(panda_model, lost_timeout_s=0.2)
    t = _run(ctrl, [_pose([0, 1, 0])] * 5)
    assert ctrl.anchors == 1
    t = _run(ctrl, [_pose([0.5, 1, 0])] * 3, t, epoch=1)  # recentred: the jump of the operator's pose is ignored
    assert ctrl.anchors == 2
    q = ctrl.q_cmd.copy()
    for _ in range(30):  # 0.3 s without frames: released
        ctrl.update(None, t, DT)
        t += DT
    t = _run(ctrl, [_pose([-0.4, 1.3, 0.2])] * 10, t, epoch=1)  # comes back elsewhere: re-anchored, no jump
    assert ctrl.anchors == 3
    np.testing.assert_allclose(ctrl.q_cmd, q, atol=1e-3)


def test_recentre_home_drives_back_under_the_speed_limit(panda_model):
    ctrl = _controller(panda_model)
    t = _run(ctrl, [_pose([0, 1, 0])] + [_pose([0.0, 1.1, -0.1])] * 200)
    assert np.abs(ctrl.q_cmd - ctrl.home).max() > 0.05
    ctrl.recentre(home=True)
    prev = ctrl.q_cmd.copy()
    for _ in range(400):
        q = ctrl.update(_pose([0.0, 1.1, -0.1]), t, DT)
        assert np.all(np.abs(q - prev) <= ctrl.vmax * DT + 1e-12)
        prev = q
        t += DT
    np.testing.assert_allclose(ctrl.q_cmd, ctrl.home, atol=0.01)


def test_joint_speed_limit_and_workspace(panda_model):
    ctrl = _controller(panda_model, workspace_min=(0.1, -0.5, 0.3), workspace_max=(0.7, 0.5, 0.9), reach=0.8)
    t = _run(ctrl, [_pose([0, 1, 0])])
    prev = ctrl.q_cmd.copy()
    for _ in range(300):  # the operator reaches 1.5 m down: far below the floor of the workspace
        q = ctrl.update(_pose([0.0, -0.5, 0.0]), t, DT)
        assert np.all(np.abs(q - prev) <= ctrl.vmax * DT + 1e-12)
        prev = q
        t += DT
    p, _ = ctrl.ik.forward(ctrl.q_cmd)
    assert p[2] == pytest.approx(0.3, abs=0.003)
    assert np.all(ctrl.q_cmd >= ctrl.ik.lower) and np.all(ctrl.q_cmd <= ctrl.ik.upper)
    assert np.linalg.norm(ctrl.clamp_workspace(np.array([3.0, 0.0, 0.333])) - [0, 0, 0.333]) == pytest.approx(0.7)


def test_config_validation():
    with pytest.raises(ValueError, match="must exceed workspace_min"):
        WristControlConfig(workspace_min=(0, 0, 0), workspace_max=(1, -1, 1))
    with pytest.raises(ValueError):
        WristControlConfig(scale=0)
