"""Packet formats, byte for byte: the test vectors, and agreement with the official SDKs' own code."""

from __future__ import annotations

import random

import pytest

from orca.hardware import control_table as ct
from orca.hardware.protocol import dynamixel as dxl
from orca.hardware.protocol import feetech as ft


def h(s: str) -> bytes:
    return bytes.fromhex(s)


def test_dynamixel_vectors():
    assert dxl.instruction(1, dxl.PING) == h("FF FF FD 00 01 03 00 01 19 4E")
    assert dxl.instruction(1, dxl.READ, dxl.read_params(132, 4)) == h("FF FF FD 00 01 07 00 02 84 00 04 00 1D 15")
    assert dxl.status(1, 0, bytes((0xC4, 0x04, 0x34))) == h("FF FF FD 00 01 07 00 55 00 C4 04 34 22 D2")


def test_feetech_vectors():
    assert ft.instruction(1, ft.PING) == h("FF FF 01 02 01 FB")
    assert ft.instruction(1, ft.READ, bytes((56, 2))) == h("FF FF 01 04 02 38 02 BE")
    body = bytes((42, 2, 1)) + (2048).to_bytes(2, "little") + bytes((2,)) + (2047).to_bytes(2, "little")
    assert ft.instruction(0xFE, ft.SYNC_WRITE, body) == h("FF FF FE 0A 83 2A 02 01 00 08 02 FF 07 37")


def test_crc_matches_the_dynamixel_sdk():
    from dynamixel_sdk.protocol2_packet_handler import Protocol2PacketHandler

    sdk = Protocol2PacketHandler()
    rng = random.Random(0)
    for n in (0, 1, 2, 7, 15, 16, 17, 99, 544, 1000):
        data = bytes(rng.randrange(256) for _ in range(n))
        assert dxl.crc16(data) == sdk.updateCRC(0, list(data), n)


def test_byte_stuffing_round_trip_and_sdk_agreement():
    from dynamixel_sdk.protocol2_packet_handler import Protocol2PacketHandler

    params = bytes((0x10, 0x00)) + h("FF FF FD 07 FF FF FD FD 01")
    pkt = dxl.instruction(7, dxl.WRITE, params)
    # the SDK stuffs the same way: build its packet and compare
    sdk = Protocol2PacketHandler()
    tx = [0] * 7 + [dxl.WRITE] + list(params) + [0, 0]
    tx[4], tx[5], tx[6] = 7, (len(params) + 3) & 0xFF, (len(params) + 3) >> 8
    tx = sdk.addStuffing(tx)  # (its txPacket drops this return value: the SDK never sends stuffed packets)
    n = (tx[5] | tx[6] << 8) + 7
    tx[0:4] = [0xFF, 0xFF, 0xFD, 0x00]
    crc = sdk.updateCRC(0, tx, n - 2)
    tx[n - 2], tx[n - 1] = crc & 0xFF, crc >> 8
    assert pkt == bytes(tx[:n])
    assert pkt.count(h("FF FF FD")) == 3  # header + two stuffed occurrences (each followed by FD)
    result, parsed, end = dxl.parse(bytearray(pkt))
    assert result == dxl.ParseResult.PACKET and parsed.params == params and end == len(pkt)


def test_parser_resyncs_after_garbage_and_bad_crc():
    good = dxl.status(3, 0, b"\x01\x02")
    bad = bytearray(dxl.status(4, 0, b"\x05\x06"))
    bad[-3] ^= 0x40
    buf = bytearray(h("00 FF 12 FF FF")) + bad + good
    results = []
    start = 0
    while True:
        r, p, start = dxl.parse(buf, start)
        if r == dxl.ParseResult.NEED_MORE:
            break
        results.append((r, p.id if p else None))
    assert (dxl.ParseResult.BAD_CRC, None) in results
    assert results[-1] == (dxl.ParseResult.PACKET, 3)
    # a packet split across reads: NEED_MORE keeps the partial header
    r, _, keep = dxl.parse(bytearray(good[:5]))
    assert r == dxl.ParseResult.NEED_MORE and keep == 0


