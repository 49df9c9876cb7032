"""``orca record ... workers=K``: one recording split into K shards run in parallel, merged into one dataset.

A serial session gives episode ``i`` (counting the episodes already in the dataset, ``M``) the reset seed
``seed + M + i``.  The sharded session cuts ``range(N)`` into K contiguous blocks; shard ``k`` is an ordinary
``orca record`` with ``seed = seed + M + start_k`` and ``-n = len(block k)`` into its own dataset under
``<root>.shards/``, so each of its episodes gets exactly the seed the serial session would give it.  When every
shard is complete, lerobot's own ``aggregate_datasets`` concatenates the existing dataset (if any) and the shards
in block order into ``<root>``: the same episodes in the same order as a serial recording of the same seeds.
For a simulated sink the shards run with ``sink.episode_clock=true`` (:func:`episode_clock`), so an episode's
frames depend on its seed alone; the serial session that gives the same dataset bit for bit is the same command
with ``sink.episode_clock=true`` (the default serial session also lets earlier episodes shift the physics grid).
(A redone episode -- ``recorder.discard_failures`` -- gets ``+ 100003 x discards so far in its process``, so
redos are the one place where a shard's seeds can differ from the serial session's.)

Crash safety comes from the shards being ordinary recordings: a killed shard keeps every episode it committed
(:mod:`orca.record.journal`), the run reports it and merges nothing, and running the same command again records
only what is missing (each shard resumes its own dataset and seed sequence), then merges.  The plan is stored in
``<root>.shards/plan.json`` so a different ``-n``/``workers`` cannot silently mix two plans.
"""

from __future__ import annotations

import json
import shutil
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

from orca.errors import ConfigError, OrcaError
from orca.learn.workers import Job, WorkerSettings, orca_argv, run_jobs, split_evenly

#: keys the shards set themselves (everything else of the user's command goes to every shard unchanged)
_OWN = ("seed", "recorder.num_episodes", "recorder.root", "recorder.repo_id", "recorder.resume",
        "recorder.push_to_hub", "recorder.keyboard")  # fmt: skip


@dataclass
class Shard:
    index: int
    start: int  # first episode of the session (0-based, after the M already in the dataset)
    episodes: int
    seed: int  # reset seed of its first episode

    def root(self, shards_dir: Path) -> Path:
        return shards_dir / f"shard-{self.index:03d}"


@dataclass
class Plan:
    seed: int  # the session's seed (the serial session's ``seed``)
    before: int  # episodes already in the dataset at the session's start
    episodes: int
    workers: int
    repo_id: str
    shards: list[Shard]

    @classmethod
    def make(cls, *, seed: int, before: int, episodes: int, workers: int, repo_id: str) -> Plan:
        shards = [Shard(k, a, b - a, seed + before + a) for k, (a, b) in enumerate(split_evenly(episodes, workers))]
        return cls(seed, before, episodes, workers, repo_id, shards)

    def save(self, path: Path) -> None:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(path.name + ".tmp")
        tmp.write_text(json.dumps(asdict(self), indent=2))
        tmp.replace(path)

    @classmethod
    def load(cls, path: Path) -> Plan:
        d = json.loads(path.read_text())
        d["shards"] = [Shard(**s) for s in d["shards"]]
        return cls(**d)


def episode_clock(cfg: Any, overrides: Sequence[str], echo: Callable[[str], None]) -> list[str]:
    """``sink.episode_clock=true`` for a simulated sink unless the user chose: every episode then depends on its seed
    alone, so which process records it makes no difference (without it an episode's physics also depends on how
    many ticks the same process ran before it: 30 fps frames are 16.67 physics steps of 2 ms)."""
    sink = dict(cfg.get("sink") or {})
    if sink.get("type") != "sim" or any(o.lstrip("+~").startswith("sink.episode_clock=") for o in overrides):
        return []
    echo("defaults: sink.episode_clock=true (each episode's physics depends on its seed alone; the serial equivalent "
         "of this run is the same command with sink.episode_clock=true and no workers=)")  # fmt: skip
    return ["sink.episode_clock=true"]


def shards_dir(root: Path) -> Path:
    return root.with_name(root.name + ".shards")


