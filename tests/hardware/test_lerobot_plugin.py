"""The LeRobot plugin's real backend: `--robot.type=orca_hand --robot.backend=real` over the pty emulator."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from orca.core.joints import JOINT_NAMES


def test_lerobot_robot_drives_the_emulated_hand(calibrated, tmp_path):
    from lerobot_robot_orca import OrcaHand, OrcaHandConfig

    emu, path = calibrated("dynamixel")
    (tmp_path / "cal").mkdir()
    (tmp_path / "cal" / "right.yaml").write_bytes(Path(path).read_bytes())
    robot = OrcaHand(OrcaHandConfig(backend="real", port=emu.port, id="right", calibration_dir=tmp_path / "cal"))
    assert robot._calibration_path == tmp_path / "cal" / "right.yaml"
    robot.connect(calibrate=False)
    try:
        assert robot.is_calibrated
        assert any(m.torque for m in emu.motors)  # configure() turned torque on
        start = robot.get_observation()
        assert set(start) == {f"{j}.pos" for j in JOINT_NAMES}
        goal = start["index_mcp.pos"] + 0.4
        robot.send_action({"index_mcp.pos": goal})
        t0 = time.monotonic()
        while time.monotonic() - t0 < 3.0:
            obs = robot.get_observation()
            if abs(obs["index_mcp.pos"] - goal) < 0.05:
                break
            time.sleep(0.02)
        assert obs["index_mcp.pos"] == pytest.approx(goal, abs=0.05)  # real bytes moved the emulated finger
    finally:
        robot.disconnect()
    assert not any(m.torque for m in emu.motors)  # torque off on disconnect


def test_lerobot_calibrate_flow_on_an_uncalibrated_hand(dxl_emu, tmp_path):
    """What `lerobot-calibrate` does: connect(calibrate=False) leaves the hand limp, calibrate() measures it."""
    from lerobot_robot_orca import OrcaHand, OrcaHandConfig

    robot = OrcaHand(OrcaHandConfig(backend="real", port=dxl_emu.port, calibration_dir=tmp_path))
    robot.connect(calibrate=False)
    try:
        assert not robot.is_calibrated
        assert not any(m.torque for m in dxl_emu.motors)  # not stiffened without a calibration
        with pytest.raises(ConnectionError, match="no calibration .*lerobot-calibrate"):
            robot.get_observation()
        robot.calibrate()
        assert robot.is_calibrated and (tmp_path / "orca_hand.yaml").is_file()
    finally:
        robot.disconnect()