def test_fast_sync_status_layout_matches_the_sdk_parser():
    entries = [(0, 1, b"\x01\x02\x03\x04"), (0x80, 2, b"\xff\xff\xfd\x00"), (0, 3, b"\x10\x20\x30\x40")]
    pkt = dxl.fast_status(entries)
    assert len(pkt) == dxl.fast_status_size([4, 4, 4])
    result, p, _ = dxl.parse(bytearray(pkt), fast=True)
    assert result == dxl.ParseResult.PACKET and p.id == dxl.BROADCAST_ID
    assert dxl.split_fast(bytes((p.error,)) + p.params, 4) == entries
    # the inner CRC slots: each covers the packet so far
    assert pkt[8 + 6 : 8 + 8] == dxl.crc16(pkt[: 8 + 6]).to_bytes(2, "little")


def test_feetech_checksum_and_parse():
    pkt = ft.status(5, 0x20, b"\x00\x08")
    r, p, _end = ft.parse(bytearray(b"\xff" + pkt))  # a stray FF before the header
    assert r == ft.ParseResult.PACKET and p.id == 5 and p.error == 0x20 and p.params == b"\x00\x08"
    broken = bytearray(pkt)
    broken[-1] ^= 1
    assert ft.parse(broken)[0] == ft.ParseResult.BAD_CRC


@pytest.mark.parametrize("value", [0, 1, 2047, -1, -2047, 4095, -4095, 32767, -32767])
def test_feetech_sign_magnitude_matches_the_sdk(value):
    from scservo_sdk.scservo_def import SCS_TOHOST, SCS_TOSCS

    reg = ct.HLS3915["Goal_Position"]  # bit 15
    raw = int.from_bytes(reg.encode(value), "little")
    assert raw == SCS_TOSCS(value, 15)
    assert reg.decode(raw.to_bytes(2, "little")) == SCS_TOHOST(raw, 15) == value
    off = ct.HLS3915["Homing_Offset"]  # bit 11
    if abs(value) <= 2047:
        assert int.from_bytes(off.encode(value), "little") == SCS_TOSCS(value, 11)


def test_control_tables_hold_the_documented_facts():
    x330, x430 = ct.XC330_T288, ct.XC430_T240BB
    assert (x330.model_number, x430.model_number) == (1220, 1080)
    for name, addr, size in [
        ("Torque_Enable", 64, 1),
        ("Goal_Position", 116, 4),
        ("Present_Position", 132, 4),
        ("Present_Current", 126, 2),
        ("Present_Temperature", 146, 1),
        ("Goal_Current", 102, 2),
        ("Current_Limit", 38, 2),
        ("Return_Delay_Time", 9, 1),
        ("Status_Return_Level", 68, 1),
    ]:
        r = x330[name]
        assert (r.address, r.size) == (addr, size), name
    # the XC430-T240BB has no current control and 126 is its load
    assert not x430.has("Goal_Current") and not x430.has("Current_Limit") and x430["Present_Load"].address == 126
    assert 5 not in x430.modes and 5 in x330.modes
    hls = ct.HLS3915
    for name, addr in [
        ("Torque_Enable", 40),
        ("Goal_Position", 42),
        ("Goal_Torque", 44),
        ("Present_Position", 56),
        ("Present_Temperature", 63),
        ("Present_Current", 69),
        ("Homing_Offset", 31),
        ("Lock", 55),
    ]:
        assert hls[name].address == addr, name
    assert [ct.FEETECH_BAUDS[c] for c in (5, 6, 7)] == [76_800, 57_600, 38_400]
    assert ct.DXL_BAUDS[3] == 1_000_000 and ct.DXL_BAUDS[5] == 3_000_000
    assert ct.model_by_number("feetech", 5130) is ct.HLS3915
