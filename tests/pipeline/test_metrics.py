import json
import os
import subprocess
import sys
from pathlib import Path

from rich.console import Console

from orca.config import compose
from orca.pipeline import build_pipeline
from orca.pipeline.metrics import sweep_table, write_metrics

REPO = Path(__file__).resolve().parents[2]


def test_metrics_json_holds_rates_latencies_and_counters(tmp_path):
    r = build_pipeline(compose(["source=poses", "sink=mock", "pipeline.deterministic=true",
                                "pipeline.duration_s=0.5"])).run()  # fmt: skip
    m = write_metrics(r, tmp_path / "job" / "metrics.json", ["sink=mock"])
    back = json.loads((tmp_path / "job" / "metrics.json").read_text())
    assert back == json.loads(json.dumps(m))
    assert back["ticks"] == 50 and back["overrides"] == ["sink=mock"] and back["drops"] == 0
    assert set(back["nodes"]) == {"source", "sink"} and back["nodes"]["sink"]["extra"]["commands"] > 0
    console = Console(record=True, width=200)
    console.print(sweep_table([("#0 a=1", back), ("#1 a=x", None)]))
    text = console.export_text()
    assert "#0 a=1" in text and "failed" in text and "100" in text


def test_a_sweep_writes_each_jobs_figures_and_one_table(tmp_path):
    env = {**os.environ, "PYTHONPATH": str(REPO) + os.pathsep + os.environ.get("PYTHONPATH", "")}
    r = subprocess.run([sys.executable, "-m", "orca.cli", "run", "-m", "source=poses", "sink=mock",
                        "pipeline.rate_hz=50,100", "pipeline.duration_s=0.3", f"hydra.sweep.dir={tmp_path}"],
                       capture_output=True, text=True, env=env, timeout=240)  # fmt: skip
    assert r.returncode == 0, r.stderr
    rates = [json.loads((tmp_path / j / "metrics.json").read_text())["target_rate_hz"] for j in ("0", "1")]
    assert rates == [50.0, 100.0]
    assert "sweep: 2 jobs" in r.stderr and "#1 pipeline.rate_hz=100" in r.stderr