def saved_episodes(root: Path) -> int:
    """Episodes committed in the dataset at ``root`` (0 when there is none), after undoing an interrupted save."""
    from orca.record.journal import recover

    info = root / "meta" / "info.json"
    if not info.exists():
        return 0
    recover(root)
    try:
        return int(json.loads(info.read_text())["total_episodes"])
    except (OSError, ValueError, KeyError):
        raise OrcaError(f"{info} is unreadable: repair or remove that dataset, then record again") from None


def record_sharded(
    overrides: Sequence[str],
    settings: WorkerSettings,
    *,
    echo: Callable[[str], None] = lambda m: print(m, file=sys.stderr, flush=True),
) -> Path:
    """Record the session of ``overrides`` in ``settings.workers`` shards and merge them; the dataset's root."""
    from orca.config import compose
    from orca.learn.recording import recording_overrides

    full, notes = recording_overrides(overrides)
    cfg = compose(full)
    rec = dict(cfg.get("recorder") or {})
    task = dict(cfg.get("task") or {})
    repo_id = str(rec.get("repo_id") or f"local/orca-{task.get('name') or 'demo'}")
    if repo_id.count("/") != 1 or not all(repo_id.split("/")):
        raise ConfigError(f"recorder.repo_id must look like '<user>/<name>', got {repo_id!r}")
    out_dir = Path(str(cfg.pipeline.get("output_dir") or "outputs"))
    root = Path(str(rec["root"])) if rec.get("root") else out_dir / "datasets" / repo_id.split("/")[1]
    if rec.get("push_to_hub") and repo_id.startswith("local/"):
        raise ConfigError("recorder.push_to_hub needs a Hub repo id: set recorder.repo_id=<your-hf-user>/<name>")
    if rec.get("start") == "key":
        raise ConfigError("recorder.start=key waits for a key press: sharded recording (workers>1) runs headless")
    _restore_interrupted_swap(root)
    sdir = shards_dir(root)
    plan_path = sdir / "plan.json"
    n = int(rec.get("num_episodes") or 10)
    before = saved_episodes(root)
    if before and not rec.get("resume", True):
        raise ConfigError(
            f"a dataset already exists at {root}: pass recorder.resume=true to append to it, or choose another "
            "recorder.repo_id / recorder.root"
        )
    if plan_path.exists():
        plan = Plan.load(plan_path)
        if (plan.episodes, plan.workers, plan.seed, plan.before) != (n, settings.workers, int(cfg.seed), before):
            raise ConfigError(
                f"{sdir} holds an unfinished sharded recording of {plan.episodes} episodes with workers="
                f"{plan.workers}, seed={plan.seed}: run that command again to finish it, or delete {sdir}"
            )
        echo(f"continuing the sharded recording in {sdir}")
    else:
        plan = Plan.make(seed=int(cfg.seed), before=before, episodes=n, workers=settings.workers, repo_id=repo_id)
        plan.save(plan_path)
    for note in notes:
        echo(f"defaults: {note}")
    user = [o for o in overrides if o.lstrip("+~").partition("=")[0] not in _OWN]
    user += episode_clock(cfg, user, echo)
    jobs: list[Job] = []
    for s in plan.shards:
        done = saved_episodes(s.root(sdir))
        if done >= s.episodes:
            continue
        args = [*user, f"seed={s.seed}", f"recorder.num_episodes={s.episodes - done}",
                f"recorder.root={s.root(sdir)}", f"recorder.repo_id={repo_id}", "recorder.resume=true",
                "recorder.keyboard=false", "-q"]  # fmt: skip
        jobs.append(Job(f"shard {s.index} (episodes {plan.before + s.start}-{plan.before + s.start + s.episodes - 1}"
                        f", seeds {s.seed}-{s.seed + s.episodes - 1})", orca_argv("record", *args),
                        sdir / "logs" / f"shard-{s.index:03d}.log"))  # fmt: skip
    echo(
        f"recording {n} episode(s) into {root} in {len(plan.shards)} shard(s) on launcher={settings.launcher}"
        + (f" ({len(plan.shards) - len(jobs)} already complete)" if len(jobs) < len(plan.shards) else "")
    )
    started = time.perf_counter()
    results = run_jobs(jobs, settings, echo=echo)
    failed = [r for r in results if not r.ok]
    if failed:
        kept = sum(saved_episodes(s.root(sdir)) for s in plan.shards)
        raise OrcaError(
            f"{len(failed)} of {len(plan.shards)} shard(s) failed (see above); the {kept} episode(s) they saved are "
            f"kept in {sdir}: run the same command again to record the rest and merge"
        )
    merge_shards(root, plan, echo=echo)
    frames = json.loads((root / "meta" / "info.json").read_text())["total_frames"]
    echo(
        f"dataset {root}: {plan.before + n} episode(s) ({n} new from {len(plan.shards)} shard(s), {frames} frames "
        f"in all) in {time.perf_counter() - started:.0f} s; train it with: orca train dataset.root={root}"
    )
    if rec.get("push_to_hub"):
        _push(repo_id, root, private=bool(rec.get("private")))
        echo(f"pushed {repo_id} to the Hugging Face Hub")
    return root


