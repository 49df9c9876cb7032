"""``orca view DATASET``: a LeRobot dataset's episodes in Rerun (3D hand from state and action, cameras)."""

from __future__ import annotations

from pathlib import Path

import typer


def register(app: typer.Typer) -> None:
    @app.command()
    def view(
        dataset: Path = typer.Argument(..., help="the dataset root (holds meta/info.json)"),
        episode: list[int] = typer.Option(None, "--episode", "-e", help="episode index (repeatable); default all"),
        save: Path = typer.Option(None, "--save", help="write a .rrd instead of opening a viewer"),
        connect: str = typer.Option(
            None, "--connect", help="stream to a running viewer, e.g. rerun+http://127.0.0.1:9876/proxy"
        ),
        side: str = typer.Option("right", "--side", help="which hand model to pose (right, left)"),
    ) -> None:
        """Show a dataset's episodes in Rerun: the hand posed from observation.state (solid) and action (ghost)."""
        import time

        import rerun as rr

        from orca.record.announce import announce, announce_file
        from orca.viz.dataset import log_dataset, open_dataset

        ds = open_dataset(dataset)
        rec = rr.RecordingStream("orca-dataset", recording_id=f"{dataset.name}-{time.time_ns()}")
        if save is not None:
            save.parent.mkdir(parents=True, exist_ok=True)
            rec.save(str(save))
            where = str(save)
        elif connect:
            rec.connect_grpc(connect)
            where = connect
        else:
            rec.spawn(connect=True)
            where = "a Rerun viewer"
        announce("view", f"{dataset} ({ds.num_episodes} episodes, {ds.num_frames} frames) -> {where}")
        summary = log_dataset(ds, rec, episode or None, side=side, destination=where)
        rec.flush()
        if save is not None:
            rec.disconnect()
            announce_file("view", save, summary.frames, extra=f"episodes {summary.episodes}", unit="frames")
        else:
            rec.disconnect()
