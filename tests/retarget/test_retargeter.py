"""The retargeter end to end: round trips, real landmarks, pinches, mirroring, bad frames, the API."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from orca.core.types import HandFrame, OrcaJointPositions
from orca.errors import OrcaError
from orca.retarget import Retargeter
from orca.retarget import metrics as M

from .conftest import random_q


def _random_rigid(rng):
    a = rng.normal(size=(3, 3))
    u, _, vt = np.linalg.svd(a)
    r = u @ vt
    if np.linalg.det(r) < 0:
        r[:, 0] *= -1
    return r, rng.normal(0, 0.3, size=3)


@pytest.mark.parametrize("side", ["right", "left"])
def test_round_trip_random_configurations(side):
    """Random joints → the robot posed as landmarks (moved anywhere in space) → retarget → keypoints within 5 mm."""
    rt = Retargeter.from_config(side)
    rng = np.random.default_rng(7)
    worst = 0.0
    for q in random_q(rt, rng, 25):
        r, t = _random_rigid(rng)
        landmarks = rt.geometry.landmarks(q) @ r.T + t
        rt.recalibrate()
        rt.reset()
        for k in range(40):  # the pose held for 1.3 s: calibration (15 frames), then convergence
            out = rt.retarget_array(landmarks, t=k / 30)
        err = np.linalg.norm(rt.kinematics.fk(q) - rt.kinematics.fk(out), axis=1)
        worst = max(worst, float(err.max()))
    assert worst < 0.005, f"worst keypoint error {worst * 1e3:.2f} mm"


def test_round_trip_without_calibration_converges_to_the_pose():
    """Scale factors exactly 1: a held pose converges onto the robot's own (the smoothness term sets the pace)."""
    rt = Retargeter.from_config("right", calibration_frames=0, one_euro={"enabled": False})
    rng = np.random.default_rng(8)
    for q in random_q(rt, rng, 10):
        rt.reset()
        for _ in range(100):
            out = rt.retarget_array(rt.geometry.landmarks(q))
        assert np.abs(rt.kinematics.fk(q) - rt.kinematics.fk(out)).max() < 1e-3


def test_real_frames_finite_within_rom(real_run):
    rt, outs, _ = real_run
    assert all(o is None for o in outs[:14]) and all(o is not None for o in outs[14:])  # 15 calibration frames
    q = np.array([o.as_array() for o in outs[14:]])
    assert np.all(np.isfinite(q))
    lo, hi = rt.hand_model.lower, rt.hand_model.upper
    assert np.all(q >= lo - 1e-12) and np.all(q <= hi + 1e-12)
    assert rt.rejected == 0


def _pinch_check(rt, q, local, fingers, threshold=0.015):
    tips = M.robot_points_wrist_frame(rt.kinematics, rt.geometry, q, [n for _, n in M.KEYVECTOR_PAIRS[:5]])
    robot = M.pinch_distances(tips)
    human = M.human_pinch_distances(local)
    counted = {}
    for k, f in enumerate(M.PINCH_FINGERS):
        if f not in fingers:
            continue
        frames = np.flatnonzero(human[:, k] < threshold)
        bad = [
            (int(i), round(human[i, k] * 1e3, 1), round(robot[i, k] * 1e3, 1))
            for i in frames
            if robot[i, k] >= threshold
        ]
        assert not bad, f"thumb→{f}: (frame, human mm, robot mm) {bad}"
        counted[f] = len(frames)
    return counted


def test_real_frames_pinch_where_the_human_pinches(real_run):
    """Wherever the human's thumb tip is within 15 mm of a fingertip, the robot's is within 15 mm of the same one.

    In this video the human's thumb comes within 15 mm of the pinky only (22 frames; index and middle never
    come closer than 15.0 and 26 mm); the synthetic test below covers index and middle contact."""
    rt, outs, local = real_run
    q = np.array([o.as_array() for o in outs[15:]])
    counted = _pinch_check(rt, q, local[15:], ("index", "middle", "ring", "pinky"))
    assert counted["pinky"] >= 20  # the check is not vacuous


def test_synthetic_pinches_reach_every_fingertip(synthetic_frames):
    """The synthetic programme touches the thumb tip to each fingertip: the robot follows on all four (the
    Orcahand's thumb reaches every fingertip; docs/retarget.md)."""
    frames, _labels = synthetic_frames
    rt = Retargeter.from_config("right")
    outs = [rt.retarget(f) for f in frames]
    keep = [i for i, o in enumerate(outs) if o is not None]
    q = np.array([outs[i].as_array() for i in keep])
    local = np.array([frames[i].landmarks for i in keep])
    counted = _pinch_check(rt, q, local, ("index", "middle", "ring", "pinky"))
    assert all(n >= 10 for n in counted.values()), counted


