"""Live view ``viz=foxglove``: the Foxglove SDK's WebSocket server, fed with the same topics as the MCAP file.

Connect Foxglove to ``ws://127.0.0.1:8765`` and import ``docs/foxglove_layout.json``: the 3D hand (state solid,
target as a ghost), the human landmarks beside it, the cameras, joint plots and per-node latency.  The tap only
hands values to a worker thread that keeps the newest of each stream and sends at most ``max_hz`` batches per
second, so the loop never waits on encoding or on a slow client.  The server binds to loopback only: the
Foxglove WebSocket protocol has no authentication, so remote viewing goes through an SSH tunnel.
"""

from __future__ import annotations

import json
import time
from typing import Any

from pydantic import Field

from orca.errors import ConfigError, OrcaError
from orca.pipeline.component import ComponentConfig, Recorder, RunContext
from orca.pipeline.registry import register
from orca.record.announce import announce

LOOPBACK = ("127.0.0.1", "localhost", "::1")


class FoxgloveViewConfig(ComponentConfig):
    host: str = Field("127.0.0.1", description="bind address: loopback only (127.0.0.1, localhost, ::1)")
    port: int = Field(8765, ge=0, le=65535, description="0 = any free port")
    image_format: str = Field("jpeg", pattern="^(jpeg|png)$")
    jpeg_quality: int = Field(80, ge=1, le=100)
    max_hz: float = Field(30.0, gt=0, description="batches sent per second at most")
    ghost: bool = Field(True, description="draw the commanded target as a translucent second hand")


@register("recorder", "foxglove")
class FoxgloveView(Recorder):
    """Streams the hand, landmarks, cameras and joints to Foxglove over a loopback WebSocket."""

    Config = FoxgloveViewConfig
    config: FoxgloveViewConfig

    def __init__(self, config: FoxgloveViewConfig, context: RunContext) -> None:
        super().__init__(config, context)
        if config.host not in LOOPBACK:
            raise ConfigError(
                f"viz.host={config.host}: the Foxglove server binds to loopback only (it has no authentication); "
                "use 127.0.0.1 and an SSH tunnel (ssh -L 8765:127.0.0.1:8765 host) to view remotely"
            )
        self.server: Any = None
        self._channels: dict[str, Any] = {}
        self._worker: Any = None
        self._logs: Any = None
        self.sent = 0

    @property
    def port(self) -> int:
        return int(self.server.port) if self.server is not None else 0

    def start(self) -> None:
        import foxglove

        from orca.viz.foxglove_msgs import FoxgloveScene
        from orca.viz.scene import load_scene
        from orca.viz.worker import LogTap, TapWorker

        hand = self.ctx.hand
        self._scene = FoxgloveScene(load_scene(hand.side), image_format=self.config.image_format,
                                    jpeg_quality=self.config.jpeg_quality, neutral=hand.neutral,
                                    ghost=self.config.ghost, model_period_s=2.0)  # fmt: skip
        self._scene.warm()
        self._context = foxglove.Context()
        try:
            self.server = foxglove.start_server(name="orca", host=self.config.host, port=self.config.port,
                                                context=self._context)  # fmt: skip
        except Exception as e:  # noqa: BLE001 - the SDK raises its own error types
            raise OrcaError(f"viz: cannot start the Foxglove server on {self.config.host}:{self.config.port} "
                            f"({e}): choose another viz.port (0 = any free port)") from None  # fmt: skip
        self._worker = TapWorker(self._send, conflate=True, max_hz=self.config.max_hz, name="orca-foxglove")
        self._logs = LogTap(self._worker)
        announce(self.node_name, f"Foxglove live view on ws://{self.config.host}:{self.port} "
                                 "(open connection in Foxglove; layout: docs/foxglove_layout.json)")  # fmt: skip

    def record(self, stream: str, value: Any, t: float) -> None:
        self._worker.put(stream, value, t)

    def on_report(self, report: Any) -> None:
        self._worker.put("\0latency", report, report.duration_s)

    def _channel(self, topic: str, msg: Any) -> Any:
        ch = self._channels.get(topic)
        if ch is None:
            import foxglove

            from orca.viz.foxglove_msgs import JSON_SCHEMAS

            if isinstance(msg, bytes):
                schema = JSON_SCHEMAS[topic]
                ch = foxglove.Channel(topic, schema=foxglove.Schema(name=schema["title"], encoding="jsonschema",
                                      data=json.dumps(schema).encode()), message_encoding="json",
                                      context=self._context)  # fmt: skip
            else:
                s = type(msg).get_schema()
                ch = foxglove.Channel(topic, schema=s, message_encoding=s.encoding, context=self._context)
            self._channels[topic] = ch
        return ch

    def _send(self, stream: str, value: Any, t: float) -> None:
        from orca.viz.foxglove_msgs import LATENCY, FoxgloveScene

        now = time.time_ns()
        if stream.startswith("\0log"):
            from orca.viz.foxglove_msgs import LOG, log_message

            level, text, name = value
            msg = log_message(text, int(t * 1e9), level, name)
            self._channel(LOG, msg).log(msg.encode(), log_time=int(t * 1e9))
            return
        if stream == "\0latency":
            self._channel(LATENCY, b"").log(FoxgloveScene.latency(value), log_time=now)
            return
        for topic, msg in self._scene.convert(stream, value, now):
            self._channel(topic, msg).log(msg if isinstance(msg, bytes) else msg.encode(), log_time=now)
            self.sent += 1

    def stop(self) -> None:
        if self._logs is not None:
            self._logs.close()
        if self._worker is not None:
            self._worker.close(timeout=2.0)
        if self.server is not None:
            self.server.stop()
            announce(self.node_name, f"Foxglove live view closed ({self.sent} messages sent)")

    def stats(self) -> dict[str, float]:
        w = self._worker
        return {
            "sent": float(self.sent),
            "conflated": float(w.dropped if w else 0),
            "worker_cpu_s": float(w.cpu_s if w else 0),
        }
