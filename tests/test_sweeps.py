"""Sweeps on a launcher other than Hydra's in-process one: each job's outcome is read back from its folder."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from orca.runner import collect_sweep

REPO = Path(__file__).resolve().parents[1]


def _job_dir(root: Path, num: int, record: dict | None, metrics: dict | None = None) -> None:
    d = root / str(num)
    (d / ".hydra").mkdir(parents=True)
    if metrics is not None:
        (d / "metrics.json").write_text(json.dumps(metrics))
        record = {**(record or {}), "metrics": str(d / "metrics.json")}
    if record is not None:
        (d / "job.json").write_text(json.dumps({"num": num, "label": f"#{num}", "overrides": [], **record}))


def test_collect_sweep_reports_failed_and_killed_jobs(tmp_path, capsys):
    _job_dir(tmp_path, 0, {"status": "ok"}, {"rate_hz": 100.0})
    _job_dir(tmp_path, 1, {"status": "failed", "error": "sink.tau_s: Input should be a valid number"})
    _job_dir(tmp_path, 2, None)  # a folder Hydra made for a job that never finished (killed)
    _job_dir(tmp_path, 10, {"status": "ok"}, {"rate_hz": 50.0})
    rows, failed = collect_sweep(tmp_path)
    assert [label for label, _ in rows] == ["#0", "#1", "#2 2", "#10"]  # job order, not folder-name order
    assert rows[0][1] == {"rate_hz": 100.0} and rows[1][1] is None and rows[2][1] is None
    assert failed == ["1", "2"]
    err = capsys.readouterr().err
    assert "job #1 (): sink.tau_s: Input should be a valid number" in err
    assert "job #2 left no result" in err


@pytest.mark.slow
def test_submitit_local_sweep_collects_each_job_and_reports_the_failing_one(tmp_path):
    pytest.importorskip("hydra_plugins.hydra_submitit_launcher")
    env = {"PYTHONPATH": str(REPO), "PATH": "/usr/bin:/bin", "HOME": str(tmp_path)}
    r = subprocess.run(
        [sys.executable, "-m", "orca.cli", "run", "-m", "hydra/launcher=submitit_local", "sink=mock",
         "sink.tau_s=a,0", "pipeline.duration_s=0.2", f"hydra.sweep.dir={tmp_path / 'sweep'}"],
        capture_output=True, text=True, timeout=300, env=env, cwd=tmp_path, check=False,
    )  # fmt: skip
    assert r.returncode == 2, r.stderr[-3000:]
    assert "Traceback" not in r.stderr
    assert "orca: error: job #0 (" in r.stderr and "sink.tau_s: Input should be a valid number" in r.stderr
    assert "orca: error: 1 sweep job failed (#0)" in r.stderr
    good = json.loads((tmp_path / "sweep" / "1" / "metrics.json").read_text())  # job #1 ran in its own process
    assert good["stop_reason"].startswith("duration 0.2 s") and good["rate_hz"] > 0
    assert (tmp_path / "sweep" / ".submitit").is_dir()  # submitit, not Hydra's in-process launcher, ran them
    assert "sweep: 2 jobs" in r.stderr
