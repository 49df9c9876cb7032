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
writing runs on a thread of its own (the tick only enqueues).

A killed run (SIGKILL, power loss) leaves no summary or footer and a record cut short, which the ``mcap``
library's default reader refuses.  The chunk in progress is finished at least every ``flush_s`` (and when it
fills), so such a file holds everything up to ``flush_s`` before the kill; :func:`recover` (``orca mcap
recover FILE``) rewrites it as a complete file and says how much may be lost.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

from pydantic import Field

from orca.core.types import Image, Observation
from orca.errors import OrcaError
from orca.pipeline.component import ComponentConfig, Recorder, RunContext
from orca.pipeline.registry import register
from orca.record.announce import announce, announce_file
from orca.schema.codec import BY_TYPE, Codec, codec_for


class McapConfig(ComponentConfig):
    path: str | None = Field(None, description="output file; default <pipeline.output_dir>/orca-<time>.mcap")
    chunk_size: int = Field(256 * 1024, ge=1024, description="bytes per chunk (smaller = less lost on a crash)")
    compression: str = Field("zstd", pattern="^(zstd|lz4|none)$")
    images: bool = Field(True, description="record camera images")
    format: str = Field(
        "foxglove",
        pattern="^(foxglove|json)$",
        description="foxglove: SDK schemas (3D hand, compressed images) + orca JSON; json: legacy",
    )
    image_format: str = Field("jpeg", pattern="^(jpeg|png)$", description="camera compression (format=foxglove)")
    jpeg_quality: int = Field(85, ge=1, le=100)
    max_pending: int = Field(4096, ge=16, description="values queued for the writer thread before dropping")
    flush_s: float = Field(0.2, gt=0, description="finish the chunk in progress this often: a kill loses at most this")


#: the metadata record a recording starts with (what :func:`recover` reports the loss bound from)
METADATA_NAME = "orca.recording"


class McapWriter:
    """A thin layer over ``mcap.writer.Writer`` that registers one schema per type and one channel per stream."""

    def __init__(
        self, path: Path, chunk_size: int = 256 * 1024, compression: str = "zstd", flush_s: float = 0.2
    ) -> None:
        from mcap.writer import CompressionType, Writer

        self.path = path
        path.parent.mkdir(parents=True, exist_ok=True)
        self._fh = open(path, "wb")  # noqa: SIM115 - closed in close()
        comp = {"zstd": CompressionType.ZSTD, "lz4": CompressionType.LZ4, "none": CompressionType.NONE}[compression]
        self._w = Writer(self._fh, chunk_size=chunk_size, compression=comp)
        self._w.start(profile="", library="orca")
        self.flush_s = flush_s
        self._w.add_metadata(METADATA_NAME, {"flush_s": repr(flush_s), "chunk_size": str(chunk_size)})
        self._fh.flush()
        self._last_flush = time.monotonic()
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
        now = time.monotonic()
        if now - self._last_flush >= self.flush_s:  # bound what a kill loses to flush_s, not a whole chunk
            self._w.flush()
            self._last_flush = now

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
            self._writer = McapWriter(self.path, self.config.chunk_size, self.config.compression, self.config.flush_s)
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


@dataclass(frozen=True)
class Recovery:
    """What :func:`recover` found: ``complete`` files are left alone (nothing written)."""

    complete: bool
    messages: int
    topics: int
    span_s: float  # first to last recovered message, publish time
    lost_at_most_s: float | None  # the recording's flush_s: what the kill may have cost (None: unknown)
    output: Path | None


def recover(path: Path, output: Path | None = None) -> Recovery:
    """Rewrite a killed recording as a complete MCAP file (``<name>.recovered.mcap`` unless ``output``).

    Reads the records in order up to where the file was cut (its CRCs are not trusted past that point) and
    writes every complete message, with its schema and channel, to a fresh file with a summary and footer.
    """
    from mcap.reader import make_reader
    from mcap.records import Channel, Message, Metadata, Schema
    from mcap.stream_reader import StreamReader
    from mcap.writer import CompressionType, Writer

    path = Path(path)
    try:
        with open(path, "rb") as f:
            reader = make_reader(f)
            summary = reader.get_summary()
            if summary is not None:
                stats = summary.statistics
                n = stats.message_count if stats else 0
                span = (stats.message_end_time - stats.message_start_time) * 1e-9 if stats and n else 0.0
                return Recovery(True, n, len(summary.channels), span, 0.0, None)
    except FileNotFoundError:
        raise OrcaError(f"no such file {path}: pass an .mcap recording") from None
    except Exception:  # noqa: BLE001 - no summary or footer: a killed recording, recovered below
        pass
    out = Path(output) if output is not None else path.with_suffix(".recovered.mcap")
    if out.resolve() == path.resolve():
        raise OrcaError(f"recovering {path} onto itself would lose it: pass another output file")
    flush_s: float | None = None
    messages, first, last = 0, None, None
    schemas: dict[int, int] = {}
    channels: dict[int, int] = {}
    with open(path, "rb") as f, open(out, "wb") as g:
        w = Writer(g, compression=CompressionType.ZSTD)
        w.start(profile="", library="orca recover")
        try:
            for record in StreamReader(f, skip_magic=False, emit_chunks=False, validate_crcs=False).records:
                if isinstance(record, Schema) and record.id not in schemas:
                    schemas[record.id] = w.register_schema(record.name, record.encoding, record.data)
                elif isinstance(record, Channel) and record.id not in channels:
                    channels[record.id] = w.register_channel(
                        record.topic, record.message_encoding, schemas.get(record.schema_id, 0), record.metadata
                    )
                elif isinstance(record, Metadata):
                    w.add_metadata(record.name, dict(record.metadata))
                    if record.name == METADATA_NAME and "flush_s" in record.metadata:
                        flush_s = float(record.metadata["flush_s"])
                elif isinstance(record, Message) and record.channel_id in channels:
                    w.add_message(channels[record.channel_id], record.log_time, record.data, record.publish_time,
                                  record.sequence)  # fmt: skip
                    messages += 1
                    first = record.publish_time if first is None else min(first, record.publish_time)
                    last = record.publish_time if last is None else max(last, record.publish_time)
        except Exception:  # noqa: BLE001 - the record the kill cut short: everything before it is kept
            pass
        finally:
            w.finish()
    if messages == 0:
        out.unlink(missing_ok=True)
        raise OrcaError(f"{path} holds no complete message to recover: is it an MCAP recording?")
    span = ((last or 0) - (first or 0)) * 1e-9
    return Recovery(False, messages, len(channels), span, flush_s, out)
