"""Motor buses: request/response transactions over a :class:`~orca.hardware.link.SerialLink`.

One class per family, same shape: ``ping``, ``read``, ``write``, ``sync_read``, ``sync_write`` (+ Dynamixel
``fast_sync_read``, ``bulk_read``, ``bulk_write``, ``reboot``).  Replies are matched by motor id; a reply that is
missing or fails its CRC/checksum is retried (``retries`` times) and counted in :class:`BusStats`, so a noisy
cable shows up as a number in ``orca doctor`` and in run summaries instead of as a frozen finger.

Every status packet's error byte is kept in :attr:`Bus.alerts` (Dynamixel Alert bit / Feetech status bits) for the
safety layer to act on.

**Split-phase reads.**  ``begin_sync_read`` / ``begin_fast_sync_read`` / ``begin_fast_bulk_read`` put a request
(with reply-less packets ahead of it, e.g. the goals) on the wire and return at once; :meth:`Bus.finish` collects
and validates the reply later, against the deadline set when the request was sent, with the same retries as the
blocking calls (which are ``begin_*`` + ``finish``).  While a read is in flight the wire belongs to it: any other
transaction first collects that reply (kept for ``finish``), so a reply is never taken as another request's.
"""

from __future__ import annotations

import abc
import os
import time
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

from orca.errors import OrcaError
from orca.hardware.link import SerialLink
from orca.hardware.protocol import dynamixel as dxl
from orca.hardware.protocol import feetech as ft


class MotorStatusError(OrcaError):
    """A motor answered with an error number (bad address, range, EEPROM locked...)."""


@dataclass
class BusStats:
    """Counters that cannot drift: what went over the wire and what went wrong."""

    transactions: int = 0
    timeouts: int = 0
    corrupt: int = 0
    retries: int = 0
    recovered: int = 0
    missing_replies: int = 0
    motor_errors: int = 0
    #: well-formed packets that are not the answer to the request (wrong length or layout: a late reply to an
    #: earlier request): refused, and the wait for the real answer goes on
    rejected: int = 0

    def as_dict(self) -> dict[str, int]:
        return dict(self.__dict__)


@dataclass
class SyncResult:
    """Data per motor id that answered, plus the error byte each one sent."""

    data: dict[int, bytes] = field(default_factory=dict)
    errors: dict[int, int] = field(default_factory=dict)
    #: FAST_SYNC_READ: the reply body (ERR ID DATA CRC per motor, last CRC dropped) when every motor answered
    raw: bytes | None = None

    def missing(self, ids: Iterable[int]) -> list[int]:
        return [i for i in ids if i not in self.data]


@dataclass
class _Flight:
    """A request on the wire whose reply is not collected yet."""

    expect: list[int]
    deadline: float
    fast: bool
    reply_len: int | Mapping[int, int] | None
    #: what the collected replies become (validation of the layout, retries of the missing ids)
    then: Callable[[dict[int, tuple[int, bytes]]], SyncResult] | None = None


