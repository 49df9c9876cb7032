"""Running a batch of independent ``orca`` commands in parallel on an existing engine (no scheduler of our own).

Sharded recording and evaluation split their work into *shards*, each one ordinary ``orca record`` /
``orca eval`` command line over its own seeds and its own output folder.  This module only starts those command
lines and waits for them, on one of:

* ``local`` (default): one child process per shard on this machine (nothing to install);
* ``submitit_local`` / ``submitit_slurm``: submitit's executors (``pip install 'orca[cluster]'``); on SLURM every
  shard is one job, and ``launcher.<key>=<value>`` options go to ``executor.update_parameters`` (e.g.
  ``launcher.slurm_partition=gpu launcher.timeout_min=120``);
* ``ray``: one Ray task per shard (``launcher.address=auto`` joins a running cluster; without it a local Ray
  instance starts; ``launcher.num_cpus`` per task, 1 by default).

Each shard writes its output to a log file; a shard that fails (non-zero exit, killed) is reported with the
end of its log while the others run on, so the caller can keep what finished and run the rest again.
"""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from orca.errors import ConfigError

LAUNCHERS = ("local", "submitit_local", "submitit_slurm", "ray")


@dataclass
class Job:
    """One shard: a command line and the file its output goes to."""

    name: str
    argv: list[str]
    log: Path


@dataclass
class JobResult:
    name: str
    returncode: int
    log: Path
    seconds: float = 0.0
    note: str = ""  # why it failed when there is no exit status (an engine error)

    @property
    def ok(self) -> bool:
        return self.returncode == 0

    def tail(self, lines: int = 3) -> str:
        """The last meaningful lines of the shard's log (its one-line error, usually)."""
        try:
            text = self.log.read_text(errors="replace")
        except OSError:
            text = ""
        rows = [r for r in text.replace("\r", "\n").splitlines() if r.strip()]
        return " | ".join(([self.note] if self.note else []) + rows[-lines:])


@dataclass
class WorkerSettings:
    """``workers=K launcher=<name> launcher.<key>=<value>`` taken off a command's overrides."""

    workers: int = 1
    launcher: str = "local"
    options: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def split(cls, overrides: Sequence[str]) -> tuple[WorkerSettings, list[str]]:
        """These settings, and the overrides that remain (the command's own)."""
        s = cls()
        rest: list[str] = []
        for ov in overrides:
            key, sep, value = ov.partition("=")
            if key == "workers":
                try:
                    s.workers = int(value)
                except ValueError:
                    raise ConfigError(
                        f"workers={value}: expected a whole number of parallel workers, e.g. workers=4"
                    ) from None
                if s.workers < 1:
                    raise ConfigError(f"workers={value}: needs at least 1 worker")
            elif key == "launcher":
                if value not in LAUNCHERS:
                    import difflib

                    close = difflib.get_close_matches(value, LAUNCHERS, n=1)
                    hint = f" (did you mean '{close[0]}'?)" if close else ""
                    raise ConfigError(f"launcher={value}: unknown launcher{hint}; valid: {', '.join(LAUNCHERS)}")
                s.launcher = value
            elif key.startswith("launcher.") and sep:
                s.options[key.partition(".")[2]] = _scalar(value)
            else:
                rest.append(ov)
        if s.options and s.launcher == "local":
            raise ConfigError(
                f"launcher.{next(iter(s.options))}: the local launcher takes no options; choose "
                "launcher=submitit_slurm or launcher=ray"
            )
        return s, rest


def _scalar(value: str) -> Any:
    import yaml

    try:
        return yaml.safe_load(value)
    except yaml.YAMLError:
        return value


def orca_argv(*args: str) -> list[str]:
    """A command line running this orca (same interpreter, same checkout) with ``args``."""
    return [sys.executable, "-m", "orca.cli", *args]


def checkout() -> str:
    """The folder this orca is imported from (put first on a shard's ``PYTHONPATH``)."""
    # this file is orca/learn/workers.py: the checkout is two folders up (no import of the orca facade)
    return str(Path(__file__).resolve().parents[2])


def child_env(first: str | None = None, base: Mapping[str, str] | None = None) -> dict[str, str]:
    """The environment of a shard: ``base`` (default: this process's) with ``first`` importable first."""
    env = dict(os.environ if base is None else base)
    first = first or checkout()
    parts = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p]
    if first not in parts:
        env["PYTHONPATH"] = os.pathsep.join([first, *parts])
    return env


def run_jobs(
    jobs: Sequence[Job],
    settings: WorkerSettings,
    *,
    echo: Callable[[str], None] = lambda m: print(m, file=sys.stderr, flush=True),
) -> list[JobResult]:
    """Run every job on the chosen launcher and wait for all of them; one result per job, in order."""
    if not jobs:
        return []
    for j in jobs:
        j.log.parent.mkdir(parents=True, exist_ok=True)
    runner = {"local": _run_local, "ray": _run_ray}.get(settings.launcher, _run_submitit)
    return runner(list(jobs), settings, echo)


def run_logged(argv: list[str], log: str, pythonpath: str | None = None) -> int:
    """Run one command with its output appended to ``log``; its exit status.  The engines call this on the node
    that runs the shard, so the environment is that node's own (a SLURM job's, a Ray worker's) plus this checkout
    on ``PYTHONPATH``."""
    with open(log, "ab") as out:
        return subprocess.call(argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                               env=child_env(pythonpath))  # fmt: skip


