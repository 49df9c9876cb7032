"""The emulator speaks the real protocols: the official dynamixel_sdk and scservo_sdk talk to it unmodified."""

from __future__ import annotations

import dynamixel_sdk as dsdk
import pytest
import scservo_sdk as ssdk

IDS = list(range(1, 18))


@pytest.fixture(autouse=True)
def patient_sdks(monkeypatch):
    """The SDKs time a reply out 2x16 ms + wire time after the request; the in-process emulator on a loaded 2-core
    CI machine can miss that by a scheduler hiccup.  Their LATENCY_TIMER knob widens it (protocol, not timing, is
    under test here)."""
    import dynamixel_sdk.port_handler as dph
    import scservo_sdk.port_handler as sph

    monkeypatch.setattr(dph, "LATENCY_TIMER", 100)
    monkeypatch.setattr(sph, "LATENCY_TIMER", 100)


@pytest.fixture
def dxl_port(dxl_emu):
    ph = dsdk.PortHandler(dxl_emu.port)
    assert ph.openPort() and ph.setBaudRate(1_000_000)
    yield ph, dsdk.PacketHandler(2.0), dxl_emu
    ph.closePort()


def test_dynamixel_sdk_ping_models_and_firmware(dxl_port):
    ph, pk, _emu = dxl_port
    assert pk.ping(ph, 2)[:2] == (1220, dsdk.COMM_SUCCESS)  # XC330-T288 finger
    assert pk.ping(ph, 1)[:2] == (1080, dsdk.COMM_SUCCESS)  # XC430-T240BB wrist
    assert pk.ping(ph, 30)[1] == dsdk.COMM_RX_TIMEOUT  # absent ids stay silent
    fw, res, _ = pk.read1ByteTxRx(ph, 2, 6)
    assert (fw, res) == (52, dsdk.COMM_SUCCESS)


def test_dynamixel_sdk_sync_read_and_fast_sync_read_agree_with_the_emulator(dxl_port):
    ph, pk, emu = dxl_port
    for fast in (False, True):
        group = dsdk.GroupSyncRead(ph, pk, 126, 21)  # current/load, velocity, position, voltage, temperature
        for i in IDS:
            assert group.addParam(i)
        assert (group.fastSyncRead() if fast else group.txRxPacket()) == dsdk.COMM_SUCCESS
        for i in IDS:
            m = emu.motor(i)
            pos = group.getData(i, 132, 4)
            pos = pos - (1 << 32) if pos & (1 << 31) else pos
            assert abs(pos - m.present_raw()) <= 2  # ±1 tick encoder noise
            assert group.getData(i, 146, 1) == round(m.temperature)
            assert group.getData(i, 144, 2) == 120  # 12.0 V


def test_dynamixel_sdk_bulk_read_and_sync_write_move_a_motor(dxl_port):
    ph, pk, emu = dxl_port
    assert pk.write1ByteTxRx(ph, 3, 11, 5)[0] == dsdk.COMM_SUCCESS  # current-based position
    start = emu.motor(3).present_raw()
    assert pk.write1ByteTxRx(ph, 3, 64, 1)[0] == dsdk.COMM_SUCCESS
    writer = dsdk.GroupSyncWrite(ph, pk, 116, 4)
    goal = start + 150
    writer.addParam(3, list(goal.to_bytes(4, "little", signed=True)))
    assert writer.txPacket() == dsdk.COMM_SUCCESS
    import time

    time.sleep(0.15)
    bulk = dsdk.GroupBulkRead(ph, pk)
    assert bulk.addParam(3, 132, 4) and bulk.addParam(1, 146, 1)
    assert bulk.txRxPacket() == dsdk.COMM_SUCCESS
    assert abs(bulk.getData(3, 132, 4) - goal) < 10
    assert bulk.getData(1, 146, 1) == 25


def test_dynamixel_eeprom_is_locked_while_torque_is_on(dxl_port):
    ph, pk, emu = dxl_port
    assert pk.write1ByteTxRx(ph, 4, 64, 1) == (dsdk.COMM_SUCCESS, 0)
    res, err = pk.write1ByteTxRx(ph, 4, 11, 3)  # Operating_Mode is EEPROM
    assert res == dsdk.COMM_SUCCESS and err == 7  # access error
    assert emu.motor(4).mode == 3  # unchanged (factory default)


