"""The signals that end a command, and how a command that torques motors turns them into a safe exit.

SIGINT (Ctrl-C), SIGTERM (``timeout``, systemd, ``docker stop``), SIGHUP (a closed terminal, a dropped SSH
session) and SIGQUIT (Ctrl-\\) all mean "stop now".  Their default action kills the process without running any
``finally``: a hand left torqued, pressing into its stops.  Two ways to stop cleanly:

* the pipeline scheduler asks its loop to stop (:data:`STOP_SIGNALS`, see :mod:`orca.pipeline.scheduler`);
* a blocking hardware command (calibrate, tension, stress) runs under :func:`stop_on_signals`, which turns the
  signal into :class:`StopSignal` (a ``KeyboardInterrupt``) so the command's ``finally`` switches torque off.

What no handler can catch (``kill -9``, a pulled USB cable) is left to the motors' own bus watchdog
(:mod:`orca.hardware.motors`).
"""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager

#: every signal that ends an orca command with a safe shutdown (SIGHUP/SIGQUIT do not exist on Windows)
STOP_SIGNALS: tuple[signal.Signals, ...] = tuple(
    getattr(signal, name) for name in ("SIGINT", "SIGTERM", "SIGHUP", "SIGQUIT") if hasattr(signal, name)
)


class StopSignal(KeyboardInterrupt):
    """A stop signal arrived: unwinds like Ctrl-C so every ``finally`` runs (torque off, files closed)."""

    def __init__(self, signum: int) -> None:
        super().__init__(signal.Signals(signum).name)
        self.signum = signum

    @property
    def exit_code(self) -> int:
        """The shell's convention for "ended by signal N": 128 + N."""
        return 128 + self.signum


def install(handler: Callable[[int, object], None]) -> Callable[[], None]:
    """Route every stop signal to ``handler`` (main thread only); returns the function that restores the old ones."""
    if threading.current_thread() is not threading.main_thread():
        return lambda: None
    previous = {s: signal.getsignal(s) for s in STOP_SIGNALS}
    for s in previous:
        signal.signal(s, handler)

    def restore() -> None:
        for s, h in previous.items():
            signal.signal(s, h)

    return restore


@contextmanager
def stop_on_signals() -> Iterator[None]:
    """Raise :class:`StopSignal` in the main thread at the first stop signal; later ones are ignored, so the
    cleanup that follows (torque off, saving what was measured) cannot itself be cut short by a second Ctrl-C."""
    fired: list[int] = []

    def handler(signum: int, _frame: object) -> None:
        if fired:
            return  # already unwinding: let the cleanup finish
        fired.append(signum)
        raise StopSignal(signum)

    restore = install(handler)
    try:
        yield
    finally:
        restore()
