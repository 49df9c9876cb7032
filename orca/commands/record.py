"""``orca record``: episodes into a LeRobot dataset (task=cube; source=expert by default in simulation)."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def record(
        ctx: typer.Context,
        episodes: int = typer.Option(None, "-n", "--episodes", help="episodes to record (recorder.num_episodes)"),
        episode_s: float = typer.Option(None, "--episode-s", help="longest episode, s (recorder.episode_time_s)"),
        repo_id: str = typer.Option(None, "--repo-id", help="dataset id <user>/<name> (recorder.repo_id)"),
        root: str = typer.Option(None, "--root", help="dataset folder (recorder.root)"),
        push_to_hub: bool = typer.Option(False, "--push-to-hub", help="upload to the Hugging Face Hub at the end"),
        quiet: bool = typer.Option(False, "-q", "--quiet", help="no progress line or summary table"),
    ) -> None:
        """Record demonstrations, e.g. `orca record task=cube` (headless expert) or `orca record task=cube
        source=quest retargeter=keyvector`.  Keys: space start, →/s save, ←/r discard & redo, esc/q stop.
        Killing it never loses a saved episode; running it again appends.  workers=K records K shards of the
        episodes in parallel (launcher=local|submitit_local|submitit_slurm|ray) and merges them into one dataset."""
        from orca.learn.workers import WorkerSettings

        workers, overrides = WorkerSettings.split(list(ctx.args))
        for key, value in (("num_episodes", episodes), ("episode_time_s", episode_s), ("repo_id", repo_id),
                           ("root", root)):  # fmt: skip
            if value is not None:
                overrides.append(f"recorder.{key}={value}")
        if push_to_hub:
            overrides.append("recorder.push_to_hub=true")
        if workers.workers > 1 or workers.launcher != "local":
            from orca.learn.sharded_record import record_sharded

            typer.echo(str(record_sharded(overrides, workers, echo=lambda m: typer.echo(m, err=True))))
            return
        from orca.learn.recording import record as run_record

        result = run_record(overrides, status=not quiet)
        typer.echo(str(result.root))
