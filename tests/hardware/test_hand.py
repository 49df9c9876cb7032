"""OrcaHand on the emulator: connect without stiffening, clamping, one read per tick, and the safety policies."""

from __future__ import annotations

import time
from pathlib import Path

import numpy as np
import pytest

from orca.core.joints import JOINT_INDEX
from orca.hardware.hand import HardwareOptions, NotCalibratedError, OrcaHand
from orca.hardware.motors import MotorsMissingError
from orca.hardware.safety import MotorsNotRespondingError


def connected(emu, path, **kw) -> OrcaHand:
    hand = OrcaHand(hand=emu.family, port=emu.port, calibration_path=path, **kw)
    hand.connect()
    return hand


def test_connect_never_stiffens_and_disconnect_releases(calibrated):
    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    assert hand.is_calibrated()
    assert not any(m.torque for m in emu.motors)
    assert hand.connect()[0]  # idempotent
    hand.enable_torque()
    assert all(m.torque for m in emu.motors)
    assert {m.mode for m in emu.motors} == {5, 4}  # fingers current-based position, XC430 wrist extended position
    hand.disconnect()
    assert not any(m.torque for m in emu.motors)
    hand.disconnect()  # twice is fine


def test_torque_on_holds_where_the_hand_is(calibrated):
    emu, path = calibrated("feetech")
    hand = connected(emu, path)
    before = hand.get_joint_positions_array()
    hand.enable_torque()
    time.sleep(0.2)
    assert np.abs(hand.get_joint_positions_array() - before).max() < 0.03  # no jump to a stale goal
    hand.disconnect()


def test_uncalibrated_hand_refuses_joint_space(dxl_emu, tmp_path):
    hand = connected(dxl_emu, tmp_path / "none.yaml")
    with pytest.raises(NotCalibratedError, match="orca calibrate hand=dynamixel"):
        hand.get_joint_position()
    assert len(hand.get_motor_temp(as_dict=True)) == 17  # motor-space diagnostics still work
    hand.disconnect()


def test_missing_or_wrong_motors_fail_connect_with_the_ids(dxl_emu, tmp_path):
    dxl_emu.power_off([6, 12])
    with pytest.raises(MotorsMissingError, match="motors 6, 12 do not answer"):
        connected(dxl_emu, tmp_path / "c.yaml")


def test_every_command_is_clamped_into_rom_and_calibrated_limits(calibrated):
    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    hand.enable_torque()
    beyond = hand.model.upper + 1.0  # far past every joint's ROM
    hand.set_joint_positions(beyond)
    m = hand.map
    turn = hand.chain._turn
    for k, mid in enumerate(hand.motor_ids):
        mot = emu.motor(mid)
        goal_host = mot.get("Goal_Position") * mot.step + turn[k] * 2 * np.pi  # the driver's frame
        assert m.lower[k] - 1e-3 <= goal_host <= m.upper[k] + 1e-3, mid
    # motor-space writes are clamped too
    hand.write_motor_pos([3], [m.upper[JOINT_INDEX["index_mcp"]] + 2.0])
    k = hand.chain.index[3]
    assert emu.motor(3).get("Goal_Position") * emu.motor(3).step + hand.chain._turn[k] * 2 * np.pi <= m.upper[k] + 1e-3
    hand.disconnect()


def test_neutral_move_never_uses_single_turn_mode(calibrated):
    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    hand.init_joints()  # calibrated: torque on, clamped neutral move
    assert all(m.mode != 3 for m in emu.motors)
    time.sleep(0.3)
    q = hand.get_joint_positions_array()
    assert np.abs(q - hand.model.neutral).max() < 0.1
    with pytest.raises(ValueError, match="no 'current' mode"):
        hand.set_control_mode("current")  # the XC430 wrist has no current control
    hand.set_control_mode("position")
    assert {m.mode for m in emu.motors} == {4}
    hand.disconnect()


