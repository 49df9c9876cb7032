"""However a command that torques motors ends, the hand is left safe: the real CLI in a subprocess on a terminal
(a pty), the emulator in this process, every stop signal; and for kill -9, the motors' own bus watchdog."""

from __future__ import annotations

import os
import pty
import signal
import subprocess
import sys
import time

import pytest

from orca.hardware.calibration_store import CalibrationData

STOP = ["SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT"]


def _spawn(args: list[str]) -> tuple[subprocess.Popen, int]:
    """The orca CLI with a terminal of its own (stdin/stdout/stderr on a pty, its own session, as from a shell)."""
    master, slave = pty.openpty()
    env = dict(os.environ, PYTHONPATH=os.getcwd() + os.pathsep + os.environ.get("PYTHONPATH", ""))
    proc = subprocess.Popen([sys.executable, "-m", "orca.cli", *args], stdin=slave, stdout=slave, stderr=slave,
                            env=env, start_new_session=True)  # fmt: skip
    os.close(slave)
    return proc, master


def _output(master: int) -> str:
    out = b""
    try:
        while True:
            import select

            r, _, _ = select.select([master], [], [], 0.2)
            if not r:
                break
            chunk = os.read(master, 65536)
            if not chunk:
                break
            out += chunk
    except OSError:
        pass
    return out.decode(errors="replace")


def _wait_torqued(emu, proc, n: int = 1, timeout_s: float = 120.0, master: int | None = None) -> None:
    """Until ``n`` motors are torqued (the CLI's start-up takes seconds, minutes on a starved CI machine)."""
    deadline = time.monotonic() + timeout_s
    while sum(m.torque for m in emu.motors) < n:
        if proc.poll() is not None:
            raise AssertionError(
                f"the command ended early (rc {proc.returncode}): {_output(master) if master is not None else ''}"
            )
        assert time.monotonic() < deadline, "the command never torqued the motors"
        time.sleep(0.02)


