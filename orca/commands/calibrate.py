"""``orca calibrate``: drive every joint into its hard stops and save the limits (resumes an interrupted run)."""

from __future__ import annotations

import typer


def register(app: typer.Typer) -> None:
    @app.command(context_settings={"allow_extra_args": True, "ignore_unknown_options": True})
    def calibrate(
        ctx: typer.Context,
        port: str = typer.Option("auto", help="serial port of the motor bus (auto = detect the USB adapter)"),
        baudrate: int = typer.Option(None, help="bus baud rate (default: the hand model's)"),
        calibration: str = typer.Option(None, help="calibration file (default ~/.orca/calibration/...)"),
        force: bool = typer.Option(False, "--force", help="start over instead of resuming the last run"),
        joints: str = typer.Option(None, help="only these joints, comma separated (e.g. index_mcp,index_pip)"),
    ) -> None:
        """Calibrate the hand, e.g. `orca calibrate hand=feetech` (Ctrl-C keeps every finished step)."""
        from rich.progress import BarColumn, Progress, TextColumn, TimeElapsedColumn

        from orca.commands._hardware import echo, make_hand, stopping_safely
        from orca.core.joints import JOINT_NAMES, unknown_joint_message, unknown_joints
        from orca.errors import OrcaError

        wanted = [j.strip() for j in joints.split(",") if j.strip()] if joints else None
        if wanted is not None and (not wanted or unknown_joints(wanted)):  # before touching the hand
            raise OrcaError(f"--joints {joints!r}: {unknown_joint_message(unknown_joints(wanted) or [joints])}")
        hand = make_hand(list(ctx.args), port, baudrate, calibration)
        with stopping_safely(lambda: what_was_kept(hand.calibration_path, hand.model)):
            try:
                _ok, msg = hand.connect()
                echo(f"{msg} on {hand.port} ({hand.model.name}, {hand.model.family} at {hand.baudrate} baud)")
                with Progress(TextColumn("{task.description}"), BarColumn(), TextColumn("{task.completed}/{task.total}"),
                              TimeElapsedColumn()) as bar:  # fmt: skip
                    task = bar.add_task("calibrating", total=None)

                    def progress(e) -> None:
                        if e.kind == "started":
                            bar.update(task, total=e.total)
                        if e.kind in ("step_started", "step_skipped"):
                            bar.update(task, description=f"step {e.step}/{e.total}: {e.message}"[:70])
                        if e.kind in ("step_done", "step_skipped"):
                            bar.update(task, completed=e.step)
                        elif e.kind == "retry":
                            bar.console.print(f"[yellow]{e.message}")

                    data = hand.calibrate(force=force, joints=wanted, progress=progress)
            finally:
                hand.disconnect()
        echo(f"saved {hand.calibration_path}")
        echo(f"{'joint':<12} {'motor':>5} {'lower (rad)':>12} {'upper (rad)':>12} {'travel (deg)':>13}")
        import math

        for j, mid in zip(JOINT_NAMES, hand.motor_ids, strict=True):
            lim = data.motors.get(mid)
            if lim is None or not lim.complete:
                echo(f"{j:<12} {mid:>5} {'-':>12} {'-':>12} {'-':>13}")
                continue
            echo(f"{j:<12} {mid:>5} {lim.lower:>12.4f} {lim.upper:>12.4f} {math.degrees(lim.upper - lim.lower):>13.1f}")


def what_was_kept(path, model) -> str:
    """One line for an interrupted run: the calibration file as it is now, and where this run's steps wait."""
    from pathlib import Path

    from orca.hardware.calibration_store import CalibrationData, CalibrationFileError, progress_path

    path = Path(path)
    parts = []
    try:
        data = CalibrationData.load(path)
        if data.is_complete_for(list(model.motor_ids)):
            parts.append(f"kept {path} unchanged (the complete calibration of {data.updated or 'an earlier run'})")
        else:
            parts.append(f"kept {path} with steps {', '.join(map(str, sorted(data.steps_done))) or 'none'} finished")
    except (OSError, CalibrationFileError):
        parts.append(f"there is no usable calibration in {path}")
    partial = progress_path(path)
    if partial.exists():
        parts.append(f"this run's finished steps are in {partial}: `orca calibrate` resumes them, --force starts over")
    else:
        parts.append("`orca calibrate` resumes after the last finished step")
    return "; ".join(parts)
