"""Source ``replay``: plays back a stream recorded by the ``mcap`` recorder.

At ``speed: 1`` messages come out at their original timing (the pipeline clock of the recording); at ``speed: 0``
one message per tick, as fast as the pipeline runs (batch conversion, with ``pipeline.deterministic=true``).  The
stream is a HandFrame stream (then retarget it again, e.g. with other weights) or a joint stream (replay on a
hand); ``stream`` picks one when a file has several.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

from pydantic import Field

from orca.core.types import HandFrame, OrcaJointPositions
from orca.errors import OrcaError
from orca.pipeline.component import ComponentConfig, Inputs, RunContext, Source
from orca.pipeline.registry import register
from orca.schema.codec import BY_SCHEMA


class ReplayConfig(ComponentConfig):
    path: str = Field(..., description="an .mcap file written by recorder=mcap")
    stream: str | None = Field(None, description="topic to play, e.g. source.hand; default: the first HandFrame "
                               "stream, else the first joint stream")  # fmt: skip
    speed: float = Field(1.0, ge=0, description="1 = original timing; 0 = one message per tick, as fast as possible")
    loop: bool = False


def read_messages(path: Path, topic: str | None = None) -> tuple[dict[str, str], list[tuple[str, int, bytes]]]:
    """(topic -> schema name, [(topic, publish_time_ns, data)]) of an MCAP file, truncated files included."""
    from mcap.reader import NonSeekingReader, SeekingReader

    def collect(reader, tolerate_truncation: bool) -> tuple[dict[str, str], list]:
        topics: dict[str, str] = {}
        msgs = []
        try:
            for schema, channel, message in reader.iter_messages(log_time_order=False):
                topics[channel.topic] = schema.name if schema else ""
                if topic is None or channel.topic == topic:
                    msgs.append((channel.topic, message.publish_time, message.data))
        except Exception:
            if not (tolerate_truncation and topics):  # a killed recording ends mid-record: keep what came before
                raise
        return topics, msgs

    with open(path, "rb") as f:
        try:
            return collect(SeekingReader(f), tolerate_truncation=False)
        except Exception:  # noqa: BLE001 - no summary (the recording was killed): read the chunks in order
            f.seek(0)
            try:
                return collect(NonSeekingReader(f, validate_crcs=False), tolerate_truncation=True)
            except Exception as e:  # noqa: BLE001 - mcap raises many types for a file that is not MCAP
                raise OrcaError(
                    f"source.path: {path} is not a readable MCAP file ({e}): give an orca recording"
                ) from None


@register("source", "replay")
class ReplaySource(Source):
    """Plays a recorded HandFrame or joint stream back, at original timing or as fast as possible."""

    Config = ReplayConfig
    config: ReplayConfig

    def __init__(self, config: ReplayConfig, context: RunContext) -> None:
        super().__init__(config, context)
        path = Path(config.path)
        if not path.is_file():
            raise OrcaError(f"source.path: no such file {path}: record one with recorder=mcap, or fix the path")
        topics, _ = read_messages(path, topic="\0none")
        playable = {t: s for t, s in topics.items() if s in ("orca.HandFrame", "orca.JointPositions")}
        if config.stream is not None:
            if config.stream not in playable:
                raise OrcaError(
                    f"source.stream: '{config.stream}' is not a playable stream of {path.name}; it has "
                    f"{', '.join(playable) or 'none'}"
                )
            self.topic = config.stream
        elif playable:
            hands = [t for t, s in playable.items() if s == "orca.HandFrame"]
            self.topic = hands[0] if hands else next(iter(playable))
        else:
            raise OrcaError(f"source.path: {path.name} holds no HandFrame or joint stream to replay")
        self._schema = playable[self.topic]
        self._port = "hand" if self._schema == "orca.HandFrame" else "joints"
        self._path = path
        self._i = 0
        self._t0: float | None = None
        self.dropped = 0

    def output_ports(self) -> dict[str, type]:
        return {self._port: HandFrame if self._port == "hand" else OrcaJointPositions}

    def start(self) -> None:
        _, self._messages = read_messages(self._path, self.topic)
        if not self._messages:
            raise OrcaError(f"source.stream: {self.topic} in {self._path.name} has no messages")
        self._codec = BY_SCHEMA[self._schema]
        self._start_ns = self._messages[0][1]

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        if self._t0 is None:
            self._t0 = t
        n = len(self._messages)
        if self._i >= n:
            if not self.config.loop:
                return None
            self._i, self._t0 = 0, t
        if self.config.speed == 0:
            idx = self._i
        else:
            due_ns = self._start_ns + (t - self._t0) * self.config.speed * 1e9
            idx = self._i - 1
            while idx + 1 < n and self._messages[idx + 1][1] <= due_ns + 1:
                idx += 1
            if idx < self._i:
                return None
            self.dropped += idx - self._i  # several due in one tick: only the newest goes out
        self._i = idx + 1
        value = self._codec.decode_bytes(self._messages[idx][2])
        return {self._port: value}

    def finished(self) -> bool:
        return not self.config.loop and hasattr(self, "_messages") and self._i >= len(self._messages)

    def stats(self) -> dict[str, float]:
        return {"played": float(self._i), "skipped": float(self.dropped)}