def test_left_hand_mirrors_right(real_landmarks):
    right = Retargeter.from_config("right")
    left = Retargeter.from_config("left")
    mirror = np.array([-1.0, 1.0, 1.0])
    for i, lm in enumerate(real_landmarks[:60]):
        a = right.retarget(lm, t=i / 30)
        b = left.retarget(lm * mirror, t=i / 30)
        assert (a is None) == (b is None)
        if a is not None:
            assert np.allclose(a.as_array(), b.as_array(), atol=1e-9)


def test_bad_frames_hold_the_last_good_output(real_landmarks):
    rt = Retargeter.from_config("right")
    for i, lm in enumerate(real_landmarks[:20]):
        good = rt.retarget(lm, t=i / 30)
    assert isinstance(good, OrcaJointPositions)
    nan = real_landmarks[20].copy()
    nan[8] = np.nan
    assert rt.retarget(nan) is good
    flat = np.outer(np.linspace(0, 0.1, 21), [1.0, 0.0, 0.0])  # collinear: no palm
    assert rt.retarget(flat) is good
    assert rt.rejected == 2 and "degenerate palm" in rt.last_error
    degenerate = HandFrame(landmarks=flat)
    assert rt.retarget(degenerate) is good and rt.rejected == 3
    assert rt.retarget(real_landmarks[21], t=21 / 30) is not good  # and it carries on


def test_input_errors_are_one_line():
    rt = Retargeter.from_config("right")
    with pytest.raises(OrcaError, match=r"\(21, 3\)"):
        rt.retarget(np.zeros((5, 3)))
    with pytest.raises(OrcaError, match="left HandFrame"):
        rt.retarget(HandFrame(landmarks=np.zeros((21, 3)), handedness="left"))
    from orca.errors import ConfigError

    with pytest.raises(ConfigError, match="huber_delta"):
        Retargeter.from_config("right", huber_delta=-1)
    with pytest.raises(ConfigError, match="hand must be"):
        Retargeter.from_config("middle")


def test_calibration_and_recalibrate(real_landmarks):
    rt = Retargeter.from_config("right", calibration_frames=5)
    outs = [rt.retarget(lm, t=i / 30) for i, lm in enumerate(real_landmarks[:8])]
    assert [o is None for o in outs] == [True] * 4 + [False] * 4
    assert rt.calibrated and rt.calibration_progress == (5, 5)
    rt.recalibrate()
    assert not rt.calibrated and rt.retarget(real_landmarks[8], t=8 / 30) is None
    bones = rt.bone_lengths
    assert bones is None


def test_wrist_follows_the_forearm(real_landmarks):
    rt = Retargeter.from_config("right")
    for i, lm in enumerate(real_landmarks[:16]):
        rt.retarget(lm, t=i / 30)
    lm = real_landmarks[16]
    neutral = rt.retarget(lm, t=16 / 30)["wrist"]
    assert neutral == pytest.approx(rt.neutral[0])
    # a forearm along the hand (elbow → wrist = +y of the wrist frame) straightens the wrist at its zero
    kin, geo = rt.kinematics, rt.geometry
    straight = geo.rotation.T @ kin.forearm_direction  # the robot's own forearm, seen in the wrist frame
    assert rt.retarget(lm, t=17 / 30, forearm=straight)["wrist"] == pytest.approx(0.0, abs=1e-9)
    bent = rt.retarget(lm, t=18 / 30, forearm=-straight)["wrist"]
    assert bent in (pytest.approx(rt.lower[0]), pytest.approx(rt.upper[0]))  # opposite: clipped at a stop


def test_import_is_light():
    code = (
        "import sys, orca.retarget; from orca.retarget import metrics, keyvector; "
        "bad = [m for m in ('scipy', 'yourdfpy', 'torch', 'mujoco', 'cv2') if m in sys.modules]; "
        "print(bad); sys.exit(1 if bad else 0)"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 0, r.stdout + r.stderr


def test_config_file_and_defaults_agree():
    from orca.retarget.config import KeyVectorConfig
    from orca.retarget.retargeter import load_config

    assert load_config() == KeyVectorConfig()
    rt = Retargeter.from_config("right", {"huber_delta": 0.03, "type": "keyvector"}, smoothness=0.0)
    assert rt.config.huber_delta == 0.03 and rt.config.smoothness == 0.0
    assert math.isclose(Retargeter.from_config("right", KeyVectorConfig(), tip_weight=2.0).config.tip_weight, 2.0)
