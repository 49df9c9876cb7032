"""Source ``manus``: Manus gloves through a ZeroMQ bridge (orca's typed v1 frame, or the Bidex SDKClient CSV).

``protocol=orca``: run ``bridges/manus`` (built against your licensed SDK); it publishes v1 frames on
``tcp://127.0.0.1:5570`` and this source subscribes.  ``protocol=bidex``: an existing Bidex ``SDKClient`` pushes
CSV on port 8000 and this source pulls.  Either way only the newest frame per glove counts.
"""

from __future__ import annotations

import threading
import time
from typing import Any, Literal

from pydantic import Field

from orca.core.types import HandFrame
from orca.pipeline.component import ComponentConfig
from orca.pipeline.registry import register
from orca.tracking.stream import StreamSource


class ManusConfig(ComponentConfig):
    protocol: Literal["orca", "bidex"] = Field("orca", description="orca = the typed v1 bridge; bidex = SDKClient CSV")
    endpoint: str | None = Field(
        None, description="ZeroMQ endpoint; default tcp://127.0.0.1:5570 (orca) / :8000 (bidex)"
    )
    hand: Literal["right", "left"] = "right"
    glove_ids: dict[str, str] = Field(default_factory=dict, description="bidex: {right: <serial>, left: <serial>}")
    bidex_layout: Literal["windows", "linux"] = Field("windows", description="bidex: the SDK's node order")
    max_age_s: float = Field(0.2, gt=0, description="drop frames older than this (bridge clock vs host)")
    max_message_bytes: int = Field(64 * 1024, ge=1024, description="drop (and count) larger messages")


#: what libzmq itself refuses: it closes the connection of a peer that sends more, so this only bounds memory
#: (RCVHWM x this); the much smaller ``max_message_bytes`` is enforced here, one message at a time
_ZMQ_MAX_MESSAGE_BYTES = 16 * 1024 * 1024


@register("source", "manus")
class ManusSource(StreamSource):
    """Manus raw skeleton → 21 landmarks (by chain and joint type) + wrist pose → HandFrames."""

    Config = ManusConfig
    config: ManusConfig

    def start(self) -> None:
        import zmq

        from orca.teleop.webxr import ClockMap

        super().start()
        self._clock = ClockMap()
        self._last_seq: dict[int, tuple[int, int]] = {}
        self._ctx: Any = zmq.Context.instance()  # (pyzmq's Context is generic over its socket type)
        if self.config.protocol == "orca":
            self._sock = self._ctx.socket(zmq.SUB)
            self._sock.setsockopt(zmq.SUBSCRIBE, b"")
            endpoint = self.config.endpoint or "tcp://127.0.0.1:5570"
        else:
            self._sock = self._ctx.socket(zmq.PULL)
            endpoint = self.config.endpoint or "tcp://127.0.0.1:8000"
        self._sock.setsockopt(zmq.RCVHWM, 64)
        self._sock.setsockopt(zmq.LINGER, 0)
        # not max_message_bytes: libzmq drops the whole connection on a larger message, and a PUB or PUSH peer's
        # reconnect then loses the stream (0 of the next 300 good frames arrived); one oversize message is one drop
        self._sock.setsockopt(zmq.MAXMSGSIZE, max(_ZMQ_MAX_MESSAGE_BYTES, self.config.max_message_bytes))
        self._sock.connect(endpoint)
        self.endpoint = endpoint
        self._running = True
        self._thread = threading.Thread(target=self._serve, name="orca-manus", daemon=True)
        self._thread.start()

    def _serve(self) -> None:
        import zmq

        poller = zmq.Poller()
        poller.register(self._sock, zmq.POLLIN)
        while self._running:
            if not poller.poll(100):
                continue
            try:
                data = self._sock.recv(zmq.NOBLOCK)
            except zmq.Again:
                continue
            except zmq.ZMQError:
                break
            self.counters.add("messages")
            if len(data) > self.config.max_message_bytes:
                self.counters.drop("oversize")
                continue
            self._handle(data)
        self._sock.close(0)

    def _handle(self, data: bytes) -> None:
        from orca.teleop.manus import FrameError

        try:
            frame = self._decode_orca(data) if self.config.protocol == "orca" else self._decode_bidex(data)
        except FrameError as e:
            self.counters.drop(e.reason)
            return
        if frame is not None:
            self.offer(frame)

    def _finish(self, points, side, world: bool, source_time: float) -> HandFrame:
        from orca.teleop.landmarks import hand_frame
        from orca.teleop.manus import FrameError

        try:
            frame = hand_frame(points, side, source=self.name, source_time=source_time, receive_time=self.ctx.now(),
                               world=world)  # fmt: skip
        except ValueError:
            raise FrameError("degenerate", "the hand's palm is degenerate") from None
        self.counters.add("frames")
        return frame

    def _decode_orca(self, data: bytes) -> HandFrame | None:
        from orca.teleop.manus import FrameError, decode_frame, landmarks_from_nodes

        f = decode_frame(data)
        last = self._last_seq.get(f.glove_id)
        if last is not None and f.t_publish_ns <= last[0]:
            raise FrameError("out_of_order", "an older or repeated frame")  # ordered by the bridge's clock
        if last is not None and f.sequence != (last[1] + 1) & 0xFFFFFFFF:
            self.counters.add("sequence_gaps")  # frames lost between the bridge and here (or a bridge restart)
        host = time.time()
        source_time, late = self._clock.update(f.t_publish_ns * 1e-9, host)
        if late > self.config.max_age_s:
            raise FrameError("stale", "the frame arrived late")
        points, _ = landmarks_from_nodes(f.chains, f.joints, f.positions)
        frame = self._finish(points, f.side, f.world, source_time)
        self._last_seq[f.glove_id] = (f.t_publish_ns, f.sequence)  # only accepted frames move the order on
        return frame

    def _decode_bidex(self, data: bytes) -> HandFrame | None:
        from orca.teleop.manus import BIDEX_LAYOUTS, FrameError, parse_bidex

        try:
            text = data.decode("utf-8")
        except UnicodeDecodeError:
            raise FrameError("malformed", "not UTF-8 text") from None
        gloves = parse_bidex(text)
        sides = {serial.lower(): side for side, serial in self.config.glove_ids.items()}
        layout = list(BIDEX_LAYOUTS[self.config.bidex_layout])
        newest = None
        for serial, values in gloves:
            side = sides.get(serial)
            if side is None:
                if sides or len(gloves) > 1:
                    self.counters.drop("unknown_glove")
                    continue
                side = self.config.hand  # one glove and no ids given: it is the configured hand
            if side != self.config.hand:
                self.counters.add("other_hand")
                continue
            newest = self._finish(values[layout, :3], side, True, time.time())  # world positions
        return newest

    def stop(self) -> None:
        super().stop()
        if getattr(self, "_running", False):
            self._running = False
            self._thread.join(timeout=2.0)