class Bus(abc.ABC):
    """What both families share: the link, deadlines, reply collection, retries and statistics."""

    family: str = ""

    def __init__(
        self,
        port: str,
        baudrate: int,
        *,
        retries: int = 2,
        timeout_margin_s: float | None = None,
        max_return_delay_s: float = 0.0005,
        link: SerialLink | None = None,
    ) -> None:
        self.link = link or SerialLink(port, baudrate)
        self.retries = retries
        #: extra wait beyond the wire time for a reply; ORCA_BUS_TIMEOUT_MARGIN_S raises it on slow hosts (CI)
        floor = float(os.environ.get("ORCA_BUS_TIMEOUT_MARGIN_S", "0") or 0)
        self.timeout_margin_s = max(0.025 if timeout_margin_s is None else timeout_margin_s, floor)
        self.max_return_delay_s = max_return_delay_s
        self.stats = BusStats()
        self.alerts: dict[int, int] = {}
        #: perf_counter() of the last packet put on the wire (the motors' bus watchdog counts silence from it)
        self.last_write = 0.0
        #: a silence longer than this (s) between two writes sets :attr:`quiet_seen` (0 = not watched)
        self.quiet_after_s = 0.0
        #: the bus was silent long enough for the motors' watchdog to stop them (cleared by whoever re-arms it)
        self.quiet_seen = False
        self._rx = bytearray()
        self._flight: _Flight | None = None
        self._settled: SyncResult | None = None

    # --- lifecycle -------------------------------------------------------------------------------------
    def open(self) -> None:
        dxl.warm_up()
        self.link.open()
        from orca.hardware.link import latency_timer_ms

        timer = latency_timer_ms(self.link.port)
        if timer:  # an FTDI adapter holds replies up to its latency timer: wait at least twice that
            self.timeout_margin_s = max(self.timeout_margin_s, 2e-3 * timer + 0.005)

    def close(self) -> None:
        self._flight = self._settled = None
        self.link.close()

    @property
    def port(self) -> str:
        return self.link.port

    @property
    def baudrate(self) -> int:
        return self.link.baudrate

    def set_baudrate(self, baudrate: int) -> None:
        self.link.set_baudrate(baudrate)

    def __enter__(self) -> Bus:
        self.open()
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- family hooks: the packet codec ----------------------------------------------------------------
    @abc.abstractmethod
    def _parse(self, buf: bytearray, start: int, fast: bool) -> tuple[int, object, int]:
        """Next packet in ``buf[start:]`` (the protocol module's ``parse``)."""

    @abc.abstractmethod
    def _instruction(self, motor_id: int, inst: int, params: bytes) -> bytes:
        """An instruction packet."""

    @abc.abstractmethod
    def _status_size(self, nparams: int) -> int:
        """Bytes of a status packet carrying ``nparams`` params."""

    @abc.abstractmethod
    def _sync_read_packet(self, ids: Sequence[int], address: int, length: int) -> bytes:
        """The SYNC_READ instruction for ``ids``."""

    # --- per-family transactions (the motor layer calls these on any bus) ------------------------------
    @abc.abstractmethod
    def read(self, motor_id: int, address: int, length: int) -> bytes | None:
        """READ ``length`` bytes at ``address``; None when the motor did not answer."""

    @abc.abstractmethod
    def write(self, motor_id: int, address: int, data: bytes, *, ack: bool = True) -> bool:
        """WRITE ``data`` at ``address``; False when (with ``ack``) the motor did not answer."""

    @abc.abstractmethod
    def sync_write(self, address: int, length: int, data: Mapping[int, bytes]) -> None:
        """SYNC_WRITE the same register on many motors (no reply)."""

    @abc.abstractmethod
    def reboot(self, motor_id: int) -> bool:
        """REBOOT one motor; False where it did not answer or the family has no reboot."""

    # --- shared transactions ---------------------------------------------------------------------------
    def _unicast(self, motor_id: int, inst: int, params: bytes, reply_params: int) -> tuple[int, bytes] | None:
        """One instruction to one motor and its status packet, retried; None when it never answered."""
        pkt = self._instruction(motor_id, inst, params)
        for attempt in range(self.retries + 1):
            got = self._exchange(pkt, (motor_id,), self._status_size(reply_params), reply_len=reply_params)
            if motor_id in got:
                if attempt:
                    self.stats.recovered += 1
                return got[motor_id]
            if attempt < self.retries:
                self.stats.retries += 1
        return None

    def sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> SyncResult:
        """SYNC_READ ``length`` bytes at ``address`` from every id; missing replies are retried (only those)."""
        return self._complete(self._sync_read_flight(ids, address, length, prefix))

    def begin_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> None:
        """The first attempt of :meth:`sync_read` goes on the wire; :meth:`finish` collects it (and retries)."""
        self._begin(self._sync_read_flight(ids, address, length, prefix))

    def _sync_read_flight(self, ids: Sequence[int], address: int, length: int, prefix: bytes) -> _Flight:
        todo = list(ids)
        pkt = self._sync_read_packet(todo, address, length)
        flight = self._request(pkt, todo, len(todo) * self._status_size(length), prefix=prefix, reply_len=length)
        flight.then = lambda got: self._sync_read_rest(got, todo, address, length)
        return flight

    def _sync_read_rest(self, got: dict[int, tuple[int, bytes]], ids: list[int], address: int,
                        length: int) -> SyncResult:  # fmt: skip
        out = SyncResult()
        todo = ids
        attempt = 0
        while True:
            for i, (err, data) in got.items():
                if len(data) == length:
                    out.data[i] = data
                    out.errors[i] = err
            todo = [i for i in todo if i not in out.data]
            if not todo:
                if attempt:
                    self.stats.recovered += 1
                return out
            if attempt >= self.retries:
                return out
            self.stats.retries += 1
            attempt += 1
            pkt = self._sync_read_packet(todo, address, length)
            got = self._exchange(pkt, todo, len(todo) * self._status_size(length), reply_len=length)

    @abc.abstractmethod
    def fast_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> SyncResult:
        """The family's fastest read of one block from every id (Dynamixel FAST_SYNC_READ, else SYNC_READ)."""

    @abc.abstractmethod
    def begin_fast_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> None:
        """:meth:`fast_sync_read`, split phase."""

    # --- split phase -----------------------------------------------------------------------------------
    @property
    def in_flight(self) -> bool:
        """Whether a split-phase read awaits :meth:`finish`."""
        return self._flight is not None or self._settled is not None

    def _complete(self, flight: _Flight) -> SyncResult:
        """A blocking read: collect its reply now (a split-phase read in flight was settled by ``_request`` and
        stays there for its own :meth:`finish`)."""
        got = self._collect(flight)
        return flight.then(got) if flight.then is not None else SyncResult()

    def _begin(self, flight: _Flight) -> None:
        self._settled = None  # an earlier read nobody finished: superseded
        self._flight = flight

    def finish(self) -> SyncResult:
        """Collect the reply of the split-phase read in flight (waiting at most until the deadline set when it was
        sent), validated and retried as the blocking read would be."""
        if self._settled is not None:
            out, self._settled = self._settled, None
            return out
        flight, self._flight = self._flight, None
        if flight is None:
            raise RuntimeError("Bus.finish() without a read in flight (call a begin_* first)")
        return self._complete(flight)

    def settle(self) -> None:
        """Another transaction needs the wire: collect the reply in flight first and keep it for :meth:`finish`."""
        flight, self._flight = self._flight, None
        if flight is not None:
            self._settled = self._complete(flight)

    def ping(self, motor_id: int, *, retries: int | None = None) -> tuple[int, int] | None:
        """``(model_number, firmware)`` or None if nothing answers."""
        saved = self.retries
        if retries is not None:
            self.retries = retries
        try:
            return self._ping(motor_id)
        finally:
            self.retries = saved

    @abc.abstractmethod
    def _ping(self, motor_id: int) -> tuple[int, int] | None: ...

    # --- transactions ----------------------------------------------------------------------------------
    def _deadline(self, tx_bytes: int, rx_bytes: int, replies: int) -> float:
        wire = (tx_bytes + rx_bytes) * self.link.byte_time
        return time.perf_counter() + wire + replies * self.max_return_delay_s + self.timeout_margin_s

    def send(self, packet: bytes) -> None:
        """Put a packet that gets no reply on the wire (SYNC_WRITE, broadcast)."""
        self.settle()
        self.stats.transactions += 1
        self.link.write(packet)
        self._wrote()

    def _wrote(self) -> None:
        now = time.perf_counter()
        if self.quiet_after_s and now - self.last_write > self.quiet_after_s:
            self.quiet_seen = True
        self.last_write = now

    def _exchange(
        self,
        packet: bytes,
        expect: Sequence[int],
        rx_bytes: int,
        *,
        fast: bool = False,
        prefix: bytes = b"",
        reply_len: int | Mapping[int, int] | None = None,
    ) -> dict[int, tuple[int, bytes]]:
        """Send ``prefix + packet`` in one write and collect one status packet per id in ``expect``.

        Replies are matched by id *and* shape: ``reply_len`` is the params length each status packet must have (per
        id, or one for all; a status carrying an error number may come without data), for a fast read the length
        of the whole body.  A packet of another shape is the late answer to an earlier request: it is counted in
        ``stats.rejected`` and never returned, so its bytes are never decoded with this request's layout.

        ``prefix`` holds packets that get no reply (a SYNC_WRITE of goals): sending them in the same write as the
        read request saves a USB transfer (and a scheduler wake-up) per tick; the wire carries them back to back.
        """
        return self._collect(self._request(packet, expect, rx_bytes, fast=fast, prefix=prefix, reply_len=reply_len))

    def _request(
        self,
        packet: bytes,
        expect: Sequence[int],
        rx_bytes: int,
        *,
        fast: bool = False,
        prefix: bytes = b"",
        reply_len: int | Mapping[int, int] | None = None,
    ) -> _Flight:
        """The sending half of :meth:`_exchange`: the reply's deadline counts from now."""
        self.settle()  # a split-phase reply still on its way is collected first: it must not answer this request
        self.stats.transactions += 1 + bool(prefix)
        if self._rx:
            self._rx.clear()
        self.link.write(prefix + packet if prefix else packet)
        self._wrote()
        deadline = self._deadline(len(prefix) + len(packet), rx_bytes, len(expect))
        return _Flight(list(expect), deadline, fast, reply_len)

    def _collect(self, flight: _Flight) -> dict[int, tuple[int, bytes]]:
        """The receiving half of :meth:`_exchange`: one status packet per expected id, until the deadline."""
        expect, deadline, fast, reply_len = flight.expect, flight.deadline, flight.fast, flight.reply_len
        if not expect:
            return {}
        want = set(expect)
        got: dict[int, tuple[int, bytes]] = {}
        buf = self._rx
        start = 0
        while True:
            result, pkt, nxt = self._parse(buf, start, fast)
            if result == 1:
                start = nxt
                pid = pkt.id  # type: ignore[attr-defined]
                if not self._is_status(pkt):
                    continue
                if fast and pid == dxl.BROADCAST_ID:
                    if reply_len is not None and 1 + len(pkt.params) != reply_len:  # type: ignore[attr-defined]
                        self.stats.rejected += 1
                        continue
                    got[dxl.BROADCAST_ID] = (pkt.error, pkt.params)  # type: ignore[attr-defined]
                    break
                if pid in want and pid not in got:
                    n = reply_len.get(pid) if isinstance(reply_len, Mapping) else reply_len
                    size = len(pkt.params)  # type: ignore[attr-defined]
                    if n is not None and size != n and not (size == 0 and pkt.error):  # type: ignore[attr-defined]
                        self.stats.rejected += 1
                        continue
                    got[pid] = (pkt.error, pkt.params)  # type: ignore[attr-defined]
                    if len(got) == len(want):
                        break
                continue
            if result == 2:
                self.stats.corrupt += 1
                start = nxt
                continue
            # need more bytes: keep from the possible header start, then wait for the wire
            if nxt:
                del buf[:nxt]
            start = 0
            if not self.link.read_available(buf, deadline):
                break
        del buf[:start]
        if len(got) < len(want) and not (fast and dxl.BROADCAST_ID in got):
            self.stats.timeouts += 1
            self.stats.missing_replies += len(want) - len(got)
            self._rx.clear()
            self.link.drain()
        for i, (err, _) in got.items():
            self._note_error(i, err)
        return got

    def _is_status(self, pkt: object) -> bool:
        """Whether a parsed packet is a status packet (Feetech status and instruction packets look alike)."""
        return True

    def _note_error(self, motor_id: int, err: int) -> None:
        if err:
            self.alerts[motor_id] = err
        else:
            self.alerts.pop(motor_id, None)


