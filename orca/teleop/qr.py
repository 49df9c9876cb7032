"""A QR code of a URL for the terminal, so a headset's camera can open the page without typing the token."""

from __future__ import annotations

import io


def terminal_qr(text: str) -> str:
    """``text`` as a QR code of half-height block characters (two modules per character row)."""
    import segno

    out = io.StringIO()
    segno.make(text, error="l").terminal(out=out, compact=True)
    return out.getvalue().rstrip("\n")
