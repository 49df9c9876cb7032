"""Where the files that ship with the package live.

The repo keeps ``conf/`` and ``models/`` at its root (so a reader sees them beside ``orca/``); a wheel carries them
inside the package as ``orca/_bundled/{conf,models}``.  Both layouts resolve through these two functions, so no
other module needs to know which install it is running from.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

_PACKAGE_DIR = Path(__file__).resolve().parent


def _locate(name: str) -> Path:
    for candidate in (_PACKAGE_DIR.parent / name, _PACKAGE_DIR / "_bundled" / name):
        if candidate.is_dir():
            return candidate
    raise FileNotFoundError(
        f"orca cannot find its '{name}/' folder next to the package or in orca/_bundled/: reinstall orca "
        "(pip install -e . from the repo, or the wheel)"
    )


@cache
def conf_dir() -> Path:
    """The Hydra config root (``conf/``)."""
    return _locate("conf")


@cache
def models_dir() -> Path:
    """The shipped URDF/MJCF models (``models/``)."""
    return _locate("models")
