"""``orca plot FILE.mcap``: the picture of a recording's fingertip forces (see :mod:`orca.viz.tactile`)."""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    @app.command()
    def plot(
        path: Path = typer.Argument(..., help="an MCAP recording with fingertip forces (sink.tactile)"),
        output: Path = typer.Option(None, "-o", "--output", help="PNG to write (default <name>.tactile.png)"),
        topic: str = typer.Option(None, help="the orca.Tactile channel (default: the first one)"),
    ) -> None:
        """Draw each fingertip's normal force over time from a recording (lines and a heat strip)."""
        from orca.errors import OrcaError
        from orca.viz.tactile import read_tactile, tactile_figure

        if not path.is_file():
            raise OrcaError(f"{path}: no such recording")
        times, readings, name = read_tactile(path, topic)
        out = tactile_figure(times, readings, output or path.with_suffix(".tactile.png"), title=f"{path.name}: {name}")
        typer.echo(str(out))
