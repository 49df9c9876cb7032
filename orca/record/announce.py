"""What a recorder tells the user: where it writes when it starts, what it wrote when it stops.

One line each on stderr (the live status line shares it), so a run's log always says which file holds the data.
"""

from __future__ import annotations

import sys
from pathlib import Path


def human_size(n_bytes: float) -> str:
    for unit, scale in (("GB", 1e9), ("MB", 1e6), ("kB", 1e3)):
        if n_bytes >= scale:
            return f"{n_bytes / scale:.1f} {unit}"
    return f"{int(n_bytes)} B"


def announce(node: str, text: str) -> None:
    sys.stderr.write(f"orca: {node}: {text}\n")
    sys.stderr.flush()


def announce_file(node: str, path: Path, messages: int, *, extra: str = "", unit: str = "messages") -> None:
    """The closing line: the file, its message count and its size on disk."""
    size = path.stat().st_size if path.is_file() else 0
    announce(node, f"wrote {path} ({messages} {unit}, {human_size(size)}{', ' + extra if extra else ''})")
