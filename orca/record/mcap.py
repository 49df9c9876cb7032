"""Recorder ``mcap``: every stream of the pipeline to one MCAP file, with JSON schemas (opens in Foxglove).

One channel per stream (``source.hand``, ``sink.observation``, ...); the images inside an Observation get
channels of their own (``sink.observation/images/top``) in Foxglove's RawImage layout.  Message ``publish_time``
is the pipeline's clock (what replay uses), ``log_time`` the wall clock.

A killed run (SIGKILL, power loss) leaves no summary or footer and a record cut short, which the ``mcap``
library's default reader refuses.  The chunk in progress is finished at least every ``flush_s`` (and when it
fills), so such a file holds everything up to ``flush_s`` before the kill; :func:`recover` (``orca mcap
recover FILE``) rewrites it as a complete file and says how much may be lost.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from pydantic import Field

from orca.core.types import Observation
from orca.errors import OrcaError
from orca.pipeline.component import ComponentConfig, Recorder, RunContext
from orca.pipeline.registry import register
from orca.record.codec import BY_TYPE, Codec, codec_for


class McapConfig(ComponentConfig):
    path: str | None = Field(None, description="output file; default <pipeline.output_dir>/orca-<time>.mcap")
    chunk_size: int = Field(256 * 1024, ge=1024, description="bytes per chunk (smaller = less lost on a crash)")
    compression: str = Field("zstd", pattern="^(zstd|lz4|none)$")
    images: bool = Field(True, description="record camera images (large)")
    flush_s: float = Field(0.2, gt=0, description="finish the chunk in progress this often: a kill loses at most this")


#: the metadata record a recording starts with (what :func:`recover` reports the loss bound from)
METADATA_NAME = "orca.recording"


class McapWriter:
    """A thin layer over ``mcap.writer.Writer`` that registers one schema per type and one channel per stream."""

    def __init__(self, path: Path, chunk_size: int = 256 * 1024, compression: str = "zstd", flush_s: float = 0.2) -> None:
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

    def write(self, topic: str, codec: Codec, value: Any, t: float) -> None:
        data = codec.encode_bytes(value, t)
        cid = self._channel(topic, codec)
        self._seq[topic] += 1
        self._w.add_message(
            channel_id=cid, log_time=time.time_ns(), publish_time=int(t * 1e9), data=data, sequence=self._seq[topic]
        )
        self.messages += 1
        self.bytes += len(data)
        now = time.monotonic()
        if now - self._last_flush >= self.flush_s:  # bound what a kill loses to flush_s, not a whole chunk
            self._w.flush()
            self._last_flush = now

    def close(self) -> None:
        if self._fh.closed:
            return
        try:
            self._w.finish()
        finally:
            self._fh.close()


@register("recorder", "mcap")
class McapRecorder(Recorder):
    """Writes every stream to an MCAP file (JSON + JSON Schema; Foxglove shows it)."""

    Config = McapConfig
    config: McapConfig

    def __init__(self, config: McapConfig, context: RunContext) -> None:
        super().__init__(config, context)
        stamp = time.strftime("%Y%m%d-%H%M%S")
        self.path = Path(config.path) if config.path else context.output_dir / f"orca-{stamp}.mcap"
        self._writer: McapWriter | None = None
        self.skipped = 0

    def start(self) -> None:
        try:
            self._writer = McapWriter(self.path, self.config.chunk_size, self.config.compression, self.config.flush_s)
        except OSError as e:
            raise OrcaError(f"recorder.path: cannot write {self.path} ({e.strerror}): choose a writable path") from None

    def record(self, stream: str, value: Any, t: float) -> None:
        assert self._writer is not None
        codec = codec_for(value)
        if codec is None:
            self.skipped += 1
            return
        self._writer.write(stream, codec, value, t)
        if self.config.images and isinstance(value, Observation):
            for cam, img in value.images.items():
                self._writer.write(f"{stream}/images/{cam}", BY_TYPE[type(img)], img, t)

    def stop(self) -> None:
        if self._writer is not None:
            self._writer.close()

    def stats(self) -> dict[str, float]:
        w = self._writer
        return {"messages": float(w.messages if w else 0), "MB": (w.bytes if w else 0) / 1e6}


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
