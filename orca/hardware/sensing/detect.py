"""Which variant a hand is, and on which port its sensing board talks.

1. **Provisioned code**: the controller board answers ``ORCA_INFO?`` with the sensing configuration stored at the
   factory (CFG 1000 motors only, 1500 joint encoders, 2000 tactile, 2500 both).  It is what the hand *is*, so it
   wins over probing.
2. **Probing**, for boards that report no (known) code: joint encoders if a valid encoder frame arrives at 2 Mbaud
   within 0.3 s; tactile if the connected-sensors register answers (2 Mbaud, then the tactile adapter's 921600).

Probing still runs after a declaration, to name declared sensors that do not answer (``missing``: a cable, a
power problem) and answering ones that are not declared (``undeclared``: the board was provisioned wrong).
"""

from __future__ import annotations

import time
from collections.abc import Iterable
from dataclasses import dataclass

from orca.hardware.link import PortOpenError
from orca.hardware.sensing import protocol as p
from orca.hardware.sensing.link import SensingError, SensingLink


@dataclass(frozen=True)
class SensingDetection:
    """What was found: the variant (``none`` if no sensing), the port and baud to open, and why."""

    variant: str
    port: str | None = None
    baudrate: int | None = None
    info: p.BoardInfo | None = None
    declared: str | None = None
    probed_tactile: bool = False
    probed_encoders: bool = False
    missing: tuple[str, ...] = ()
    undeclared: tuple[str, ...] = ()

    def describe(self) -> str:
        how = f"provisioned CFG={self.info.config}" if self.declared and self.info is not None else "probed"
        where = f" on {self.port} at {self.baudrate} baud" if self.port else ""
        text = f"{self.variant} ({how}){where}"
        if self.missing:
            text += f"; declared but silent: {', '.join(self.missing)} (check the sensing cable, power-cycle the hand)"
        if self.undeclared:
            text += f"; answering but not provisioned: {', '.join(self.undeclared)} (re-provision the board)"
        return text


def probe_info(port: str, timeout_s: float = 0.2) -> p.BoardInfo | None:
    try:
        with SensingLink(port, p.PROBE_BAUDRATE) as link:
            return link.query_info(timeout_s)
    except (PortOpenError, OSError):
        return None


def probe_encoders(port: str, baudrate: int = p.SENSING_BAUDRATE, timeout_s: float = 0.3) -> bool:
    """True if an encoder frame with at least one valid slot arrives."""
    seen: list[bool] = []

    def on_frame(frame: bytes, t: float) -> None:
        try:
            seen.append(bool(p.decode_encoder_frame(frame).valid.any()))
        except p.FrameError:
            pass

    try:
        with SensingLink(port, baudrate) as link:
            link.on_frame(p.AUTO_ENCODER, on_frame)
            end = time.monotonic() + timeout_s
            while time.monotonic() < end and not any(seen):
                time.sleep(0.01)
    except (PortOpenError, OSError):
        return False
    return any(seen)


def probe_tactile(port: str, bauds: Iterable[int] = (p.SENSING_BAUDRATE, p.TACTILE_BAUDRATE)) -> int | None:
    """The baud rate at which the tactile registers answer, or None."""
    for baud in bauds:
        try:
            with SensingLink(port, baud) as link:
                link.read_register(p.ADDR_CONNECTED, p.CONNECTED_LENGTH, attempts=2, timeout_s=0.1)
                return baud
        except (PortOpenError, SensingError, OSError):
            continue
    return None


def detect_sensing(ports: Iterable[str]) -> SensingDetection:
    """Find the sensing board among ``ports`` (candidates, e.g. every serial port but the motor bus)."""
    ports = list(dict.fromkeys(ports))
    best: SensingDetection | None = None
    for port in ports:
        info = probe_info(port)
        if info is not None and info.role == "motor":
            continue
        encoders = probe_encoders(port)
        tactile_baud = probe_tactile(port)
        if info is None and not encoders and tactile_baud is None:
            continue
        declared = info.variant if info is not None and info.variant in p.VARIANT_CAPS else None
        probed = (tactile_baud is not None, encoders)
        want = p.VARIANT_CAPS[declared] if declared else probed
        variant = next(v for v, caps in p.VARIANT_CAPS.items() if caps == want)
        names = ("tactile", "encoders")
        missing = tuple(n for n, w, h in zip(names, want, probed, strict=True) if w and not h)
        undeclared = tuple(n for n, w, h in zip(names, want, probed, strict=True) if h and not w)
        baud = p.SENSING_BAUDRATE if want[1] else (tactile_baud or p.TACTILE_BAUDRATE)
        found = SensingDetection(variant, port, baud, info, declared, probed[0], probed[1], missing, undeclared)
        if best is None or (best.variant == "none" and variant != "none"):
            best = found
    return best or SensingDetection("none")