def test_status_return_level_and_baud_mismatch(emulator_factory):
    emu = emulator_factory("dynamixel", status_return_level=1)
    ph = dsdk.PortHandler(emu.port)
    assert ph.openPort() and ph.setBaudRate(1_000_000)
    pk = dsdk.PacketHandler(2.0)
    assert pk.read1ByteTxRx(ph, 2, 7)[:2] == (2, dsdk.COMM_SUCCESS)  # reads still answer at level 1
    assert pk.write1ByteTxRx(ph, 2, 65, 1)[0] == dsdk.COMM_RX_TIMEOUT  # writes do not
    assert emu.motor(2).get("LED") == 1  # ...but were applied
    assert ph.setBaudRate(57600)  # the motors run at 1 Mbaud: nothing answers at another rate
    assert pk.ping(ph, 2)[1] == dsdk.COMM_RX_TIMEOUT
    ph.closePort()


def test_feetech_sdk_ping_sync_read_and_sync_write(ft_emu):
    ph = ssdk.PortHandler(ft_emu.port)
    assert ph.openPort() and ph.setBaudRate(1_000_000)
    pk = ssdk.PacketHandler(0)
    assert pk.ping(ph, 2)[:2] == (6922, ssdk.COMM_SUCCESS)  # HLS3915 (the SDK reads the model at address 3)
    assert pk.ping(ph, 1)[:2] == (4106, ssdk.COMM_SUCCESS)  # HLS3930 wrist
    group = ssdk.GroupSyncRead(ph, pk, 56, 15)
    for i in IDS:
        assert group.addParam(i)
    assert group.txRxPacket() == ssdk.COMM_SUCCESS
    for i in IDS:
        m = ft_emu.motor(i)
        assert abs(group.getData(i, 56, 2) - m.present_raw()) <= 2
        assert group.getData(i, 63, 1) == 25
    assert pk.write1ByteTxRx(ph, 5, 40, 1)[0] == ssdk.COMM_SUCCESS
    start = ft_emu.motor(5).present_raw()
    writer = ssdk.GroupSyncWrite(ph, pk, 42, 2)
    writer.addParam(5, list((start + 200).to_bytes(2, "little")))
    assert writer.txPacket() == ssdk.COMM_SUCCESS
    import time

    time.sleep(0.15)
    pos, res, _ = pk.read2ByteTxRx(ph, 5, 56)
    assert res == ssdk.COMM_SUCCESS and abs(pos - (start + 200)) < 10
    ph.closePort()


def test_id_and_baud_changes_take_effect_after_the_reply(dxl_port):
    ph, pk, _emu = dxl_port
    assert pk.write1ByteTxRx(ph, 3, 7, 30) == (dsdk.COMM_SUCCESS, 0)  # the reply still comes from id 3
    assert pk.ping(ph, 30)[:2] == (1220, dsdk.COMM_SUCCESS) and pk.ping(ph, 3)[1] == dsdk.COMM_RX_TIMEOUT
    assert pk.write1ByteTxRx(ph, 30, 8, 5) == (dsdk.COMM_SUCCESS, 0)  # Baud_Rate 5 = 3 Mbaud
    assert pk.ping(ph, 30)[1] == dsdk.COMM_RX_TIMEOUT
    assert ph.setBaudRate(3_000_000) and pk.ping(ph, 30)[:2] == (1220, dsdk.COMM_SUCCESS)


def test_feetech_eeprom_persists_only_when_unlocked(ft_emu):
    from orca.hardware.bus import FeetechBus

    bus = FeetechBus(ft_emu.port, 1_000_000)
    bus.open()
    before = bus.read(6, 7, 1)
    assert bus.write(6, 7, b"\x05")  # Return_Delay_Time with Lock = 1 (the default): works until power-off
    assert bus.read(6, 7, 1) == b"\x05"
    assert bus.write(7, 55, b"\x00") and bus.write(7, 7, b"\x06") and bus.write(7, 55, b"\x01")
    ft_emu.power_off([6, 7])
    ft_emu.power_on([6, 7])
    assert bus.read(6, 7, 1) == before
    assert bus.read(7, 7, 1) == b"\x06"
    bus.close()
