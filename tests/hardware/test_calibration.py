"""Calibration against the emulator's hard stops: accuracy, atomic persistence, resume, rejection."""

from __future__ import annotations

import math

import pytest
import yaml

from orca.core.joints import JOINT_NAMES
from orca.hardware.calibration import CalibrationError, CalibrationRejected
from orca.hardware.calibration_store import CalibrationData, CalibrationFileError
from orca.hardware.emulator import Emulator, specs_from_hand
from orca.hardware.hand import OrcaHand
from orca.hardware.link import PortLostError

from .conftest import FAST


def wrapped(a: float, b: float) -> float:
    return abs((a - b + math.pi) % (2 * math.pi) - math.pi)


def assert_recovers_stops(emu: Emulator, data: CalibrationData, tol: float = 0.02) -> None:
    for joint, mid in zip(JOINT_NAMES, OrcaHand(hand=emu.family).motor_ids, strict=True):
        lo, hi = emu.stops_reported(mid)
        lim = data.motors[mid]
        assert wrapped(lim.lower, lo) < tol, f"{joint} lower {lim.lower:.4f} vs stop {lo:.4f}"
        assert wrapped(lim.upper, hi) < tol, f"{joint} upper {lim.upper:.4f} vs stop {hi:.4f}"


@pytest.mark.parametrize("family", ["dynamixel", "feetech"])
def test_calibration_recovers_every_hard_stop(calibrated, family):
    emu, path = calibrated(family)
    data = CalibrationData.load(path)
    assert data.complete and len(data.steps_done) == 16
    assert_recovers_stops(emu, data)
    assert set(data.ratios) == set(JOINT_NAMES) and all(0.5 < r < 3 for r in data.ratios.values())
    if family == "feetech":  # ranges centred in the single-turn frame, far from the 0/4095 wrap
        for lim in data.motors.values():
            assert 0.3 < lim.lower < lim.upper < 2 * math.pi - 0.3


def test_joint_space_after_calibration_reaches_the_rom(calibrated):
    emu, path = calibrated("dynamixel")
    hand = OrcaHand(port=emu.port, calibration_path=path)
    hand.connect()
    hand.enable_torque()
    hand.set_named_position("fist", num_steps=10, step_size=0.02)
    import time

    time.sleep(0.4)
    q = hand.get_joint_positions_array()
    want = hand.model.named_pose("fist")
    assert abs(q - want).max() < 0.08  # current-limited motors settle close to the target
    hand.disconnect()


def test_interrupted_calibration_keeps_finished_steps_and_resumes(emulator_factory, tmp_path):
    emu = emulator_factory("dynamixel", seed=11)
    path = tmp_path / "cal.yaml"
    hand = OrcaHand(port=emu.port, calibration_path=path)
    hand.connect()

    def unplug_after_step_4(e):
        if e.kind == "step_done" and e.step == 4:
            emu.unplug()

    with pytest.raises(PortLostError) as err:
        hand.calibrate(progress=unplug_after_step_4)
    assert "unplugged" in str(err.value) and "\n" not in str(err.value)
    hand.disconnect()  # must not raise on a dead port
    saved = CalibrationData.load(path)  # intact, parseable, exactly the finished steps
    assert saved.steps_done == [1, 2, 3, 4] and not saved.complete
    assert not list(tmp_path.glob("*.tmp"))

    port = emu.replug()
    hand = OrcaHand(port=port, calibration_path=path)
    hand.connect()
    events = []
    data = hand.calibrate(progress=events.append)
    skipped = [e.step for e in events if e.kind == "step_skipped"]
    assert skipped == [1, 2, 3, 4]
    assert data.complete
    assert_recovers_stops(emu, data)
    hand.disconnect()


def test_power_loss_mid_calibration_stops_with_torque_off(emulator_factory, tmp_path):
    emu = emulator_factory("dynamixel", seed=5)
    path = tmp_path / "cal.yaml"
    hand = OrcaHand(port=emu.port, calibration_path=path)
    hand.connect()

    def pull_the_thumb_cable(e):
        if e.kind == "step_started" and e.step == 3:
            emu.power_off([14])  # thumb_abd: driven in step 3

    with pytest.raises(CalibrationError, match="14"):
        hand.calibrate(progress=pull_the_thumb_cable)
    assert all(not m.torque for m in emu.motors if m.powered)
    assert CalibrationData.load(path).steps_done == [1, 2]
    hand.disconnect()


