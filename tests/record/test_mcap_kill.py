"""A recording killed mid-run (SIGKILL: no footer, a chunk cut short): `orca mcap recover` turns it into a file
the `mcap` library's default reader opens, and says how much was lost."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from mcap.reader import make_reader

ROOT = Path(__file__).resolve().parents[2]
ENV = dict(os.environ, PYTHONPATH=str(ROOT))


def _all_messages(path: Path) -> list:
    with open(path, "rb") as f:
        return list(make_reader(f).iter_messages())


@pytest.mark.slow
def test_a_killed_recording_is_recovered_and_the_loss_is_bounded(tmp_path):
    path = tmp_path / "killed.mcap"
    p = subprocess.Popen([sys.executable, "-m", "orca.cli", "run", "-q", "source=poses", "retargeter=none",
                          "sink=mock", "recorder=mcap", f"recorder.path={path}", "pipeline.duration_s=null"],
                         env=ENV, cwd=tmp_path, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)  # fmt: skip
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and (not path.exists() or path.stat().st_size < 20_000):
            time.sleep(0.1)
        assert path.exists() and path.stat().st_size >= 20_000, p.stderr.read().decode()[-2000:] if p.poll() else ""
        time.sleep(1.0)
        killed_ns = time.time_ns()
        p.send_signal(signal.SIGKILL)
        p.wait(30)
    finally:
        if p.poll() is None:
            p.kill()
    with pytest.raises(Exception):  # noqa: B017 - what the default reader makes of a killed file
        _all_messages(path)
    r = subprocess.run([sys.executable, "-m", "orca.cli", "mcap", "recover", str(path)], env=ENV,
                       capture_output=True, text=True, timeout=120)  # fmt: skip
    assert r.returncode == 0, r.stderr
    out = tmp_path / "killed.recovered.mcap"
    msgs = _all_messages(out)
    assert len(msgs) > 50 and {c.topic for _, c, _ in msgs} >= {"source.joints", "sink.observation"}
    last_ns = max(m.log_time for _, _, m in msgs)
    lost_s = (killed_ns - last_ns) * 1e-9
    assert 0 <= lost_s < 0.2 + 0.6, lost_s  # recorder.flush_s (0.2 s) plus scheduling on a loaded machine
    m = re.search(r"lost at most ([\d.]+) s", r.stderr)
    assert m and float(m.group(1)) == pytest.approx(0.2), r.stderr
    assert f"{len(msgs)} messages" in r.stderr
    # the original is left as it was; recovering a complete file says there is nothing to do
    assert path.exists()
    again = subprocess.run([sys.executable, "-m", "orca.cli", "mcap", "recover", str(out)], env=ENV,
                           capture_output=True, text=True, timeout=120)  # fmt: skip
    assert again.returncode == 0 and "already complete" in again.stderr, again.stderr
