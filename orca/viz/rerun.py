"""Live view ``viz=rerun``: the Rerun SDK, spawning a viewer, streaming to a running one, or saving a .rrd.

No ``serve`` mode: the SDK's gRPC server binds every interface without authentication (rerun-sdk 0.46 has no
bind address), and orca's servers bind to loopback only.  To watch from another machine, run the viewer there
(``rerun``) and tunnel its port: ``ssh -R 9876:127.0.0.1:9876 robot``, then ``viz.mode=connect``.

The same picture as the Foxglove view (:mod:`orca.viz.rerun_log`): the hand posed from the measured state and
the commanded target (ghost), landmarks beside it, cameras, joints and per-node latency on the ``time``
timeline (pipeline seconds).  Work happens on a worker thread that keeps only the newest value of each stream and
logs at most ``max_hz`` batches per second; Rerun's own sink threads do the network and file I/O.
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

from pydantic import Field

from orca.errors import OrcaError
from orca.pipeline.component import ComponentConfig, Recorder, RunContext
from orca.pipeline.registry import register
from orca.record.announce import announce, announce_file


class RerunViewConfig(ComponentConfig):
    mode: str = Field("spawn", pattern="^(spawn|connect|save)$",
                      description="spawn a viewer, connect to a running viewer (url), or save a .rrd")  # fmt: skip
    path: str | None = Field(None, description="save: the .rrd; default <pipeline.output_dir>/orca-<time>.rrd")
    url: str = Field("rerun+http://127.0.0.1:9876/proxy", description="connect: the viewer's gRPC address")
    memory_limit: str = Field("75%", description="spawn: the viewer's memory limit")
    jpeg_quality: int = Field(80, ge=1, le=100)
    max_hz: float = Field(30.0, gt=0)
    ghost: bool = Field(True, description="draw the commanded target as a translucent second hand")


@register("recorder", "rerun")
class RerunView(Recorder):
    """Logs the hand, landmarks, cameras and joints to Rerun."""

    Config = RerunViewConfig
    config: RerunViewConfig

    def __init__(self, config: RerunViewConfig, context: RunContext) -> None:
        super().__init__(config, context)
        stamp = time.strftime("%Y%m%d-%H%M%S")
        self.path = Path(config.path) if config.path else context.output_dir / f"orca-{stamp}.rrd"
        self.url = ""
        self.rec: Any = None
        self._worker: Any = None
        self.logged = 0

    def start(self) -> None:
        import rerun as rr

        from orca.viz.rerun_log import RerunHand
        from orca.viz.scene import load_scene
        from orca.viz.worker import TapWorker

        self.rec = rr.RecordingStream("orca", recording_id=f"orca-{time.time_ns()}")
        mode = self.config.mode
        try:
            if mode == "save":
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self.rec.save(str(self.path))
                where = f"writing {self.path} (open with: rerun {self.path})"
            elif mode == "connect":
                self.url = self.config.url
                self.rec.connect_grpc(self.url)
                where = f"Rerun live view streaming to the viewer at {self.url}"
            else:
                self.rec.spawn(connect=True, memory_limit=self.config.memory_limit)
                where = "Rerun viewer spawned"
        except Exception as e:  # noqa: BLE001 - the SDK raises several types
            raise OrcaError(f"viz.mode={mode}: Rerun could not start ({e}): try viz.mode=save") from None
        hand = self.ctx.hand
        self._hand = RerunHand(self.rec, load_scene(hand.side), jpeg_quality=self.config.jpeg_quality,
                               ghost=self.config.ghost, neutral=hand.neutral)  # fmt: skip
        self._hand.log_static()
        self._worker = TapWorker(self._log, conflate=True, max_hz=self.config.max_hz, name="orca-rerun")
        announce(self.node_name, where)

    def record(self, stream: str, value: Any, t: float) -> None:
        self._worker.put(stream, value, t)

    def on_report(self, report: Any) -> None:
        self._worker.put("\0latency", report, float("nan"))

    def _log(self, stream: str, value: Any, t: float) -> None:
        if stream == "\0latency":
            self._hand.latency(value)
            return
        self.rec.set_time("time", duration=t)
        self._hand.value(stream, value)
        self.logged += 1

    def stop(self) -> None:
        if self._worker is not None:
            self._worker.close(timeout=5.0)
        if self.rec is not None:
            try:
                self.rec.flush()
            except RuntimeError as e:  # the viewer went away: the run itself is fine
                announce(self.node_name, f"Rerun viewer connection lost ({e})")
            if self.config.mode == "save":
                self.rec.disconnect()
                announce_file(self.node_name, self.path, self.logged, unit="values")
            else:
                announce(self.node_name, f"Rerun live view done ({self.logged} values logged)")
                self.rec.disconnect()

    def stats(self) -> dict[str, float]:
        w = self._worker
        return {
            "logged": float(self.logged),
            "conflated": float(w.dropped if w else 0),
            "worker_cpu_s": float(w.cpu_s if w else 0),
        }
