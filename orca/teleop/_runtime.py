"""Small thread-safe pieces every network/camera source shares: drop counters and a latest-value slot.

Bad input never crashes a source; it is dropped and counted under a reason (``malformed``, ``nan``, ``stale``, …),
and :meth:`Counters.snapshot` is what the source returns from ``Component.stats()``, so the run summary says how
many frames were dropped and why.  :class:`LatestSlot` is the hand-off between a server thread and the
scheduler's read thread: the newest value wins, and an overwritten value is counted, never queued.
"""

from __future__ import annotations

import ipaddress
import threading
from collections import Counter
from typing import Generic, TypeVar

T = TypeVar("T")


def is_loopback(host: str) -> bool:
    """True for an interface only this machine reaches (127.0.0.0/8, ::1, localhost)."""
    if host == "localhost":
        return True
    try:
        return ipaddress.ip_address(host.strip("[]")).is_loopback
    except ValueError:
        return False  # a host name other than localhost: it may resolve to anything


class Counters:
    """Named event counts (``received``, ``dropped_<reason>``), safe to bump from any thread."""

    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._counts: Counter[str] = Counter()

    def add(self, name: str, n: int = 1) -> None:
        with self._lock:
            self._counts[name] += n

    def drop(self, reason: str, n: int = 1) -> None:
        """Count one dropped input under ``dropped_<reason>``."""
        self.add(f"dropped_{reason}", n)

    def get(self, name: str) -> int:
        with self._lock:
            return self._counts[name]

    @property
    def dropped(self) -> int:
        with self._lock:
            return sum(v for k, v in self._counts.items() if k.startswith("dropped_"))

    def snapshot(self) -> dict[str, float]:
        with self._lock:
            out = {k: float(v) for k, v in sorted(self._counts.items())}
        out["dropped"] = float(sum(v for k, v in out.items() if k.startswith("dropped_")))
        return out


class LatestSlot(Generic[T]):
    """One value, newest wins.  ``put`` never blocks; ``take`` waits (up to a timeout) for a value not yet taken."""

    def __init__(self, counters: Counters | None = None) -> None:
        self._cond = threading.Condition()
        self._value: T | None = None
        self._fresh = False
        self._closed = False
        self._counters = counters

    def put(self, value: T) -> None:
        with self._cond:
            if self._fresh and self._counters is not None:
                self._counters.add("superseded")  # a newer frame replaced one the pipeline had not read yet
            self._value = value
            self._fresh = True
            self._cond.notify_all()

    def take(self, timeout: float | None = 0.1) -> T | None:
        """The newest value not taken before, or None after ``timeout`` seconds (or once closed)."""
        with self._cond:
            if not self._fresh and not self._closed:
                self._cond.wait(timeout)
            if not self._fresh:
                return None
            self._fresh = False
            return self._value

    def close(self) -> None:
        """Wake any waiter; later ``take`` calls return at once."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()
