"""scripts/bench.sh (what `make bench` runs): every script runs even after one fails, and the run fails at the end
naming the ones that failed."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def _run(folder: Path, *args: str) -> subprocess.CompletedProcess:
    env = dict(os.environ, PYTHON=sys.executable, BENCH_DIR=str(folder))
    return subprocess.run(["bash", str(REPO / "scripts" / "bench.sh"), *args], env=env, capture_output=True,
                          text=True, timeout=60)  # fmt: skip


def test_a_failing_benchmark_does_not_stop_the_others(tmp_path):
    (tmp_path / "bench_a.py").write_text("import sys\nprint('a ran', sys.argv[1:])\n")
    (tmp_path / "bench_b.py").write_text("raise SystemExit(3)\n")
    (tmp_path / "bench_c.py").write_text("print('c ran')\n")
    (tmp_path / "figures_x.py").write_text("raise SystemExit('not a benchmark: never run')\n")
    r = _run(tmp_path, "--smoke")
    assert r.returncode == 1
    assert "a ran ['--smoke']" in r.stdout and "c ran" in r.stdout  # c runs after b failed
    assert "bench_b.py: FAILED (exit 3" in r.stdout
    assert "1 of 3 failed" in r.stderr and "bench_b.py" in r.stderr and "bench_a.py" not in r.stderr


def test_all_passing_exits_zero_and_an_empty_folder_fails(tmp_path):
    (tmp_path / "bench_a.py").write_text("print('ok')\n")
    r = _run(tmp_path)
    assert r.returncode == 0 and "all 1 ran" in r.stdout
    empty = tmp_path / "empty"
    empty.mkdir()
    r = _run(empty)
    assert r.returncode == 1 and "no " in r.stderr
