"""Forked children die with their parent: a recording killed mid-save leaves no worker running.

LeRobot encodes each camera's video in a ``ProcessPoolExecutor`` worker when an episode is saved: a fork of the
recorder (590 MB each with torch loaded) that a SIGKILL of the recorder would orphan, still encoding into a
dataset nobody owns, and ignoring SIGTERM while busy.  :func:`die_with_parent` makes every process this one forks
from then on ask the kernel for SIGKILL when its parent dies (``PR_SET_PDEATHSIG``, Linux; a no-op elsewhere).
"""

from __future__ import annotations

import ctypes
import os
import signal
import sys

_PR_SET_PDEATHSIG = 1
_installed = False
_parent_pid = 0
_prctl = None  # looked up when installing: a child of a threaded parent should not dlopen


def _before_fork() -> None:
    global _parent_pid
    _parent_pid = os.getpid()


def _in_child() -> None:
    if _prctl is None:  # pragma: no cover - no prctl: nothing more to do
        return
    _prctl(_PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0)
    if os.getppid() != _parent_pid:  # the parent died between fork and prctl: follow it now
        os._exit(1)


def die_with_parent() -> bool:
    """Install the at-fork hook (idempotent); True where the platform supports it."""
    global _installed, _prctl
    if not sys.platform.startswith("linux"):
        return False
    if not _installed:
        try:
            _prctl = ctypes.CDLL(None, use_errno=True).prctl
        except (OSError, AttributeError):  # pragma: no cover
            return False
        os.register_at_fork(before=_before_fork, after_in_child=_in_child)
        _installed = True
    return True