def merge_shards(root: Path, plan: Plan, *, echo: Callable[[str], None] = print) -> None:
    """Concatenate the dataset at ``root`` (if any) and the plan's shards, in order, into ``root``.

    lerobot writes the merge into a new folder; it replaces ``root`` by two renames, and an interruption between
    them is undone by the next run (:func:`_restore_interrupted_swap`), so the old dataset is never lost.
    """
    import logging

    from lerobot.datasets.aggregate import aggregate_datasets

    sdir = shards_dir(root)
    sources = ([root] if plan.before else []) + [s.root(sdir) for s in plan.shards]
    counts = [saved_episodes(p) for p in sources]
    want = [plan.before] * bool(plan.before) + [s.episodes for s in plan.shards]
    if counts != want:
        raise OrcaError(f"the shards in {sdir} hold {counts} episodes, not the planned {want}: run the command again")
    merged = root.with_name(root.name + ".merging")
    shutil.rmtree(merged, ignore_errors=True)
    logging.getLogger("lerobot").setLevel(logging.WARNING)
    aggregate_datasets(
        repo_ids=[plan.repo_id] * len(sources), aggr_repo_id=plan.repo_id, roots=sources, aggr_root=merged
    )
    _move_raw(sdir, root)
    old = root.with_name(root.name + ".old")
    if root.exists():
        root.rename(old)
    merged.rename(root)
    shutil.rmtree(old, ignore_errors=True)
    done = sdir.with_name(sdir.name + ".done")  # one rename retires the plan; a later run starts afresh
    sdir.rename(done)
    shutil.rmtree(done)
    echo(f"merged {len(plan.shards)} shard(s) into {root} with lerobot's aggregate_datasets")


def _push(repo_id: str, root: Path, *, private: bool) -> None:
    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    if repo_id.startswith("local/"):
        raise ConfigError(f"recorder.push_to_hub needs a Hub repo id (the dataset is safe in {root}): set "
                          "recorder.repo_id=<your-hf-user>/<name>")  # fmt: skip
    try:
        LeRobotDataset(repo_id, root=root, video_backend="pyav").push_to_hub(private=private)
    except Exception as e:  # noqa: BLE001 - network/auth problems become one line; the local copy is intact
        raise OrcaError(f"pushing {repo_id} to the Hub failed ({type(e).__name__}: {e}); the dataset is safe in "
                        f"{root}: log in with `hf auth login` and push again") from None  # fmt: skip


def _restore_interrupted_swap(root: Path) -> None:
    """A merge killed between its two renames left ``<root>.old`` and no ``<root>``: put the old one back."""
    old = root.with_name(root.name + ".old")
    if old.exists():
        if root.exists():
            shutil.rmtree(old)
        else:
            old.rename(root)
    shutil.rmtree(root.with_name(root.name + ".merging"), ignore_errors=True)
    shutil.rmtree(root.with_name(root.name + ".shards.done"), ignore_errors=True)


def _move_raw(sdir: Path, root: Path) -> None:
    """The shards' raw MCAPs go beside the merged dataset, as a serial session's do."""
    raws = sorted(sdir.glob("shard-*.raw/*.mcap"))
    if not raws:
        return
    dest = root.with_name(root.name + ".raw")
    dest.mkdir(parents=True, exist_ok=True)
    for p in raws:
        p.replace(dest / f"{p.parent.name.removesuffix('.raw')}-{p.name}")
