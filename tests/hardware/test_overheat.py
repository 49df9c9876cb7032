"""An overheat latch left by an earlier run clears itself once the motor has cooled (and says so)."""

from __future__ import annotations

import pytest

from orca.hardware import control_table as ct
from orca.hardware.hand import OrcaHand


def test_a_cooled_motor_with_a_latched_overheat_error_is_rebooted_and_engaged(calibrated):
    emu, path = calibrated("dynamixel")
    m = emu.motor(9)
    m.set_hw_error(ct.DXL_HW_OVERHEAT)  # what an earlier run's trip leaves: latched until a reboot
    emu.set_temperature(9, 35)  # since then it has cooled
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path)
    hand.connect()
    hand.enable_torque()
    assert all(x.torque for x in emu.motors) and not m.hw_error
    assert any("motor 9" in e and "overheat" in e and "rebooted" in e for e in hand.events), hand.events
    hand.disconnect()


def test_a_motor_still_hot_keeps_torque_off_with_a_message_saying_why(calibrated):
    from orca.errors import OrcaError

    emu, path = calibrated("dynamixel", physics={"cool_tau_s": 1e6})
    emu.motor(9).set_hw_error(ct.DXL_HW_OVERHEAT)
    emu.set_temperature(9, 66)  # below the firmware's limit, above orca's resume threshold (60 °C)
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path)
    hand.connect()
    with pytest.raises(
        OrcaError, match=r"motor 9 \(middle_pip\) overheated earlier and is still at 66 °C.*below 60 °C"
    ):
        hand.enable_torque()
    assert not any(x.torque for x in emu.motors)
    hand.disconnect()


def test_calibrate_clears_an_old_overheat_latch_too(emulator_factory, tmp_path):
    """What orca_core's own calibration can leave behind: a motor latched overheated, cool by now."""
    emu = emulator_factory("dynamixel", seed=4)
    emu.motor(14).set_hw_error(ct.DXL_HW_OVERHEAT)
    emu.set_temperature(14, 40)
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=tmp_path / "cal.yaml")
    hand.connect()
    data = hand.calibrate(joints=["thumb_abd"])
    assert data.motors[14].complete and not emu.motor(14).hw_error
    assert any("motor 14" in e and "rebooted" in e for e in hand.events)
    hand.disconnect()
