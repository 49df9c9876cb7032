"""``orca eval``: roll a trained policy out N times in simulation; success rate with a confidence interval."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(name="eval", context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def eval_(ctx: typer.Context) -> None:
        """Evaluate a policy, e.g. `orca eval task=cube policy.path=outputs/train/<run>`.

        policy.path (required), policy.device, policy.dataset_root; eval.episodes (10), eval.episode_s (10),
        eval.seed, eval.video (true), eval.output_dir; any other key=value composes the pipeline (sink=sim, ...).
        workers=K splits the episodes across K parallel shards (launcher=local|submitit_local|submitit_slurm|ray)
        and joins their results into one report.
        """
        from orca.learn.workers import WorkerSettings

        workers, overrides = WorkerSettings.split(list(ctx.args))
        if workers.workers > 1 or workers.launcher != "local":
            from orca.learn.sharded_eval import eval_sharded

            _report, out = eval_sharded(overrides, workers, echo=lambda m: typer.echo(m, err=True))
        else:
            from orca.learn.evaluate import run_eval

            _report, out = run_eval(overrides, echo=lambda m: typer.echo(m, err=True))
        typer.echo(str(out / "report.json"))
