"""What the retargeter refuses or explains: the other hand's landmarks, a hand too large to calibrate, landmarks
in millimetres; and an offline call without times that depends on nothing but its inputs."""

from __future__ import annotations

import logging
import time

import numpy as np
import pytest

from orca.errors import OrcaError
from orca.retarget import Retargeter
from orca.retarget.normalise import bone_lengths, normalise_landmarks
from orca.teleop.simulate import mediapipe_local

MIRROR = np.array([-1.0, 1.0, 1.0])


def _motion(n: int = 40) -> list[np.ndarray]:
    """A right hand (MediaPipe world coordinates, m) closing and opening."""
    return [mediapipe_local(0.2 + 0.5 * (0.5 - 0.5 * np.cos(2 * np.pi * i / n))) for i in range(n)]


def test_the_other_hands_landmarks_are_refused_with_the_fix():
    left = Retargeter.from_config("left")
    with pytest.raises(OrcaError, match=r"right hand's landmarks.*left-hand retargeter.*from_config\('right'\)"):
        for i, lm in enumerate(_motion()):
            left.retarget(lm, t=i / 30)
    assert not left.calibrated  # nothing was retargeted from the wrong hand
    right = Retargeter.from_config("right")
    with pytest.raises(OrcaError, match=r"left hand's landmarks.*right-hand retargeter"):
        for i, lm in enumerate(_motion()):
            right.retarget(lm * MIRROR, t=i / 30)
    # the right hand's own landmarks, and their mirror image on the left retargeter, go through
    left, right = Retargeter.from_config("left"), Retargeter.from_config("right")
    for i, lm in enumerate(_motion()):
        a, b = right.retarget(lm, t=i / 30), left.retarget(lm * MIRROR, t=i / 30)
    assert a is not None and b is not None and np.allclose(a.as_array(), b.as_array(), atol=1e-9)


def test_a_hand_beyond_the_calibration_limit_says_why(caplog):
    local = normalise_landmarks(mediapipe_local(0.4), "right")[0]
    big = mediapipe_local(0.4) * (1.15 * 0.12 / bone_lengths(local).max())  # its longest bone 15 % over 120 mm
    rt = Retargeter.from_config("right")
    with caplog.at_level(logging.WARNING, logger="orca.retarget"):
        outs = [rt.retarget(big, t=i / 30) for i in range(60)]
    assert all(o is None for o in outs) and not rt.calibrated
    assert "138 mm" in rt.last_error and "5-120 mm" in rt.last_error, rt.last_error
    warned = [r.getMessage() for r in caplog.records if r.name == "orca.retarget"]
    assert len(warned) == 1 and "not calibrated after 60 frames" not in warned[0] and "138 mm" in warned[0], warned
    assert rt.stats()["calibration_refused"] == 60


def test_landmarks_in_millimetres_are_refused_with_the_fix():
    rt = Retargeter.from_config("right")
    with pytest.raises(OrcaError, match=r"millimetres.*divide by 1000"):
        rt.retarget(mediapipe_local(0.4) * 1000.0, t=0.0)
    with pytest.raises(OrcaError, match=r"centimetres.*divide by 100"):
        rt.retarget_array(mediapipe_local(0.4) * 100.0)
    assert rt.frames == 0 and rt.retarget(mediapipe_local(0.4), t=0.0) is None  # metres: calibrating, as usual


def test_without_times_the_output_depends_only_on_the_inputs():
    """No ``t``: the One-Euro filter assumes ``assumed_fps``, not the wall clock."""
    runs = []
    for pause in (0.0, 0.02):
        rt = Retargeter.from_config("right")
        outs = []
        for lm in _motion(30):
            q = rt.retarget_array(lm)
            outs.append(np.full(17, np.nan) if q is None else q)
            time.sleep(pause)
        runs.append(np.array(outs))
    np.testing.assert_array_equal(runs[0], runs[1])
    timed = Retargeter.from_config("right")  # ... the same as passing t = k / assumed_fps
    ref = np.array([q if (q := timed.retarget_array(lm, t=k / 30.0)) is not None else np.full(17, np.nan)
                    for k, lm in enumerate(_motion(30))])  # fmt: skip
    np.testing.assert_array_equal(runs[0], ref)
