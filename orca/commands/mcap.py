"""``orca mcap recover FILE``: make a killed recording a complete MCAP file that any reader opens."""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    mcap_app = typer.Typer(help="MCAP recordings: recover a killed one.", no_args_is_help=True)
    app.add_typer(mcap_app, name="mcap")

    @mcap_app.command()
    def recover(
        path: Path = typer.Argument(..., help="the .mcap file a killed run left"),
        output: Path = typer.Option(None, "-o", "--output", help="where to write (default <name>.recovered.mcap)"),
    ) -> None:
        """Rewrite a recording that was killed (no footer, a record cut short) as a complete file."""
        import sys

        from orca.record.mcap import recover as do_recover

        r = do_recover(path, output)
        if r.complete:
            print(f"{path} is already complete ({r.messages} messages on {r.topics} channels): nothing to do",
                  file=sys.stderr)  # fmt: skip
            return
        lost = (f"lost at most {r.lost_at_most_s:g} s before the kill (the chunk in progress; recorder.flush_s)"
                if r.lost_at_most_s is not None else "the loss is unknown (recorded before recorder.flush_s existed: "
                "up to one recorder.chunk_size of data)")  # fmt: skip
        print(f"recovered {r.messages} messages on {r.topics} channels ({r.span_s:.2f} s) into {r.output}; {lost}",
              file=sys.stderr)  # fmt: skip
