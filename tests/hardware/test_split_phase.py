"""Split-phase ticks (``OrcaHand.command(overlap=True)``, the real sink's default): each tick writes exactly its
goals followed by the next read request, in one write, and returns the reply to the previous tick's request; a
transaction in between never takes that reply as its own.  Checked byte for byte on the emulator's pty."""

from __future__ import annotations

import time

import numpy as np

from orca.hardware.bus import FeetechBus
from orca.hardware.hand import OrcaHand
from orca.hardware.protocol import dynamixel as dxl
from orca.hardware.protocol import feetech as ft

IDS = list(range(1, 18))


def _record_writes(link) -> list[bytes]:
    writes: list[bytes] = []
    real = link.write

    def write(data: bytes) -> None:
        writes.append(bytes(data))
        real(data)

    link.write = write
    return writes


def _wait(cond, timeout: float = 2.0) -> None:
    deadline = time.monotonic() + timeout
    while not cond():
        assert time.monotonic() < deadline, "the emulator did not get there"
        time.sleep(0.002)


def test_each_tick_sends_its_goals_then_the_next_request_and_returns_the_previous_reply(calibrated):
    emu, path = calibrated("dynamixel")
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path)
    hand.connect()
    hand.enable_torque()
    chain = hand.chain
    assert chain.uses_indirect
    request = dxl.instruction(dxl.BROADCAST_ID, dxl.FAST_BULK_READ,
                              b"".join(bytes((i,)) + dxl.read_params(a, n) for i, a, n in chain._indirect_items))  # fmt: skip
    q0 = hand.get_joint_positions_array()
    poses = [np.clip(q0 + 0.02 * (k + 1), hand.model.lower, hand.model.upper) for k in range(4)]
    writes = _record_writes(hand.bus.link)

    # tick 1: nothing in flight yet, so it reads at once; then its goals and the next request leave in one write
    hand.command(poses[0], overlap=True)
    goals0 = hand.map.to_motor(poses[0])
    assert writes == [request, chain._goal_packet(goals0) + request]
    assert chain.exchange_in_flight
    _wait(lambda: all(emu.motor(i).get("Goal_Position") == chain.raw_ticks(i, g)
                      for i, g in zip(chain.ids, goals0, strict=True)))  # fmt: skip

    # tick 2: one write (its goals + the next request); the reply it returns is the one tick 1 asked for
    writes.clear()
    n_reads = emu.stats.by_instruction[dxl.FAST_BULK_READ]
    hand.command(poses[1], overlap=True)
    assert writes == [chain._goal_packet(hand.map.to_motor(poses[1])) + request]
    _wait(lambda: emu.stats.by_instruction[dxl.FAST_BULK_READ] == n_reads + 1)  # tick 2's request was answered...
    base = float(hand.chain.last.temperature_c[chain.index[5]])
    emu.set_temperature(5, base + 5.0)  # ...before motor 5 warmed up

    # tick 3 returns tick 2's reply (sent before the change); tick 4 returns tick 3's (after it)
    hand.command(poses[2], overlap=True)
    assert float(hand.chain.last.temperature_c[chain.index[5]]) == base
    hand.command(poses[3], overlap=True)
    assert float(hand.chain.last.temperature_c[chain.index[5]]) == base + 5.0

    # a transaction while a reply is in flight collects that reply first (kept for the next tick) and gets its own
    writes.clear()
    temps = chain.read_register("Present_Temperature")
    assert temps[5] == int(base + 5.0) and len(temps) == 17  # the register's own reply, not the fast read's
    assert writes[0].startswith(b"\xff\xff\xfd\x00\xfe") and writes[0][7] == dxl.SYNC_READ
    assert chain.exchange_in_flight  # the settled reply still waits for its tick
    before = hand.bus.stats.rejected
    hand.command(None, overlap=True)  # no fresh command: the next request without goals
    assert writes[1:] == [request] and hand.bus.stats.rejected == before
    assert hand.bus.stats.timeouts == 0 and hand.bus.stats.corrupt == 0 and chain.implausible == 0

    # a blocking read (hold, a script's read_state) decodes the older in-flight reply first, then its own
    hand.hold()
    assert not chain.exchange_in_flight
    hand.disconnect()
    assert not any(m.torque for m in emu.motors)


def test_feetech_split_read_and_an_interleaved_ping(ft_emu):
    bus = FeetechBus(ft_emu.port, ft_emu.motors[0].baudrate)
    bus.open()
    writes = _record_writes(bus.link)
    bus.begin_sync_read(IDS, 56, 15)
    assert bus.in_flight
    assert bus.ping(3) is not None  # collects the sync read's replies first, then pings
    res = bus.finish()
    assert sorted(res.data) == IDS and all(len(d) == 15 for d in res.data.values())
    assert writes[0] == ft.instruction(ft.BROADCAST_ID, ft.SYNC_READ, bytes((56, 15)) + bytes(IDS))
    assert writes[1] == ft.instruction(3, ft.PING, b"")
    assert bus.stats.rejected == 0 and bus.stats.timeouts == 0 and not bus.in_flight
    bus.close()
