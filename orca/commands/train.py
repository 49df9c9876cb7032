"""``orca train``: LeRobot's training on a recorded dataset (policy=act by default, offline)."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def train(
        ctx: typer.Context,
        dry_run: bool = typer.Option(False, "--dry-run", help="print the lerobot-train command and stop"),
    ) -> None:
        """Train a policy with lerobot-train, e.g. `orca train dataset.root=outputs/datasets/orca-cube policy=act`.

        Overrides compose conf/train.yaml: policy=<act|act_cpu|diffusion|pi0|smolvla>, policy.<field>=<value>,
        steps, batch_size, device, output_dir, resume=true, lerobot_args=[...].
        """
        from orca.config import compose
        from orca.learn.train import TrainSettings, command_line
        from orca.learn.train import train as run_training

        overrides = list(ctx.args)
        _check_keys(overrides)
        settings = TrainSettings.from_config(compose(overrides, config_name="train"))
        if dry_run:
            settings.check()
            typer.echo(command_line(settings))
            return
        result = run_training(settings, echo=lambda m: typer.echo(m, err=True))
        typer.echo(str(result.checkpoint))


def _check_keys(overrides: list[str]) -> None:
    """Unknown top-level training keys get a message listing conf/train.yaml's keys (Hydra's names none)."""
    import difflib

    from omegaconf import OmegaConf

    from orca.errors import ConfigError
    from orca.paths import conf_dir

    known = [str(k) for k in OmegaConf.load(conf_dir() / "train.yaml") if k != "defaults"] + ["policy"]
    for ov in overrides:
        key = ov.lstrip("+~").partition("=")[0].split(".")[0]
        if key and key not in known:
            close = difflib.get_close_matches(key, known, n=1)
            hint = f" (did you mean '{close[0]}'?)" if close else ""
            raise ConfigError(f"{key}: unknown training setting{hint}; valid: {', '.join(sorted(known))}")
