"""The base of the network sources (quest, quest_hts, manus, grpc): frames arrive on a server thread, the
newest frame of the wanted hand waits in a latest-value slot, ``read()`` hands it to the scheduler.

A subclass opens its socket in :meth:`StreamSource.start` (after ``super().start()``), calls :meth:`offer` for each
decoded frame, and closes the socket in :meth:`StreamSource.stop` (before ``super().stop()``).  Counts of received
and dropped input are in ``self.counters`` and come back from :meth:`stats`.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from orca.core.types import HandFrame
from orca.pipeline.component import Source
from orca.teleop._runtime import Counters, LatestSlot


class StreamSource(Source):
    outputs = {"hand": HandFrame}
    blocking = True
    #: how long read() waits for a frame before returning None (so the scheduler's thread can notice a stop)
    read_timeout_s = 0.1

    def start(self) -> None:
        self.counters = Counters()
        self._slot: LatestSlot[HandFrame] = LatestSlot(self.counters)

    def offer(self, frame: HandFrame) -> None:
        """A decoded frame: kept if it is the hand this source publishes (``config.hand``; 'any' takes both)."""
        if getattr(self.config, "hand", "any") in ("any", frame.handedness):
            self._slot.put(frame)
        else:
            self.counters.add("other_hand")

    def read(self) -> Mapping[str, Any] | None:
        frame = self._slot.take(timeout=self.read_timeout_s)
        return {"hand": frame} if frame is not None else None

    def stop(self) -> None:
        slot = getattr(self, "_slot", None)
        if slot is not None:
            slot.close()

    def stats(self) -> dict[str, float]:
        return self.counters.snapshot() if hasattr(self, "counters") else {}
