"""The host side of the Quest link: an aiohttp server for the WebXR page and its WebSocket, on its own thread.

``GET /`` serves the page (``orca/teleop/web/``, never cached, so a headset always runs the installed version),
``GET /ws`` is the telemetry WebSocket (one :class:`~orca.teleop.webxr.TelemetryDecoder` per connection),
``POST /log`` takes the page's error reports (counted, printed once each), ``GET /status`` returns the counters
as JSON.  It binds 127.0.0.1 by default: with ``adb reverse tcp:PORT tcp:PORT`` the headset reaches it as
``http://localhost:PORT``, a secure context, so WebXR works with no certificate.

Anything that can reach the port could drive the hand, so every request but the page itself carries the
session token (``?token=``, in the URL :attr:`QuestServer.url` prints), compared in constant time; a WebSocket
opened by a web page must come from the page's own origin (a page on another site in the headset's or the PC's
browser sends its own ``Origin``); and a non-loopback interface needs TLS (the token would travel in clear text
on the network) unless ``insecure=True`` says the operator accepts that.
"""

from __future__ import annotations

import asyncio
import contextlib
import hmac
import json
import secrets
import sys
import threading
import time
from collections.abc import Callable
from importlib import resources
from pathlib import Path

from orca.core.types import HandFrame
from orca.errors import OrcaError
from orca.teleop._runtime import Counters, is_loopback
from orca.teleop.webxr import EpochCounter, TelemetryDecoder

STATIC_FILES = {"/": "index.html", "/index.html": "index.html", "/app.js": "app.js", "/style.css": "style.css"}
_CONTENT_TYPES = {".html": "text/html", ".js": "text/javascript", ".css": "text/css"}
LOG_LEVELS = ("debug", "info", "warn", "error")  # /log counts these; anything else counts as client_other


def check_exposure(host: str, tls: bool, insecure: bool, *, key: str = "source") -> None:
    """Refuse to serve a non-loopback interface in clear text unless ``insecure`` says so (one line, the fix)."""
    if not is_loopback(host) and not tls and not insecure:
        raise OrcaError(
            f"{key}.host={host} without TLS would send the session token and the hand stream in clear text to the "
            f"network: pass {key}.certfile=... (and {key}.keyfile=...), keep {key}.host=127.0.0.1 with adb reverse, "
            f"or accept the risk with {key}.insecure=true"
        )


def web_dir() -> Path:
    return Path(str(resources.files("orca.teleop") / "web"))


