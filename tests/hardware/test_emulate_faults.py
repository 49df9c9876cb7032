"""`orca emulate` injects faults from the command line: drops, corruption, overheating, overload, an unplug."""

from __future__ import annotations

import json
import subprocess
import sys
import time

import pytest

from orca.hardware.bus import DynamixelBus
from orca.hardware.link import PortLostError

IDS = list(range(1, 18))


def test_orca_emulate_fault_flags():
    proc = subprocess.Popen([sys.executable, "-m", "orca.cli", "emulate", "--drop", "0.05", "--corrupt", "0.02",
                             "--overheat", "9@75", "--overload", "7", "--unplug-after", "6", "--stats",
                             "hand=dynamixel"], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
    try:
        port = proc.stdout.readline().strip()
        assert port.startswith("/dev/pts/"), proc.stderr.read()
        started = time.monotonic()
        bus = DynamixelBus(port, 1_000_000, timeout_margin_s=0.1)
        bus.open()
        temp = bus.read(9, 146, 1)
        assert temp is not None and 70 <= temp[0] <= 75  # hot (and cooling from 75 °C)
        assert bus.read(8, 146, 1) == bytes((25,))
        hw = bus.read(7, 70, 1)
        assert hw is not None and hw[0] & 0x20  # overload latched
        while bus.stats.retries == 0 and time.monotonic() - started < 3:
            bus.sync_read(IDS, 132, 4)
        assert bus.stats.retries > 0  # the bus is noisy...
        with pytest.raises(PortLostError):  # ...and the adapter goes away after 6 s
            while time.monotonic() - started < 12:
                bus.sync_read(IDS, 132, 4)
        bus.close()
        _, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
    stats = json.loads(err.strip().splitlines()[-1])
    assert stats["replies_dropped"] > 0 and stats["replies_corrupted"] > 0


def test_orca_emulate_rejects_a_malformed_fault(capsys):
    from orca.cli import main

    assert main(["emulate", "--overheat", "9-75"]) == 2
    err = capsys.readouterr().err
    assert "--overheat '9-75'" in err and "ID@CELSIUS" in err
