"""What every benchmark prints first: the machine, so a figure can be compared with another."""

from __future__ import annotations

import os
import platform
import time
from pathlib import Path


def cpu_model() -> str:
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or "unknown CPU"


def machine(extra: str = "") -> str:
    """CPU model, cores, Python, date and current load average (shared machines make absolute times move)."""
    load = f", load average {os.getloadavg()[0]:.1f}" if hasattr(os, "getloadavg") else ""
    tail = f", {extra}" if extra else ""
    return (f"{cpu_model()}, {os.cpu_count()} cores, Python {platform.python_version()}, "
            f"{platform.system()} {platform.release()}, {time.strftime('%Y-%m-%d')}{load}{tail}")  # fmt: skip


SMOKE_NOTE = ("SMOKE RUN (--smoke): tiny sizes through the same code paths, so the suite catches a benchmark that "
              "breaks; the figures below mean nothing")  # fmt: skip


def smoke_banner() -> None:
    """Printed first by every ``--smoke`` run, so its figures are never mistaken for measurements."""
    print(SMOKE_NOTE, flush=True)
