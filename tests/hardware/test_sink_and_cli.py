"""The user's commands against the emulator: `orca run sink=real`, doctor, calibrate, tension, stress, emulate."""

from __future__ import annotations

import csv
import time

import numpy as np
import pytest
import typer
from typer.testing import CliRunner

from orca.hardware.calibration_store import CalibrationData


def cli(*modules) -> typer.Typer:
    import importlib

    app = typer.Typer()
    for name in modules:
        importlib.import_module(f"orca.commands.{name}").register(app)
    return app


def test_orca_run_sink_real_drives_the_emulated_hand(calibrated, capsys):
    from orca.cli import main

    emu, path = calibrated("dynamixel")
    code = main(["run", "source=poses", "retargeter=none", "sink=real", f"sink.port={emu.port}",
                 f"sink.calibration_path={path}",
                 "pipeline.duration_s=1.5", "pipeline.status=false"])  # fmt: skip
    out = capsys.readouterr()
    assert code == 0, out.err
    assert emu.stats.by_instruction.get(0x83, 0) > 50  # goals went out every tick (SYNC_WRITE)
    assert emu.stats.by_instruction.get(0x9A, 0) > 50  # and one FAST_BULK_READ of the indirect block per tick
    assert not any(m.torque for m in emu.motors)  # torque off at the end of the run
    assert max(m.peak_current_ma for m in emu.motors) > 0  # the fingers moved


def test_real_sink_refuses_an_uncalibrated_hand(dxl_emu, tmp_path):
    from orca.cli import main

    code = main(["run", "source=poses", "retargeter=none", "sink=real", f"sink.port={dxl_emu.port}", f"sink.calibration_path={tmp_path / 'none.yaml'}",
                 "pipeline.duration_s=0.5", "pipeline.status=false"])  # fmt: skip
    assert code == 2
    assert not any(m.torque for m in dxl_emu.motors)


def test_command_watchdog_holds_the_hand(calibrated):
    from orca.core.hand_model import load_hand_model
    from orca.core.types import OrcaJointPositions
    from orca.pipeline.component import Inputs, RunContext
    from orca.sinks.real import RealSink, RealSinkConfig

    emu, path = calibrated("dynamixel")
    model = load_hand_model("dynamixel")
    sink = RealSink(RealSinkConfig(port=emu.port, calibration_path=path, watchdog_s=0.1), RunContext(hand=model))
    sink.start()
    far = OrcaJointPositions.from_array(model.named_pose("fist"), model=model)
    sink.step(Inputs({"command": far}, {"command": True}), 0.0)
    time.sleep(0.15)
    out = sink.step(Inputs({"command": far}, {"command": False}), 0.2)  # nothing fresh for > watchdog_s
    assert sink.watchdog.trips == 1 and out["observation"].state is not None
    hand = sink.hand
    goals = np.array([emu.motor(i).get("Goal_Position") for i in hand.motor_ids]) * emu.motor(2).step
    goals = goals + hand.chain._turn * 2 * np.pi
    assert np.abs(goals - hand.chain.last.position).max() < 0.05  # holding where it is, not pulling to the fist
    sink.safe_stop()
    sink.stop()
    assert sink.stats()["watchdog_trips"] == 1
    assert not any(m.torque for m in emu.motors)


def test_orca_doctor_reports_what_is_wrong(emulator_factory, tmp_path):
    emu = emulator_factory("feetech", return_delay_us=500, physics={"cool_tau_s": 1e6})
    emu.power_off([8])
    emu.set_temperature(3, 64)
    r = CliRunner().invoke(cli("doctor"), ["--port", emu.port, "--calibration", str(tmp_path / "x.yaml"),
                                           "hand=feetech"])  # fmt: skip
    assert r.exit_code == 1, r.output
    assert "motors 8 (ring_pip) do not answer" in r.output
    assert "motor 3 (index_mcp) is at 64 °C" in r.output
    assert "--fix-return-delay" in r.output and "no calibration" in r.output
    r = CliRunner().invoke(cli("doctor"), ["--port", emu.port, "hand=dynamixel"])
    assert r.exit_code == 1 and "the motors speak feetech" in r.output and "hand=feetech" in r.output


def test_orca_doctor_fixes_the_return_delay(emulator_factory, tmp_path):
    emu = emulator_factory("dynamixel", return_delay_us=500)
    r = CliRunner().invoke(cli("doctor"), ["--port", emu.port, "--fix-return-delay", "hand=dynamixel"])
    assert "return delay set to 0" in r.output, r.output
    assert all(m.return_delay_s == 0 for m in emu.motors)