def test_implausibly_short_travel_is_retried_then_rejected(tmp_path):
    from orca.core.hand_model import load_hand_model

    model = load_hand_model("dynamixel")
    specs = specs_from_hand(model, seed=2)
    thumb = next(s for s in specs if s.joint == "thumb_cmc")
    thumb.stop_hi = thumb.stop_lo + 0.02  # a snagged tendon: the joint barely moves
    thumb.start = thumb.stop_lo + 0.01
    with Emulator("dynamixel", specs, time_scale=FAST) as emu:
        hand = OrcaHand(model, port=emu.port, calibration_path=tmp_path / "cal.yaml")
        hand.connect()
        events = []
        with pytest.raises(CalibrationRejected, match=r"thumb_cmc \(motor 17\): only 0\.0\d+ rad.*orca tension"):
            hand.calibrate(progress=events.append)
        assert sum(e.kind == "retry" for e in events) == model.calibration.retries
        assert all(not m.torque for m in emu.motors)
        hand.disconnect()


def test_a_damaged_calibration_file_is_one_clear_line(dxl_emu, tmp_path):
    path = tmp_path / "cal.yaml"
    path.write_text("format: 1\nmotors: {3: {lower: 1.0, upper: [oops\n")
    hand = OrcaHand(port=dxl_emu.port, calibration_path=path)
    with pytest.raises(CalibrationFileError, match=r"not valid YAML \(line \d+\).*orca calibrate"):
        hand.connect()
    good = CalibrationData("orcahand_v2_dynamixel", "feetech", "right", "v2")
    good.save(path)
    with pytest.raises(CalibrationFileError, match="family feetech"):
        OrcaHand(port=dxl_emu.port, calibration_path=path).connect()
    raw = yaml.safe_load(path.read_text())
    raw.update(family="dynamixel", motors={3: {"lower": 2.0, "upper": 1.0}})
    path.write_text(yaml.safe_dump(raw))
    with pytest.raises(CalibrationFileError, match="upper 1.0 must be above lower 2.0"):
        OrcaHand(port=dxl_emu.port, calibration_path=path).connect()


def test_ctrl_c_mid_calibration_releases_torque_and_keeps_the_file(emulator_factory, tmp_path):
    emu = emulator_factory("feetech", seed=6)
    path = tmp_path / "cal.yaml"
    hand = OrcaHand(hand="feetech", port=emu.port, calibration_path=path)
    hand.connect()

    def press_ctrl_c(e):
        if e.kind == "limit_recorded" and e.step == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        hand.calibrate(progress=press_ctrl_c)
    assert not any(m.torque for m in emu.motors)
    assert CalibrationData.load(path).steps_done == [1, 2]
    hand.disconnect()


def test_an_interrupted_forced_run_keeps_the_complete_file_and_resumes_from_its_own(calibrated):
    from orca.hardware.calibration_store import progress_path

    emu, path = calibrated("dynamixel")
    before = CalibrationData.load(path)
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path)
    hand.connect()

    def press_ctrl_c(e):
        if e.kind == "limit_recorded" and e.step == 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        hand.calibrate(force=True, progress=press_ctrl_c)
    kept = CalibrationData.load(path)
    assert kept.complete and kept.motors == before.motors  # the working calibration is untouched
    partial = progress_path(path)
    assert CalibrationData.load(partial).steps_done == [1, 2]  # this run's steps wait beside it
    events = []
    data = hand.calibrate(progress=events.append)  # resumes the forced run, not the old file
    assert [e.step for e in events if e.kind == "step_skipped"] == [1, 2]
    assert data.complete and not partial.exists() and CalibrationData.load(path).complete
    hand.disconnect()


def test_a_calibration_from_another_hand_is_refused_at_connect(calibration_file, emulator_factory, tmp_path):
    """Same model, other motors: their present positions do not fit the calibrated ranges."""
    import shutil

    path = tmp_path / "other.yaml"
    shutil.copy(calibration_file("dynamixel"), path)
    emu = emulator_factory("dynamixel", seed=11)  # another physical hand: its stops lie elsewhere
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path)
    hand.connect()  # connecting is fine (`orca calibrate` must still work); driving it with this file is not
    assert not hand.is_calibrated()
    with pytest.raises(
        CalibrationFileError, match=r"does not fit this hand: motors .* outside .*another hand.*orca calibrate --force"
    ):
        hand.get_joint_position()
    hand.disconnect()
    from orca.cli import main

    assert (
        main(
            [
                "run",
                "source=poses",
                "retargeter=none",
                "sink=real",
                f"sink.port={emu.port}",
                f"sink.calibration_path={path}",
                "pipeline.duration_s=0.5",
                "pipeline.status=false",
            ]
        )
        == 2
    )
    assert not any(m.torque for m in emu.motors)
