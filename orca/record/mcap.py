"""Recorder ``mcap``: every stream of the pipeline to one MCAP file that Foxglove shows as a 3D hand.

``format: foxglove`` (the default) writes two kinds of channel.  The pipeline's own streams (``source.hand``,
``retargeter.joints``, ``sink.observation`` without pixels) as orca JSON with a JSON Schema, one channel per
stream: what ``source=replay`` plays back.  And the viewer's topics in the Foxglove SDK's protobuf schemas
(:mod:`orca.viz.foxglove_msgs`: ``/tf``, ``/hand/model``, ``/human/landmarks``, ``/camera/<name>`` compressed
once, ``/joints/state``, ``/log``), which ``docs/foxglove_layout.json`` opens as a 3D view, cameras and plots.
``format: json`` is the legacy layout (every stream as JSON, images as base64 ``foxglove.RawImage``, each camera
twice); both replay.

Message ``publish_time`` is the pipeline's clock (what replay uses); ``log_time`` is the wall clock at the first
message plus pipeline time, so Foxglove's timeline reads as dates and deterministic runs keep their spacing.  The
writing runs on a thread of its own (the tick only enqueues); chunks are small and flushed as they fill, so a
killed run keeps everything up to its last chunk.
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from dataclasses import replace
from typing import Any

from pydantic import Field

from orca.core.types import Image, Observation
from orca.errors import OrcaError
from orca.pipeline.component import ComponentConfig, Recorder, RunContext
from orca.pipeline.registry import register
from orca.record.announce import announce, announce_file
from orca.record.codec import BY_TYPE, Codec, codec_for


class McapConfig(ComponentConfig):
    path: str | None = Field(None, description="output file; default <pipeline.output_dir>/orca-<time>.mcap")
    chunk_size: int = Field(256 * 1024, ge=1024, description="bytes per chunk (smaller = less lost on a crash)")
    compression: str = Field("zstd", pattern="^(zstd|lz4|none)$")
    images: bool = Field(True, description="record camera images")
    format: str = Field("foxglove", pattern="^(foxglove|json)$",
                        description="foxglove: SDK schemas (3D hand, compressed images) + orca JSON; json: legacy")
    image_format: str = Field("jpeg", pattern="^(jpeg|png)$", description="camera compression (format=foxglove)")
    jpeg_quality: int = Field(85, ge=1, le=100)
    max_pending: int = Field(4096, ge=16, description="values queued for the writer thread before dropping")


class McapWriter:
    """A thin layer over ``mcap.writer.Writer`` that registers one schema per type and one channel per stream."""

    def __init__(self, path: Path, chunk_size: int = 256 * 1024, compression: str = "zstd") -> None:
        from mcap.writer import CompressionType, Writer

        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(path, "wb")  # noqa: SIM115 - closed in close()
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}[compression]
        self._w = Writer(self._fh, chunk_size=chunk_size, compression=comp)
        self._w.start(profile="", library="orca")
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._seq: dict[str, int] = {}
        self.messages = 0
        self.bytes = 0

    def _channel(self, topic: str, codec: Codec) -> int:
        if topic not in self._channels:
            sid = self._schemas.get(codec.schema_name)
            if sid is None:
                sid = self._w.register_schema(
                    name=codec.schema_name, encoding="jsonschema", data=json.dumps(codec.schema).encode()
                )
                self._schemas[codec.schema_name] = sid
            self._channels[topic] = self._w.register_channel(topic=topic, message_encoding="json", schema_id=sid)
            self._seq[topic] = 0
        return self._channels[topic]

    def write(self, topic: str, codec: Codec, value: Any, t: float, log_time: int | None = None) -> None:
        data = codec.encode_bytes(value, t)
        cid = self._channel(topic, codec)
        self._add(topic, cid, data, int(t * 1e9), time.time_ns() if log_time is None else log_time)

    def _add(self, topic: str, cid: int, data: bytes, publish_ns: int, log_ns: int) -> None:
        self._seq[topic] += 1
        self._w.add_message(channel_id=cid, log_time=log_ns, publish_time=publish_ns, data=data,
                            sequence=self._seq[topic])  # fmt: skip
        self.messages += 1
        self.bytes += len(data)

    def write_encoded(self, topic: str, schema: tuple[str, str, bytes], message_encoding: str, data: bytes,
                      publish_ns: int, log_ns: int) -> None:  # fmt: skip
        """A message already encoded, with its schema ``(name, encoding, data)`` (a Foxglove SDK schema)."""
        if topic not in self._channels:
            sid = self._schemas.get(schema[0])
            if sid is None:
                sid = self._schemas[schema[0]] = self._w.register_schema(
                    name=schema[0], encoding=schema[1], data=schema[2]
                )
            self._channels[topic] = self._w.register_channel(topic=topic, message_encoding=message_encoding,
                                                             schema_id=sid)  # fmt: skip
            self._seq[topic] = 0
        self._add(topic, self._channels[topic], data, publish_ns, log_ns)

    def close(self) -> None:
        if self._fh.closed:
            return
        try:
            self._w.finish()
        finally:
            self._fh.close()


@register("recorder", "mcap")
class McapRecorder(Recorder):
    """Writes every stream to an MCAP file: Foxglove's schemas for the viewer, orca JSON for replay."""

    Config = McapConfig
    config: McapConfig

    def __init__(self, config: McapConfig, context: RunContext) -> None:
        super().__init__(config, context)
        stamp = time.strftime("%Y%m%d-%H%M%S")
        self.path = Path(config.path) if config.path else context.output_dir / f"orca-{stamp}.mcap"
        self._writer: McapWriter | None = None
        self._worker: Any = None
        self._scene: Any = None
        self._t0: float | None = None
        self._wall0 = 0
        self._logs: Any = None
        self.skipped = 0

    def start(self) -> None:
        from orca.viz.worker import TapWorker

        if self.config.format == "foxglove":
            from orca.viz.foxglove_msgs import FoxgloveScene
            from orca.viz.scene import load_scene

            hand = self.ctx.hand
            self._scene = FoxgloveScene(load_scene(hand.side), image_format=self.config.image_format,
                                        jpeg_quality=self.config.jpeg_quality, neutral=hand.neutral)  # fmt: skip
            self._scene.warm()
        try:
            self._writer = McapWriter(self.path, self.config.chunk_size, self.config.compression)
        except OSError as e:
            raise OrcaError(f"recorder.path: cannot write {self.path} ({e.strerror}): choose a writable path") from None
        self._worker = TapWorker(self._write, conflate=False, max_pending=self.config.max_pending,
                                 name=f"orca-{self.node_name}")  # fmt: skip
        if self._scene is not None:
            from orca.viz.worker import LogTap

            self._logs = LogTap(self._worker)
        announce(self.node_name, f"writing {self.path} (mcap, {self.config.format})")

    def record(self, stream: str, value: Any, t: float) -> None:
        assert self._worker is not None
        if self._worker.error is not None:  # the writer failed (disk full, ...): stop the run safely now
            err = self._worker.error
            raise OrcaError(f"recorder '{self.name}': writing {self.path} failed: {type(err).__name__}: {err}")
        self._worker.put(stream, value, t)

    def _write(self, stream: str, value: Any, t: float) -> None:
        w = self._writer
        assert w is not None
        if stream.startswith("\0log"):  # a log record: t is its wall-clock time
            from orca.viz.foxglove_msgs import LOG, log_message

            level, text, name = value
            ns = int(t * 1e9)
            _write_viz(w, LOG, log_message(text, ns, level, name), ns, ns)
            return
        if self._t0 is None:
            self._t0, self._wall0 = t, time.time_ns()
        log_ns = self._wall0 + int((t - self._t0) * 1e9)
        codec = codec_for(value)
        if self._scene is None:  # legacy JSON layout
            if codec is None:
                self.skipped += 1
                return
            w.write(stream, codec, value, t, log_ns)
            if self.config.images and isinstance(value, Observation):
                for cam, img in value.images.items():
                    w.write(f"{stream}/images/{cam}", BY_TYPE[type(img)], img, t, log_ns)
            return
        if codec is not None and not isinstance(value, Image):
            w.write(stream, codec, value, t, log_ns)
        elif codec is None:
            self.skipped += 1
        if not self.config.images and isinstance(value, Image):
            return
        if not self.config.images and isinstance(value, Observation):
            value = replace(value, images={})
        pub = int(t * 1e9)
        for topic, msg in self._scene.convert(stream, value, log_ns):
            _write_viz(w, topic, msg, pub, log_ns)

    def stop(self) -> None:
        if self._logs is not None:
            self._logs.close()
        if self._worker is not None:
            self._worker.close(timeout=None)  # everything queued reaches the file before it is finished
        if self._writer is not None:
            self._writer.close()
            extra = f"{self._worker.dropped} dropped" if self._worker is not None and self._worker.dropped else ""
            announce_file(self.node_name, self.path, self._writer.messages, extra=extra)
        if self._worker is not None and self._worker.error is not None:
            err = self._worker.error
            raise OrcaError(f"recorder '{self.name}': writing {self.path} failed: {type(err).__name__}: {err}")

    def stats(self) -> dict[str, float]:
        w = self._writer
        out = {"messages": float(w.messages if w else 0), "MB": (w.bytes if w else 0) / 1e6}
        if self._worker is not None:
            out["dropped"] = float(self._worker.dropped)
            out["worker_cpu_s"] = float(self._worker.cpu_s)
        return out


def _write_viz(w: McapWriter, topic: str, msg: Any, publish_ns: int, log_ns: int) -> None:
    """One message of :mod:`orca.viz.foxglove_msgs`: JSON bytes on the joint topics, an SDK message elsewhere."""
    if isinstance(msg, bytes):
        from orca.viz.foxglove_msgs import JSON_SCHEMAS

        schema = JSON_SCHEMAS[topic]
        w.write_encoded(topic, (schema["title"], "jsonschema", json.dumps(schema).encode()), "json", msg,
                        publish_ns, log_ns)  # fmt: skip
        return
    s = _sdk_schema(type(msg))
    w.write_encoded(topic, s, s[1], msg.encode(), publish_ns, log_ns)


_SCHEMAS: dict[type, tuple[str, str, bytes]] = {}


def _sdk_schema(cls: type) -> tuple[str, str, bytes]:
    if cls not in _SCHEMAS:
        s = cls.get_schema()  # type: ignore[attr-defined]
        _SCHEMAS[cls] = (s.name, s.encoding, bytes(s.data))
    return _SCHEMAS[cls]
