"""Source ``quest``: Meta Quest hand tracking through the WebXR page orca serves (no app to install).

Start ``orca run source=quest …`` (or ``orca quest`` to set up ``adb reverse`` first), open the URL it prints
(``http://localhost:8765/?token=…``, also shown as a QR code) in the Quest Browser and press Start.  Frames arrive over a WebSocket; the newest frame
of the requested hand is published, late or bad ones are dropped and counted (see :mod:`orca.teleop.webxr`).
"""

from __future__ import annotations

import sys
from typing import Literal

from pydantic import Field

from orca.pipeline.component import ComponentConfig
from orca.pipeline.registry import register
from orca.tracking.stream import StreamSource


class QuestConfig(ComponentConfig):
    host: str = Field("127.0.0.1", description="interface to listen on (0.0.0.0 for Wi-Fi, which then needs https)")
    port: int = Field(8765, ge=0, le=65535, description="HTTP + WebSocket port (0 = any free port)")
    hand: Literal["right", "left"] = Field("right", description="which hand to publish")
    max_age_s: float = Field(0.1, gt=0, description="drop frames that arrive later than this (s)")
    max_rate_hz: float = Field(240.0, gt=0, description="drop messages beyond this rate (floods)")
    max_message_bytes: int = Field(64 * 1024, ge=1024, description="close connections that send larger messages")
    certfile: str | None = Field(None, description="PEM certificate: serve https/wss (Wi-Fi headsets need it)")
    keyfile: str | None = Field(None, description="its private key (PEM), if not inside certfile")
    token: str | None = Field(
        None, min_length=8, description="session token clients must send (None = a fresh random one)"
    )
    insecure: bool = Field(False, description="allow a non-loopback host without TLS (the token travels in clear text)")
    allowed_origins: list[str] = Field(
        default_factory=list, description="web origins besides the page's own that may open /ws"
    )
    show_url: bool = Field(
        True, description="print the URL (with its token) and a QR code of it when the server starts"
    )


@register("source", "quest")
class QuestSource(StreamSource):
    """WebXR hand tracking from a Quest headset: 25 joints → 21 landmarks, wrist pose, session epochs."""

    Config = QuestConfig
    config: QuestConfig

    def start(self) -> None:
        from orca.teleop.quest_server import QuestServer

        super().start()
        self.server = QuestServer(
            self.offer,
            host=self.config.host,
            port=self.config.port,
            counters=self.counters,
            max_age_s=self.config.max_age_s,
            max_rate_hz=self.config.max_rate_hz,
            max_message_bytes=self.config.max_message_bytes,
            source=self.name,
            monotonic=self.ctx.now,
            certfile=self.config.certfile,
            keyfile=self.config.keyfile,
            token=self.config.token,
            insecure=self.config.insecure,
            allowed_origins=tuple(self.config.allowed_origins),
        )
        self.server.start()
        if self.config.show_url:
            from orca.teleop.qr import terminal_qr

            print(f"open {self.url} in the Quest Browser and press Start", file=sys.stderr)
            print(terminal_qr(self.url), file=sys.stderr, flush=True)

    @property
    def url(self) -> str:
        """The page's address with the session token (what the operator opens)."""
        return self.server.url

    @property
    def ws_url(self) -> str:
        return self.server.ws_url

    def stop(self) -> None:
        super().stop()
        if hasattr(self, "server"):
            self.server.stop()

    def stats(self) -> dict[str, float]:
        out = super().stats()
        dec = self.server.last_decoder if hasattr(self, "server") else None
        if dec is not None and dec.clock.best is not None:
            # headset clock → host clock, plus the fastest one-way delay seen (what source_time adds to the stamp)
            out["clock_offset_ms"] = dec.clock.best * 1e3
        return out