def test_one_sync_read_per_state_read(calibrated):
    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    before = dict(emu.stats.by_instruction)
    for _ in range(5):
        hand.get_joint_position()
    reads = {k: v - before.get(k, 0) for k, v in emu.stats.by_instruction.items() if v != before.get(k, 0)}
    assert reads == {0x8A: 5}  # five FAST_SYNC_READs, nothing else
    temps = hand.get_motor_temp(as_dict=True)
    assert set(temps) == set(hand.motor_ids) and all(t == 25 for t in temps.values())
    cur = hand.get_motor_current()
    assert np.isnan(cur[0]) and not np.isnan(cur[1:]).any()  # the XC430 wrist reports load, not current
    hand.disconnect()


def test_torque_on_maps_the_indirect_block_and_reads_7_bytes_per_motor(calibrated):
    import dynamixel_sdk as dsdk

    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    direct = hand.read_state()
    assert not hand.chain.uses_indirect  # connect only reads
    hand.enable_torque()
    assert hand.chain.uses_indirect
    before = dict(emu.stats.by_instruction)
    tx_before = emu.stats.bytes_by_instruction.get(0x9A, (0, 0))[1]
    state = hand.read_state()
    assert {k: v - before.get(k, 0) for k, v in emu.stats.by_instruction.items() if v != before.get(k, 0)} == {0x9A: 1}
    deadline = time.monotonic() + 1.0  # the emulator's thread counts a reply's bytes just after writing them
    while emu.stats.bytes_by_instruction[0x9A][1] == tx_before and time.monotonic() < deadline:
        time.sleep(0.001)
    _, tx = emu.stats.bytes_by_instruction[0x9A]
    assert tx - tx_before == 8 + 17 * (4 + 7)  # this read: one packet, 7 data bytes per motor
    assert np.abs(state.position - direct.position).max() < 0.01
    assert (state.temperature_c == direct.temperature_c).all()
    hand.disconnect()
    # what orca mapped is plain X-series indirect addressing: the official SDK reads the same block
    ph = dsdk.PortHandler(emu.port)
    assert ph.openPort() and ph.setBaudRate(1_000_000)
    group = dsdk.GroupSyncRead(ph, dsdk.PacketHandler(2.0), 208, 7)  # the XC330 fingers' Indirect_Data_1..7
    for i in range(2, 18):
        group.addParam(i)
    assert group.txRxPacket() == dsdk.COMM_SUCCESS
    for i in range(2, 18):
        pos = group.getData(i, 210, 4)
        assert abs((pos - (1 << 32) if pos & (1 << 31) else pos) - emu.motor(i).present_raw()) <= 2
        assert group.getData(i, 214, 1) == round(emu.motor(i).temperature)
    ph.closePort()


def test_old_firmware_falls_back_to_the_direct_block(emulator_factory, tmp_path):
    emu = emulator_factory("dynamixel", firmware=44)  # no fast sync/bulk read
    hand = connected(emu, tmp_path / "none.yaml")
    hand.chain.ensure_indirect()
    for _ in range(4):
        state = hand.read_state()
        assert state.fresh.all()
    assert not hand.chain.uses_indirect and emu.stats.by_instruction.get(0x82, 0) >= 4
    hand.disconnect()


def test_overheating_holds_with_torque_off_then_resumes_when_cool(calibrated):
    emu, path = calibrated("dynamixel")  # the default 120 s cooling: the motor stays hot until it is cooled below
    hand = connected(emu, path)
    events = []
    hand.on_event = events.append
    hand.enable_torque()
    emu.set_temperature(9, 75.0)  # middle_pip: above the 70 °C limit
    for reads in range(1, 10):  # noqa: B007 - counted below: a jump of 50 °C must be read again and again, then trips
        hand.get_joint_position()
        if hand.thermal.latched:
            break
    assert reads >= 3  # never on the first hot reading
    assert hand.thermal.latched and not any(m.torque for m in emu.motors)  # all motors hold, torque off
    assert "motor 9 at 75" in events[-1]
    goal = emu.motor(3).get("Goal_Position")
    hand.set_joint_positions(hand.model.upper)
    assert emu.motor(3).get("Goal_Position") == goal and hand.commands_held == 1  # commands do not get through
    emu.set_temperature(9, 65.0)  # cooler, but not yet 10 °C below the limit: still held
    hand.get_joint_position()
    assert hand.thermal.latched
    emu.set_temperature(9, 45.0)
    deadline = time.monotonic() + 10
    while hand.thermal.latched and time.monotonic() < deadline:
        time.sleep(0.1)
        hand.get_joint_position()
    assert not hand.thermal.latched and "released" in events[-1]
    assert all(m.torque for m in emu.motors)  # resumed, overheat flag cleared by a reboot
    assert emu.motor(9).hw_error == 0
    hand.disconnect()


