"""``orca quest``: set up the USB link to a Quest (adb reverse), print the URL, and run ``source=quest``."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import typer


def quest_config(overrides: Sequence[str]) -> Any:
    """The validated ``source=quest`` config that ``overrides`` (``source.host=…`` and the rest) describe."""
    from orca.config import compose, to_dict, validate_component_config
    from orca.sources.quest import QuestSource

    cfg = compose(["source=quest", *overrides])
    params = to_dict(cfg.source)
    params.pop("type", None)
    return validate_component_config("source", QuestSource, params)


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def quest(
        ctx: typer.Context,
        port: int = typer.Option(8765, "--port", min=0, max=65535, help="port of the page and its WebSocket"),
        adb: bool = typer.Option(True, "--adb/--no-adb", help="run `adb reverse` so the headset reaches localhost"),
        check: bool = typer.Option(False, "--check", help="only serve the page and show what arrives (no pipeline)"),
        duration: float = typer.Option(None, "--duration", help="stop after this many seconds"),
        quiet: bool = typer.Option(False, "-q", "--quiet", help="no live status line (as `orca run -q`)"),
    ) -> None:
        """Teleoperate from a Quest 3: `orca quest retargeter=keyvector sink=sim` (other args: `orca run` overrides)."""
        import sys

        from orca.api.quest import adb_reverse, check_link
        from orca.errors import ConfigError

        overrides = list(ctx.args)
        given = [o.split("=", 1)[1] for o in overrides if o.split("=", 1)[0] == "source.port"]
        if given:
            try:
                port = int(given[-1])
            except ValueError:
                raise ConfigError(f"source.port={given[-1]}: not a port number; use --port 8765") from None
            if not 0 <= port <= 65535:
                raise ConfigError(f"source.port={port}: out of range; use --port with 1-65535")
        else:
            overrides.append(f"source.port={port}")
        print(adb_reverse(port) if adb else "adb reverse skipped (--no-adb)", file=sys.stderr)
        # the source prints the page's URL (its scheme, the port it got and the session token) once it listens
        if check:
            check_link(config=quest_config(overrides), duration_s=duration)
            return
        from orca.runner import run_from_overrides

        if duration is not None:
            overrides.append(f"pipeline.duration_s={duration}")
        run_from_overrides(["source=quest", *overrides], status=not quiet)
