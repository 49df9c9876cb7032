"""``orca stress``: the durability test (full-ROM cycles, temperatures at 2 Hz, abort at 70 °C, CSV + plot)."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def stress(
        ctx: typer.Context,
        port: str = typer.Option("auto", help="serial port of the motor bus (auto = detect the USB adapter)"),
        baudrate: int = typer.Option(None, help="bus baud rate (default: the hand model's)"),
        calibration: str = typer.Option(None, help="calibration file (default ~/.orca/calibration/...)"),
        cycles: int = typer.Option(10, min=1, help="open/close cycles"),
        move_s: float = typer.Option(1.0, min=0.05, help="seconds per open->closed move"),
        dwell_s: float = typer.Option(1.0, min=0.0, help="seconds at each end"),
        abort_c: float = typer.Option(70.0, help="abort (torque off) when any motor reaches this temperature"),
        out: str = typer.Option("outputs/stress", help="folder for stress.csv and stress_temperature.png"),
    ) -> None:
        """Cycle all 17 joints between open and closed and log the motor temperatures."""
        from pathlib import Path

        from orca.commands._hardware import echo, make_hand, stopping_safely
        from orca.hardware.stress import stress_test

        hand = make_hand(list(ctx.args), port, baudrate, calibration)
        folder = Path(out)

        def progress(c: int, n: int, tmax: float) -> None:
            echo(f"cycle {c}/{n}: hottest motor {tmax:.0f} °C")

        with stopping_safely():
            try:
                hand.connect()
                hand._require_map()
                report = stress_test(
                    hand, cycles=cycles, move_s=move_s, dwell_s=dwell_s, abort_c=abort_c, progress=progress,
                    csv_path=folder / "stress.csv", plot_path=folder / "stress_temperature.png",
                )  # fmt: skip
            finally:
                hand.disconnect()
        state = f"ABORTED: {report.reason}" if report.aborted else "completed"
        echo(f"{report.cycles_done}/{report.cycles_planned} cycles {state}; hottest {report.hottest_joint} at "
             f"{report.max_temperature_c:.0f} °C over {report.duration_s:.0f} s")  # fmt: skip
        echo(f"wrote {report.csv_path} and {report.plot_path}")
        if report.aborted:
            raise typer.Exit(128 + report.signal if report.signal else 1)
