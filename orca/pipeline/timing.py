"""Real-time plumbing: a precise sleep, a simulated clock, and a fixed-size latency ring buffer.

``time.sleep`` on Linux overshoots by 50–100 µs typically and by milliseconds under load; at 100 Hz a 1 ms p99 jitter
goal needs better.  :func:`sleep_until` sleeps coarsely to just before the deadline and spins the rest.
"""

from __future__ import annotations

import time

import numpy as np

from orca.pipeline.component import Clock


class RealClock(Clock):
    def time(self) -> float:
        return time.perf_counter()


class SimClock(Clock):
    """A clock that only moves when told: deterministic runs go as fast as the machine allows."""

    def __init__(self, start: float = 0.0) -> None:
        self._t = start

    def time(self) -> float:
        return self._t

    def advance(self, dt: float) -> None:
        self._t += dt

    def set(self, t: float) -> None:
        self._t = t


def sleep_until(deadline: float, spin_s: float = 0.001, clock=time.perf_counter) -> float:
    """Sleep until ``clock() >= deadline`` (seconds); the last ``spin_s`` are spun.  Returns the wake time."""
    remaining = deadline - clock()
    if remaining > spin_s:
        time.sleep(remaining - spin_s)
    now = clock()
    while now < deadline:
        now = clock()
    return now


class LatencyRing:
    """The last ``size`` samples (seconds) with percentile queries; O(1) append, no allocation per sample."""

    __slots__ = ("_buf", "_i", "_n", "count", "max", "total")

    def __init__(self, size: int = 4096) -> None:
        self._buf = np.zeros(size, dtype=np.float64)
        self._n = 0
        self._i = 0
        self.count = 0
        self.total = 0.0
        self.max = 0.0

    def add(self, seconds: float) -> None:
        self._buf[self._i] = seconds
        self._i = (self._i + 1) % self._buf.shape[0]
        if self._n < self._buf.shape[0]:
            self._n += 1
        self.count += 1
        self.total += seconds
        if seconds > self.max:
            self.max = seconds

    def values(self) -> np.ndarray:
        return self._buf[: self._n].copy()

    def percentile(self, q: float) -> float:
        if self._n == 0:
            return float("nan")
        return float(np.percentile(self._buf[: self._n], q))

    @property
    def mean(self) -> float:
        return self.total / self.count if self.count else float("nan")
