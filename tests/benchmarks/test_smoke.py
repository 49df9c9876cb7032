"""Every ``benchmarks/bench_*.py`` runs end to end in its ``--smoke`` mode, so a benchmark that breaks (a renamed
config key, a changed API, a peer that moved) fails the suite instead of the next person who runs ``make bench``.

Each runs as its own process, as ``make bench`` runs it, with this checkout first on ``PYTHONPATH``.  Smoke mode
uses tiny sizes and data it makes itself (nothing outside the repo), so nothing here depends on the machine's speed: the
only assertions are that the script finishes, says it was a smoke run, and prints no traceback.
"""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCRIPTS = sorted((REPO / "benchmarks").glob("bench_*.py"))
#: the ones that take more than ~10 s on 2 cores (lerobot/torch imports, emulator and env processes)
SLOW = {
    "bench_cluster.py",
    "bench_mjx.py",
    "bench_record.py",
    "bench_retarget.py",
    "bench_sim.py",
    "bench_motors.py",
    "bench_teleop.py",
    "bench_noisy_bus.py",
    "bench_sensing.py",
}
SMOKE_NOTE = "SMOKE RUN (--smoke)"
#: smoke runs that start many orca processes (bench_cluster: 7 record/train/eval commands); the rest get 240 s
TIMEOUT_S = {"bench_cluster.py": 600}


def _cases():
    for path in SCRIPTS:
        marks = [pytest.mark.slow] if path.name in SLOW else []
        if path.name in TIMEOUT_S:
            marks.append(pytest.mark.timeout(TIMEOUT_S[path.name] + 60))
        yield pytest.param(path, id=path.stem, marks=marks)


def test_the_benchmarks_are_found():
    assert len(SCRIPTS) >= 7, SCRIPTS


@pytest.mark.parametrize("script", list(_cases()))
def test_benchmark_runs_in_smoke_mode(script: Path, tmp_path: Path):
    env = dict(os.environ, PYTHONPATH=os.pathsep.join([str(REPO), os.environ.get("PYTHONPATH", "")]).rstrip(os.pathsep),
               MPLBACKEND="Agg", TMPDIR=str(tmp_path))  # fmt: skip
    try:
        proc = subprocess.run([sys.executable, str(script), "--smoke"], cwd=tmp_path, env=env, capture_output=True,
                              text=True, timeout=TIMEOUT_S.get(script.name, 240), stdin=subprocess.DEVNULL)  # fmt: skip
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"{script.name} --smoke ran past {e.timeout:.0f} s: its smoke sizes are too big\n{e.stdout or ''}")
    tail = f"\n--- stdout (end) ---\n{proc.stdout[-3000:]}\n--- stderr (end) ---\n{proc.stderr[-3000:]}"
    assert proc.returncode == 0, f"{script.name} --smoke exited {proc.returncode}{tail}"
    assert proc.stdout.startswith(SMOKE_NOTE), f"{script.name} --smoke must say first that it is a smoke run{tail}"
    assert "Traceback (most recent call last)" not in proc.stderr, tail


@pytest.mark.parametrize("script", SCRIPTS, ids=[p.stem for p in SCRIPTS])
def test_benchmark_says_how_long_its_full_run_takes(script: Path):
    doc = " ".join((ast.get_docstring(ast.parse(script.read_text())) or "").split())
    found = re.search(r"full run: about [\d.]+ (s|min)", doc, re.IGNORECASE)
    assert found, f"{script.name}: say at its top how long it takes ('full run: about N min')"
    assert "--smoke" in doc, f"{script.name}: its docstring should say what --smoke does"
