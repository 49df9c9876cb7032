"""`orca quest` and its helpers: adb reverse where adb exists, the URL, and a pipeline-free link check."""

from __future__ import annotations

import os
import re
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from orca.api.quest import adb_reverse

ROOT = Path(__file__).resolve().parents[2]


def _fake_adb(tmp_path: Path, rc: int = 0, out: str = "") -> Path:
    exe = tmp_path / "adb"
    exe.write_text(f"#!/bin/sh\necho \"$@\" >> {tmp_path}/adb.log\necho '{out}' >&2\nexit {rc}\n")
    exe.chmod(exe.stat().st_mode | stat.S_IEXEC)
    return exe


def test_adb_reverse_runs_adb_and_reports(tmp_path):
    msg = adb_reverse(8765, adb=str(_fake_adb(tmp_path)))
    assert (tmp_path / "adb.log").read_text().strip() == "reverse tcp:8765 tcp:8765"
    assert "localhost:8765" in msg
    bad = adb_reverse(8765, adb=str(_fake_adb(tmp_path / "..", rc=1, out="error: no devices/emulators found")))
    assert "no devices" in bad and "connect the headset by USB" in bad


def test_adb_missing_says_what_to_do(monkeypatch):
    monkeypatch.setenv("PATH", "/nonexistent")
    assert "adb not found" in adb_reverse(8765)


def test_orca_quest_check_serves_the_page(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT), PATH=f"{tmp_path}:{os.environ['PATH']}")
    _fake_adb(tmp_path)
    p = subprocess.run([sys.executable, "-m", "orca.cli", "quest", "--check", "--duration", "1", "--port", "0"],
                       env=env, capture_output=True, text=True, timeout=60)  # fmt: skip
    assert p.returncode == 0, p.stderr
    assert "adb reverse tcp:0 tcp:0 set" in p.stderr
    assert re.search(r"open http://localhost:[1-9]\d*/\?token=[\w-]{16,} in the Quest Browser", p.stderr), p.stderr
    assert "quest link |" in p.stderr  # the once-a-second status line
    assert (tmp_path / "adb.log").is_file()


def test_orca_quest_runs_the_pipeline_and_errors_are_one_line(tmp_path):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, "-m", "orca.cli", "quest", "--no-adb", "--port", "0", "retargeter=none", "sink=mock"],
                       env=env, capture_output=True, text=True, timeout=60)  # fmt: skip
    # with no retargeter the pipeline cannot drive a hand from HandFrames: the graph says so in one line
    assert p.returncode == 2 and "retargeter" in p.stderr and "Traceback" not in p.stderr, p.stderr


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--port", "99999"], "Invalid value for '--port'"),
        (["source.port=abc"], "source.port=abc: not a port number"),
        (["source.port=70000"], "source.port=70000: out of range"),
    ],
)
def test_orca_quest_bad_port_is_one_line(args, message):
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    p = subprocess.run([sys.executable, "-m", "orca.cli", "quest", "--check", "--no-adb", "--duration", "0.1", *args],
                       env=env, capture_output=True, text=True, timeout=60)  # fmt: skip
    assert p.returncode == 2 and message in p.stderr, p.stderr
    assert "Traceback" not in p.stderr


def _orca_run(args, timeout=180, **popen):
    env = dict(os.environ, PYTHONPATH=str(ROOT), COLUMNS="250")
    return subprocess.Popen([sys.executable, "-m", "orca.cli", "run", "-q", *args], env=env, cwd=ROOT,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **popen)  # fmt: skip


def _counter(out: str, row: str, key: str) -> float:
    line = next(ln for ln in out.splitlines() if f"({row}):" in ln)
    return float(re.search(rf"{key}=([\d.]+)", line).group(1))


def test_orca_run_video_keyvector_mock(video_path, model_path):
    p = _orca_run(["source=video", f"source.path={video_path}", "source.realtime=false", "source.max_frames=40",
                   "retargeter=keyvector", "sink=mock"])  # fmt: skip
    out, _ = p.communicate(timeout=180)
    assert p.returncode == 0, out
    assert "source 'video' finished" in out
    assert _counter(out, "video", "published") >= 38 and _counter(out, "mock", "commands") >= 20


def test_orca_run_quest_keyvector_mock_with_a_websocket_client():
    import asyncio
    import socket

    import aiohttp

    from orca.teleop.simulate import webxr_message

    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    p = _orca_run(["source=quest", f"source.port={port}", "source.token=test-token-1234", "retargeter=keyvector",
                   "sink=mock", "pipeline.duration_s=null"])  # fmt: skip

    async def operator():
        async with aiohttp.ClientSession() as session:
            for _ in range(600):  # wait for the pipeline to listen (start-up takes a few seconds)
                try:
                    ws = await session.ws_connect(f"http://127.0.0.1:{port}/ws?token=test-token-1234")
                    break
                except aiohttp.ClientError:
                    await asyncio.sleep(0.1)
            else:
                raise AssertionError("orca run source=quest never listened")
            for i in range(120):
                await ws.send_str(webxr_message(i / 90, seq=i))
                await asyncio.sleep(1 / 90)
            await ws.close()

    try:
        asyncio.run(operator())
        import time

        time.sleep(0.5)
    finally:
        p.send_signal(2)  # Ctrl-C: the pipeline stops safely and prints its report
        out, _ = p.communicate(timeout=60)
    assert p.returncode == 0, out
    assert _counter(out, "quest", "frames") == 120 and _counter(out, "quest", "dropped") == 0
    assert _counter(out, "mock", "commands") >= 50


def test_orca_run_grpc_keyvector_mock_idles_without_a_publisher():
    p = _orca_run(["source=grpc", "source.port=0", "retargeter=keyvector", "sink=mock", "pipeline.max_ticks=30"])
    out, _ = p.communicate(timeout=180)
    assert p.returncode == 0, out
    assert "source=grpc listening on 127.0.0.1:" in out and "30 ticks done" in out
