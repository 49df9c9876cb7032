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
        serve: bool = typer.Option(False, "--serve", help="serve over gRPC on this machine for `rerun --connect`"),
        side: str = typer.Option("right", "--side", help="which hand model to pose (right, left)"),
    ) -> None:
        """Show a dataset's episodes in Rerun: the hand posed from observation.state (solid) and action (ghost)."""
        import sys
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
        elif serve:
            where = rec.serve_grpc()
        else:
            rec.spawn(connect=True)
            where = "a Rerun viewer"
        announce("view", f"{dataset} ({ds.num_episodes} episodes, {ds.num_frames} frames) -> {where}")
        summary = log_dataset(ds, rec, episode or None, side=side, destination=where)
        rec.flush()
        if save is not None:
            rec.disconnect()
            announce_file("view", save, summary.frames, extra=f"episodes {summary.episodes}", unit="frames")
        elif serve:
            print(f"serving {summary.frames} frames at {where}: `rerun --connect {where}` (Ctrl-C stops)",
                  file=sys.stderr)  # fmt: skip
            try:
                while True:
                    time.sleep(1)
            except KeyboardInterrupt:
                pass
