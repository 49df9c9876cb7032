"""A recorder's work off the pipeline's loop: the tap hands values to a thread and returns at once.

Encoding a camera frame or a scene for a viewer takes about a millisecond; done in the scheduler's tick it would
eat the loop's budget (the JSON+base64 recorder overran 49 times in 2 s).  ``conflate=True`` (live views) keeps
only the newest value of each stream, so a slow viewer shows the latest state and never builds up latency;
``conflate=False`` (files) keeps every value in order, up to ``max_pending``, and counts what it had to drop.
"""

from __future__ import annotations

import threading
from collections import deque
from collections.abc import Callable
from typing import Any

Handler = Callable[[str, Any, float], None]


class TapWorker:
    def __init__(self, handle: Handler, *, conflate: bool, max_pending: int = 4096, name: str = "orca-viz",
                 max_hz: float | None = None) -> None:  # fmt: skip
        self._handle = handle
        self.conflate = conflate
        #: a live view needs no more than a screen's rate; between batches the newest values accumulate
        self._min_period = 1.0 / max_hz if max_hz else 0.0
        self.max_pending = max_pending
        self._latest: dict[str, tuple[Any, float]] = {}
        self._queue: deque[tuple[str, Any, float]] = deque()
        self._cv = threading.Condition()
        self._closing = False
        self.dropped = 0
        self.handled = 0
        #: CPU seconds this thread spent handling values (what the view costs, whatever the machine's load)
        self.cpu_s = 0.0
        self.error: BaseException | None = None
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def put(self, stream: str, value: Any, t: float) -> None:
        with self._cv:
            if self.conflate:
                if stream in self._latest:
                    self.dropped += 1
                self._latest[stream] = (value, t)
            elif len(self._queue) >= self.max_pending:
                self.dropped += 1
                return
            else:
                self._queue.append((stream, value, t))
            self._cv.notify()

    def _take(self) -> list[tuple[str, Any, float]]:
        if self.conflate:
            items = [(s, v, t) for s, (v, t) in self._latest.items()]
            self._latest.clear()
        else:
            items = list(self._queue)
            self._queue.clear()
        return items

    def _run(self) -> None:
        import time

        while True:
            t_batch = time.monotonic()
            with self._cv:
                while not (self._latest or self._queue or self._closing):
                    self._cv.wait()
                items = self._take()
                if not items and self._closing:
                    return
            for stream, value, t in items:
                c0 = time.thread_time()
                try:
                    self._handle(stream, value, t)
                    self.handled += 1
                except Exception as e:  # noqa: BLE001 - reported by close(); the pipeline keeps running
                    self.error = self.error or e
                self.cpu_s += time.thread_time() - c0
                # hand the GIL back between values: the loop thread waits at most one value's work for it,
                # not the interpreter's whole switch interval (5 ms)
                time.sleep(0)
            if self._min_period and not self._closing:
                time.sleep(max(0.0, t_batch + self._min_period - time.monotonic()))

    def close(self, timeout: float | None = 10.0) -> None:
        """Handle what is pending, then stop the thread (``timeout=None``: however long that takes)."""
        with self._cv:
            self._closing = True
            self._cv.notify()
        self._thread.join(timeout)


class LogTap:
    """Forwards the ``orca`` loggers' records (warnings and above, as configured) to a worker as ``\\0log`` values.

    Each record gets a stream key of its own, so a conflating worker never merges two log lines.
    """

    def __init__(self, worker: TapWorker, logger_name: str = "orca") -> None:
        import logging

        worker_ref = worker
        self._n = 0

        class _Handler(logging.Handler):
            def emit(inner, record: logging.LogRecord) -> None:  # `inner`: the enclosing self is the tap
                self._n += 1
                level = record.levelname.lower()
                worker_ref.put(f"\0log{self._n}", (level, record.getMessage(), record.name), record.created)

        self._logger = logging.getLogger(logger_name)
        self._handler = _Handler()
        self._logger.addHandler(self._handler)

    def close(self) -> None:
        self._logger.removeHandler(self._handler)
