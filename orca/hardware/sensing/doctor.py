"""The sensing part of ``orca doctor``: which variant the hand is, on which port, and what its sensors report.

Read-only: it asks the board who it is, listens to the encoder stream and reads the tactile registers (the tactile
auto-stream is not switched on).
"""

from __future__ import annotations

import time
from collections.abc import Iterable

from orca.core.joints import FINGERS, JOINT_NAMES
from orca.hardware.sensing import protocol as p
from orca.hardware.sensing.detect import SensingDetection, detect_sensing


def check_sensing(candidates: Iterable[str]) -> tuple[SensingDetection, list[tuple[str, str]]]:
    """``(detection, [(level, message), ...])`` for the sensing board among ``candidates``."""
    from orca.hardware.link import PortOpenError
    from orca.hardware.sensing.encoders import EncoderClient
    from orca.hardware.sensing.link import SensingError, SensingLink
    from orca.hardware.sensing.tactile import TactileClient

    found = detect_sensing(candidates)
    out: list[tuple[str, str]] = []
    if found.variant == "none" or found.port is None:
        out.append(("ok", "no sensing board answers (a motors-only hand; pass --sensor-port if it has one)"))
        return found, out
    level = "error" if found.missing else ("warn" if found.undeclared else "ok")
    out.append((level, f"sensing: {found.describe()}"))
    tactile, encoders = p.VARIANT_CAPS[found.variant]
    try:
        with SensingLink(found.port, found.baudrate or p.SENSING_BAUDRATE) as link:
            if tactile and found.probed_tactile:
                client = TactileClient(link)
                fingers = client.read_layout()
                lost = [f for f in FINGERS if f not in fingers]
                seen = ", ".join(f"{f} ({client.taxel_counts[f]} taxels)" for f in fingers) or "none"
                tail = f"; not connected: {', '.join(lost)} (check the fingertip cables)" if lost else ""
                out.append(("warn" if lost else "ok", f"fingertips: {seen}{tail}"))
            if encoders and found.probed_encoders:
                enc = EncoderClient(link)
                enc.start()
                time.sleep(0.25)
                r = enc.latest()
                bad = [] if r is None else [JOINT_NAMES[i] for i, ok in enumerate(r.valid) if not ok]
                tail = f"; invalid readings on {', '.join(bad)} (magnet or cable)" if bad else ""
                out.append(("warn" if bad else "ok", f"joint encoders: {enc.rate_hz():.0f} frames/s{tail}"))
    except (SensingError, PortOpenError, OSError) as e:
        out.append(("error", f"sensing board on {found.port}: {e}"))
    return found, out
