"""The CLI as a user meets it: help, list, config, runs, and bad input (one line, exit code 2, no traceback)."""

import ast
import subprocess
import sys

import pytest


def orca(*args, timeout=120):
    return subprocess.run([sys.executable, "-m", "orca.cli", *args], capture_output=True, text=True, timeout=timeout)


def test_help_lists_the_commands():
    r = orca("--help")
    assert r.returncode == 0
    for cmd in ("run", "list", "config"):
        assert cmd in r.stdout


def test_help_does_not_import_heavy_packages():
    code = (
        "import sys; from orca.cli import main, _load_plugins; _load_plugins(); "
        "heavy = [m for m in ('torch', 'lerobot', 'mediapipe', 'mujoco', 'cv2', 'scipy', 'hydra', 'jax', 'brax') if m in sys.modules]; "
        "print(heavy)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.stdout.strip() == "[]", r.stdout + r.stderr


def test_every_command_help_is_light():
    """`orca <cmd> --help` for every command (built-in and plugin) imports nothing heavy and exits 0."""
    code = (
        "import contextlib, io, sys; from orca.cli import app, main, _load_plugins; _load_plugins(); "
        "cmds = [c.name or c.callback.__name__ for c in app.registered_commands]; "
        "codes = {}\n"
        "for c in cmds:\n"
        "    with contextlib.redirect_stdout(io.StringIO()): codes[c] = main([c, '--help'])\n"
        "heavy = [m for m in ('torch', 'lerobot', 'mediapipe', 'mujoco', 'cv2', 'scipy', 'hydra', 'grpc', 'dm_control', 'jax', 'brax')"
        " if m in sys.modules]; "
        "print(sorted(cmds)); print(codes); print(heavy)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    cmds, codes, heavy = r.stdout.strip().splitlines()
    for cmd in ("run", "list", "config", "doctor", "calibrate", "tension", "stress", "emulate", "quest", "publish"):
        assert f"'{cmd}'" in cmds, cmds
    assert set(ast.literal_eval(codes).values()) == {0}, codes
    assert heavy == "[]", heavy + r.stderr


def test_list_shows_components_and_fields():
    r = orca("list")
    assert r.returncode == 0
    for word in ("poses", "synthetic", "replay", "mock", "mcap", "rate_hz", "sequence"):
        assert word in r.stdout
    assert orca("list", "sink").returncode == 0
    bad = orca("list", "sinks")
    assert bad.returncode == 2 and "unknown kind 'sinks'" in bad.stderr


def test_config_prints_the_composed_yaml():
    r = orca("config", "sink=mock", "pipeline.rate_hz=50")
    assert r.returncode == 0 and "rate_hz: 50" in r.stdout and "type: mock" in r.stdout


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["run", "source=quets"], "source=quets: no such option"),
        (["run", "source=poses", "source.rate_hz=fast"], "source.rate_hz"),
        (["config", "sink.nope=1"], "sink.nope: unknown key"),
        (["run", "source=synthetic", "retargeter=none"], "add retargeter=keyvector"),
        (["frobnicate"], "No such command"),
    ],
)
def test_bad_input_is_one_line_exit_2(args, message):
    r = orca(*args)
    assert r.returncode == 2, r.stderr
    assert message in r.stderr
    assert "Traceback" not in r.stderr and len(r.stderr.strip().splitlines()) == 1


def test_bounded_run_prints_rates():
    r = orca("run", "pipeline.duration_s=0.5", "-q")
    assert r.returncode == 0, r.stderr
    assert "stopped: duration 0.5 s reached" in r.stderr and "Hz" in r.stderr


def test_multirun_sweeps(tmp_path):
    r = orca(
        "run",
        "-m",
        "sink=mock",
        "sink.tau_s=0,0.05",
        "pipeline.duration_s=0.2",
        f"hydra.sweep.dir={tmp_path}",
        timeout=240,
    )
    assert r.returncode == 0, r.stderr
    assert r.stdout.count("#") >= 2 or "Launching 2 jobs" in (r.stdout + r.stderr)
    assert sorted(p.name for p in tmp_path.iterdir() if p.is_dir()) == ["0", "1"]


def test_multirun_bad_job_is_one_line_and_the_rest_run(tmp_path):
    r = orca(
        "run",
        "-m",
        "sink=mock",
        "sink.tau_s=a,0",
        "pipeline.duration_s=0.2",
        f"hydra.sweep.dir={tmp_path}",
        timeout=240,
    )
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    assert "orca: error: job #0 (" in r.stderr and "sink.tau_s: Input should be a valid number" in r.stderr
    assert "orca: error: 1 sweep job failed (#0)" in r.stderr
    assert "stopped: duration 0.2 s reached" in r.stderr  # job #1 still ran


def test_command_exit_codes_reach_the_shell(tmp_path):
    """A command that exits 1 by itself (orca doctor finding a problem) exits 1, not 0."""
    r = orca("doctor", "--port", str(tmp_path / "no-such-tty"), "--calibration", str(tmp_path / "c.yaml"))
    assert r.returncode == 1, r.stdout + r.stderr
    assert "Traceback" not in r.stderr
