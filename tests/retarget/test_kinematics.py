"""Forward kinematics and Jacobians against yourdfpy and finite differences; the left hand mirrors the right."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError
from orca.retarget.kinematics import HandKinematics


def test_fk_matches_yourdfpy(kin_right):
    import yourdfpy

    from orca.sim.models import hand_urdf_path

    urdf = yourdfpy.URDF.load(str(hand_urdf_path("right")), load_meshes=False)
    rng = np.random.default_rng(0)
    for q in rng.uniform(kin_right.lower, kin_right.upper, size=(5, 17)):
        urdf.update_cfg(dict(zip(JOINT_NAMES, q, strict=True)))
        p = kin_right.fk(q)
        for i, name in enumerate(kin_right.keypoint_names):
            assert np.allclose(urdf.get_transform(name, "palm")[:3, 3], p[i], atol=1e-12), name


def test_jacobian_matches_finite_differences(kin_right):
    rng = np.random.default_rng(1)
    q = rng.uniform(kin_right.lower, kin_right.upper)
    _p, jac = kin_right.fk_jac(q)
    eps = 1e-6
    for j in range(17):
        dq = np.zeros(17)
        dq[j] = eps
        num = (kin_right.fk(q + dq) - kin_right.fk(q - dq)) / (2 * eps)
        assert np.allclose(jac[:, :, j], num, atol=1e-8), JOINT_NAMES[j]
    assert np.allclose(jac[:, :, 0], 0.0)  # palm-relative keypoints do not depend on the wrist


def test_batched_equals_single(kin_right):
    rng = np.random.default_rng(2)
    qs = rng.uniform(kin_right.lower, kin_right.upper, size=(4, 3, 17))
    p, jac = kin_right.fk_jac(qs)
    p1, j1 = kin_right.fk_jac(qs[2, 1])
    assert p.shape == (4, 3, kin_right.num_keypoints, 3)
    assert np.allclose(p[2, 1], p1) and np.allclose(jac[2, 1], j1)
    assert np.allclose(kin_right.fk(qs)[3, 0], kin_right.fk(qs[3, 0]))


def test_linear_map_matches_keypoint_jacobian(kin_right):
    rng = np.random.default_rng(3)
    g = rng.normal(size=(6, kin_right.num_keypoints))
    lmap = kin_right.linear_map(g, columns=range(1, 17))
    q = rng.uniform(kin_right.lower, kin_right.upper)
    y = lmap(q)
    a = lmap.jacobian()
    p, jac = kin_right.fk_jac(q)
    assert np.allclose(y, g @ p, atol=1e-12)
    ref = np.einsum("rk,kcj->jrc", g, jac[:, :, 1:]).reshape(16, -1)
    assert np.allclose(a, ref, atol=1e-12)


def test_left_hand_is_the_mirror_of_the_right(kin_right, kin_left):
    q = np.random.default_rng(4).uniform(kin_right.lower, kin_right.upper, size=(8, 17))
    assert np.allclose(kin_left.fk(q), kin_right.fk(q) * np.array([-1.0, 1.0, 1.0]), atol=1e-12)
    assert np.allclose(kin_left.lower, kin_right.lower) and np.allclose(kin_left.upper, kin_right.upper)


def test_wrist_angle_recovers_a_forearm_direction(kin_right):
    from orca.retarget.kinematics import _rot

    for angle in (-0.9, -0.2, 0.0, 0.4):
        # turning the wrist by `angle` turns the forearm, seen from the palm, by -angle about the wrist axis
        f = _rot(kin_right.wrist_axis, -angle) @ kin_right.forearm_direction
        assert kin_right.wrist_angle_for_forearm(f) == pytest.approx(angle, abs=1e-9)
    far = _rot(kin_right.wrist_axis, 2.5) @ kin_right.forearm_direction  # beyond the range: clipped
    assert kin_right.lower[0] <= kin_right.wrist_angle_for_forearm(far) <= kin_right.upper[0]


def test_bad_urdf_is_one_clear_error(tmp_path):
    bad = tmp_path / "bad.urdf"
    bad.write_text(
        '<robot name="x"><link name="palm"/><link name="a"/>'
        '<joint name="finger" type="revolute"><parent link="palm"/><child link="a"/><axis xyz="0 0 1"/>'
        '<limit lower="0" upper="1" effort="1" velocity="1"/></joint></robot>'
    )
    with pytest.raises(OrcaError, match="JOINT_NAMES"):
        HandKinematics.from_urdf(bad)
    with pytest.raises(OrcaError, match="no URDF"):
        HandKinematics.from_urdf(tmp_path / "missing.urdf")