def _run_local(jobs: list[Job], settings: WorkerSettings, echo: Callable[[str], None]) -> list[JobResult]:
    env = child_env()
    procs: list[tuple[Job, subprocess.Popen, Any, float]] = []
    try:
        for j in jobs:
            out = open(j.log, "ab")  # noqa: SIM115 - closed below, once the child is done
            p = subprocess.Popen(j.argv, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env)
            procs.append((j, p, out, time.perf_counter()))
        results: dict[str, JobResult] = {}
        while len(results) < len(procs):
            for j, p, out, t0 in procs:
                if j.name not in results and p.poll() is not None:
                    out.close()
                    results[j.name] = JobResult(j.name, p.returncode, j.log, time.perf_counter() - t0)
                    _report(results[j.name], echo)
            time.sleep(0.1)
        return [results[j.name] for j in jobs]
    except KeyboardInterrupt:
        for _, p, _, _ in procs:  # each shard discards its partial episode on SIGINT and keeps the rest
            if p.poll() is None:
                p.send_signal(signal.SIGINT)
        for _, p, out, _ in procs:
            try:
                p.wait(timeout=60)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
            out.close()
        raise


def _report(r: JobResult, echo: Callable[[str], None]) -> None:
    if r.ok:
        echo(f"{r.name}: done in {r.seconds:.0f} s")
    else:
        how = f"killed by signal {-r.returncode}" if r.returncode < 0 else f"exit status {r.returncode}"
        echo(f"{r.name}: failed ({how}): {r.tail()} (log {r.log})")


def _run_submitit(jobs: list[Job], settings: WorkerSettings, echo: Callable[[str], None]) -> list[JobResult]:
    try:
        import submitit
    except ImportError:
        raise ConfigError(
            f"launcher={settings.launcher} needs submitit: pip install 'orca[cluster]' (or submitit)"
        ) from None
    cluster = "local" if settings.launcher == "submitit_local" else "slurm"
    folder = jobs[0].log.parent / "submitit"
    executor = submitit.AutoExecutor(folder=folder, cluster=cluster)
    params = {"timeout_min": 24 * 60, **settings.options}
    if cluster == "local":
        params = {k: v for k, v in params.items() if not k.startswith("slurm_")}
    try:
        executor.update_parameters(**params)
    except (TypeError, ValueError) as e:
        raise ConfigError(f"launcher options {params}: {e}") from None
    started = time.perf_counter()
    with executor.batch():
        handles = [executor.submit(run_logged, j.argv, str(j.log), checkout()) for j in jobs]
    echo(f"submitted {len(handles)} {cluster} job(s); logs in {folder}")
    results = []
    for j, h in zip(jobs, handles, strict=True):
        try:
            rc, note = int(h.result()), ""
        except Exception as e:  # noqa: BLE001 - a job the engine lost (killed, pre-empted): report, keep going
            rc, note = 1, f"{type(e).__name__}: {str(e).strip().splitlines()[-1] if str(e).strip() else ''}"
        r = JobResult(j.name, rc, j.log, time.perf_counter() - started, note)
        _report(r, echo)
        results.append(r)
    return results


def _run_ray(jobs: list[Job], settings: WorkerSettings, echo: Callable[[str], None]) -> list[JobResult]:
    try:
        import ray
    except ImportError:
        raise ConfigError("launcher=ray needs Ray: pip install 'orca[cluster]' (or ray)") from None
    opts = dict(settings.options)
    num_cpus = float(opts.pop("num_cpus", 1))
    num_gpus = float(opts.pop("num_gpus", 0))
    started_here = not ray.is_initialized()
    if started_here:
        init = {"include_dashboard": False, "log_to_driver": False, **opts}
        if "address" not in init:
            init.setdefault("num_cpus", max(len(jobs) * num_cpus, os.cpu_count() or 1))
        ray.init(**init)
    try:
        task = ray.remote(num_cpus=num_cpus, num_gpus=num_gpus, max_retries=0)(run_logged)
        t0 = time.perf_counter()
        refs = {task.remote(j.argv, str(j.log), checkout()): j for j in jobs}  # type: ignore[call-arg]  # ray's stubs lose the arity of a decorated function
        results: dict[str, JobResult] = {}
        pending = list(refs)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            j = refs[done[0]]
            try:
                rc, note = int(ray.get(done[0])), ""
            except Exception as e:  # noqa: BLE001 - a task the engine lost (worker died): report, keep going
                rc, note = 1, f"{type(e).__name__}"
            results[j.name] = JobResult(j.name, rc, j.log, time.perf_counter() - t0, note)
            _report(results[j.name], echo)
        return [results[j.name] for j in jobs]
    finally:
        if started_here:
            ray.shutdown()


def split_evenly(n: int, parts: int) -> list[tuple[int, int]]:
    """``[start, stop)`` ranges covering ``range(n)`` in order, sizes differing by at most one, none empty."""
    parts = max(1, min(parts, n))
    base, extra = divmod(n, parts)
    out, start = [], 0
    for k in range(parts):
        stop = start + base + (1 if k < extra else 0)
        out.append((start, stop))
        start = stop
    return out
