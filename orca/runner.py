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
    """A Hydra multirun sweep over ``overrides`` (e.g. ``sink.tau_s=0,0.05 pipeline.rate_hz=50,100``)."""
    import hydra
    from omegaconf import DictConfig

    from orca.config import ConfigError, _precheck
    from orca.paths import conf_dir

    for ov in overrides:  # check every value of every swept group before launching anything
        key, _, values = ov.partition("=")
        _precheck([f"{key}={v}" for v in values.split(",")] if "," in values else [ov])

    from orca.errors import OrcaError
    from orca.pipeline.metrics import sweep_table, write_metrics

    failed: list[str] = []
    results: list[tuple[str, dict | None]] = []
    swept_keys = {ov.partition("=")[0].lstrip("+~") for ov in overrides if "," in ov.partition("=")[2]}

    @hydra.main(config_path=str(conf_dir()), config_name="config", version_base=None)
    def _job(cfg: DictConfig) -> None:
        from hydra.core.hydra_config import HydraConfig

        hc = HydraConfig.get()
        job = hc.job
        swept = [o for o in job.override_dirname.split(",") if o.partition("=")[0] in swept_keys]
        label = f"#{job.num} {' '.join(swept)}".strip()
        try:
            report = run_config(cfg, status=False)
        except OrcaError as e:  # one line per bad job; the other jobs of the sweep still run
            failed.append(str(job.num))
            results.append((label, None))
            print(f"orca: error: job #{job.num} ({' '.join(job.override_dirname.split(','))}): {e}", file=sys.stderr)
            return
        # each job's figures beside its Hydra output (rates, latencies, drops, the components' own counters)
        from pathlib import Path

        path = Path(hc.runtime.output_dir) / "metrics.json"
        results.append((label, write_metrics(report, path, list(job.override_dirname.split(",")))))
        print(f"orca: job #{job.num}: figures in {path}", file=sys.stderr)

    argv = sys.argv
    sys.argv = ["orca", "--multirun", *overrides]
    try:
        _job()
    except SystemExit as e:
        if e.code not in (0, None):
            raise ConfigError("the sweep failed: see the message above") from None
    finally:
        sys.argv = argv
        if results:
            from rich.console import Console

            console = Console(stderr=True)
            if not console.is_terminal:
                console.width = 160  # a log file: one line per job rather than wrapped cells
            console.print(sweep_table(results))
    if failed:
        jobs = f"{len(failed)} sweep job{'s' if len(failed) > 1 else ''}"
        raise ConfigError(f"{jobs} failed (#{', #'.join(failed)}): see the error lines above")