def test_orca_calibrate_command(emulator_factory, tmp_path):
    emu = emulator_factory("feetech", seed=8)
    path = tmp_path / "cal.yaml"
    r = CliRunner().invoke(cli("calibrate"), ["--port", emu.port, "--calibration", str(path), "hand=feetech"])
    assert r.exit_code == 0, r.output
    assert f"saved {path}" in r.output and "index_mcp" in r.output
    assert CalibrationData.load(path).complete
    r = CliRunner().invoke(cli("calibrate"), ["--port", emu.port, "--calibration", str(path), "--joints", "index_mcp",
                                              "hand=feetech"])  # fmt: skip
    assert r.exit_code == 0, r.output
    bad = CliRunner().invoke(cli("calibrate"), ["--port", emu.port, "source=webcam"])
    assert bad.exit_code != 0 and "not a hand override" in str(bad.exception)


def test_orca_tension_command(emulator_factory):
    emu = emulator_factory("dynamixel", seed=4)
    r = CliRunner().invoke(cli("tension"), ["--port", emu.port, "--yes", "--stall-window-s", "0.25",
                                            "--wind-period-s", "0.03", "hand=dynamixel"])  # fmt: skip
    assert r.exit_code == 0, r.output
    assert "[winding]" in r.output and "[holding]" in r.output and "ratchet" in r.output
    assert "16 tendons wound to both stops" in r.output
    assert not any(m.torque for m in emu.motors)
    assert all(abs(emu.motor(i).current_ma) == 0 for i in range(1, 18))


def test_tension_finds_a_slack_tendon(emulator_factory):
    from orca.core.hand_model import load_hand_model
    from orca.hardware.emulator import Emulator, specs_from_hand
    from orca.hardware.hand import OrcaHand

    model = load_hand_model("dynamixel")
    specs = specs_from_hand(model, seed=4)
    pip = next(s for s in specs if s.joint == "index_pip")
    pip.stop_hi = pip.stop_lo + 1.4 * (pip.stop_hi - pip.stop_lo)  # slack: the spool turns 40 % further
    with Emulator("dynamixel", specs, time_scale=4.0) as emu:
        hand = OrcaHand(model, port=emu.port)
        hand.connect()
        prompts = []
        report = hand.tension(prompt=prompts.append, stall_window_s=0.25, wind_period_s=0.03)
        hand.disconnect()
    assert [j.joint for j in report.problems()] == ["index_pip"] and report.problems()[0].verdict == "slack"
    assert report.held and len(prompts) == 1


def test_orca_stress_aborts_when_hot_and_writes_csv_and_plot(calibrated, tmp_path):
    emu, path = calibrated("dynamixel", physics={"heat_per_ma2_s": 3e-4})  # a hand that heats quickly
    out = tmp_path / "stress"
    r = CliRunner().invoke(cli("stress"), ["--port", emu.port, "--calibration", path, "--cycles", "50",
                                           "--move-s", "0.3", "--dwell-s", "0.3", "--out", str(out),
                                           "hand=dynamixel"])  # fmt: skip
    assert r.exit_code == 1, r.output
    assert "ABORTED" in r.output and "°C (limit 70 °C)" in r.output
    rows = list(csv.reader((out / "stress.csv").read_text().splitlines()))
    assert rows[0][:3] == ["t_s", "cycle", "phase"] and len(rows[0]) == 3 + 17
    t = [float(x[0]) for x in rows[1:]]
    assert len(t) > 3 and 0.4 < np.median(np.diff(t)) < 0.7  # polled at 2 Hz
    assert max(float(v) for row in rows[1:] for v in row[3:]) >= 70
    assert (out / "stress_temperature.png").stat().st_size > 10_000
    assert not any(m.torque for m in emu.motors)


def test_orca_stress_completes_on_a_cool_hand(calibrated, tmp_path):
    emu, path = calibrated("feetech")
    r = CliRunner().invoke(cli("stress"), ["--port", emu.port, "--calibration", path, "--cycles", "2", "--move-s",
                                           "0.2", "--dwell-s", "0.2", "--out", str(tmp_path), "hand=feetech"])  # fmt: skip
    assert r.exit_code == 0, r.output
    assert "2/2 cycles completed" in r.output


