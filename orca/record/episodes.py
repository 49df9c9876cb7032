"""Episode control for recording sessions: start, save, discard-and-redo, stop — from keys or from code.

A recorder polls :class:`EpisodeControl` once per frame; anything may post to it (the keyboard listener below, a
test, a GUI).  The keyboard listener reads the terminal in cbreak mode on a thread of its own, only when stdin is
a terminal, so headless runs (CI, ``nohup``) are never blocked waiting for a key.

Keys: ``space``/``enter`` start an episode (when ``recorder.start=key``), ``→`` or ``s`` save the episode now,
``←`` or ``r`` discard it and record it again, ``esc`` or ``q`` stop the session (the episode in progress is
discarded; every saved one stays).
"""

from __future__ import annotations

import enum
import os
import queue
import select
import sys
import threading
from collections.abc import Callable
from typing import Any

KEY_HELP = "space: start  →/s: save episode  ←/r: discard & redo  esc/q: stop"


class Event(str, enum.Enum):
    START = "start"
    SAVE = "save"
    DISCARD = "discard"
    STOP = "stop"


class EpisodeControl:
    """A thread-safe queue of episode events."""

    def __init__(self) -> None:
        self._q: queue.SimpleQueue[Event] = queue.SimpleQueue()

    def post(self, event: Event | str) -> None:
        self._q.put(Event(event))

    def poll(self) -> list[Event]:
        out = []
        while True:
            try:
                out.append(self._q.get_nowait())
            except queue.Empty:
                return out


#: raw key sequences -> events
KEYMAP: dict[str, Event] = {
    " ": Event.START, "\n": Event.START, "\r": Event.START,
    "\x1b[C": Event.SAVE, "s": Event.SAVE,
    "\x1b[D": Event.DISCARD, "r": Event.DISCARD,
    "\x1b": Event.STOP, "q": Event.STOP,
}  # fmt: skip


def parse_keys(data: str) -> list[Event]:
    """Events in a chunk of terminal input (arrow keys arrive as escape sequences)."""
    events = []
    i = 0
    while i < len(data):
        if data.startswith("\x1b[", i) and i + 2 < len(data):
            seq = data[i : i + 3]
            if seq in KEYMAP:
                events.append(KEYMAP[seq])
            i += 3
            continue
        ch = data[i]
        ev = KEYMAP.get(ch) or KEYMAP.get(ch.lower())
        if ev is not None:
            events.append(ev)
        i += 1
    return events


class KeyboardEvents:
    """Posts key presses to an :class:`EpisodeControl` while active (a no-op when stdin is not a terminal)."""

    def __init__(self, control: EpisodeControl, stream=None, on_event: Callable[[Event], None] | None = None) -> None:
        self.control = control
        self.stream = stream if stream is not None else sys.stdin
        self.on_event = on_event
        self._thread: threading.Thread | None = None
        self._stop = threading.Event()
        self._saved_attrs: list[Any] | None = None  # termios.tcgetattr's list, restored on stop

    @property
    def available(self) -> bool:
        try:
            return self.stream.isatty()
        except (AttributeError, ValueError):
            return False

    def start(self) -> bool:
        """Start listening; False (and nothing started) when there is no terminal to listen to."""
        if not self.available or self._thread is not None:
            return False
        import termios
        import tty

        fd = self.stream.fileno()
        self._saved_attrs = termios.tcgetattr(fd)
        tty.setcbreak(fd)
        self._thread = threading.Thread(target=self._run, args=(fd,), name="orca-keys", daemon=True)
        self._thread.start()
        return True

    def _run(self, fd: int) -> None:
        while not self._stop.is_set():
            ready, _, _ = select.select([fd], [], [], 0.1)
            if not ready:
                continue
            try:
                data = os.read(fd, 32).decode(errors="ignore")
            except OSError:
                return
            if data == "\x1b":  # a lone escape, or the start of an arrow key split across reads
                more, _, _ = select.select([fd], [], [], 0.05)
                if more:
                    data += os.read(fd, 32).decode(errors="ignore")
            for ev in parse_keys(data):
                self.control.post(ev)
                if self.on_event is not None:
                    self.on_event(ev)

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=1.0)
            self._thread = None
        if self._saved_attrs is not None:
            import termios

            try:
                termios.tcsetattr(self.stream.fileno(), termios.TCSADRAIN, self._saved_attrs)
            except (OSError, ValueError):
                pass
            self._saved_attrs = None

    def __enter__(self) -> KeyboardEvents:
        self.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self.stop()
