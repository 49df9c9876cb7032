"""The ``orca`` command line.  Commands stay thin: compose a config, build the graph, run it.

Further commands are plugins: every module in :mod:`orca.commands` defines ``register(app)``.  Only typer is
imported here; everything heavy is imported inside the command that needs it, so ``orca --help`` is fast.
"""

from __future__ import annotations

import importlib
import os
import pkgutil
import sys

# Plain help text: typer's rich formatter costs ~0.3 s of imports on every `orca --help`.
os.environ.setdefault("TYPER_USE_RICH", "0")

import typer

app = typer.Typer(
    name="orca",
    help="The Orcahand robot-learning stack: run pipelines, simulate, teleoperate, record, train.",
    no_args_is_help=False,
    add_completion=False,
    pretty_exceptions_enable=False,
    context_settings={"help_option_names": ["-h", "--help"]},
)

_OVERRIDES_HELP = "Hydra overrides, e.g. source=synthetic sink=sim pipeline.duration_s=10"


@app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
def run(
    ctx: typer.Context,
    multirun: bool = typer.Option(False, "-m", "--multirun", help="sweep: one run per combination (Hydra multirun)"),
    quiet: bool = typer.Option(False, "-q", "--quiet", help="no live status line"),
) -> None:
    """Run a pipeline (default: the embedded demo), e.g. `orca run source=quest sink=sim`."""
    from orca.runner import run_from_overrides, run_multirun

    overrides = list(ctx.args)
    if multirun:
        run_multirun(overrides)
    else:
        run_from_overrides(overrides, status=not quiet)


@app.command(name="config", context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
def show_config(ctx: typer.Context) -> None:
    """Print the composed config for the given overrides (what `orca run` would use)."""
    from omegaconf import OmegaConf

    from orca.config import compose

    typer.echo(OmegaConf.to_yaml(compose(list(ctx.args)), resolve=True), nl=False)


@app.command(name="list")
def list_components(kind: str = typer.Argument(None, help="source, retargeter, sink, env or recorder")) -> None:
    """List the registered components with their config fields."""
    from orca.catalog import print_catalog

    print_catalog(kind)


def _load_plugins() -> None:
    import orca.commands as pkg

    for info in pkgutil.iter_modules(pkg.__path__, pkg.__name__ + "."):
        if info.name.rsplit(".", 1)[-1].startswith("_"):
            continue
        module = importlib.import_module(info.name)
        register = getattr(module, "register", None)
        if callable(register):
            register(app)


def main(argv: list[str] | None = None) -> int:
    """Entry point: runs the app and turns user errors into one line and exit code 2."""
    from typer import Abort, Exit
    from typer._click.exceptions import ClickException  # typer vendors click

    from orca.errors import OrcaError

    args = list(argv if argv is not None else sys.argv[1:])
    while args and args[0] in ("-v", "--verbose"):  # `orca -v CMD ...`: the libraries' own output too
        from orca.verbosity import set_verbose

        set_verbose()
        args.pop(0)
    _load_plugins()
    try:
        # without standalone mode click returns a command's typer.Exit(code) instead of raising it
        rc = app(args=args, standalone_mode=False)
    except OrcaError as e:
        typer.echo(f"orca: error: {e}", err=True)
        return 2
    except Abort:
        typer.echo("orca: aborted", err=True)
        return 130
    except Exit as e:
        return int(e.exit_code or 0)
    except ClickException as e:
        typer.echo(f"orca: error: {e.format_message()}", err=True)
        return 2
    return rc if isinstance(rc, int) else 0


if __name__ == "__main__":
    sys.exit(main())
