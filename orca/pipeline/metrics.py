"""A run's figures as data: ``metrics.json`` per sweep job, and one table comparing the jobs of a sweep.

The same numbers the end-of-run table prints (loop rate, tick and jitter percentiles, overruns, drops, each
node's latency and its component's own counters), as JSON a script can load, so a sweep over
``pipeline.rate_hz`` or a retargeter weight is compared without reading logs.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from orca.pipeline.scheduler import RunReport


def report_metrics(report: RunReport, overrides: Sequence[str] = ()) -> dict[str, Any]:
    d = asdict(report)
    d["drops"] = report.drops
    d["overrides"] = list(overrides)
    d["nodes"] = {n.pop("name"): n for n in d["nodes"]}
    return d


def write_metrics(report: RunReport, path: Path, overrides: Sequence[str] = ()) -> dict[str, Any]:
    m = report_metrics(report, overrides)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(m, indent=2, default=float) + "\n")
    return m


def sweep_table(jobs: Sequence[tuple[str, dict[str, Any] | None]]) -> Any:
    """A rich Table: one row per job (``(label, metrics or None for a failed job)``)."""
    from rich.table import Table

    t = Table(title=f"sweep: {len(jobs)} jobs")
    cols = ("job", "Hz", "of", "tick p99 ms", "jitter p99 ms", "overruns", "drops", "slowest node p99 ms", "stopped")
    for c in cols:
        t.add_column(c, justify="left" if c in ("job", "stopped", "slowest node p99 ms") else "right", no_wrap=True)
    for label, m in jobs:
        if m is None:
            t.add_row(label, *[""] * (len(cols) - 2), "failed")
            continue
        nodes = m["nodes"]
        slow = max(nodes, key=lambda n: nodes[n]["p99_ms"]) if nodes else ""
        t.add_row(label, f"{m['rate_hz']:.1f}", f"{m['target_rate_hz']:g}", f"{m['tick_p99_ms']:.2f}",
                  f"{m['jitter_p99_ms']:.2f}", str(m["overruns"]), str(m["drops"]),
                  f"{slow} {nodes[slow]['p99_ms']:.2f}" if slow else "", m["stop_reason"])  # fmt: skip
    return t
