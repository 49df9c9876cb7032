"""Readings are real or rejected: a reply that is not the answer to this request, or a value no motor can have,
is a read error (counted, never acted on, never passed on)."""

from __future__ import annotations

from orca.hardware.hand import OrcaHand


def _hand(emu, path) -> OrcaHand:
    hand = OrcaHand(hand=emu.family, port=emu.port, calibration_path=path)
    hand.connect()
    return hand


def test_a_late_fast_read_reply_is_never_decoded_as_the_next_read(calibrated):
    emu, path = calibrated("dynamixel")
    hand = _hand(emu, path)
    hand.enable_torque()  # maps the indirect block: FAST_BULK_READ of 7 bytes per motor
    assert hand.chain.uses_indirect
    lo, hi = hand.map.lower, hand.map.upper  # type: ignore[union-attr]
    for _ in range(3):
        emu.delay_replies(0.15)  # arrives while the host waits for its fallback read of the 21-byte block
        for _ in range(4):
            state = hand.read_state()
            temps = state.temperature_c[state.fresh]
            assert ((temps >= 20) & (temps <= 30)).all(), state.temperature_c
            pos = state.position[state.fresh]
            assert ((pos > lo[state.fresh] - 0.3) & (pos < hi[state.fresh] + 0.3)).all(), state.position
    assert hand.thermal.trips == 0 and hand.torque_enabled
    assert hand.stats()["bus_rejected"] >= 1  # the late packet was seen and refused
    hand.disconnect()


def test_impossible_values_are_read_errors_and_one_hot_reading_is_no_trip(calibrated):
    emu, path = calibrated("dynamixel")
    hand = _hand(emu, path)
    hand.enable_torque()
    chain = hand.chain
    good = hand.read_state()
    k = chain.index[9]
    emu.set_temperature(9, 254)  # a value no working motor reports (a decoding error looks like this)
    state = hand.read_state()
    assert not state.fresh[k] and state.temperature_c[k] == good.temperature_c[k]
    assert chain.implausible >= 1 and hand.thermal.trips == 0 and hand.torque_enabled
    for celsius in (33, 41, 49, 57, 65):  # heating at a pace physics allows: every reading counts
        emu.set_temperature(9, celsius)
        assert hand.read_state().temperature_c[k] == celsius
    emu.set_temperature(9, 71)  # over the 70 °C limit: one reading is not enough to act on
    s1 = hand.read_state()
    assert hand.thermal.trips == 0 and s1.fresh[k] and s1.temperature_c[k] == 71
    for _ in range(2):  # consistent readings are
        hand.read_state()
    assert hand.thermal.trips == 1
    hand.disconnect()


def test_noisy_bus_gives_no_false_trip_and_no_implausible_value(calibrated):
    """The short version of benchmarks/bench_noisy_bus.py (10 minutes): 5 % dropped, 2 % corrupted replies."""
    emu, path = calibrated("dynamixel")
    hand = _hand(emu, path)
    hand.enable_torque()
    lo, hi = hand.map.lower, hand.map.upper  # type: ignore[union-attr]
    emu.drop_rate, emu.corrupt_rate = 0.05, 0.02
    bad = 0
    for _ in range(400):
        state = hand.read_state()
        f = state.fresh
        bad += int((~((state.temperature_c[f] >= 20) & (state.temperature_c[f] <= 45))).sum())
        bad += int((~((state.position[f] > lo[f] - 0.3) & (state.position[f] < hi[f] + 0.3))).sum())
    assert bad == 0 and hand.thermal.trips == 0 and hand.torque_enabled, hand.stats()
    assert emu.stats.replies_dropped > 0 and emu.stats.replies_corrupted > 0, emu.stats
    assert hand.stats()["implausible_reads"] == 0  # CRCs catch every flipped bit: nothing impossible gets through
    hand.disconnect()
