"""Small rigid-transform helpers (4×4 homogeneous matrices) shared by the model description and its writers.

Kept free of scipy/mujoco so the description (and therefore ``models/``) can be regenerated with numpy alone, and
so the URDF and MJCF writers convert rotations the same way.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import numpy.typing as npt

#: The x = 0 mirror that turns a right hand into a left hand.
MIRROR_X = np.diag([-1.0, 1.0, 1.0, 1.0])


def rpy_matrix(rpy: Sequence[float]) -> np.ndarray:
    """3×3 rotation of URDF roll-pitch-yaw (fixed axes x, y, z: R = Rz(yaw) Ry(pitch) Rx(roll))."""
    r, p, y = (float(v) for v in rpy)
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array(
        [
            [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
            [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
            [-sp, cp * sr, cp * cr],
        ]
    )


def transform(xyz: npt.ArrayLike = (0.0, 0.0, 0.0), rpy: Sequence[float] = (0.0, 0.0, 0.0)) -> np.ndarray:
    """4×4 transform from a translation and URDF roll-pitch-yaw."""
    t = np.eye(4)
    t[:3, :3] = rpy_matrix(rpy)
    t[:3, 3] = np.asarray(xyz, dtype=np.float64)
    return t


def translation(xyz: npt.ArrayLike) -> np.ndarray:
    return transform(xyz)


def axis_angle(axis: Sequence[float], angle: float) -> np.ndarray:
    """4×4 rotation by ``angle`` (rad) about the unit ``axis`` (Rodrigues)."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    t = np.eye(4)
    t[:3, :3] = np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * (k @ k)
    return t


def matrix_to_quat(rot: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (w, x, y, z), MuJoCo's convention, of a 3×3 rotation (Shepperd's method, w ≥ 0)."""
    m = np.asarray(rot, dtype=np.float64)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = (0.25 * s, (m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s)
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        q = ((m[2, 1] - m[1, 2]) / s, 0.25 * s, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s)
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        q = ((m[0, 2] - m[2, 0]) / s, (m[0, 1] + m[1, 0]) / s, 0.25 * s, (m[1, 2] + m[2, 1]) / s)
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        q = ((m[1, 0] - m[0, 1]) / s, (m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, 0.25 * s)
    qa = np.array(q)
    qa /= np.linalg.norm(qa)
    if qa[0] < 0:
        qa = -qa
    return tuple(float(v) for v in qa)  # type: ignore[return-value]


def frame_from_axes(origin: npt.ArrayLike, z: npt.ArrayLike, y_hint: npt.ArrayLike) -> np.ndarray:
    """A right-handed frame at ``origin`` with z along ``z`` and y as close to ``y_hint`` as orthogonality allows."""
    zz = np.asarray(z, dtype=np.float64)
    zz = zz / np.linalg.norm(zz)
    yy = np.asarray(y_hint, dtype=np.float64)
    yy = yy - zz * float(yy @ zz)
    yy = yy / np.linalg.norm(yy)
    xx = np.cross(yy, zz)
    t = np.eye(4)
    t[:3, :3] = np.column_stack([xx, yy, zz])
    t[:3, 3] = np.asarray(origin, dtype=np.float64)
    return t


def mirror(t: np.ndarray) -> np.ndarray:
    """The x = 0 mirror image of a frame: ``M T M`` (a proper transform again, since M is its own inverse)."""
    return MIRROR_X @ t @ MIRROR_X


def mirror_axis(axis: Sequence[float]) -> np.ndarray:
    """A joint axis under the x = 0 mirror, so that a positive angle moves the mirrored link the mirrored way.

    Conjugating a rotation by a reflection reverses its sense: ``M Rot(a, θ) M = Rot(-M a, θ)``.
    """
    a = np.asarray(axis, dtype=np.float64)
    return np.array([a[0], -a[1], -a[2]])
