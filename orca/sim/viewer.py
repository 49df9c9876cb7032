"""MuJoCo's passive viewer, opened only where a display exists (one clear error otherwise)."""

from __future__ import annotations

import os
import sys
from typing import Any

from orca.errors import OrcaError


def has_display() -> bool:
    """True where a window can open: macOS/Windows, or Linux with X11/Wayland."""
    if sys.platform.startswith("linux"):
        return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY"))
    return True


def open_passive_viewer(model: Any, data: Any) -> Any:
    """``mujoco.viewer.launch_passive`` for ``model``/``data``; the caller calls ``.sync()`` after each step."""
    if not has_display():
        raise OrcaError(
            "the MuJoCo viewer needs a display and none is set (DISPLAY/WAYLAND_DISPLAY): run headless "
            "(sink.viewer=false, render_mode='rgb_array') or start it from a desktop session"
        )
    import mujoco.viewer

    try:
        return mujoco.viewer.launch_passive(model, data, show_left_ui=False, show_right_ui=False)
    except Exception as e:  # noqa: BLE001 - macOS needs `mjpython`; a broken GL stack fails here
        hint = " (on macOS run the script with `mjpython`)" if sys.platform == "darwin" else ""
        raise OrcaError(f"cannot open the MuJoCo viewer: {e}{hint}") from None
