"""What the hardware commands share: the hand model from overrides, an OrcaHand from options, one-line output.

Not a command plugin itself (the leading underscore keeps :mod:`orca.cli` from loading it as one).
"""

from __future__ import annotations

from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any

import typer

PORT_HELP = "serial port of the motor bus (auto = detect the USB adapter; `orca emulate` prints one to use)"
CAL_HELP = "calibration file (default ~/.orca/calibration/<hand>_<side>_<version>.yaml)"


def hand_model(overrides: Sequence[str]) -> Any:
    """The validated hand model for overrides such as ``hand=feetech hand.side=left``."""
    from orca.config import compose, load_hand
    from orca.errors import ConfigError

    bad = [o for o in overrides if not o.lstrip("+~").startswith("hand")]
    if bad:
        raise ConfigError(
            f"'{bad[0]}' is not a hand override: hardware commands take hand=<dynamixel|feetech> and hand.<key>=<value>"
            " (the port is --port)"
        )
    return load_hand(compose(list(overrides)))


def make_hand(overrides: Sequence[str], port: str, baudrate: int | None, calibration: str | None, **kw: Any) -> Any:
    """The hand for a command that streams to it: its motors' bus watchdog is armed (they stop by themselves
    0.1 s after the host goes silent: kill -9, a crash, a pulled cable)."""
    from orca.hardware.hand import CLI_OPTIONS, STREAMING_WATCHDOG_S, HardwareOptions, OrcaHand

    kw.setdefault("options", HardwareOptions(bus_watchdog_s=STREAMING_WATCHDOG_S))
    kw.setdefault("option_names", CLI_OPTIONS)  # hints say --port / --calibration
    return OrcaHand(hand_model(overrides), port=port, baudrate=baudrate, calibration_path=calibration, **kw)


def echo(msg: str = "") -> None:
    typer.echo(msg)


@contextmanager
def stopping_safely(after_stop: Callable[[], str] | None = None) -> Iterator[None]:
    """Run a command that torques motors so that SIGINT, SIGTERM, SIGHUP and SIGQUIT unwind it like Ctrl-C (its
    ``finally`` switches torque off), then exit with 128 + the signal number and one line saying so (plus what
    ``after_stop`` adds, e.g. what calibration was kept)."""
    from orca.signals import StopSignal, stop_on_signals

    with stop_on_signals():
        try:
            yield
        except StopSignal as e:
            extra = after_stop() if after_stop is not None else ""
            try:  # after SIGHUP the terminal may be gone: the message is best effort, the exit code is not
                typer.echo(f"orca: stopped by {e}; torque is off{'; ' + extra if extra else ''}", err=True)
            except OSError:
                pass
            raise typer.Exit(e.exit_code) from None
