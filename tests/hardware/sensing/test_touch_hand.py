"""OrcaHandTouch on the emulated hand and sensing board, for every variant: detection, tactile forces driven by the
physics, encoder angles past the tendon slack, the closed joint loop and its watchdog."""

from __future__ import annotations

import time

import numpy as np
import pytest

from orca.core.joints import FINGERS, JOINT_INDEX, JOINT_NAMES
from orca.hardware.sensing.encoder_calibration import EncoderCalibration
from orca.hardware.touch_hand import OrcaHandTouch, SensingUnavailableError


def connect(emu, board, path, **kw) -> OrcaHandTouch:
    hand = OrcaHandTouch(hand="dynamixel", port=emu.port, calibration_path=path, sensor_port=board.port, **kw)
    hand.connect()
    return hand


def test_touch_hand_detects_reads_presses_and_zeroes(sensing_rig):
    emu, board, path = sensing_rig("touch")
    hand = connect(emu, board, path)
    try:
        assert hand.variant == "touch" and hand.detection.declared == "touch" and hand.detection.baudrate == 921_600
        assert hand.get_tactile_configuration()["fingers"] == list(FINGERS)
        board.press("index", [0.5, -0.3, 4.0])
        time.sleep(0.1)
        t = hand.get_tactile_forces()
        np.testing.assert_allclose(t.forces[1], [0.5, -0.3, 4.0], atol=1e-9)
        assert t.normal[[0, 2, 3, 4]].tolist() == [0.0] * 4
        with pytest.raises(SensingUnavailableError, match="no joint encoders"):
            hand.get_measured_joints()
        board.press("thumb", 1.2)  # a resting load: zeroing takes it away, fz clamps at zero below it
        time.sleep(0.05)
        offsets = hand.zero_tactile_sensors(num_samples=5)
        assert offsets["thumb"][2] == pytest.approx(1.2)
        board.release("thumb")
        time.sleep(0.1)
        assert hand.get_tactile_forces().normal[0] == 0.0
        board.unplug_fingertip("ring")  # the frame shrinks: the client re-reads the layout
        deadline = time.monotonic() + 1.0
        while time.monotonic() < deadline and not np.isnan(hand.get_tactile_forces().forces[3]).all():
            time.sleep(0.02)
        assert hand.get_tactile_forces().present.tolist() == [True, True, True, False, True]
    finally:
        hand.disconnect()
    assert hand.link is None


def test_a_finger_pressed_against_an_object_reads_a_force_and_stops_there(sensing_rig):
    emu, board, path = sensing_rig("touch")
    hand = connect(emu, board, path)
    try:
        hand.enable_torque()
        upper = hand.model.upper
        q = hand.get_joint_positions_array()
        for j in ("middle_mcp", "middle_pip"):
            q[JOINT_INDEX[j]] = 0.2
        hand.set_joint_positions(q, num_steps=10, step_size=0.01)
        time.sleep(0.3)
        assert hand.get_tactile_forces().normal.max() == 0.0  # nothing in the way yet
        board.block("middle", 0.7)
        for j in ("middle_mcp", "middle_pip"):
            q[JOINT_INDEX[j]] = upper[JOINT_INDEX[j]]  # close the finger on the object
        hand.set_joint_positions(q, num_steps=20, step_size=0.01)
        time.sleep(0.5)
        f = hand.get_tactile_forces().normal
        assert f[2] > 1.0  # the stalled motors' holding current, as a normal force on the pad
        assert f[[0, 1, 3, 4]].max() == 0.0
        assert abs(board.joint_angles()[JOINT_INDEX["middle_mcp"]] - 0.7) < 0.02
        board.unblock()
        time.sleep(0.5)
        assert hand.get_tactile_forces().normal[2] == 0.0
    finally:
        hand.disconnect()


def test_taxel_stream_spreads_the_force_over_the_pad(sensing_rig):
    emu, board, path = sensing_rig("touch")
    hand = connect(emu, board, path, tactile_taxels=True)
    try:
        board.press("pinky", 6.0)
        time.sleep(0.1)
        tax = hand.get_tactile_taxels()
        assert tax["pinky"].shape == (51, 3) and tax["index"].shape == (87, 3)
        assert tax["pinky"][:, 2].sum() == pytest.approx(6.0, abs=0.1 * 51 / 2)
        assert tax["pinky"][25, 2] > tax["pinky"][0, 2]
    finally:
        hand.disconnect()


def test_joint_hand_reads_the_joint_past_the_slack(sensing_rig):
    emu, board, path = sensing_rig("joint", slack_rad=0.06)
    hand = connect(emu, board, path, closed_loop=False)
    try:
        assert hand.variant == "joint" and hand.tactile is None
        with pytest.raises(SensingUnavailableError, match="no tactile"):
            hand.get_tactile_forces()
        hand.enable_torque()
        j = JOINT_INDEX["index_mcp"]
        q = hand.get_joint_positions_array()
        q[j] = 1.2
        hand.set_joint_positions(q, num_steps=10, step_size=0.01)
        q[j] = 0.6  # reverse: the motor moves back, the joint trails by the slack
        hand.set_joint_positions(q, num_steps=10, step_size=0.01)
        time.sleep(0.6)
        truth = board.joint_angles()
        measured = hand.get_joint_positions_array()
        motor_side = hand._require_map().to_joint(hand.read_state().position)
        assert abs(measured[j] - truth[j]) < 0.005  # the encoder sees the joint
        assert abs(motor_side[j] - truth[j]) > 0.04  # the motor cannot see the slack
    finally:
        hand.disconnect()


