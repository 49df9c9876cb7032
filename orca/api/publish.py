"""The operator's side of the network link: run one source and stream its HandFrames to a robot over gRPC.

Used by ``orca publish source=webcam to=ROBOT:50051`` and :class:`orca.api.publishers.MediaPipePublisher`.  The
source is the very component a pipeline would run (same config, same validation), so whatever works in
``orca run source=…`` on one machine works split across two.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Callable, Iterator, Mapping, Sequence
from typing import Any

from orca.core.types import HandFrame
from orca.errors import OrcaError
from orca.pipeline.component import Component, Inputs, RunContext


def make_source(name: str, overrides: Sequence[str] = (), params: Mapping[str, Any] | None = None) -> Component:
    """The ``source=<name>`` component with ``source.*`` overrides and extra ``params``, constructed, not started."""
    from omegaconf import OmegaConf

    from orca.config import compose, load_hand, to_dict
    from orca.pipeline import make_component
    from orca.pipeline.timing import RealClock

    cfg = compose([f"source={name}", *overrides])
    source_cfg = to_dict(cfg.source)
    if params:
        source_cfg = to_dict(OmegaConf.merge(OmegaConf.create(source_cfg), OmegaConf.create(dict(params))))
    ctx = RunContext(hand=load_hand(cfg), clock=RealClock())
    comp = make_component("source", source_cfg, ctx)
    if comp is None or "hand" not in comp.output_ports():
        raise OrcaError(f"source={name} gives no HandFrames to publish: use webcam, video, quest, quest_hts or manus")
    return comp


def paced_frames(source: Component, stop: threading.Event) -> Iterator[HandFrame | None]:
    """The HandFrames of a started ``source`` as they come (None where a read or step gave none), until ``stop``
    is set or the source finishes.  A stepped source (synthetic, replay) is paced at its own ``rate_hz`` (60 Hz
    if unset); a blocking one (webcam, Quest, gRPC) paces itself."""
    period = 1.0 / float(getattr(source.config, "rate_hz", None) or 60.0)
    next_step = time.monotonic()
    while not stop.is_set() and not source.finished():
        if source.blocking:
            out = source.read()
        else:
            now = time.monotonic()
            if now < next_step:
                time.sleep(next_step - now)
            next_step = max(next_step + period, time.monotonic() - period)
            out = source.step(Inputs({}, {}), time.monotonic())
        yield out.get("hand") if out else None


class Publisher:
    """Reads HandFrames from ``source`` and streams them to ``target`` ("host:port") until stopped."""

    def __init__(self, source: Component, target: str, *, token: str | None = None, **tls: Any) -> None:
        """``tls``: ``ca=`` (PEM roots that sign the robot's certificate), ``certfile=``/``keyfile=`` (a client
        certificate, for a robot started with ``source.client_ca``), ``tls=True`` (system roots)."""
        from orca.teleop.link import HandStreamClient

        self.source = source
        self.client = HandStreamClient(target, token=token, **tls)
        self._stop = threading.Event()
        self.published = 0

    def stop(self) -> None:
        self._stop.set()

    def run(
        self,
        duration_s: float | None = None,
        max_frames: int | None = None,
        on_status: Callable[[dict[str, float]], None] | None = None,
        status_period_s: float = 1.0,
    ) -> dict[str, float]:
        """Publish until ``duration_s``, ``max_frames``, the source finishing, :meth:`stop` or Ctrl-C."""
        self.source.start()
        self.client.start()
        t0 = next_status = time.monotonic()
        try:
            for frame in paced_frames(self.source, self._stop):
                now = time.monotonic()
                if duration_s is not None and now - t0 >= duration_s:
                    break
                if max_frames is not None and self.published >= max_frames:
                    break
                if frame is not None:
                    self.client.publish(frame)
                    self.published += 1
                if on_status is not None and now >= next_status:
                    next_status = now + status_period_s
                    on_status(self.stats(now - t0))
        except KeyboardInterrupt:
            pass
        finally:
            try:
                self.source.stop()
            finally:
                self._drain()
                self.client.stop()
        return self.stats(time.monotonic() - t0)

    def _drain(self, timeout_s: float = 0.5) -> None:
        """Give the last frame a moment to leave before the stream closes."""
        end = time.monotonic() + timeout_s
        while (
            self.client.connected.is_set()
            and self.client.counters.get("sent") < self.published
            and (time.monotonic() < end)
        ):
            if self.client.counters.get("sent") + self.client.counters.get("superseded") >= self.published:
                break
            time.sleep(0.01)

    def stats(self, elapsed_s: float) -> dict[str, float]:
        c = self.client.counters.snapshot()
        return {
            "published": float(self.published),
            "sent": c.get("sent", 0.0),
            "superseded": c.get("superseded", 0.0),
            "reconnects": c.get("disconnects", 0.0) + c.get("connect_timeouts", 0.0),
            "connected": float(self.client.connected.is_set()),
            "fps": self.published / elapsed_s if elapsed_s > 0 else 0.0,
            **{f"source_{k}": v for k, v in self.source.stats().items()},
        }
