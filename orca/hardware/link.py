"""The serial port under a motor bus: pyserial opens and configures it; reads wait on a deadline.

pyserial sets the baud rate, raw mode and (on FTDI adapters) low-latency mode, and takes an advisory lock so two
programs cannot drive the same hand.  Reads then go through the port's file descriptor with ``select`` and an
absolute deadline per transaction: changing pyserial's ``timeout`` per call would reconfigure the port every time.
Where there is no file descriptor (Windows) the pyserial read API is used instead.
"""

from __future__ import annotations

import os
import select
import time
from pathlib import Path
from typing import Any

from orca.errors import OrcaError


class PortLostError(OrcaError):
    """The serial port disappeared mid-run (unplugged adapter, cable, or hub)."""


class PortOpenError(OrcaError):
    """The serial port could not be opened."""


def latency_timer_ms(port: str) -> int | None:
    """The FTDI latency timer of ``port`` in ms (Linux sysfs), or None where there is none (CH340, pty, macOS)."""
    name = Path(os.path.realpath(port)).name
    path = Path("/sys/bus/usb-serial/devices") / name / "latency_timer"
    try:
        return int(path.read_text().strip())
    except (OSError, ValueError):
        return None


class SerialLink:
    """A byte pipe to the motors with per-transaction deadlines."""

    def __init__(self, port: str, baudrate: int, *, exclusive: bool = True) -> None:
        self.port = port
        self.baudrate = int(baudrate)
        self.exclusive = exclusive
        self._ser: Any = None  # a serial.Serial once open (pyserial ships no types)
        self._fd: int | None = None
        self.bytes_tx = 0
        self.bytes_rx = 0

    # --- lifecycle -------------------------------------------------------------------------------------
    def open(self) -> None:
        import serial

        try:
            self._ser = serial.Serial(self.port, self.baudrate, timeout=0, write_timeout=1.0)
        except (serial.SerialException, OSError, ValueError) as e:
            raise PortOpenError(
                f"cannot open serial port {self.port} at {self.baudrate} baud ({e}): check the path "
                "(`orca doctor` lists the ports) and that no other program holds it"
            ) from None
        try:
            self._fd = self._ser.fileno()
        except Exception:  # noqa: BLE001 - a port without a file descriptor (pyserial URL handlers): no lock, no select
            self._fd = None
        if self._fd is not None and self.exclusive:
            try:
                import fcntl

                fcntl.flock(self._fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                self.close()
                raise PortOpenError(
                    f"serial port {self.port} is in use by another program: close it (another `orca` process, "
                    "Dynamixel Wizard, a notebook) and try again"
                ) from None
            except (ImportError, OSError):
                pass
        try:
            self._ser.set_low_latency_mode(True)  # FTDI: 1 ms instead of the 16 ms latency timer
        except Exception:  # noqa: BLE001 - an optional speed-up
            pass  # not an FTDI adapter, or no permission: `orca doctor` reports the timer

    def close(self) -> None:
        if self._ser is not None:
            try:
                self._ser.close()
            except Exception:  # noqa: BLE001 - closing a port that is already gone is best effort
                pass
        self._ser = None
        self._fd = None

    @property
    def is_open(self) -> bool:
        return self._ser is not None

    def set_baudrate(self, baudrate: int) -> None:
        self.baudrate = int(baudrate)
        if self._ser is not None:
            try:
                self._ser.baudrate = self.baudrate
            except Exception as e:  # noqa: BLE001 - whatever pyserial raises here, the link is gone
                raise self._lost(e) from None

    @property
    def byte_time(self) -> float:
        """Seconds per byte on the wire (8N1: 10 bits)."""
        return 10.0 / self.baudrate

    def _lost(self, e: BaseException | str) -> PortLostError:
        return PortLostError(
            f"lost the serial port {self.port} ({e}): the adapter was unplugged or the cable is loose; "
            "plug it back in and reconnect (motors keep their last command until the hand is powered off)"
        )

    # --- I/O -------------------------------------------------------------------------------------------
    def write(self, data: bytes) -> None:
        if self._ser is None:
            raise self._lost("port closed")
        try:
            if self._fd is not None:
                view = memoryview(data)
                while view:
                    n = os.write(self._fd, view)
                    view = view[n:]
            else:
                self._ser.write(data)
        except Exception as e:  # noqa: BLE001 - OSError, serial.SerialException, ...: the link is gone
            raise self._lost(e) from None
        self.bytes_tx += len(data)

    def read_available(self, buf: bytearray, deadline: float) -> bool:
        """Append whatever arrives before ``deadline`` (returns once something came); False on timeout."""
        if self._ser is None:
            raise self._lost("port closed")
        remaining = max(0.0, deadline - time.perf_counter())  # past the deadline: one last look, no wait
        if self._fd is None:
            self._ser.timeout = remaining
            chunk = self._ser.read(max(1, self._ser.in_waiting))
            if chunk:
                buf += chunk
                self.bytes_rx += len(chunk)
                return True
            return False
        try:
            ready, _, _ = select.select((self._fd,), (), (), remaining)
        except (OSError, ValueError) as e:
            raise self._lost(e) from None
        if not ready:
            return False
        try:
            chunk = os.read(self._fd, 65536)
        except BlockingIOError:
            return True
        except OSError as e:
            raise self._lost(e) from None
        if not chunk:
            raise self._lost("the device reports data but returns none (hung up)")
        buf += chunk
        self.bytes_rx += len(chunk)
        return True

    def drain(self, settle_s: float = 0.0) -> None:
        """Discard pending input (after a failed transaction, so a late reply cannot answer the next request)."""
        if self._ser is None:
            return
        if settle_s > 0:
            time.sleep(settle_s)
        try:
            self._ser.reset_input_buffer()
        except Exception as e:  # noqa: BLE001 - whatever pyserial raises here, the link is gone
            raise self._lost(e) from None
