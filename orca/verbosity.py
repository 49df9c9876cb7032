"""What a user sees: orca's own progress and errors; the libraries' chatter only with ``orca -v``.

Native libraries log straight to file descriptor 2, past Python's logging: SVT-AV1 prints ~20 info lines per
encoded video, MediaPipe/TFLite ~15 lines when a hand landmarker is created.  :func:`quiet_native_logs` sets the
environment variables those libraries read (before they initialise; values the user set win), and
:func:`native_stderr_silenced` holds back fd 2 around a noisy call, replaying it if the call fails, so an error
is never hidden.  ``orca -v`` (``ORCA_VERBOSE=1``) turns both off.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from collections.abc import Iterator

ENV = "ORCA_VERBOSE"
#: library log settings applied unless verbose (only where the user has not set them)
QUIET_ENV = {
    "SVT_LOG": "1",  # SVT-AV1: errors only (its default, 3, prints every encoder's settings)
    "GLOG_minloglevel": "2",  # MediaPipe's glog: errors only
    "TF_CPP_MIN_LOG_LEVEL": "3",  # TensorFlow Lite's C++ logging
}


def verbose() -> bool:
    return os.environ.get(ENV, "") not in ("", "0", "false")


def set_verbose(on: bool = True) -> None:
    os.environ[ENV] = "1" if on else "0"


def quiet_native_logs() -> None:
    """Quiet the native libraries' own logging (no-op with ``orca -v``)."""
    if verbose():
        return
    for k, v in QUIET_ENV.items():
        os.environ.setdefault(k, v)


@contextlib.contextmanager
def native_stderr_silenced() -> Iterator[None]:
    """Hold back what native code writes to fd 2 inside the block; replay it if the block raises."""
    if verbose():
        yield
        return
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):  # no real stderr (captured by a test runner, a notebook)
        yield
        return
    sys.stderr.flush()
    saved = os.dup(fd)
    with tempfile.TemporaryFile() as held:
        os.dup2(held.fileno(), fd)
        failed = False
        try:
            yield
        except BaseException:
            failed = True
            raise
        finally:
            sys.stderr.flush()
            os.dup2(saved, fd)
            os.close(saved)
            if failed:
                held.seek(0)
                os.write(fd, held.read())
