"""The arm follows the operator's wrist in simulation: hand wrist displacement = mapped operator displacement, and
the palm turns with the operator's wrist whatever the hand's own wrist joint does."""

from __future__ import annotations

import numpy as np
import pytest

from orca.arm.teleop import PlatformOptions, PlatformTeleop
from orca.arm.wrist import OPENXR_TO_ROBOT


@pytest.fixture(scope="module")
def synthetic():
    from orca.core.hand_model import default_hand_model
    from orca.pipeline.component import RunContext
    from orca.sources.synthetic import SyntheticConfig, SyntheticSource

    src = SyntheticSource(SyntheticConfig(), RunContext(hand=default_hand_model()))
    src.start()
    return src


@pytest.mark.parametrize(("platform", "side"), [("panda", "right"), ("openarm", "right"), ("panda_bimanual", "left")])
def test_flange_tracks_the_operator_wrist(platform, side, synthetic):
    from orca.core.types import HandFrame

    teleop = PlatformTeleop(PlatformOptions(name=platform), control_dt=0.01)
    ctrl = teleop.controllers[side]
    errors, moved = [], []
    p0 = op0 = None
    for k in range(250):
        t = k * 0.01
        frame = synthetic.frame_at(t, t)
        frame = HandFrame(landmarks=frame.landmarks, handedness=side, wrist_pose=frame.wrist_pose, epoch=frame.epoch)
        teleop.tick(frame=frame, t=t)
        pos, _ = teleop.robot.site_pose(teleop.robot.arm(side).control_site)
        if p0 is None:
            p0, op0 = pos.copy(), np.asarray(frame.wrist_pose.position).copy()
        expected = p0 + OPENXR_TO_ROBOT @ (np.asarray(frame.wrist_pose.position) - op0)
        if k > 30:  # after the servos have caught up with the first motion
            errors.append(np.linalg.norm(pos - expected))
            moved.append(np.linalg.norm(pos - p0))
    assert ctrl.anchors == 1
    assert max(moved) > 0.02, "the synthetic wrist moves several centimetres"
    assert np.median(errors) < 0.006 and max(errors) < 0.015, (np.median(errors), max(errors))
    # the other arm (bimanual) holds its home posture
    for other in teleop.controllers:
        if other != side:
            np.testing.assert_allclose(teleop.robot.arm_q(other), teleop.robot.arm(other).home, atol=5e-3)


def test_hand_command_reaches_the_hand_servos():
    from orca.core.types import OrcaJointPositions

    teleop = PlatformTeleop(PlatformOptions(name="panda"))
    cmd = OrcaJointPositions.from_dict({"ring_mcp": 1.2, "pinky_mcp": 1.0})  # clear of the neutral thumb
    for _ in range(60):
        teleop.tick(hand_command=cmd)
    q = teleop.robot.hand_q("right")
    from orca.core.joints import JOINT_INDEX

    assert q[JOINT_INDEX["ring_mcp"]] == pytest.approx(1.2, abs=0.05)
    assert q[JOINT_INDEX["pinky_mcp"]] == pytest.approx(1.0, abs=0.05)
    # joints the command leaves out keep their previous targets (neutral)
    arm = teleop.robot.arm("right")
    assert teleop.robot.data.ctrl[arm.hand_actuators[JOINT_INDEX["middle_mcp"]]] == pytest.approx(
        arm.hand_home[JOINT_INDEX["middle_mcp"]]
    )


def test_palm_orientation_follows_the_operator_even_when_the_hand_wrist_flexes():
    """The retargeter flexes the hand's wrist joint while the operator's wrist pose stays still: the arm makes up
    for it, so the palm keeps its orientation (no double counting of the wrist flexion)."""
    import mujoco

    from orca.core.types import HandFrame, OrcaJointPositions, Pose

    teleop = PlatformTeleop(PlatformOptions(name="panda"), control_dt=0.01)
    arm = teleop.robot.arm("right")
    lm = np.zeros((21, 3))
    lm[1:] = np.linspace([0.01, 0.02, 0.0], [0.0, 0.15, 0.01], 20)  # any landmarks: only the pose matters here
    pose = Pose(position=np.array([0.0, 1.2, 0.0]), quaternion=np.array([1.0, 0, 0, 0]), frame="operator")
    frame = HandFrame(landmarks=lm, wrist_pose=pose)
    for k in range(20):
        teleop.tick(frame=frame, t=k * 0.01)
    _, q0 = teleop.robot.site_pose(arm.control_site)
    for k in range(20, 220):  # now the hand's wrist flexes 0.5 rad
        teleop.tick(frame=frame, hand_command=OrcaJointPositions.from_dict({"wrist": -0.5 - 0.35}), t=k * 0.01)
    _, q1 = teleop.robot.site_pose(arm.control_site)
    err = np.empty(3)
    inv = np.empty(4)
    mujoco.mju_negQuat(inv, q0)
    dq = np.empty(4)
    mujoco.mju_mulQuat(dq, q1, inv)
    mujoco.mju_quat2Vel(err, dq, 1.0)
    assert np.linalg.norm(err) < 0.03  # the palm kept its orientation within 2 degrees
    from orca.core.joints import JOINT_INDEX

    assert teleop.robot.hand_q("right")[JOINT_INDEX["wrist"]] == pytest.approx(-0.85, abs=0.05)
    assert np.abs(teleop.robot.arm_q("right") - arm.home).max() > 0.3  # ... because the arm turned instead
