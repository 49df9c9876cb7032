"""A user sees orca's own progress and errors; the libraries' native output only with `orca -v`."""

from __future__ import annotations

import os
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

SVT = textwrap.dedent("""
    import io, sys
    import numpy as np
    from orca.verbosity import quiet_native_logs, set_verbose
    if sys.argv[1] == "verbose":
        set_verbose()
    quiet_native_logs()  # what the lerobot recorder does before it encodes
    import av
    buf = io.BytesIO()
    c = av.open(buf, "w", format="mp4")
    s = c.add_stream("libsvtav1", rate=10)
    s.width = s.height = 64
    s.pix_fmt = "yuv420p"
    for i in range(3):
        for p in s.encode(av.VideoFrame.from_ndarray(np.full((64, 64, 3), 40 * i, np.uint8), format="rgb24")):
            c.mux(p)
    for p in s.encode():
        c.mux(p)
    c.close()
""")


def _run(code: str, *args: str) -> subprocess.CompletedProcess:
    env = {k: v for k, v in os.environ.items() if k not in ("SVT_LOG", "GLOG_minloglevel", "TF_CPP_MIN_LOG_LEVEL")}
    env["PYTHONPATH"] = str(ROOT)
    return subprocess.run([sys.executable, "-c", code, *args], env=env, capture_output=True, text=True, timeout=240)


def test_svt_av1_encoder_chatter_only_when_verbose():
    quiet, loud = _run(SVT, "quiet"), _run(SVT, "verbose")
    assert quiet.returncode == 0 and loud.returncode == 0, quiet.stderr[-2000:]
    assert "Svt[info]" not in quiet.stderr
    assert loud.stderr.count("Svt[info]") >= 5  # the libraries' output is still there with -v


MEDIAPIPE = textwrap.dedent("""
    import sys
    import numpy as np
    from orca.verbosity import set_verbose
    if sys.argv[2] == "verbose":
        set_verbose()
    from orca.teleop.mediapipe_hands import HandTracker
    t = HandTracker(sys.argv[1])
    t.detect(np.zeros((96, 96, 3), np.uint8), 0.0)
    t.close()
    print("orca: done", file=sys.stderr)
""")


def test_mediapipe_start_up_lines_only_when_verbose(model_path):
    quiet, loud = _run(MEDIAPIPE, str(model_path), "quiet"), _run(MEDIAPIPE, str(model_path), "verbose")
    assert quiet.returncode == 0, quiet.stderr[-2000:]
    assert quiet.stderr.strip().splitlines() == ["orca: done"], quiet.stderr
    assert len(loud.stderr.strip().splitlines()) > 3


def test_a_failing_noisy_call_still_shows_its_output():
    code = textwrap.dedent("""
        import os
        from orca.verbosity import native_stderr_silenced
        try:
            with native_stderr_silenced():
                os.write(2, b"native: the reason it failed\\n")
                raise RuntimeError("boom")
        except RuntimeError:
            pass
        with native_stderr_silenced():
            os.write(2, b"native: chatter\\n")
    """)
    r = _run(code)
    assert r.returncode == 0 and "the reason it failed" in r.stderr and "chatter" not in r.stderr, r.stderr


def test_torchcodec_finds_ffmpeg_so_dataset_loads_print_no_traceback():
    """LeRobot decodes dataset videos with torchcodec when it is installed; without FFmpeg's shared libraries each
    load printed ~100 lines of its loading traceback (scripts/assets.d/ffmpeg-libs.sh installs them)."""
    r = _run("import torchcodec.decoders, torchcodec; print(torchcodec.__version__)")
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr[-1500:]


def test_orca_dash_v_is_accepted_before_any_command():
    r = subprocess.run([sys.executable, "-m", "orca.cli", "-v", "list", "sink"], env=dict(os.environ, PYTHONPATH=str(ROOT)),
                       capture_output=True, text=True, timeout=120)  # fmt: skip
    assert r.returncode == 0 and "mock" in r.stdout, r.stderr


@pytest.fixture(scope="module")
def model_path() -> Path:
    from orca.errors import OrcaError
    from orca.teleop.assets import BUILD_COMMAND, resolve_model

    try:
        return resolve_model()
    except OrcaError:
        pytest.skip(f"the MediaPipe hand model is not built here: run `{BUILD_COMMAND}`")