class QuestServer:
    """Serve the page and the WebSocket; hand each decoded :class:`HandFrame` to ``on_frame`` (server thread)."""

    def __init__(
        self,
        on_frame: Callable[[HandFrame], None],
        *,
        host: str = "127.0.0.1",
        port: int = 8765,
        counters: Counters | None = None,
        max_age_s: float = 0.1,
        max_rate_hz: float = 240.0,
        max_message_bytes: int = 64 * 1024,
        source: str = "quest",
        monotonic: Callable[[], float] = time.monotonic,
        certfile: str | None = None,
        keyfile: str | None = None,
        token: str | None = None,
        insecure: bool = False,
        allowed_origins: tuple[str, ...] = (),
    ) -> None:
        self.on_frame = on_frame
        self.token = token or secrets.token_urlsafe(16)  # a fresh one per session unless the caller fixes it
        self.insecure = insecure
        self.allowed_origins = tuple(o.rstrip("/") for o in allowed_origins)
        self.monotonic = monotonic
        self.certfile, self.keyfile = certfile, keyfile
        self.host, self.port = host, port
        self.counters = counters or Counters()
        self.max_age_s, self.max_rate_hz = max_age_s, max_rate_hz
        self.max_message_bytes = max_message_bytes
        self.source = source
        self.epochs = EpochCounter()
        self._thread: threading.Thread | None = None
        self._loop: asyncio.AbstractEventLoop | None = None
        self._ready = threading.Event()
        self._error: BaseException | None = None
        self._stop: asyncio.Event | None = None
        self._logged: set[str] = set()
        self._sockets: set = set()
        self.last_decoder: TelemetryDecoder | None = None  # the newest connection's (its clock offset is a stat)

    @property
    def base_url(self) -> str:
        """The page's address without the token (``http(s)://host:port/``)."""
        host = "localhost" if self.host in ("127.0.0.1", "0.0.0.0", "::", "") else self.host
        if ":" in host and not host.startswith("["):
            host = f"[{host}]"
        return f"{'https' if self.certfile else 'http'}://{host}:{self.port}/"

    @property
    def url(self) -> str:
        """The page's address with the session token: what the operator opens in the headset."""
        return f"{self.base_url}?token={self.token}"

    @property
    def ws_url(self) -> str:
        """The telemetry WebSocket's address with the token (``ws://`` or ``wss://``, as the page's scheme)."""
        return self.endpoint("ws").replace("http", "ws", 1)

    def endpoint(self, path: str) -> str:
        """``/status``, ``/log`` or ``/ws`` with the token."""
        return f"{self.base_url}{path}?token={self.token}"

    # --- lifecycle ------------------------------------------------------------------------------------------
    def start(self, timeout: float = 10.0) -> None:
        check_exposure(self.host, bool(self.certfile), self.insecure)
        self._thread = threading.Thread(target=self._run, name=f"orca-{self.source}-server", daemon=True)
        self._thread.start()
        if not self._ready.wait(timeout):
            raise OrcaError(f"the {self.source} server did not start within {timeout:.0f} s")
        if self._error is not None:
            err = self._error
            if isinstance(err, OSError):
                raise OrcaError(
                    f"cannot listen on {self.host}:{self.port} ({err.strerror or err}): pass another source.port="
                ) from None
            raise err

    def stop(self) -> None:
        loop, thread = self._loop, self._thread
        if loop is not None and self._stop is not None and loop.is_running():
            loop.call_soon_threadsafe(self._stop.set)
        if thread is not None:
            thread.join(timeout=5.0)
        self._thread = None

    def _run(self) -> None:
        loop = asyncio.new_event_loop()
        self._loop = loop
        try:
            loop.run_until_complete(self._serve())
        except BaseException as e:  # noqa: BLE001 - reported to start(); the server thread never raises into the void
            self._error = e
            self._ready.set()
        finally:
            loop.close()

    async def _serve(self) -> None:
        from aiohttp import web

        self._stop = asyncio.Event()
        app = web.Application(client_max_size=self.max_message_bytes)
        app.router.add_get("/ws", self._ws)
        app.router.add_post("/log", self._log)
        app.router.add_get("/status", self._status)
        for route in STATIC_FILES:
            app.router.add_get(route, self._static)
        runner = web.AppRunner(app, handle_signals=False, access_log=None)
        await runner.setup()
        site = web.TCPSite(runner, self.host, self.port, reuse_address=True, ssl_context=self._ssl())
        try:
            await site.start()
            server = site._server  # aiohttp types it as AbstractServer; on a TCPSite it is an asyncio.Server
            sock = server.sockets[0] if isinstance(server, asyncio.Server) and server.sockets else None
            if sock is not None:
                self.port = int(sock.getsockname()[1])  # port 0 → the one the OS picked
            self._ready.set()
            await self._stop.wait()
        finally:
            for ws in list(self._sockets):
                with contextlib.suppress(Exception):
                    await ws.close()
            await runner.cleanup()

    def _ssl(self):
        """An https context for Wi-Fi headsets (WebXR needs a secure context off localhost), or None."""
        if not self.certfile:
            return None
        import ssl

        ctx = ssl.create_default_context(ssl.Purpose.CLIENT_AUTH)
        try:
            ctx.load_cert_chain(self.certfile, self.keyfile)
        except (OSError, ssl.SSLError) as e:
            raise OrcaError(f"cannot load source.certfile/keyfile ({e}): pass a PEM certificate and its key") from None
        return ctx

    # --- checks ---------------------------------------------------------------------------------------------
    def _refusal(self, request, *, websocket: bool = False):
        """None when the request may go on, else the 403 to answer (counted under ``refused_<why>``)."""
        from aiohttp import web

        given = request.query.get("token", "")
        if not hmac.compare_digest(given.encode(), self.token.encode()):
            self.counters.add("refused_token")
            return web.Response(status=403, text="missing or wrong token: open the URL `orca quest` printed")
        origin = request.headers.get("Origin")
        if websocket and origin is not None:
            own = f"{request.scheme}://{request.host}"
            if origin.rstrip("/") != own and origin.rstrip("/") not in self.allowed_origins:
                self.counters.add("refused_origin")
                return web.Response(status=403, text=f"origin {origin[:100]} may not open this WebSocket")
        return None

    # --- handlers -------------------------------------------------------------------------------------------
    async def _static(self, request):
        from aiohttp import web

        name = STATIC_FILES[request.path]
        body = (web_dir() / name).read_bytes()
        return web.Response(
            body=body,
            content_type=_CONTENT_TYPES[Path(name).suffix],
            headers={"Cache-Control": "no-store"},
        )

    async def _status(self, request):
        from aiohttp import web

        if (refused := self._refusal(request)) is not None:
            return refused
        return web.json_response({"source": self.source, "epoch": self.epochs.value, **self.counters.snapshot()})

    async def _log(self, request):
        from aiohttp import web

        if (refused := self._refusal(request)) is not None:
            return refused
        try:
            body = await request.json(loads=json.loads)
            level = str(body.get("level", "info"))
            level = level if level in LOG_LEVELS else "other"  # a counter per level name would grow without bound
            message = str(body.get("message", ""))[:500]
        except Exception:  # noqa: BLE001 - any malformed body is a 400, never a server error
            self.counters.drop("bad_log")
            return web.Response(status=400, text="expected JSON {level, message}")
        self.counters.add(f"client_{level}")
        if level in ("error", "warn") and message not in self._logged and len(self._logged) < 100:
            self._logged.add(message)
            print(f"[{self.source} page {level}] {message}", file=sys.stderr, flush=True)
        return web.Response(status=204)

    async def _ws(self, request):
        from aiohttp import WSMsgType, web

        if (refused := self._refusal(request, websocket=True)) is not None:
            return refused
        ws = web.WebSocketResponse(heartbeat=10.0, max_msg_size=self.max_message_bytes)
        await ws.prepare(request)
        self._sockets.add(ws)
        self.counters.add("connections")
        decoder = TelemetryDecoder(
            self.counters,
            self.epochs,
            max_age_s=self.max_age_s,
            max_rate_hz=self.max_rate_hz,
            source=self.source,
            monotonic=self.monotonic,
        )
        self.last_decoder = decoder
        last_status = 0.0
        try:
            async for msg in ws:
                if msg.type == WSMsgType.TEXT:
                    for frame in decoder.feed(msg.data, time.time()):
                        self.on_frame(frame)
                    now = time.monotonic()
                    if now - last_status > 1.0:  # the page shows what the host receives
                        last_status = now
                        snap = self.counters.snapshot()
                        await ws.send_str(json.dumps({
                            "type": "status", "frames": snap.get("frames", 0), "dropped": snap["dropped"],
                            "epoch": self.epochs.value,
                        }))  # fmt: skip
                elif msg.type == WSMsgType.BINARY:
                    self.counters.drop("binary")
                elif msg.type == WSMsgType.ERROR:
                    self.counters.add("connection_errors")  # e.g. a message over max_message_bytes
        except (ConnectionError, asyncio.CancelledError):
            self.counters.add("connection_errors")
        finally:
            self._sockets.discard(ws)
            self.counters.add("disconnects")
        if ws.close_code == 1009:
            self.counters.drop("oversize")
        return ws