def test_orca_emulate_prints_a_port_others_can_open():
    import subprocess
    import sys

    proc = subprocess.Popen([sys.executable, "-m", "orca.cli", "emulate", "--duration-s", "20", "hand=feetech"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
    try:
        port = proc.stdout.readline().strip()
        assert port.startswith("/dev/pts/")
        from orca.hardware.bus import FeetechBus

        bus = FeetechBus(port, 1_000_000)
        bus.open()
        assert bus.ping(17) == (6922, 3)
        bus.close()
    finally:
        proc.terminate()
        proc.wait(timeout=5)


@pytest.mark.parametrize("cmd", ["doctor", "calibrate", "tension", "stress", "emulate"])
def test_help_of_each_command(cmd):
    r = CliRunner().invoke(cli(cmd), ["--help"])
    assert r.exit_code == 0 and "hand" in r.output.lower()


def test_doctor_exit_code_reaches_the_shell(capsys, tmp_path):
    """`orca doctor` exits 1 when something is wrong through the real entry point (not only under CliRunner)."""
    from orca.cli import main

    code = main(["doctor", "--port", str(tmp_path / "no-such-tty"), "--calibration", str(tmp_path / "c.yaml")])
    out = capsys.readouterr()
    assert code == 1, out.out + out.err
    assert "[FAIL] cannot open serial port" in out.out


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["emulate", "--baudrate", "123"], "cannot run at 123 baud: choose one of"),
        (["emulate", "hand=feetech", "--baudrate", "3000000"], "HLS3930 cannot run at 3000000 baud"),
        # the joint list is checked before the port is opened: the message is about the joint, not the port
        (["calibrate", "--port", "/nonexistent/tty", "--joints", "index_pp"], "did you mean 'index_pip'?"),
    ],
)
def test_hardware_command_mistakes_are_one_line(capsys, args, message):
    from orca.cli import main

    code = main(args)
    err = capsys.readouterr().err
    assert code == 2 and message in err, err
    assert len(err.strip().splitlines()) == 1


def test_doctor_names_the_baud_rate_the_user_gave(dxl_emu, tmp_path):
    """A wrong --baudrate is blamed on --baudrate, not on the hand model."""
    r = CliRunner().invoke(cli("doctor"), ["--port", dxl_emu.port, "--baudrate", "57600",
                                           "--calibration", str(tmp_path / "x.yaml")])  # fmt: skip
    assert "baud, --baudrate 57600 says 57600: pass --baudrate" in r.output, r.output


def test_orca_record_on_the_real_hand_with_opencv_cameras(calibrated, tmp_path):
    """`orca record task=cube sink=real` stores the real sink's OpenCV camera images (video files as devices)."""
    from orca.learn.recording import record

    from .test_cameras import _video

    emu, path = calibrated("dynamixel")
    top = _video(tmp_path / "top.mp4", (0, 0, 255))
    wrist = _video(tmp_path / "wrist.mp4", (255, 0, 0))
    root = tmp_path / "ds"
    result = record(["task=cube", "source=poses", "source.rate_hz=30", "task.camera_width=32", "task.camera_height=32",
                     "recorder.episode_time_s=1.0", "recorder.end_on_success=false", "sink=real", f"sink.port={emu.port}",
                     f"sink.calibration_path={path}", f"sink.cameras={{top:{top},wrist:{wrist}}}",
                     f"recorder.root={root}", "recorder.num_episodes=1", "recorder.keyboard=false"],
                    status=False)  # fmt: skip
    assert result.episodes_saved == 1
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/test", root=root, video_backend="pyav")
    assert ds.num_episodes == 1 and ds.num_frames >= 20  # ~1 s at 30 fps
    frame = ds[ds.num_frames // 2]
    assert tuple(frame["observation.images.top"].shape) == (3, 32, 32)
    assert frame["observation.images.top"][0].mean() > 0.7  # red, from the OpenCV camera
    assert frame["observation.images.wrist"][2].mean() > 0.7  # blue
    assert not any(m.torque for m in emu.motors)


def test_orca_record_on_the_real_hand_needs_its_cameras_named():
    from orca.errors import OrcaError
    from orca.learn.recording import recording_overrides

    with pytest.raises(
        OrcaError, match=r"camera 'top' but sink=real has no camera .*'sink\.cameras=\{top:0,wrist:1\}'"
    ):
        recording_overrides(["task=cube", "sink=real", "sink.cameras={wrist:0}"])
    out, _ = recording_overrides(["task=cube", "sink=real", "sink.cameras={top:0,wrist:2}", "source=poses"])
    assert "sink.camera_width=224" in out and not any(o.startswith("source=expert") for o in out)


def test_real_sink_with_a_missing_camera_never_stiffens_the_hand(calibrated, tmp_path):
    from orca.core.hand_model import load_hand_model
    from orca.errors import OrcaError
    from orca.pipeline.component import RunContext
    from orca.sinks.real import RealSink, RealSinkConfig

    emu, path = calibrated("dynamixel")
    cfg = RealSinkConfig(port=emu.port, calibration_path=path, cameras={"top": str(tmp_path / "no-camera")})
    sink = RealSink(cfg, RunContext(hand=load_hand_model("dynamixel")))
    with pytest.raises(OrcaError, match=r"no such device; set sink\.cameras\.top="):
        sink.start()
    assert not any(m.torque for m in emu.motors)
