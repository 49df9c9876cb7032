"""Wrist-frame normalisation, bone calibration and the filters."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.frames import to_wrist_frame
from orca.retarget.filters import LowPass, OneEuroFilter
from orca.retarget.normalise import BadFrameError, BoneCalibrator, bone_lengths, normalise_landmarks


def _rotation(rng):
    q = rng.normal(size=4)
    q /= np.linalg.norm(q)
    w, x, y, z = q
    return np.array(
        [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
         [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
         [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]
    )  # fmt: skip


def test_normalise_equals_the_core_wrist_frame(real_landmarks):
    rng = np.random.default_rng(0)
    for lm in real_landmarks[::40]:
        world = lm @ _rotation(rng).T + rng.normal(size=3)
        for side in ("right", "left"):
            a, ra = normalise_landmarks(world, side)
            b, rb = to_wrist_frame(world, side)
            assert np.allclose(a, b, atol=1e-12) and np.allclose(ra, rb, atol=1e-12)


def test_frame_convention_of_the_real_data(real_landmarks):
    """The data's z is wrist → middle MCP and its x the palm normal: our y and (nearly) our z (docs/retarget.md)."""
    r = np.array([normalise_landmarks(lm)[1] for lm in real_landmarks])  # columns: our axes in data coordinates
    assert np.all(r[:, 2, 1] > 0.99)  # our y ≈ data z
    tilt = np.degrees(np.arctan2(r[:, 1, 2], r[:, 0, 2]))  # our normal, turned about data z from data x
    assert 12 < np.median(tilt) < 22


def test_bad_frames_are_named():
    with pytest.raises(BadFrameError, match="NaN"):
        lm = np.zeros((21, 3))
        lm[8, 1] = np.nan
        normalise_landmarks(lm)
    with pytest.raises(BadFrameError, match="degenerate palm"):
        normalise_landmarks(np.outer(np.linspace(0, 0.1, 21), [1.0, 0.0, 0.0]))
    with pytest.raises(BadFrameError, match=r"\(21, 3\)"):
        normalise_landmarks(np.zeros((20, 3)))


def test_bone_calibrator_median_and_refinement(real_landmarks):
    local = np.array([normalise_landmarks(lm)[0] for lm in real_landmarks[:60]])
    cal = BoneCalibrator(frames=10, refine_window=40, refine_every=20)
    ready = [cal.add(x) for x in local[:10]]
    assert ready == [False] * 9 + [True]
    assert np.allclose(cal.lengths, np.median(bone_lengths(local[:10]), axis=0))
    v = cal.version
    for x in local[10:30]:
        cal.add(x)
    assert cal.version == v + 1  # refined after 20 more frames, over the last 30 (< window)
    assert np.allclose(cal.lengths, np.median(bone_lengths(local[:30]), axis=0))
    cal.reset()
    assert not cal.ready and cal.progress == (0, 10)
    bad = local[0].copy()
    bad[8] = bad[7]  # a zero-length bone: implausible, does not count
    assert not cal.add(bad) and cal.progress == (0, 10)


def test_one_euro_filters_jitter_and_follows_motion():
    rng = np.random.default_rng(0)
    f = OneEuroFilter(min_cutoff=1.0, beta=5.0)
    t = np.arange(300) / 30.0
    still = 0.1 + rng.normal(0, 0.001, size=300)
    out = np.array([f(np.array([x]), ti)[0] for x, ti in zip(still, t, strict=True)])
    assert np.std(out[60:]) < 0.3 * np.std(still[60:])  # at rest: jitter removed
    f = OneEuroFilter(min_cutoff=1.0, beta=600.0)
    ramp = 0.5 * t  # 0.5 m/s: the cutoff opens, lag stays small
    out = np.array([f(np.array([x]), ti)[0] for x, ti in zip(ramp, t, strict=True)])
    lag = (ramp[100:] - out[100:]).mean() / 0.5
    assert 0 <= lag < 0.02  # seconds
    slow = OneEuroFilter(min_cutoff=1.0, beta=0.0)
    out_slow = np.array([slow(np.array([x]), ti)[0] for x, ti in zip(ramp, t, strict=True)])
    assert (ramp[100:] - out_slow[100:]).mean() / 0.5 > 5 * lag  # beta is what buys the responsiveness
    assert np.allclose(f(np.array([9.0]), t[-1]), out[-1])  # a repeated timestamp holds the estimate
    assert np.allclose(f(np.array([9.0]), 0.0), 9.0)  # time going backwards: a new stream starts


def test_low_pass():
    lp = LowPass(0.25)
    assert lp(np.array([4.0]))[0] == 4.0
    assert lp(np.array([0.0]))[0] == pytest.approx(3.0)
    with pytest.raises(ValueError):
        LowPass(0.0)
