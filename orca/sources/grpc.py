"""Source ``grpc``: HandFrames streamed from an operator's machine (``orca publish … to=ROBOT:50051``).

The robot's pipeline listens (127.0.0.1 unless ``source.host`` says otherwise); the newest frame wins; late,
invalid and unauthorised frames are dropped and counted.  ``link_timeout_s`` without a frame or heartbeat marks the
link down in the stats (the sink keeps holding its last command, since no new command arrives).
"""

from __future__ import annotations

import sys
from typing import Literal

from pydantic import Field

from orca.pipeline.component import ComponentConfig
from orca.pipeline.registry import register
from orca.teleop._runtime import is_loopback
from orca.tracking.stream import StreamSource


class GrpcSourceConfig(ComponentConfig):
    host: str = Field("127.0.0.1", description="interface to listen on (0.0.0.0 to accept another machine)")
    port: int = Field(50051, ge=0, le=65535, description="0 = any free port")
    token: str | None = Field(None, description="shared secret the publisher must send (required off loopback)")
    hand: Literal["right", "left", "any"] = Field("right", description="which hand to publish")
    max_age_s: float = Field(0.25, gt=0, description="drop frames that arrive later than this (s)")
    link_timeout_s: float = Field(1.0, gt=0, description="no frame or heartbeat this long = link down")
    certfile: str | None = Field(None, description="PEM server certificate: serve TLS (the publisher passes ca=)")
    keyfile: str | None = Field(None, description="its private key (PEM), if not inside certfile")
    client_ca: str | None = Field(None, description="PEM CA: require client certificates it signed (needs certfile)")


@register("source", "grpc")
class GrpcSource(StreamSource):
    """The robot end of the operator link."""

    Config = GrpcSourceConfig
    config: GrpcSourceConfig

    def start(self) -> None:
        from orca.teleop.link import HandStreamServer

        super().start()
        self.server = HandStreamServer(
            self.offer,
            host=self.config.host,
            port=self.config.port,
            token=self.config.token,
            counters=self.counters,
            max_age_s=self.config.max_age_s,
            source=self.name,
            monotonic=self.ctx.now,
            certfile=self.config.certfile,
            keyfile=self.config.keyfile,
            client_ca=self.config.client_ca,
            idle_s=self.config.link_timeout_s,
        )
        self.server.start()
        local = is_loopback(self.config.host)
        where = (
            "this machine only: source.host=0.0.0.0 accepts an operator's machine"
            if local
            else ("reachable from the network")
        )
        token = "token required" if self.config.token else "no token"
        tls = (
            ("TLS, client certificates required" if self.config.client_ca else "TLS")
            if self.config.certfile
            else (
                "clear text"
                + (
                    ""
                    if local
                    else ": the token and the hand stream can be read on the network, pass source.certfile= for TLS"
                )
            )
        )
        print(f"source=grpc listening on {self.config.host}:{self.server.port} ({where}; {token}; {tls})",
              file=sys.stderr)  # fmt: skip

    @property
    def port(self) -> int:
        return self.server.port

    def link_up(self) -> bool:
        heard = self.server.last_heard
        return heard is not None and self.ctx.now() - heard < self.config.link_timeout_s

    def stop(self) -> None:
        super().stop()
        if hasattr(self, "server"):
            self.server.stop()

    def stats(self) -> dict[str, float]:
        if not hasattr(self, "server"):
            return {}
        out = {**super().stats(), "link_up": float(self.link_up())}
        clock = self.server.last_clock
        if clock is not None and clock.best is not None:
            out["clock_offset_ms"] = clock.best * 1e3  # operator clock → robot clock, plus the fastest transfer
        return out
