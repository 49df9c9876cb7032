"""Running composed pipelines: one run (Compose API) or a sweep (Hydra's own entry point for ``-m``).

Hydra's Compose API is fast and leaves the working directory alone, so single runs use it; multirun sweeps need
Hydra's launcher machinery (local by default; submitit/Ray launcher plugins for clusters), so ``-m`` hands the
overrides to a ``hydra.main`` function.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from typing import Any

from orca.pipeline.scheduler import RunReport


def run_config(cfg: Any, *, status: bool = True) -> RunReport:
    """Build and run the pipeline of a composed config; prints a live status line and a summary table."""
    from orca.pipeline import build_pipeline
    from orca.pipeline.status import LiveStatus, print_report

    pipeline = build_pipeline(cfg)
    show = status and bool(cfg.pipeline.get("status", True))
    live = LiveStatus() if show else None
    try:
        report = pipeline.run(on_status=live)
    finally:
        if live is not None:
            live.close()
    print_report(report)
    return report


def run_from_overrides(overrides: Sequence[str], *, status: bool = True) -> RunReport:
    from orca.config import compose

    return run_config(compose(overrides), status=status)


def run_multirun(overrides: Sequence[str]) -> None:
    """A Hydra multirun sweep over ``overrides`` (e.g. ``sink.tau_s=0,0.05 pipeline.rate_hz=50,100``).

    Any Hydra launcher runs the jobs (``hydra/launcher=submitit_local`` / ``submitit_slurm`` with
    ``pip install 'orca[cluster]'``), so each job leaves its outcome in its own output folder -- ``metrics.json``
    and ``job.json`` -- and the summary is read back from there: a job that failed (or was killed) is a row of the
    table and one error line, while the others finish.
    """
    import hydra
    from omegaconf import DictConfig

    from orca.config import ConfigError, _precheck
    from orca.paths import conf_dir

    for ov in overrides:  # check every value of every swept group before launching anything
        key, _, values = ov.partition("=")
        if key.startswith("hydra"):
            continue
        _precheck([f"{key}={v}" for v in values.split(",")] if "," in values else [ov])

    import time
    from pathlib import Path

    overrides = list(overrides)
    sweep_dir = next((o.partition("=")[2] for o in overrides if o.partition("=")[0] == "hydra.sweep.dir"), None)
    if sweep_dir is None:  # Hydra's own default, made explicit so the jobs' folders can be read back
        sweep_dir = time.strftime("multirun/%Y-%m-%d/%H-%M-%S")
        overrides.append(f"hydra.sweep.dir={sweep_dir}")
    swept_keys = {ov.partition("=")[0].lstrip("+~") for ov in overrides if "," in ov.partition("=")[2]}

    @hydra.main(config_path=str(conf_dir()), config_name="config", version_base=None)
    def _job(cfg: DictConfig) -> None:
        _run_sweep_job(cfg, swept_keys)

    argv = sys.argv
    sys.argv = ["orca", "--multirun", *overrides]
    crashed: str | None = None
    try:
        _job()
    except SystemExit as e:
        if e.code not in (0, None):
            crashed = "the sweep failed: see the message above"
    except Exception as e:  # noqa: BLE001 - a launcher that lost a job (killed): still report the others
        crashed = (
            f"the launcher stopped ({type(e).__name__}: {str(e).strip().splitlines()[0] if str(e).strip() else ''})"
        )
    finally:
        sys.argv = argv
    results, failed = collect_sweep(Path(sweep_dir))
    if results:
        from rich.console import Console

        from orca.pipeline.metrics import sweep_table

        console = Console(stderr=True)
        if not console.is_terminal:
            console.width = 160  # a log file: one line per job rather than wrapped cells
        console.print(sweep_table(results))
    if failed:
        jobs = f"{len(failed)} sweep job{'s' if len(failed) > 1 else ''}"
        raise ConfigError(f"{jobs} failed (#{', #'.join(failed)}): see the error lines above")
    if crashed:
        raise ConfigError(crashed)


def _run_sweep_job(cfg: Any, swept_keys: set[str]) -> None:
    """One job of a sweep, in whatever process the launcher gives it: run, then leave the outcome on disk."""
    import json
    import traceback
    from pathlib import Path

    from hydra.core.hydra_config import HydraConfig

    from orca.errors import OrcaError
    from orca.pipeline.metrics import write_metrics

    hc = HydraConfig.get()
    job = hc.job
    out = Path(hc.runtime.output_dir)
    overrides = [o for o in job.override_dirname.split(",") if o]
    swept = [o for o in overrides if o.partition("=")[0] in swept_keys]
    record = {"num": int(job.num), "label": f"#{job.num} {' '.join(swept)}".strip(), "overrides": overrides}
    try:
        report = run_config(cfg, status=False)
    except Exception as e:  # noqa: BLE001 - one line per bad job; the other jobs of the sweep still run
        msg = str(e) if isinstance(e, OrcaError) else f"{type(e).__name__}: {e} (traceback in {out / 'error.log'})"
        if not isinstance(e, OrcaError):
            (out / "error.log").write_text(traceback.format_exc())
        record.update(status="failed", error=msg)
        (out / "job.json").write_text(json.dumps(record, indent=2) + "\n")
        return  # the sweep's summary reports it (the launcher may have given this job a log of its own)
    path = out / "metrics.json"  # each job's figures beside its Hydra output (rates, latencies, drops, counters)
    write_metrics(report, path, overrides)
    record.update(status="ok", metrics=str(path))
    (out / "job.json").write_text(json.dumps(record, indent=2) + "\n")
    print(f"orca: job #{job.num}: figures in {path}", file=sys.stderr)


def collect_sweep(sweep_dir: Any) -> tuple[list[tuple[str, dict | None]], list[str]]:
    """Each job of a finished sweep, in job order: ``(label, metrics or None)``, and the numbers of failed jobs.

    A job folder (one with Hydra's ``.hydra/``) without ``job.json`` is a job that never finished (killed, lost by
    the launcher): it counts as failed, with a line saying where its log is."""
    import json
    from pathlib import Path

    rows: list[tuple[int, str, dict | None]] = []
    failed: list[str] = []
    root = Path(sweep_dir)
    for d in sorted(p.parent for p in root.glob("**/.hydra") if p.is_dir()):
        try:
            rec = json.loads((d / "job.json").read_text())
        except (OSError, ValueError):
            num = int(d.name) if d.name.isdigit() else len(rows)
            rows.append((num, f"#{num} {d.relative_to(root)}", None))
            failed.append(str(num))
            print(f"orca: error: job #{num} left no result in {d} (killed or lost by the launcher; its log is in "
                  f"{d} or {root / '.submitit'})", file=sys.stderr)  # fmt: skip
            continue
        metrics = None
        if rec.get("status") == "ok":
            try:
                metrics = json.loads(Path(rec["metrics"]).read_text())
            except (OSError, ValueError, KeyError):
                metrics = None
        if metrics is None:
            failed.append(str(rec["num"]))
            why = rec.get("error") or "its metrics.json is missing"
            print(f"orca: error: job #{rec['num']} ({' '.join(rec.get('overrides', []))}): {why}", file=sys.stderr)
        rows.append((int(rec["num"]), rec["label"], metrics))
    rows.sort(key=lambda r: r[0])
    return [(label, m) for _, label, m in rows], sorted(failed, key=int)
