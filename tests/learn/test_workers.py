"""The shard launchers: every job runs, a failing one is reported with its log while the others finish."""

from __future__ import annotations

import sys

import pytest

from orca.errors import ConfigError
from orca.learn.workers import Job, WorkerSettings, run_jobs, split_evenly


def test_split_evenly_covers_the_range_in_order():
    assert split_evenly(5, 2) == [(0, 3), (3, 5)]
    assert split_evenly(2, 4) == [(0, 1), (1, 2)]  # never an empty shard
    assert split_evenly(7, 3) == [(0, 3), (3, 5), (5, 7)]
    for n in range(1, 12):
        for k in range(1, 6):
            blocks = split_evenly(n, k)
            assert [i for a, b in blocks for i in range(a, b)] == list(range(n))
            assert max(b - a for a, b in blocks) - min(b - a for a, b in blocks) <= 1


def test_worker_settings_are_taken_off_the_overrides():
    s, rest = WorkerSettings.split(["task=cube", "workers=3", "launcher=submitit_slurm", "launcher.timeout_min=5",
                                    "launcher.slurm_partition=gpu", "sink.cameras=[top]"])  # fmt: skip
    assert (s.workers, s.launcher) == (3, "submitit_slurm")
    assert s.options == {"timeout_min": 5, "slurm_partition": "gpu"}
    assert rest == ["task=cube", "sink.cameras=[top]"]
    assert WorkerSettings.split(["task=cube"])[0].workers == 1


@pytest.mark.parametrize(
    "bad, says",
    [("workers=two", "workers=two: expected a whole number"), ("workers=0", "at least 1"),
     ("launcher=rey", "did you mean 'ray'"), ("launcher.x=1", "the local launcher takes no options")],
)  # fmt: skip
def test_bad_worker_settings_are_one_line(bad, says):
    with pytest.raises(ConfigError, match=says):
        WorkerSettings.split(["task=cube", bad])


def _job(tmp_path, name, code):
    return Job(name, [sys.executable, "-c", code], tmp_path / "logs" / f"{name}.log")


@pytest.mark.parametrize(
    "launcher",
    ["local", "submitit_local", pytest.param("ray", marks=pytest.mark.slow)],  # starts a local Ray: ~1 min
)
def test_a_failing_job_is_reported_and_the_others_finish(tmp_path, launcher):
    if launcher != "local":
        pytest.importorskip("submitit" if launcher.startswith("submitit") else launcher)
    marker = tmp_path / "late.txt"
    jobs = [
        _job(tmp_path, "bad", "import sys; print('orca: error: shard went wrong'); sys.exit(2)"),
        _job(tmp_path, "good", f"import time, pathlib; time.sleep(0.5); pathlib.Path({str(marker)!r}).write_text('x')"),
    ]
    said: list[str] = []
    results = run_jobs(jobs, WorkerSettings(workers=2, launcher=launcher), echo=said.append)
    assert [r.name for r in results] == ["bad", "good"]
    assert not results[0].ok and results[1].ok
    assert marker.read_text() == "x"  # the good job ran to its end although the other failed first
    assert "shard went wrong" in results[0].tail()
    assert any(line.startswith("bad: failed") and "shard went wrong" in line for line in said), said


def test_local_jobs_run_at_the_same_time(tmp_path):
    """Each job waits for the other's file: they only both finish if they run side by side."""
    wait = (
        "import pathlib, sys, time; d = pathlib.Path({d!r}); (d / '{me}').write_text('x'); t = time.time()\n"
        "while not (d / '{other}').exists():\n    time.sleep(0.05)\n    if time.time() - t > 60: sys.exit(3)"
    )
    jobs = [
        _job(tmp_path, me, wait.format(d=str(tmp_path), me=me, other=other)) for me, other in (("a", "b"), ("b", "a"))
    ]
    results = run_jobs(jobs, WorkerSettings(workers=2), echo=lambda m: None)
    assert all(r.ok for r in results), [r.tail() for r in results]
