"""The emulator is a test bench for other clients too: the peer orca_core calibrates it, for both motor families,
with every instruction it sends answered (Feetech offset calibration 0x0B and reboot 0x08 included)."""

from __future__ import annotations

import pathlib

import pytest
import yaml

orca_core = pytest.importorskip("orca_core")

#: orca_core's calibration waits in real time for each stall: speed the emulated physics up more than usual
SCALE = 8.0


@pytest.mark.slow
@pytest.mark.parametrize("family", ["dynamixel", "feetech"])
def test_orca_core_calibrates_the_emulated_hand(emulator_factory, tmp_path, family):
    emu = emulator_factory(family, seed=3, time_scale=SCALE)
    src = pathlib.Path(orca_core.__file__).parent / "models" / "v2" / "orcahand-right" / "config.yaml"
    cfg = yaml.safe_load(src.read_text())
    cfg.update(port=emu.port, motor_type=family, baudrate=1_000_000)
    (tmp_path / "config.yaml").write_text(yaml.safe_dump(cfg))
    hand = orca_core.OrcaHand(config_path=str(tmp_path / "config.yaml"))
    ok, msg = hand.connect(interactive=False)
    assert ok, msg
    events: list[dict] = []
    try:
        hand.calibrate(blocking=True, progress_callback=events.append)
        assert hand.calibrated, [e for e in events if "fail" in str(e) or "abort" in str(e)][:5]
        kinds = [e.get("event") for e in events]
        assert "offset_calibration_failed" not in kinds and "calibration_aborted" not in kinds
        assert kinds[-1] == "calibration_done"
    finally:
        hand.disconnect()
    assert not any(m.torque for m in emu.motors)
    if family == "feetech":
        assert emu.stats.by_instruction.get(0x0B, 0) >= 32  # one offset calibration per motor and stop


def test_feetech_offset_calibration_and_reboot_with_the_official_sdk(ft_emu):
    """scservo_sdk-style packets (orca_core's vendored copy of the Feetech SDK): OFSCAL makes the present position
    read the given value and persists in EEPROM; REBOOT draws no reply, reloads RAM, and the motor comes back."""
    import time

    from orca_core.hardware.feetech.port_handler import PortHandler
    from orca_core.hardware.feetech.protocol_packet_handler import protocol_packet_handler
    from orca_core.hardware.feetech.scservo_def import COMM_SUCCESS

    ph = PortHandler(ft_emu.port)
    assert ph.openPort() and ph.setBaudRate(1_000_000)
    pk = protocol_packet_handler(ph, 0)
    assert pk.reOfsCal(5, 3595) == (COMM_SUCCESS, 0)
    pos, res, _ = pk.read2ByteTxRx(5, 56)
    assert res == COMM_SUCCESS and abs(pos - 3595) <= 2
    m = ft_emu.motor(5)
    assert m.saved_eeprom[31:33] == bytes(m.mem[31:33])  # Homing_Offset (31) persisted
    assert pk.write1ByteTxRx(5, 40, 1)[0] == COMM_SUCCESS  # torque on (RAM)
    assert pk.reBoot(5) == COMM_SUCCESS
    time.sleep(ft_emu.reboot_s + 0.1)
    torque, res, _ = pk.read1ByteTxRx(5, 40)
    assert res == COMM_SUCCESS and torque == 0  # RAM reloaded: torque off after the reboot
    pos, res, _ = pk.read2ByteTxRx(5, 56)
    assert abs(pos - 3595) <= 2  # the offset survived it
    ph.closePort()