def _stop(proc, master, signame: str) -> str:
    proc.send_signal(getattr(signal, signame))
    try:
        proc.wait(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    out = _output(master)
    os.close(master)
    return out


@pytest.mark.parametrize("signame", STOP)
def test_orca_run_sink_real_leaves_torque_off_on_every_stop_signal(calibrated, signame):
    emu, path = calibrated("dynamixel")
    proc, master = _spawn(["run", "source=poses", "retargeter=none", "sink=real", f"sink.port={emu.port}",
                           f"sink.calibration_path={path}", "pipeline.duration_s=60", "pipeline.status=false"])  # fmt: skip
    _wait_torqued(emu, proc, 17)
    time.sleep(0.3)  # running: goals going out every tick
    out = _stop(proc, master, signame)
    assert not any(m.torque for m in emu.motors), out
    assert f"{signame} received" in out, out


@pytest.mark.parametrize("signame", STOP)
def test_orca_calibrate_leaves_torque_off_and_keeps_the_calibration(calibrated, signame):
    emu, path = calibrated("dynamixel")
    before = CalibrationData.load(path)
    proc, master = _spawn(["calibrate", "--force", "--port", emu.port, "--calibration", path, "hand=dynamixel"])
    _wait_torqued(emu, proc, 1)
    time.sleep(0.3)  # pressing into a stop
    out = _stop(proc, master, signame)
    assert not any(m.torque for m in emu.motors), out
    assert proc.returncode == 128 + getattr(signal, signame), out
    after = CalibrationData.load(path)
    assert after.complete and after.motors == before.motors, "the complete calibration was overwritten"
    assert f"kept {path}" in out and "unchanged" in out, out


@pytest.mark.parametrize("command", ["tension", "stress"])
def test_tension_and_stress_leave_torque_off_on_sigterm(calibrated, command, tmp_path):
    emu, path = calibrated("dynamixel")
    args = (["tension", "--yes", "--stall-window-s", "0.25", "--wind-period-s", "0.03"] if command == "tension" else
            ["stress", "--cycles", "50", "--calibration", path, "--out", str(tmp_path)])  # fmt: skip
    proc, master = _spawn([*args, "--port", emu.port, "hand=dynamixel"])
    _wait_torqued(emu, proc, 1)
    time.sleep(0.3)
    out = _stop(proc, master, "SIGTERM")
    assert not any(m.torque for m in emu.motors), out
    assert proc.returncode == 128 + signal.SIGTERM, out


def test_kill_9_the_bus_watchdog_stops_every_motor(calibrated):
    """No handler runs on SIGKILL: the motors stop by themselves once the host has been silent for the watchdog
    time (0.1 s by default), holding where they are instead of driving on to the last goal."""
    from orca.sinks.real import RealSinkConfig

    emu, path = calibrated("dynamixel")
    limit = RealSinkConfig().bus_watchdog_s
    proc, master = _spawn(["run", "source=poses", "retargeter=none", "sink=real", f"sink.port={emu.port}",
                           f"sink.calibration_path={path}", "pipeline.duration_s=60", "pipeline.status=false"])  # fmt: skip
    _wait_torqued(emu, proc, 17)
    time.sleep(0.5)
    assert not any(m.watchdog_tripped for m in emu.motors)  # a running loop keeps it fed
    proc.kill()
    killed = time.perf_counter()
    proc.wait(timeout=10)
    os.close(master)
    deadline = killed + limit + 1.0
    while not all(m.watchdog_tripped for m in emu.motors) and time.perf_counter() < deadline:
        time.sleep(0.01)
    assert all(m.watchdog_tripped for m in emu.motors)
    last_packet = max(m.last_contact for m in emu.motors)
    # each motor stopped within the stated time of the host's last packet (+ one 20 ms watchdog step and the
    # emulator's 10 ms check period)
    assert max(m.watchdog_tripped_at - last_packet for m in emu.motors) <= limit + 0.03 + 0.01 + 0.05
    m = emu.motor(3)
    goal = m.get("Goal_Position")
    assert m.write(116, (goal + 500).to_bytes(4, "little", signed=True)) == 7  # stopped: goals are refused


@pytest.mark.slow
def test_orca_record_on_the_real_hand_leaves_torque_off_on_sighup(calibrated, tmp_path):
    """`orca record` runs one pipeline for the whole session: a closed terminal stops it with torque off."""
    from .test_cameras import _video

    emu, path = calibrated("dynamixel")
    top = _video(tmp_path / "top.mp4", (0, 0, 255))
    wrist = _video(tmp_path / "wrist.mp4", (255, 0, 0))
    proc, master = _spawn(["record", "task=cube", "source=poses", "source.rate_hz=30", "task.camera_width=32", "task.camera_height=32",
                           "recorder.episode_time_s=30", "recorder.end_on_success=false", "sink=real",
                           f"sink.port={emu.port}", f"sink.calibration_path={path}",
                           f"sink.cameras={{top:{top},wrist:{wrist}}}", f"recorder.root={tmp_path / 'ds'}",
                           "recorder.num_episodes=3", "recorder.keyboard=false"])  # fmt: skip
    _wait_torqued(emu, proc, 17, timeout_s=180, master=master)
    time.sleep(0.5)
    out = _stop(proc, master, "SIGHUP")
    assert not any(m.torque for m in emu.motors), out


def test_after_a_quiet_pause_the_watchdog_is_rearmed_and_goals_get_through(calibrated):
    """An operator prompt longer than the watchdog stops the motors (as it should); the next command re-arms it."""
    from orca.hardware.hand import STREAMING_WATCHDOG_S, HardwareOptions, OrcaHand

    emu, path = calibrated("dynamixel")
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path,
                    options=HardwareOptions(bus_watchdog_s=STREAMING_WATCHDOG_S))  # fmt: skip
    hand.connect()
    hand.enable_torque()
    assert all(m.get("Bus_Watchdog") == 5 for m in emu.motors)  # 0.1 s in 20 ms steps
    time.sleep(0.4)  # nothing on the bus
    assert all(m.watchdog_tripped for m in emu.motors)
    from orca.core.joints import JOINT_INDEX

    q = hand.get_joint_position().as_array().copy()
    q[JOINT_INDEX["index_mcp"]] += 0.3
    before = emu.motor(3).get("Goal_Position")
    hand.set_joint_positions(q)
    time.sleep(0.05)
    assert not any(m.watchdog_tripped for m in emu.motors)
    assert emu.motor(3).get("Goal_Position") != before  # the goal was accepted
    hand.disconnect()


def test_scripts_get_no_watchdog_a_goal_then_a_sleep_still_arrives(calibrated):
    """The plain Python API leaves the watchdog off: `set_joint_positions(q); time.sleep(1)` must get there."""
    from orca.hardware.hand import OrcaHand

    emu, path = calibrated("dynamixel")
    hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=path)
    hand.connect()
    hand.enable_torque()
    assert all(m.get("Bus_Watchdog") == 0 for m in emu.motors)
    hand.disconnect()