class DynamixelBus(Bus):
    """Dynamixel Protocol 2.0."""

    family = "dynamixel"

    def __init__(self, *args: object, **kwargs: object) -> None:
        super().__init__(*args, **kwargs)  # type: ignore[arg-type]
        self._fast_packets: dict[tuple[int, int, tuple[int, ...]], bytes] = {}

    def _parse(self, buf: bytearray, start: int, fast: bool) -> tuple[int, object, int]:
        return dxl.parse(buf, start, fast=fast)

    def _is_status(self, pkt: object) -> bool:
        return pkt.inst == dxl.STATUS  # type: ignore[attr-defined]

    def _note_error(self, motor_id: int, err: int) -> None:
        if motor_id == dxl.BROADCAST_ID:
            return
        super()._note_error(motor_id, err & dxl.ERR_ALERT)
        if err & 0x7F:
            self.stats.motor_errors += 1

    @staticmethod
    def _check(motor_id: int, err: int, what: str) -> None:
        num = err & 0x7F
        if num:
            raise MotorStatusError(
                f"motor {motor_id} refused {what}: {dxl.ERROR_NAMES.get(num, f'error {num}')} "
                + ("(EEPROM settings can only change with torque off)" if num == dxl.ERR_ACCESS else "")
                + (
                    "(a hardware error is latched: `orca doctor` names it; orca reboots the motor once it is safe)"
                    if num == dxl.ERR_RESULT_FAIL
                    else ""
                )
            )

    def _instruction(self, motor_id: int, inst: int, params: bytes) -> bytes:
        return dxl.instruction(motor_id, inst, params)

    def _status_size(self, nparams: int) -> int:
        return dxl.status_size(nparams)

    def _sync_read_packet(self, ids: Sequence[int], address: int, length: int) -> bytes:
        return dxl.instruction(dxl.BROADCAST_ID, dxl.SYNC_READ, dxl.read_params(address, length) + bytes(ids))

    def _ping(self, motor_id: int) -> tuple[int, int] | None:
        r = self._unicast(motor_id, dxl.PING, b"", 3)
        if r is None or len(r[1]) < 3:
            return None
        p = r[1]
        return p[0] | (p[1] << 8), p[2]

    def broadcast_ping(self, max_id: int = 32, window_s: float = 0.05) -> dict[int, tuple[int, int]]:
        """Every motor on the bus: ``{id: (model_number, firmware)}``."""
        self.settle()
        self.stats.transactions += 1
        self.link.write(dxl.instruction(dxl.BROADCAST_ID, dxl.PING))
        deadline = time.perf_counter() + window_s + max_id * (14 * self.link.byte_time + self.max_return_delay_s)
        buf = bytearray()
        out: dict[int, tuple[int, int]] = {}
        while self.link.read_available(buf, deadline):
            pass
        start = 0
        while True:
            result, pkt, nxt = dxl.parse(buf, start)
            if result == 0:
                break
            start = nxt
            if result == 2:
                self.stats.corrupt += 1
                continue
            assert pkt is not None
            if len(pkt.params) >= 3:
                out[pkt.id] = (pkt.params[0] | (pkt.params[1] << 8), pkt.params[2])
        return out

    def read(self, motor_id: int, address: int, length: int) -> bytes | None:
        r = self._unicast(motor_id, dxl.READ, dxl.read_params(address, length), length)
        if r is None:
            return None
        self._check(motor_id, r[0], f"a read of {length} bytes at {address}")
        return r[1] if len(r[1]) == length else None

    def write(self, motor_id: int, address: int, data: bytes, *, ack: bool = True) -> bool:
        """Write and (with ``ack``) wait for the status packet; False when the motor did not answer."""
        params = dxl.u16(address) + bytes(data)
        if not ack:
            self.send(dxl.instruction(motor_id, dxl.WRITE, params))
            return True
        r = self._unicast(motor_id, dxl.WRITE, params, 0)
        if r is None:
            return False
        self._check(motor_id, r[0], f"a write at {address}")
        return True

    def fast_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> SyncResult:
        """FAST_SYNC_READ: one packet for all ids (firmware v46+ on X330); falls back to SYNC_READ on failure."""
        return self._complete(self._fast_sync_flight(ids, address, length, prefix))

    def begin_fast_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> None:
        """:meth:`fast_sync_read`, split phase (see :meth:`Bus.finish`)."""
        self._begin(self._fast_sync_flight(ids, address, length, prefix))

    def _fast_sync_flight(self, ids: Sequence[int], address: int, length: int, prefix: bytes) -> _Flight:
        key = (address, length, tuple(ids))
        pkt = self._fast_packets.get(key)
        if pkt is None:  # the same request goes out every tick: build it once
            params = dxl.read_params(address, length) + bytes(ids)
            pkt = self._fast_packets[key] = dxl.instruction(dxl.BROADCAST_ID, dxl.FAST_SYNC_READ, params)
        body = (4 + length) * len(ids) - 2
        todo = list(ids)
        flight = self._request(pkt, todo, dxl.fast_status_size([length] * len(ids)), fast=True, prefix=prefix,
                               reply_len=body)  # fmt: skip
        flight.then = lambda got: self._fast_sync_rest(got, todo, address, length)
        return flight

    def _fast_sync_rest(self, got: dict[int, tuple[int, bytes]], ids: list[int], address: int,
                        length: int) -> SyncResult:  # fmt: skip
        out = SyncResult()
        if dxl.BROADCAST_ID in got:
            self._take_fast(got[dxl.BROADCAST_ID], list(ids), length, out)
        missing = out.missing(ids)
        if missing:
            self.stats.retries += 1
            rest = self.sync_read(missing, address, length)
            if not rest.missing(missing):
                self.stats.recovered += 1
            out.data.update(rest.data)
            out.errors.update(rest.errors)
        return out

    def _take_fast(self, reply: tuple[int, bytes], ids: list[int], lengths: int | list[int], out: SyncResult) -> None:
        """Accept a fast read's body only with exactly the layout asked for: every motor in the order of the
        request with its own length (a reply of another request split with this layout is garbage)."""
        err0, params = reply
        body = bytes((err0,)) + params
        entries = dxl.split_fast(body, lengths)
        if [i for _, i, _ in entries] != ids:
            self.stats.rejected += 1
            return
        out.raw = body
        for err, i, data in entries:
            out.data[i] = data
            out.errors[i] = err
            self._note_error(i, err)

    def fast_bulk_read(self, items: Sequence[tuple[int, int, int]], *, prefix: bytes = b"") -> SyncResult:
        """FAST_BULK_READ: (id, address, length) per motor, answered in one packet; no retry (callers fall back)."""
        return self._complete(self._fast_bulk_flight(items, prefix))

    def begin_fast_bulk_read(self, items: Sequence[tuple[int, int, int]], *, prefix: bytes = b"") -> None:
        """:meth:`fast_bulk_read`, split phase (see :meth:`Bus.finish`)."""
        self._begin(self._fast_bulk_flight(items, prefix))

    def _fast_bulk_flight(self, items: Sequence[tuple[int, int, int]], prefix: bytes) -> _Flight:
        key = (0x9A, 0, tuple(items))
        pkt = self._fast_packets.get(key)  # type: ignore[arg-type]
        if pkt is None:
            params = b"".join(bytes((i,)) + dxl.read_params(a, n) for i, a, n in items)
            pkt = self._fast_packets[key] = dxl.instruction(dxl.BROADCAST_ID, dxl.FAST_BULK_READ, params)  # type: ignore[index]
        lengths = [n for _, _, n in items]
        ids = [i for i, _, _ in items]
        flight = self._request(pkt, ids, dxl.fast_status_size(lengths), fast=True, prefix=prefix,
                               reply_len=sum(4 + n for n in lengths) - 2)  # fmt: skip

        def then(got: dict[int, tuple[int, bytes]]) -> SyncResult:
            out = SyncResult()
            if dxl.BROADCAST_ID in got:
                self._take_fast(got[dxl.BROADCAST_ID], ids, lengths, out)
            return out

        flight.then = then
        return flight

    def bulk_read(self, items: Sequence[tuple[int, int, int]]) -> SyncResult:
        """BULK_READ: a different (address, length) per id."""
        out = SyncResult()
        todo = list(items)
        for attempt in range(self.retries + 1):
            params = b"".join(bytes((i,)) + dxl.read_params(a, n) for i, a, n in todo)
            pkt = dxl.instruction(dxl.BROADCAST_ID, dxl.BULK_READ, params)
            got = self._exchange(pkt, [i for i, _, _ in todo], sum(dxl.status_size(n) for _, _, n in todo),
                                 reply_len={i: n for i, _, n in todo})  # fmt: skip
            for i, _a, n in todo:
                if i in got and len(got[i][1]) == n:
                    out.data[i], out.errors[i] = got[i][1], got[i][0]
            todo = [t for t in todo if t[0] not in out.data]
            if not todo:
                if attempt:
                    self.stats.recovered += 1
                break
            if attempt < self.retries:
                self.stats.retries += 1
        return out

    def sync_write(self, address: int, length: int, data: Mapping[int, bytes]) -> None:
        """SYNC_WRITE the same register on many motors (no reply)."""
        body = b"".join(bytes((i,)) + d for i, d in data.items())
        self.send(dxl.instruction(dxl.BROADCAST_ID, dxl.SYNC_WRITE, dxl.u16(address) + dxl.u16(length) + body))

    def bulk_write(self, items: Sequence[tuple[int, int, bytes]]) -> None:
        body = b"".join(bytes((i,)) + dxl.u16(a) + dxl.u16(len(d)) + d for i, a, d in items)
        self.send(dxl.instruction(dxl.BROADCAST_ID, dxl.BULK_WRITE, body))

    def reboot(self, motor_id: int) -> bool:
        r = self._unicast(motor_id, dxl.REBOOT, b"", 0)
        return r is not None


