"""``orca eval ... workers=K``: the episodes of one evaluation split across K parallel ``orca eval`` shards.

Episode ``i`` of an evaluation always has the seed ``eval.seed + i``, whoever runs it.  Shard ``k`` is an ordinary
``orca eval`` over the contiguous block ``eval.first = start_k``, ``eval.episodes = len(block k)`` writing into
``<output_dir>/shards/shard-k``; once all are done their per-episode results are joined in episode order into one
report (success rate and Wilson interval over all episodes), their videos moved beside it and the plot drawn:
the report a serial ``orca eval`` of the same seeds writes, save for ``wall_s`` (the sharded run's own time).
With the simulated sink the shards run with ``sink.episode_clock=true`` (an episode then depends on its seed alone,
not on the ticks its process ran before it), so the serial run to compare with is the same command with
``sink.episode_clock=true``.
"""

from __future__ import annotations

import json
import math
import shutil
import sys
import time
from collections.abc import Callable, Sequence
from pathlib import Path

from orca.errors import OrcaError
from orca.learn.evaluate import EpisodeResult, EvalReport, EvalSettings, plot_report
from orca.learn.workers import Job, WorkerSettings, orca_argv, run_jobs, split_evenly

_OWN = ("eval.episodes", "eval.first", "eval.output_dir")


def eval_sharded(
    overrides: Sequence[str],
    workers: WorkerSettings,
    *,
    echo: Callable[[str], None] = lambda m: print(m, file=sys.stderr, flush=True),
) -> tuple[EvalReport, Path]:
    """Run the evaluation of ``overrides`` in ``workers.workers`` shards; the joined report and its folder."""
    from orca.config import compose

    settings, rest = EvalSettings.split(overrides)
    if settings.first:
        raise OrcaError("eval.first is set by sharded evaluation itself: leave it out with workers>1")
    keys = [o.lstrip("+~").partition("=")[0] for o in rest]
    if settings.output_dir:
        out = Path(settings.output_dir)
    else:
        base = [o for o in rest if "." not in o.partition("=")[0] or o.startswith("pipeline.")]
        if "task" not in keys:
            raise OrcaError("orca eval needs a task: add task=<name> (e.g. task=cube)")
        out = (
            Path(str(compose(base).pipeline.get("output_dir") or "outputs"))
            / "eval"
            / time.strftime("%Y-%m-%d/%H-%M-%S")
        )
    sdir = out / "shards"
    if sdir.exists():
        shutil.rmtree(sdir)  # an interrupted sharded run: its episodes are cheap to roll out again
    user = [o for o in overrides if o.partition("=")[0] not in _OWN]
    sink = next((o.partition("=")[2] for o in rest if o.lstrip("+~").partition("=")[0] == "sink"), "sim")
    if sink == "sim" and "sink.episode_clock" not in keys:
        echo("defaults: sink.episode_clock=true (each episode depends on its seed alone; the serial equivalent of "
             "this run is the same command with sink.episode_clock=true and no workers=)")  # fmt: skip
        user.append("sink.episode_clock=true")
    blocks = split_evenly(settings.episodes, workers.workers)
    jobs = []
    for k, (a, b) in enumerate(blocks):
        args = [*user, f"eval.first={a}", f"eval.episodes={b - a}", f"eval.output_dir={sdir / f'shard-{k:03d}'}"]
        name = f"shard {k} (episodes {a}-{b - 1}, seeds {settings.seed + a}-{settings.seed + b - 1})"
        jobs.append(Job(name, orca_argv("eval", *args), sdir / "logs" / f"shard-{k:03d}.log"))
    echo(f"evaluating {settings.episodes} episode(s) in {len(jobs)} shard(s) on launcher={workers.launcher}")
    started = time.perf_counter()
    results = run_jobs(jobs, workers, echo=echo)
    failed = [r for r in results if not r.ok]
    if failed:
        raise OrcaError(
            f"{len(failed)} of {len(jobs)} evaluation shard(s) failed (see above; logs in {sdir / 'logs'}): fix the "
            "cause and run the command again"
        )
    report = join_reports([sdir / f"shard-{k:03d}" for k in range(len(jobs))], out)
    report.wall_s = time.perf_counter() - started
    report.save(out / "report.json")
    task = dict(compose([o for o in rest if o.partition("=")[0] == "task" or o.startswith("task.")]).get("task") or {})
    threshold = math.cos(math.radians(float(task["success_angle_deg"]))) if "success_angle_deg" in task else None
    if any(e.curve for e in report.episodes):
        plot_report(report, out / "alignment.png", threshold=threshold)
    shutil.rmtree(sdir)
    echo(f"{report.summary()}; report, videos and plot in {out}")
    return report, out


def join_reports(shard_dirs: Sequence[Path], out: Path) -> EvalReport:
    """One report of the shards' ``report.json`` files, episodes in index order, videos moved into ``out``."""
    episodes: list[EpisodeResult] = []
    head: dict | None = None
    for d in shard_dirs:
        path = Path(d) / "report.json"
        try:
            data = json.loads(path.read_text())
        except (OSError, ValueError) as e:
            raise OrcaError(
                f"{path}: the shard's report is missing or unreadable ({e}): run the command again"
            ) from None
        head = head or data
        for ep in data["per_episode"]:
            result = EpisodeResult(**ep)
            if result.video:
                src = Path(result.video)
                dst = out / src.name
                out.mkdir(parents=True, exist_ok=True)
                if src.exists():
                    src.replace(dst)
                result.video = str(dst)
            episodes.append(result)
    if head is None:
        raise OrcaError("no shard reports to join")
    episodes.sort(key=lambda e: e.index)
    indices = [e.index for e in episodes]
    if indices != list(range(indices[0], indices[0] + len(indices))):
        raise OrcaError(f"the shards' episodes {indices} are not one contiguous range: run the command again")
    return EvalReport(
        policy=head["policy"], task=head["task"], episodes=episodes, confidence=float(head["confidence"]),
        fps=int(head["fps"]), device=str(head["device"]),
    )  # fmt: skip
