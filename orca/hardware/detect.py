"""Finding the hand: which serial port, which motor family, which baud rate.

1. **Port**: a USB serial adapter whose vendor id belongs to a known motor adapter (ROBOTIS U2D2 is FTDI 0x0403;
   0x16D0 too; Feetech boards use CH340 0x1A86 or CP210x 0x10C4), preferring the hand's family; else the only
   USB serial port; else an error that lists what is there.
2. **Family and baud**: ping the first and last motor id at each candidate rate, Dynamixel first (its CRC makes
   a false positive impossible), then Feetech.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

from orca.errors import OrcaError

#: (vendor id, family it usually carries, adapter name)
KNOWN_ADAPTERS: tuple[tuple[int, str, str], ...] = (
    (0x0403, "dynamixel", "FTDI (ROBOTIS U2D2)"),
    (0x16D0, "dynamixel", "MCS (ROBOTIS)"),
    (0x1A86, "feetech", "WCH CH340 (Feetech URT)"),
    (0x10C4, "feetech", "Silicon Labs CP210x"),
)
#: USB devices that are serial ports but never a motor bus (tactile boards)
NOT_MOTORS: tuple[int, ...] = (0x28E9,)

BAUD_CANDIDATES = {
    "dynamixel": (1_000_000, 3_000_000, 57_600, 2_000_000, 4_000_000, 115_200),
    "feetech": (1_000_000, 500_000, 115_200),
}


class PortNotFoundError(OrcaError):
    """No (single) serial port that could be the hand."""


class BusNotFoundError(OrcaError):
    """Nothing answers on the port at any candidate baud rate."""


@dataclass(frozen=True)
class PortInfo:
    device: str
    vid: int | None = None
    pid: int | None = None
    description: str = ""
    serial_number: str | None = None

    @property
    def adapter(self) -> tuple[str, str] | None:
        for vid, family, name in KNOWN_ADAPTERS:
            if self.vid == vid:
                return family, name
        return None

    def describe(self) -> str:
        ids = f" [{self.vid:04x}:{self.pid or 0:04x}]" if self.vid is not None else ""
        known = self.adapter
        what = known[1] if known else (self.description or "serial port")
        return f"{self.device}{ids} {what}"


def list_ports() -> list[PortInfo]:
    """Serial ports the OS reports (pyserial's ``list_ports``)."""
    from serial.tools import list_ports as lp

    out = []
    for p in lp.comports():
        out.append(PortInfo(p.device, p.vid, p.pid, p.description or "", p.serial_number))
    return sorted(out, key=lambda p: p.device)


@dataclass(frozen=True)
class PortChoice:
    device: str
    reason: str


#: how the Python API spells the port in hints; commands pass their own (``--port <device>``, ``sink.port=<device>``)
PORT_OPTION = "port=<device>"


def choose_port(ports: Iterable[PortInfo], family: str | None = None, *, option: str = PORT_OPTION) -> PortChoice:
    """The port the hand is most likely on, or a :class:`PortNotFoundError` that lists the candidates.

    ``option``: how the caller names the port setting, so the hint says what to type where the user is."""
    ports = [p for p in ports if p.vid not in NOT_MOTORS]
    usb = [p for p in ports if p.vid is not None]
    known = [p for p in usb if p.adapter is not None]
    same = [p for p in known if family is None or p.adapter[0] == family]  # type: ignore[index]
    for group, why in ((same, "the only {} adapter"), (known, "the only known motor adapter")):
        if len(group) == 1:
            p = group[0]
            return PortChoice(p.device, why.format(p.adapter[1]))  # type: ignore[index]
        if len(group) > 1:
            raise PortNotFoundError(
                f"several motor adapters are plugged in ({'; '.join(p.describe() for p in group)}): "
                f"choose one with {option}"
            )
    if len(usb) == 1:
        return PortChoice(usb[0].device, "the only USB serial port")
    if not usb:
        hint = f" (other serial ports: {', '.join(p.device for p in ports)})" if ports else ""
        raise PortNotFoundError(
            "no USB serial port found: plug in the hand's USB adapter (U2D2 or the Feetech board) and power it, "
            f"or pass {option}{hint}"
        )
    raise PortNotFoundError(
        f"cannot tell which serial port is the hand ({'; '.join(p.describe() for p in usb)}): choose one with {option}"
    )


@dataclass(frozen=True)
class BusFound:
    family: str
    baudrate: int
    responding: dict[int, tuple[int, int]]


def probe_bus(
    port: str,
    ids: Sequence[int],
    families: Sequence[str] = ("dynamixel", "feetech"),
    bauds: Mapping[str, Sequence[int]] | None = None,
) -> BusFound:
    """Ping ``ids[0]`` and ``ids[-1]`` at each (family, baud) until one answers."""
    from orca.hardware.bus import make_bus

    bauds = bauds or BAUD_CANDIDATES
    sample = [ids[0]] if len(ids) == 1 else [ids[0], ids[-1]]
    tried = []
    for family in families:
        bus = make_bus(family, port, bauds[family][0], retries=0, timeout_margin_s=0.015)
        bus.open()
        try:
            for baud in bauds[family]:
                bus.set_baudrate(baud)
                tried.append(f"{family}@{baud}")
                found = {}
                for i in sample:
                    r = bus.ping(i, retries=1)
                    if r is not None:
                        found[i] = r
                if found:
                    return BusFound(family, baud, found)
        finally:
            bus.close()
    alt = "feetech" if families[0] == "dynamixel" else "dynamixel"
    other = "" if len(families) > 1 else f"; if it is a {alt} hand, pass hand={alt}"
    raise BusNotFoundError(
        f"no motor answers on {port} (tried {', '.join(tried)} with ids {', '.join(map(str, sample))}): "
        f"check that the hand is powered and the motor cable is plugged in{other}"
    )
