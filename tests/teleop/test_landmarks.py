"""Joint maps and frame conversions: every device's joints land in the same wrist frame."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.frames import DegeneratePalmError
from orca.core.types import Pose
from orca.teleop import landmarks as L
from orca.teleop.simulate import OperatorHand, hand_local_25, mediapipe_local

from .helpers import check_hand_frame


def test_webxr_map_keeps_the_thumb_metacarpal_and_drops_the_finger_metacarpals():
    assert len(L.WEBXR_TO_MEDIAPIPE) == 21 and len(L.WEBXR_JOINTS) == 25
    kept = {L.WEBXR_JOINTS[i] for i in L.WEBXR_TO_MEDIAPIPE}
    assert "thumb-metacarpal" in kept
    assert {f"{f}-finger-metacarpal" for f in ("index", "middle", "ring", "pinky")}.isdisjoint(kept)
    assert L.WEBXR_JOINTS[L.WEBXR_TO_MEDIAPIPE[8]] == "index-finger-tip"
    assert L.WEBXR_JOINTS[L.WEBXR_TO_MEDIAPIPE[17]] == "pinky-finger-phalanx-proximal"
    # OpenXR's 26 joints have the palm first: the same joints, shifted by one
    assert tuple(i - 1 for i in L.OPENXR_TO_MEDIAPIPE) == L.WEBXR_TO_MEDIAPIPE
    with pytest.raises(ValueError, match="25 joints"):
        L.webxr_to_mediapipe(np.zeros((21, 3)))


@pytest.mark.parametrize("side", ["right", "left"])
def test_world_hand_becomes_the_wrist_frame_whatever_the_pose(side):
    for t in np.linspace(0, 2, 7):
        joints, _m = OperatorHand(side).world_25(t)
        frame = L.hand_frame(L.webxr_to_mediapipe(joints), side, source="t", source_time=0.0, receive_time=0.0)
        check_hand_frame(frame, handedness=side)
        expect = mediapipe_local(OperatorHand(side).state(t)[2]) * ([1, 1, 1] if side == "right" else [-1, 1, 1])
        np.testing.assert_allclose(frame.landmarks, expect, atol=1e-9)


def test_a_reflected_hand_is_caught_by_the_convention():
    """A left-handed engine's data used without conversion flips the palm normal: the fingers curl to −z."""
    local = mediapipe_local(0.8)
    mirrored = local * [1, 1, -1]
    frame = L.hand_frame(mirrored, "right", source="t", source_time=0, receive_time=0)
    assert frame.landmarks[[8, 12, 16, 20], 2].mean() < -0.02  # what check_hand_frame rejects
    with pytest.raises(AssertionError):
        check_hand_frame(frame)
    fixed = L.hand_frame(L.unity_to_openxr_points(mirrored), "right", source="t", source_time=0, receive_time=0)
    check_hand_frame(fixed)


def test_unity_quaternion_conversion_is_the_mirrored_rotation():
    rng = np.random.default_rng(0)
    s = np.diag([1.0, 1.0, -1.0])
    for _ in range(20):
        q = rng.normal(size=4)
        q /= np.linalg.norm(q)
        r = Pose(position=np.zeros(3), quaternion=q).matrix()[:3, :3]  # a rotation in OpenXR axes
        w, x, y, z = q
        unity_xyzw = (-x, -y, z, w)  # its Unity counterpart: conjugated by the z mirror
        r_unity = Pose(position=np.zeros(3), quaternion=[unity_xyzw[3], *unity_xyzw[:3]]).matrix()[:3, :3]
        np.testing.assert_allclose(r_unity, s @ r @ s, atol=1e-12)
        back = Pose(position=np.zeros(3), quaternion=L.unity_to_openxr_quat(unity_xyzw)).matrix()[:3, :3]
        np.testing.assert_allclose(back, r, atol=1e-12)


def test_quaternion_from_matrix_round_trips_every_branch():
    rng = np.random.default_rng(1)
    quats = [rng.normal(size=4) for _ in range(200)] + [np.array(v, float) for v in
             ([1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1], [0, 1, 1, 0])]  # fmt: skip
    for q in quats:
        q = q / np.linalg.norm(q)
        r = Pose(position=np.zeros(3), quaternion=q).matrix()[:3, :3]
        got = L.quat_from_matrix(r)
        assert min(np.abs(got - q).max(), np.abs(got + q).max()) < 1e-9


def test_column_major_pose_and_its_errors():
    m = np.eye(4)
    m[:3, 3] = (0.1, 1.2, -0.3)
    pose = L.pose_from_column_major(m.flatten(order="F"))
    np.testing.assert_allclose(pose.position, (0.1, 1.2, -0.3))
    np.testing.assert_allclose(pose.quaternion, (1, 0, 0, 0))
    with pytest.raises(ValueError, match="16 numbers"):
        L.pose_from_column_major([0.0] * 12)
    with pytest.raises(ValueError, match="not a rotation"):
        L.pose_from_column_major((np.diag([1.0, 1.0, -1.0, 1.0])).flatten())


def test_bad_points_are_refused():
    with pytest.raises(ValueError, match="21 landmarks"):
        L.hand_frame(np.zeros((20, 3)), "right", source="", source_time=0, receive_time=0)
    bad = mediapipe_local()
    bad[3, 1] = np.nan
    with pytest.raises(ValueError, match="NaN"):
        L.hand_frame(bad, "right", source="", source_time=0, receive_time=0)
    with pytest.raises(DegeneratePalmError):
        L.hand_frame(np.zeros((21, 3)), "right", source="", source_time=0, receive_time=0)


def test_synthetic_hand_has_25_distinct_joints():
    j = hand_local_25(0.5)
    assert j.shape == (25, 3)
    d = np.linalg.norm(j[:, None] - j[None], axis=-1)
    assert (d + np.eye(25)).min() > 0.003
