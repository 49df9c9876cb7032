"""``orca tension``: the tendon-tensioning routine with operator prompts."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def tension(
        ctx: typer.Context,
        port: str = typer.Option("auto", help="serial port of the motor bus (auto = detect the USB adapter)"),
        baudrate: int = typer.Option(None, help="bus baud rate (default: the hand model's)"),
        hold: bool = typer.Option(True, "--hold/--no-hold", help="hold the tendons while you ratchet the spools"),
        yes: bool = typer.Option(False, "--yes", "-y", help="do not wait for Enter (scripts and tests)"),
        stall_window_s: float = typer.Option(1.0, help="a tendon is wound when it moves < 0.01 rad for this long"),
        wind_period_s: float = typer.Option(0.1, help="seconds between 0.1 rad winding steps"),
    ) -> None:
        """Wind every finger tendon to both stops, relax, then hold while you tighten the ratchets."""
        from orca.commands._hardware import echo, make_hand, stopping_safely

        hand = make_hand(list(ctx.args), port, baudrate, None)

        def prompt(text: str) -> None:
            echo(text)
            if not yes:
                input()

        def progress(e) -> None:
            echo(f"[{e.phase}] {e.message}")

        with stopping_safely():
            try:
                _ok, msg = hand.connect()
                echo(f"{msg} on {hand.port}")
                echo("The fingers will wind in and out under a low current limit: keep the hand free of objects.")
                report = hand.tension(prompt=prompt, progress=progress, hold=hold, stall_window_s=stall_window_s,
                                      wind_period_s=wind_period_s)  # fmt: skip
            finally:
                hand.disconnect()
        echo(f"{'joint':<12} {'travel (rad)':>12} {'baseline':>9} {'verdict':>12}")
        for j in report.joints:
            echo(f"{j.joint:<12} {j.travel_rad:>12.3f} {j.baseline_rad:>9.3f} {j.verdict:>12}")
        echo(report.summary())
        if report.problems():
            echo("Slack tendons: tighten their ratchet and run `orca tension` again; then recalibrate "
                 "(`orca calibrate --force`).")  # fmt: skip
