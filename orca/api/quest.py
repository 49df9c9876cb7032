"""Helpers behind ``orca quest``: the adb reverse tunnel and a pipeline-free link check."""

from __future__ import annotations

import shutil
import subprocess
import sys
import time
from typing import Any


def adb_reverse(port: int, adb: str | None = None) -> str:
    """Run ``adb reverse tcp:PORT tcp:PORT``; returns one line saying what happened (never raises)."""
    exe = adb or shutil.which("adb")
    if exe is None:
        return (f"adb not found: install it (apt install adb) and connect the headset by USB, or open "
                f"http://<this-machine>:{port} over Wi-Fi with https (see docs/teleop.md)")  # fmt: skip
    try:
        proc = subprocess.run(
            [exe, "reverse", f"tcp:{port}", f"tcp:{port}"], capture_output=True, text=True, timeout=10, check=False
        )  # a failure is a message, below
    except (OSError, subprocess.TimeoutExpired) as e:
        return f"adb reverse failed ({e}): is the headset connected and USB debugging allowed?"
    if proc.returncode != 0:
        msg = (proc.stderr or proc.stdout).strip().splitlines()[-1:] or ["no output"]
        return f"adb reverse failed ({msg[0]}): connect the headset by USB and accept the debugging prompt"
    return f"adb reverse tcp:{port} tcp:{port} set: the headset reaches this machine as localhost:{port}"


def check_link(config: Any = None, duration_s: float | None = None) -> dict[str, float]:
    """Serve the page as ``config`` (a ``QuestSource.Config``) says and print, once a second, how many frames
    arrive (no retargeter, no hand).  The source prints the URL to open, with its token."""
    from orca.core.hand_model import default_hand_model
    from orca.pipeline.component import RunContext
    from orca.sources.quest import QuestSource

    src = QuestSource(config or QuestSource.Config(), RunContext(hand=default_hand_model()))
    src.start()
    t0 = last = time.monotonic()
    n = 0
    try:
        while duration_s is None or time.monotonic() - t0 < duration_s:
            if src.read() is not None:
                n += 1
            now = time.monotonic()
            if now - last >= 1.0:
                s = src.stats()
                sys.stderr.write(f"\rquest link | {n / (now - last):5.1f} Hz {src.config.hand} hand | connections "
                                 f"{s.get('connections', 0):.0f} | dropped {s['dropped']:.0f}\x1b[K")  # fmt: skip
                sys.stderr.flush()
                n, last = 0, now
    except KeyboardInterrupt:
        pass
    finally:
        src.stop()
        sys.stderr.write("\n")
    return src.stats()
