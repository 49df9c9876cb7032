"""``orca doctor``: find the hand (port, family, baud), read every motor, and say what is wrong and how to fix it."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def doctor(
        ctx: typer.Context,
        port: str = typer.Option("auto", help="serial port of the motor bus (auto = detect the USB adapter)"),
        baudrate: int = typer.Option(None, help="expected baud rate (default: the hand model's)"),
        calibration: str = typer.Option(None, help="calibration file to check (default ~/.orca/calibration/...)"),
        fix_return_delay: bool = typer.Option(False, help="set Return_Delay_Time to 0 on motors with torque off"),
        sensor_port: str = typer.Option(
            "auto", help="sensing board port of a touch/joint/full hand (auto = ask every other port; none = skip)"
        ),
    ) -> None:
        """Diagnose the hand, e.g. `orca doctor hand=feetech`; exit code 1 when something is wrong."""
        from orca.commands._hardware import echo, hand_model
        from orca.hardware.doctor import diagnose, render

        model = hand_model(list(ctx.args))
        rep = diagnose(model, port=port, baudrate=baudrate, calibration_path=calibration,
                       fix_return_delay=fix_return_delay)  # fmt: skip
        if sensor_port != "none":
            from orca.hardware.detect import list_ports
            from orca.hardware.sensing.doctor import check_sensing

            candidates = ([p.device for p in list_ports() if p.device != rep.port and p.vid is not None]
                          if sensor_port == "auto" else [sensor_port])  # fmt: skip
            for level, message in check_sensing(candidates)[1]:
                rep.add(level, message)
        echo(render(rep))
        if rep.errors:
            raise typer.Exit(1)