class FeetechBus(Bus):
    """Feetech STS/HLS (SCS-style protocol, little-endian)."""

    family = "feetech"

    def _parse(self, buf: bytearray, start: int, fast: bool) -> tuple[int, object, int]:
        return ft.parse(buf, start)

    def _instruction(self, motor_id: int, inst: int, params: bytes) -> bytes:
        return ft.instruction(motor_id, inst, params)

    def _status_size(self, nparams: int) -> int:
        return ft.status_size(nparams)

    def _sync_read_packet(self, ids: Sequence[int], address: int, length: int) -> bytes:
        return ft.instruction(ft.BROADCAST_ID, ft.SYNC_READ, bytes((address, length)) + bytes(ids))

    def _ping(self, motor_id: int) -> tuple[int, int] | None:
        """PING, then the model number at address 3 (as the Feetech SDK does)."""
        if self._unicast(motor_id, ft.PING, b"", 0) is None:
            return None
        r = self._unicast(motor_id, ft.READ, bytes((0, 5)), 5)
        if r is None or len(r[1]) < 5:
            return None
        p = r[1]
        return p[3] | (p[4] << 8), p[0]

    def read(self, motor_id: int, address: int, length: int) -> bytes | None:
        r = self._unicast(motor_id, ft.READ, bytes((address, length)), length)
        if r is None:
            return None
        return r[1] if len(r[1]) == length else None

    def write(self, motor_id: int, address: int, data: bytes, *, ack: bool = True) -> bool:
        params = bytes((address,)) + bytes(data)
        if not ack:
            self.send(ft.instruction(motor_id, ft.WRITE, params))
            return True
        return self._unicast(motor_id, ft.WRITE, params, 0) is not None

    def fast_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> SyncResult:
        return self.sync_read(ids, address, length, prefix=prefix)

    def begin_fast_sync_read(self, ids: Sequence[int], address: int, length: int, *, prefix: bytes = b"") -> None:
        self.begin_sync_read(ids, address, length, prefix=prefix)

    def sync_write(self, address: int, length: int, data: Mapping[int, bytes]) -> None:
        body = b"".join(bytes((i,)) + d for i, d in data.items())
        self.send(ft.instruction(ft.BROADCAST_ID, ft.SYNC_WRITE, bytes((address, length)) + body))

    def reboot(self, motor_id: int) -> bool:
        """Feetech has no REBOOT instruction; recovery re-enables torque instead (see the safety layer)."""
        return False


def make_bus(family: str, port: str, baudrate: int, **kw: object) -> Bus:
    if family == "dynamixel":
        return DynamixelBus(port, baudrate, **kw)
    if family == "feetech":
        return FeetechBus(port, baudrate, **kw)  # type: ignore[arg-type]
    raise ValueError(f"unknown motor family '{family}': use dynamixel or feetech")