def test_overload_is_recovered_by_reboot_and_restore(calibrated):
    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    hand.enable_torque()
    hand.set_max_current(250)
    emu.inject_overload(7)
    assert not emu.motor(7).torque
    hand.get_joint_position()  # the alert bit in the status packet triggers the recovery
    m = emu.motor(7)
    assert m.hw_error == 0 and m.torque and m.mode == 5 and m.get("Goal_Current") == 250
    assert hand.overload.reboots == {7: 1} and emu.stats.by_instruction.get(0x08) == 1
    hand.disconnect()


def test_feetech_overload_is_rearmed(calibrated):
    emu, path = calibrated("feetech")
    hand = connected(emu, path)
    hand.enable_torque()
    emu.inject_overload(4)
    hand.get_joint_position()
    assert emu.motor(4).torque and emu.motor(4).hw_error == 0 and hand.overload.reboots == {4: 1}
    hand.disconnect()


def test_unplugged_motor_cable_stops_with_torque_off_and_calibration_intact(calibrated):
    emu, path = calibrated("dynamixel")
    before = Path(path).read_text()
    hand = connected(emu, path, options=HardwareOptions(stale_after_s=0.1))
    hand.enable_torque()
    emu.power_off([10, 11, 12])  # the pinky/middle branch of the daisy chain is pulled
    with pytest.raises(MotorsNotRespondingError, match="motors 10, 11, 12 stopped answering.*torque is off"):
        for _ in range(50):
            hand.get_joint_position()
            time.sleep(0.01)
    assert not any(m.torque for m in emu.motors if m.powered)
    assert Path(path).read_text() == before
    hand.disconnect()


def test_usb_unplug_mid_run_is_a_clear_error(calibrated):
    from orca.hardware.link import PortLostError

    emu, path = calibrated("dynamixel")
    before = Path(path).read_text()
    hand = connected(emu, path)
    hand.enable_torque()
    emu.unplug()
    with pytest.raises(PortLostError) as err:
        for _ in range(3):
            hand.set_joint_positions(hand.model.neutral)
            hand.get_joint_position()
    msg = str(err.value)
    assert "lost the serial port" in msg and "plug it back in" in msg and "\n" not in msg
    hand.disconnect()
    assert not hand.is_connected() and Path(path).read_text() == before


def test_corrupted_replies_while_streaming_are_retried_and_counted(calibrated):
    emu, path = calibrated("dynamixel")
    hand = connected(emu, path)
    hand.enable_torque()
    emu.corrupt_rate = 0.05
    for _ in range(40):
        hand.set_joint_positions(hand.model.neutral)
        hand.get_joint_position()
    emu.corrupt_rate = 0.0
    stats = hand.stats()
    assert emu.stats.replies_corrupted > 0
    assert stats["bus_corrupt"] >= emu.stats.replies_corrupted * 0.5 and stats["bus_retries"] > 0
    hand.disconnect()


def test_family_and_baud_rate_are_detected_when_not_given(emulator_factory, tmp_path):
    ft = emulator_factory("feetech")
    hand = OrcaHand(port=ft.port, calibration_path=tmp_path / "a.yaml")  # no hand=: the bundled model is Dynamixel
    hand.connect()
    assert hand.model.family == "feetech" and hand.motor_models[0].name == "HLS3930"
    hand.disconnect()
    fast = emulator_factory("dynamixel", baudrate=3_000_000)
    hand = OrcaHand(hand="dynamixel", port=fast.port, calibration_path=tmp_path / "b.yaml")
    hand.connect()
    assert hand.baudrate == 3_000_000 and hand.bus.baudrate == 3_000_000
    hand.disconnect()
    with pytest.raises(MotorsMissingError, match="at 1000000 baud.*no motor answers"):
        OrcaHand(hand="dynamixel", port=fast.port, baudrate=1_000_000, calibration_path=tmp_path / "c.yaml").connect()
