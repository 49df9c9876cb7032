import numpy as np
import pytest

from orca.core.frames import DegeneratePalmError, to_wrist_frame, wrist_frame_rotation


def _hand():
    from orca.sources.synthetic import HandPose, landmarks

    return landmarks(HandPose.open())


def test_wrist_frame_axes_follow_the_convention():
    local, r = to_wrist_frame(_hand())
    assert np.allclose(local[0], 0)
    assert np.allclose(r.T @ r, np.eye(3), atol=1e-12) and np.linalg.det(r) == pytest.approx(1.0)
    assert local[9, 0] == pytest.approx(0, abs=1e-12) and local[9, 1] > 0.05  # middle knuckle on +y
    assert local[4, 0] > 0.03  # thumb on +x for a right hand
    assert local[5, 0] > local[17, 0]  # index knuckle on the thumb side of the pinky's


def test_rotation_invariance_and_mirror():
    from scipy.spatial.transform import Rotation

    lm = _hand()
    rot = Rotation.from_euler("xyz", [0.4, -1.1, 2.0]).as_matrix()
    a, _ = to_wrist_frame(lm)
    b, _ = to_wrist_frame(lm @ rot.T + np.array([0.3, -0.2, 1.0]))
    assert np.allclose(a, b, atol=1e-12)
    mirrored = lm * np.array([-1, 1, 1])
    c, _ = to_wrist_frame(mirrored, "left")
    assert np.allclose(c, a * np.array([-1, 1, 1]), atol=1e-12)


def test_degenerate_palm_is_rejected():
    lm = np.zeros((21, 3))
    lm[:, 1] = np.linspace(0, 0.2, 21)  # all on a line
    with pytest.raises(DegeneratePalmError, match="degenerate palm"):
        to_wrist_frame(lm)


def _reference_rotation(p: np.ndarray, handedness: str) -> np.ndarray:
    """The frame's definition written with numpy vector ops (what the scalar code must reproduce)."""
    a, b = p[5] - p[0], p[17] - p[0]
    n = np.cross(a, b) if handedness == "right" else np.cross(b, a)
    z = n / np.linalg.norm(n)
    y = p[9] - p[0]
    y = y - z * (y @ z)
    y /= np.linalg.norm(y)
    return np.stack([np.cross(y, z), y, z], axis=1)


def test_scalar_wrist_frame_matches_the_vector_definition():
    rng = np.random.default_rng(3)
    for k in range(200):
        p = rng.normal(scale=0.05, size=(21, 3))
        side = "right" if k % 2 else "left"
        r = wrist_frame_rotation(p, side)
        np.testing.assert_allclose(r, _reference_rotation(p, side), atol=1e-12)
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
        assert np.linalg.det(r) > 0


def test_nan_palm_is_degenerate_not_a_crash():
    p = np.zeros((21, 3))
    p[5] = np.nan
    with pytest.raises(DegeneratePalmError, match="degenerate palm"):
        wrist_frame_rotation(p)
