"""``orca emulate``: a hand's motor bus on a pseudo-terminal, for trying everything without hardware."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def emulate(
        ctx: typer.Context,
        baudrate: int = typer.Option(None, help="the motors' baud rate (default: the hand model's)"),
        seed: int = typer.Option(0, help="where the emulated hard stops lie (random, reproducible)"),
        return_delay_us: float = typer.Option(0.0, help="the motors' Return_Delay_Time (µs)"),
        time_scale: float = typer.Option(1.0, help="physics speed-up (motion and heat), 1 = real time"),
        precise: bool = typer.Option(False, help="spin for exact wire timing (uses a core; for benchmarks)"),
        duration_s: float = typer.Option(0.0, help="stop after this long (0 = until Ctrl-C)"),
        stats: bool = typer.Option(False, help="print the wire statistics as one JSON line on stderr at exit"),
        drop: float = typer.Option(0.0, min=0.0, max=1.0, help="fault: swallow this fraction of replies"),
        corrupt: float = typer.Option(0.0, min=0.0, max=1.0, help="fault: flip one bit in this fraction of replies"),
        overheat: list[str] = typer.Option([], help="fault: ID@CELSIUS, a motor that starts that hot (repeatable)"),
        overload: list[int] = typer.Option([], help="fault: ID of a motor that starts with its overload error latched"),
        unplug_after: float = typer.Option(0.0, min=0.0, help="fault: the adapter disappears after this many s"),
    ) -> None:
        """Emulate the hand's motors, e.g. `orca emulate hand=feetech`; prints the port to connect to.

        `variant=touch|joint|full` adds the sensing board (fingertip sensors, joint encoders, both) on a second
        port, printed on the second line.

        Faults for trying the safety code from the shell: `--drop 0.05 --corrupt 0.02 --overheat 9@75
        --overload 7 --unplug-after 30`."""
        import sys
        import time

        from orca.commands._hardware import hand_model
        from orca.errors import OrcaError
        from orca.hardware.emulator import Emulator

        hot: dict[int, float] = {}
        for spec in overheat:
            motor, _, celsius = spec.partition("@")
            try:
                hot[int(motor)] = float(celsius)
            except ValueError:
                raise OrcaError(f"--overheat {spec!r}: write ID@CELSIUS, e.g. --overheat 9@75") from None
        args = list(ctx.args)
        variants = [a.partition("=")[2] for a in args if a.startswith("variant=")]
        args = [a for a in args if not a.startswith("variant=")]
        variant = variants[-1] if variants else "none"
        if variant not in ("none", "touch", "joint", "full"):
            raise OrcaError(f"variant={variant!r}: use variant=touch, variant=joint or variant=full (or leave it out)")
        model = hand_model(args)
        for i in [*hot, *overload]:
            if i not in model.motor_ids:
                raise OrcaError(f"motor {i} is not on this hand (ids {min(model.motor_ids)}..{max(model.motor_ids)})")
        emu = Emulator.for_hand(
            model, seed=seed, baudrate=baudrate or model.baudrate, return_delay_us=return_delay_us,
            time_scale=time_scale, precise_timing=precise,
        )  # fmt: skip
        emu.drop_rate, emu.corrupt_rate = drop, corrupt
        for i, temp_c in hot.items():
            emu.set_temperature(i, temp_c)
        for i in overload:
            emu.inject_overload(i)
        with emu:
            print(emu.port, flush=True)
            board = None
            if variant != "none":
                from orca.hardware.emulator.sensing import attach_sensing

                board = attach_sensing(emu, model, variant, seed=seed)
                print(board.port, flush=True)
                print(
                    f"emulating the {variant} sensing board at {board.baudrate} baud on {board.port} (provisioned "
                    f"CFG={board.info().config})", file=sys.stderr, flush=True,
                )  # fmt: skip
            print(
                f"emulating {len(emu.motors)} {model.family} motors ({model.name}) at {baudrate or model.baudrate} "
                f"baud on {emu.port}; try `orca doctor --port {emu.port} hand={model.family}`; Ctrl-C stops",
                file=sys.stderr, flush=True,
            )  # fmt: skip
            t0 = time.monotonic()
            end = t0 + duration_s if duration_s > 0 else float("inf")
            unplug_at = t0 + unplug_after if unplug_after > 0 else float("inf")
            try:
                while time.monotonic() < end:
                    time.sleep(0.02)
                    if time.monotonic() >= unplug_at:
                        emu.unplug()
                        unplug_at = float("inf")
                        print("the adapter was unplugged (--unplug-after)", file=sys.stderr, flush=True)
                        if duration_s <= 0:
                            end = time.monotonic() + 1.0
            except KeyboardInterrupt:
                pass
            if board is not None:
                board.stop()
            if stats:
                import json

                print(json.dumps(emu.stats.as_dict()), file=sys.stderr, flush=True)
