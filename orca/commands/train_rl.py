"""``orca train-rl``: PPO (brax) on the batched MJX twin of a sim task (the ``rl`` extra)."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(name="train-rl", context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def train_rl(ctx: typer.Context) -> None:
        """Train an RL policy on batched MJX envs, e.g. `orca train-rl task=cube num_envs=4096`.

        Overrides compose conf/train_rl.yaml: task=cube, task.<key>=<value> (reward, reset randomisation),
        num_timesteps, num_envs, num_evals, output_dir, resume=true, ...  Evaluate the result on the CPU env with
        `orca eval task=cube policy.path=<run folder>`.
        """
        from orca.config import compose
        from orca.rl.train import RLSettings
        from orca.rl.train import train_rl as run

        settings = RLSettings.from_config(compose(list(ctx.args), config_name="train_rl"))
        result = run(settings, echo=lambda m: typer.echo(m, err=True))
        typer.echo(str(result.out))
