"""Processes a recording forks (LeRobot encodes each camera's video in a ProcessPoolExecutor worker, a 590 MB copy
of the recorder) die with it, even killed with SIGKILL mid-save and even if they ignore SIGTERM."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]

SCRIPT = textwrap.dedent("""
    import concurrent.futures, multiprocessing, os, signal, sys, time
    if sys.argv[1] == "hook":
        from orca.record.children import die_with_parent
        die_with_parent()

    def encode(_):
        signal.signal(signal.SIGTERM, signal.SIG_IGN)  # as busy encoders effectively do
        os.write(1, f"{os.getpid()}\\n".encode())  # one write: two workers' lines never interleave
        time.sleep(60)

    with concurrent.futures.ProcessPoolExecutor(2, mp_context=multiprocessing.get_context("fork")) as ex:
        list(ex.map(encode, range(2)))
""")


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    try:  # a zombie (dead, not yet reaped by init) counts as gone
        return Path(f"/proc/{pid}/stat").read_text().split()[2] != "Z"
    except OSError:
        return False


def _children_after_parent_killed(mode: str) -> list[int]:
    p = subprocess.Popen([sys.executable, "-c", SCRIPT, mode], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                         stdout=subprocess.PIPE, text=True)  # fmt: skip
    pids: list[int] = []
    while len(pids) < 2:
        line = p.stdout.readline()
        if not line:
            raise AssertionError("the recorder-like script ended before its two workers started")
        pids += [int(tok) for tok in line.split()]
    p.send_signal(signal.SIGKILL)
    p.wait(10)
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and any(_alive(c) for c in pids):
        time.sleep(0.05)
    alive = [c for c in pids if _alive(c)]
    for c in alive:
        os.kill(c, signal.SIGKILL)
    return alive


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="PR_SET_PDEATHSIG is Linux's")
def test_forked_workers_die_with_the_recorder():
    assert _children_after_parent_killed("hook") == []
    assert len(_children_after_parent_killed("plain")) == 2  # what happened before: orphans left running


def test_the_lerobot_recorder_installs_it():
    import inspect

    from orca.record import lerobot

    assert "die_with_parent()" in inspect.getsource(lerobot.LeRobotRecorder.start)
