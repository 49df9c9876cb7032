"""Source ``quest_hts``: the Hand Tracking Streamer Quest app's CSV stream, over TCP (USB via adb) or UDP (Wi-Fi).

TCP: run ``adb reverse tcp:8000 tcp:8000``, choose "Wired" in the app; orca listens on 127.0.0.1:8000.
UDP: the app broadcasts to port 9000; listen with ``source.host=0.0.0.0`` (Wi-Fi only reaches non-loopback).
"""

from __future__ import annotations

import selectors
import socket
import threading
import time
from typing import Any, Literal

from pydantic import Field

from orca.errors import OrcaError
from orca.pipeline.component import ComponentConfig
from orca.pipeline.registry import register
from orca.tracking.stream import StreamSource


class QuestHTSConfig(ComponentConfig):
    transport: Literal["tcp", "udp"] = Field("tcp", description="tcp (USB, adb reverse) or udp (Wi-Fi broadcast)")
    host: str = Field("127.0.0.1", description="interface to listen on")
    port: int | None = Field(None, ge=0, le=65535, description="default 8000 for tcp, 9000 for udp; 0 = any free")
    hand: Literal["right", "left"] = "right"
    max_line_bytes: int = Field(4096, ge=256, description="longer lines are dropped")
    max_clients: int = Field(4, ge=1, description="TCP connections accepted at once")


@register("source", "quest_hts")
class QuestHTSSource(StreamSource):
    """HTS CSV (21 wrist-relative landmarks + wrist pose) → HandFrames."""

    Config = QuestHTSConfig
    config: QuestHTSConfig

    def start(self) -> None:
        super().start()
        self._running = True
        port = self.config.port if self.config.port is not None else (8000 if self.config.transport == "tcp" else 9000)
        kind = socket.SOCK_STREAM if self.config.transport == "tcp" else socket.SOCK_DGRAM
        self._sock = socket.socket(socket.AF_INET, kind)
        self._sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        try:
            self._sock.bind((self.config.host, port))
        except OSError as e:
            self._sock.close()
            raise OrcaError(f"cannot listen on {self.config.transport} {self.config.host}:{port} ({e.strerror}): "
                            "pass another source.port=") from None  # fmt: skip
        if kind == socket.SOCK_STREAM:
            self._sock.listen(self.config.max_clients)
        self._sock.setblocking(False)
        self.port = int(self._sock.getsockname()[1])
        self._thread = threading.Thread(target=self._serve, name="orca-quest-hts", daemon=True)
        self._thread.start()

    def _parser(self):
        from orca.teleop.hts import HTSParser

        return HTSParser(self.counters, source=self.name, max_line_bytes=self.config.max_line_bytes)

    def _deliver(self, parser, line: bytes) -> None:
        frame = parser.feed_line(line, time.time(), self.ctx.now())
        if frame is not None:
            self.offer(frame)

    def _serve(self) -> None:
        sel = selectors.DefaultSelector()
        sel.register(self._sock, selectors.EVENT_READ, None)
        udp_parser = self._parser() if self.config.transport == "udp" else None
        clients: dict[socket.socket, tuple[bytearray, Any]] = {}
        try:
            while self._running:
                for key, _ in sel.select(timeout=0.1):
                    sock = key.fileobj
                    if sock is self._sock and udp_parser is not None:
                        try:
                            data, _addr = self._sock.recvfrom(65536)
                        except (BlockingIOError, OSError):
                            continue
                        self.counters.add("datagrams")
                        for line in data.split(b"\n"):
                            self._deliver(udp_parser, line)
                    elif sock is self._sock:
                        try:
                            conn, _addr = self._sock.accept()
                        except (BlockingIOError, OSError):
                            continue
                        if len(clients) >= self.config.max_clients:
                            self.counters.drop("too_many_clients")
                            conn.close()
                            continue
                        conn.setblocking(False)
                        conn.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
                        clients[conn] = (bytearray(), self._parser())
                        sel.register(conn, selectors.EVENT_READ, None)
                        self.counters.add("connections")
                    else:
                        self._read_client(sock, clients, sel)  # type: ignore[arg-type]
        finally:
            for conn in clients:
                conn.close()
            sel.close()

    def _read_client(self, conn: socket.socket, clients: dict, sel: selectors.BaseSelector) -> None:
        buf, parser = clients[conn]
        try:
            data = conn.recv(65536)
        except (BlockingIOError, InterruptedError):
            return
        except OSError:
            data = b""
        if not data:
            sel.unregister(conn)
            conn.close()
            del clients[conn]
            self.counters.add("disconnects")
            return
        buf.extend(data)
        *lines, rest = buf.split(b"\n")
        for line in lines:
            self._deliver(parser, bytes(line))
        if len(rest) > self.config.max_line_bytes:  # a line that never ends: drop it, keep the connection
            self.counters.drop("oversize")
            rest = b""
        buf[:] = rest

    def stop(self) -> None:
        super().stop()
        if getattr(self, "_running", False):
            self._running = False
            self._thread.join(timeout=2.0)
            self._sock.close()