@pytest.mark.slow
def test_closed_loop_takes_up_the_slack_the_open_loop_leaves(sensing_rig):
    errors = {}
    for closed in (False, True):
        emu, board, path = sensing_rig("joint", slack_rad=0.06)
        hand = connect(emu, board, path, closed_loop=closed)
        try:
            hand.enable_torque()
            j = JOINT_INDEX["ring_pip"]
            q = hand.get_joint_positions_array()
            q[j] = 1.4
            hand.set_joint_positions(q, num_steps=10, step_size=0.01)
            q[j] = 0.8
            for _ in range(150):  # the control tick, 100 Hz
                hand.command(q)
                time.sleep(0.01)
            errors[closed] = abs(board.joint_angles()[j] - 0.8)
            if closed:
                assert hand.get_loop_stats()["active"] and abs(hand.get_loop_correction()["ring_pip"]) > 0.03
        finally:
            hand.disconnect()
    assert errors[False] > 0.045 and errors[True] < 0.015, errors


def test_loop_watchdog_switches_itself_off_when_the_encoders_go_silent(sensing_rig):
    emu, board, path = sensing_rig("joint")
    hand = connect(emu, board, path)
    try:
        hand.enable_torque()
        q = hand.get_joint_positions_array()
        hand.command(q)
        assert hand.loop_active
        board.has_encoders = False  # the stream stops (cable pulled)
        t0 = time.monotonic()
        while hand.loop_active and time.monotonic() - t0 < 3.0:
            hand.command(q)
            time.sleep(0.02)
        assert not hand.loop_active and "silent" in hand.get_loop_stats()["fallback"]
        assert hand.get_loop_stats()["base_only"] > 0  # between 200 ms and 1 s: the plain motor target
        assert any("joint loop off" in e for e in hand.events)
    finally:
        hand.disconnect()


def test_anchor_encoders_finds_the_magnets_and_survives_a_reconnect(sensing_rig):
    emu, board, path = sensing_rig("joint", anchored=False)
    hand = connect(emu, board, path)
    try:
        assert not hand.loop_active  # no anchors yet: open loop
        with pytest.raises(SensingUnavailableError, match="anchor all encoders first"):
            hand.calibrate_joint_encoder_manual("index_mcp", 0.3)
        cal = hand.anchor_encoders(settle_s=0.5, sample_s=0.05)
        wrapped = (cal.counts - board.anchor_counts + 8192) % 16384 - 8192
        assert np.abs(wrapped).max() < 0.04 / (2 * np.pi / 16384)  # within the slack of the true magnet zero
        assert hand.loop_active
        n = hand.calibrate_joint_encoder_manual("index_mcp", float(board.joint_angles()[JOINT_INDEX["index_mcp"]]))
        assert abs(((n - board.anchor_counts[JOINT_INDEX["index_mcp"]] + 8192) % 16384) - 8192) < 20
    finally:
        hand.disconnect()
    again = EncoderCalibration.load(hand.encoder_calibration_path)
    assert again.counts[JOINT_INDEX["index_mcp"]] == n


def test_full_hand_shares_one_port_and_an_unprovisioned_board_is_probed(sensing_rig):
    emu, board, path = sensing_rig("full", provisioned=False)
    hand = connect(emu, board, path)
    try:
        assert hand.variant == "full" and hand.detection.declared is None
        assert hand.detection.probed_encoders and hand.detection.probed_tactile
        board.press("ring", 2.5)
        time.sleep(0.1)
        assert hand.get_tactile_forces().normal[3] == pytest.approx(2.5)
        assert set(hand.get_measured_joints()) == set(JOINT_NAMES)
    finally:
        hand.disconnect()


def test_declared_but_silent_encoders_are_named(sensing_rig):
    from orca.hardware.sensing.detect import detect_sensing

    emu, board, _path = sensing_rig("full")
    board.has_encoders = False
    found = detect_sensing([board.port])
    assert found.variant == "full" and found.missing == ("encoders",)
    assert "declared but silent: encoders" in found.describe()
    board.has_encoders, board.has_tactile = True, False
    board.provisioned = False
    assert detect_sensing([board.port, emu.port]).variant == "joint"


def test_an_unplugged_sensing_board_is_a_clear_error_not_stale_numbers(sensing_rig):
    from orca.hardware.link import PortLostError

    emu, board, path = sensing_rig("touch")
    hand = connect(emu, board, path)
    try:
        assert hand.get_tactile_forces() is not None
        board.stop()  # the adapter disappears
        deadline = time.monotonic() + 2.0
        while hand.link.lost is None and time.monotonic() < deadline:
            time.sleep(0.02)
        with pytest.raises(PortLostError, match="sensing board's port"):
            hand.get_tactile_forces()
        hand.get_joint_positions_array()  # the motors still answer
    finally:
        hand.disconnect()
