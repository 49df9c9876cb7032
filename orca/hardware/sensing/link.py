"""The serial link to a sensing board: one reader thread splits the byte stream into frames.

One port can carry everything at once (the full hand's controller board sends encoder frames, tactile frames and
register replies interleaved), so a single thread owns the reads and hands each frame to whoever waits for it:
register replies to the caller of :meth:`SensingLink.read_register`, auto-stream frames to the registered
handlers, identity lines to :meth:`SensingLink.query_info`.  The port itself is :class:`orca.hardware.link.
SerialLink` (pyserial, an advisory lock so two programs cannot share a hand).
"""

from __future__ import annotations

import logging
import queue
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field

from orca.errors import OrcaError
from orca.hardware.link import PortLostError, SerialLink
from orca.hardware.sensing import protocol as p

log = logging.getLogger("orca.hardware.sensing")

#: a register round trip is occasionally lost on a busy link; reads are pure and writes idempotent, so resend
REGISTER_ATTEMPTS = 5
REPLY_TIMEOUT_S = 0.1


class SensingError(OrcaError):
    """The sensing board did not answer as it should."""


@dataclass
class LinkStats:
    frames: dict[str, int] = field(default_factory=lambda: {"tactile": 0, "encoder": 0, "reply": 0, "info": 0})
    resyncs: int = 0
    register_retries: int = 0
    bytes_rx: int = 0


Handler = Callable[[bytes, float], None]


class SensingLink:
    """A sensing board on ``port`` at ``baudrate``; :meth:`open` starts the reader thread."""

    def __init__(self, port: str, baudrate: int = p.SENSING_BAUDRATE, *, exclusive: bool = True) -> None:
        self.port = port
        self.baudrate = int(baudrate)
        self._serial = SerialLink(port, self.baudrate, exclusive=exclusive)
        self._handlers: dict[bytes, Handler] = {}
        self._replies: queue.Queue[p.RegisterFrame] = queue.Queue(maxsize=8)
        self._infos: queue.Queue[bytes] = queue.Queue(maxsize=8)
        self._request_lock = threading.Lock()
        self._thread: threading.Thread | None = None
        self._running = False
        self.lost: str | None = None
        self.stats = LinkStats()

    # --- lifecycle ---------------------------------------------------------------------------------------------
    def open(self) -> SensingLink:
        self._serial.open()
        self._running = True
        self._thread = threading.Thread(target=self._read_loop, name=f"orca-sensing-{self.port}", daemon=True)
        self._thread.start()
        return self

    def close(self) -> None:
        self._running = False
        if self._thread is not None:
            self._thread.join(timeout=1.0)
            self._thread = None
        self._serial.close()

    def __enter__(self) -> SensingLink:
        return self.open()

    def __exit__(self, *exc: object) -> None:
        self.close()

    @property
    def is_open(self) -> bool:
        return self._running and self.lost is None

    def on_frame(self, header: bytes, handler: Handler | None) -> None:
        """Call ``handler(frame, t_receive)`` (monotonic time) from the reader thread for each frame of that kind."""
        if handler is None:
            self._handlers.pop(header, None)
        else:
            self._handlers[header] = handler

    # --- the reader ------------------------------------------------------------------------------------------
    def _read_loop(self) -> None:
        buf = bytearray()
        while self._running:
            try:
                got = self._serial.read_available(buf, time.perf_counter() + 0.05)
            except PortLostError as e:
                self.lost = str(e)
                log.warning("%s", e)
                return
            if not got:
                continue
            now = time.monotonic()
            self.stats.bytes_rx = self._serial.bytes_rx
            start = 0
            while True:
                frame, start, skipped = p.scan(buf, start)
                if skipped:
                    self.stats.resyncs += 1
                if frame is None:
                    break
                self._dispatch(frame, now)
            del buf[:start]

    def _dispatch(self, frame: bytes, now: float) -> None:
        head = frame[:2]
        if head == p.AUTO_TACTILE or head == p.AUTO_ENCODER:
            self.stats.frames["tactile" if head == p.AUTO_TACTILE else "encoder"] += 1
            handler = self._handlers.get(head)
            if handler is not None:
                try:
                    handler(frame, now)
                except Exception:  # a bad handler must not kill the link for the other stream
                    log.exception("sensing frame handler failed")
        elif head == p.RESPONSE:
            self.stats.frames["reply"] += 1
            try:
                reply = p.parse_register(frame)
            except p.FrameError:
                return
            _put_latest(self._replies, reply)
        elif frame.startswith(b"ORCA:"):
            self.stats.frames["info"] += 1
            _put_latest(self._infos, frame)

    # --- requests ------------------------------------------------------------------------------------------
    def _transact(self, request: bytes, func: int, address: int, attempts: int, timeout_s: float) -> p.RegisterFrame:
        with self._request_lock:
            for attempt in range(attempts):
                if self.lost is not None:
                    raise PortLostError(self.lost)
                _drain(self._replies)
                self._serial.write(request)
                deadline = time.monotonic() + timeout_s
                while (left := deadline - time.monotonic()) > 0:
                    try:
                        reply = self._replies.get(timeout=left)
                    except queue.Empty:
                        break
                    if reply.func == func and reply.address == address:
                        return reply
                if attempt + 1 < attempts:
                    self.stats.register_retries += 1
        raise SensingError(
            f"the sensing board on {self.port} did not answer a register {'read' if func == p.FUNC_READ else 'write'} "
            f"at 0x{address:04X} ({attempts} tries at {self.baudrate} baud): check the sensing cable and the port "
            "(`orca doctor` lists the sensing ports), or power-cycle the hand"
        )

    def read_register(self, address: int, count: int, *, attempts: int = REGISTER_ATTEMPTS,
                      timeout_s: float = REPLY_TIMEOUT_S) -> bytes:  # fmt: skip
        reply = self._transact(p.read_request(address, count), p.FUNC_READ, address, attempts, timeout_s)
        if len(reply.data) != count:
            raise SensingError(f"the sensing board answered {len(reply.data)} bytes at 0x{address:04X}, not {count}")
        return reply.data

    def write_register(self, address: int, data: bytes, *, attempts: int = REGISTER_ATTEMPTS,
                       timeout_s: float = REPLY_TIMEOUT_S) -> None:  # fmt: skip
        reply = self._transact(p.write_request(address, data), p.FUNC_WRITE, address, attempts, timeout_s)
        if reply.data and reply.data[0] != 0:
            raise SensingError(f"the sensing board refused a write at 0x{address:04X} (status 0x{reply.data[0]:02X})")

    def query_info(self, timeout_s: float = 0.2) -> p.BoardInfo | None:
        """Ask the controller board who it is (``ORCA_INFO?``); None if nothing answers in time."""
        with self._request_lock:
            _drain(self._infos)
            self._serial.write(p.INFO_QUERY)
            try:
                return p.parse_info(self._infos.get(timeout=timeout_s))
            except queue.Empty:
                return None


def _put_latest(q: queue.Queue, item: object) -> None:
    try:
        q.put_nowait(item)
    except queue.Full:
        _drain(q)
        q.put_nowait(item)


def _drain(q: queue.Queue) -> None:
    while True:
        try:
            q.get_nowait()
        except queue.Empty:
            return
