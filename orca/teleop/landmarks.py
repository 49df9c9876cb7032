"""Every tracker's joints → the one HandFrame: the 25→21 / 26→21 joint maps and the wrist-frame conversion.

Each source hands :func:`hand_frame` 21 points in MediaPipe/OpenPose order, in metres, in *any* right-handed frame
(camera, headset world, glove world).  :func:`hand_frame` expresses them in the wrist frame of
:mod:`orca.core.frames`, so the retargeter never learns which device a frame came from.  Frames from left-handed
engines (Unity) are converted to right-handed first (:func:`unity_to_openxr_points`); a reflection left in would
flip the palm normal, which the conformance tests catch.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from orca.core.frames import to_wrist_frame
from orca.core.joints import Side
from orca.core.types import HandFrame, Pose

#: WebXR Hand Input joint order (the ``XRHand`` iteration order), 25 joints.
WEBXR_JOINTS: tuple[str, ...] = (
    "wrist",
    "thumb-metacarpal", "thumb-phalanx-proximal", "thumb-phalanx-distal", "thumb-tip",
    "index-finger-metacarpal", "index-finger-phalanx-proximal", "index-finger-phalanx-intermediate",
    "index-finger-phalanx-distal", "index-finger-tip",
    "middle-finger-metacarpal", "middle-finger-phalanx-proximal", "middle-finger-phalanx-intermediate",
    "middle-finger-phalanx-distal", "middle-finger-tip",
    "ring-finger-metacarpal", "ring-finger-phalanx-proximal", "ring-finger-phalanx-intermediate",
    "ring-finger-phalanx-distal", "ring-finger-tip",
    "pinky-finger-metacarpal", "pinky-finger-phalanx-proximal", "pinky-finger-phalanx-intermediate",
    "pinky-finger-phalanx-distal", "pinky-finger-tip",
)  # fmt: skip

#: WebXR 25 → MediaPipe 21.  The thumb metacarpal joint sits at the CMC; the four finger metacarpal joints (near
#: the wrist, not at the knuckle) have no MediaPipe counterpart and are dropped.
WEBXR_TO_MEDIAPIPE: tuple[int, ...] = (0, 1, 2, 3, 4, 6, 7, 8, 9, 11, 12, 13, 14, 16, 17, 18, 19, 21, 22, 23, 24)

#: OpenXR XR_EXT_hand_tracking 26 (0 = palm, 1 = wrist, …) → MediaPipe 21; the Hand Tracking Streamer app already
#: sends its landmarks in this reduced order.
OPENXR_TO_MEDIAPIPE: tuple[int, ...] = (1, 2, 3, 4, 5, 7, 8, 9, 10, 12, 13, 14, 15, 17, 18, 19, 20, 22, 23, 24, 25)
_WEBXR_TO_MEDIAPIPE = np.array(WEBXR_TO_MEDIAPIPE)


def webxr_to_mediapipe(joints: np.ndarray) -> np.ndarray:
    """(25, 3) WebXR joint positions → (21, 3) in MediaPipe order."""
    j = np.asarray(joints, dtype=np.float64)
    if j.shape != (25, 3):
        raise ValueError(f"WebXR hands have 25 joints of 3 coordinates, got shape {j.shape}")
    return j[_WEBXR_TO_MEDIAPIPE]


def hand_frame(
    points: np.ndarray,
    handedness: Side,
    *,
    source: str,
    source_time: float,
    receive_time: float,
    world: bool | Pose = False,
    epoch: int = 0,
) -> HandFrame:
    """A :class:`HandFrame` from 21 points (m, MediaPipe order, any right-handed frame).

    ``world`` says where the points are: ``True`` — in the operator's world frame (x right, y up, z back: WebXR,
    Manus); a :class:`Pose` — in that pose's frame, given in the world (HTS's wrist-relative landmarks and its
    wrist root pose); ``False`` — in a frame unrelated to the world (a camera).  When known, ``wrist_pose`` is
    the wrist-frame itself in the world: its position the wrist landmark, its rotation the HandFrame's axes
    (x, y, z of :mod:`orca.core.frames`), so every device's wrist pose means the same thing.

    Raises ``ValueError`` (or :class:`orca.core.frames.DegeneratePalmError`) for points that cannot be a hand;
    sources count those as dropped.
    """
    p = np.asarray(points, dtype=np.float64)
    if p.shape != (21, 3):
        raise ValueError(f"a hand needs 21 landmarks of 3 coordinates, got shape {p.shape}")
    if not np.all(np.isfinite(p)):
        raise ValueError("landmarks hold NaN or inf")
    local, r = to_wrist_frame(p, handedness)
    wrist_pose = None
    if world is True:
        wrist_pose = Pose(position=p[0], quaternion=quat_from_matrix(r), frame="operator")
    elif isinstance(world, Pose):
        t = world.matrix()
        wrist_pose = Pose(position=t[:3, 3] + t[:3, :3] @ p[0], quaternion=quat_from_matrix(t[:3, :3] @ r),
                          frame=world.frame)  # fmt: skip
    return HandFrame(
        landmarks=local,
        handedness=handedness,
        source_time=float(source_time),
        receive_time=float(receive_time),
        wrist_pose=wrist_pose,
        source=source,
        epoch=int(epoch),
    )


# --- poses ------------------------------------------------------------------------------------------------------
def quat_from_matrix(r: np.ndarray) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a 3×3 rotation matrix (Shepperd's method: stable for every rotation)."""
    # Python floats, not numpy scalars: this runs once per tracked frame, and a numpy scalar op costs ~10x more.
    (m00, m01, m02), (m10, m11, m12), (m20, m21, m22) = np.asarray(r, dtype=np.float64)[:3, :3].tolist()
    tr = m00 + m11 + m22
    if tr > 0:
        s = 2.0 * math.sqrt(tr + 1.0)
        q = [0.25 * s, (m21 - m12) / s, (m02 - m20) / s, (m10 - m01) / s]
    elif m00 > m11 and m00 > m22:
        s = 2.0 * math.sqrt(1.0 + m00 - m11 - m22)
        q = [(m21 - m12) / s, 0.25 * s, (m01 + m10) / s, (m02 + m20) / s]
    elif m11 > m22:
        s = 2.0 * math.sqrt(1.0 + m11 - m00 - m22)
        q = [(m02 - m20) / s, (m01 + m10) / s, 0.25 * s, (m12 + m21) / s]
    else:
        s = 2.0 * math.sqrt(1.0 + m22 - m00 - m11)
        q = [(m10 - m01) / s, (m02 + m20) / s, (m12 + m21) / s, 0.25 * s]
    n = math.sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3])
    return np.array([v / n for v in q] if q[0] >= 0 else [-v / n for v in q])


def is_rigid_column_major(m: Sequence[float], atol: float = 1e-3) -> bool:
    """Whether 16 finite floats (a column-major 4×4, as WebXR sends) hold a proper rotation: RᵀR = I within
    ``atol`` (the diagonal, as ``np.allclose``, within ``atol`` + 1e-5) and det R > 0.

    Scalar arithmetic on the nine numbers: the Quest decoder checks two matrices per message, and ``np.allclose``
    plus ``np.linalg.det`` on a 3×3 cost ~20x more than the arithmetic.
    """
    a0, a1, a2, _, b0, b1, b2, _, c0, c1, c2 = m[:11]  # the rotation's three columns (row 3 is 0, 0, 0, 1)
    diag = atol + 1e-5
    if not (abs(a0 * a0 + a1 * a1 + a2 * a2 - 1.0) <= diag and abs(b0 * b0 + b1 * b1 + b2 * b2 - 1.0) <= diag
            and abs(c0 * c0 + c1 * c1 + c2 * c2 - 1.0) <= diag):  # fmt: skip
        return False
    if not (abs(a0 * b0 + a1 * b1 + a2 * b2) <= atol and abs(a0 * c0 + a1 * c1 + a2 * c2) <= atol
            and abs(b0 * c0 + b1 * c1 + b2 * c2) <= atol):  # fmt: skip
        return False
    return a0 * (b1 * c2 - b2 * c1) - a1 * (b0 * c2 - b2 * c0) + a2 * (b0 * c1 - b1 * c0) >= 0


def pose_from_column_major(values: np.ndarray | list[float], frame: str = "operator") -> Pose:
    """A :class:`Pose` from a WebXR ``XRRigidTransform.matrix`` (16 floats, column-major, metres)."""
    m = np.asarray(values, dtype=np.float64).reshape(-1)
    if m.shape != (16,):
        raise ValueError(f"a 4×4 pose matrix needs 16 numbers, got {m.shape[0]}")
    t = m.reshape(4, 4, order="F")
    if not np.isfinite(m).all() or not is_rigid_column_major(m.tolist()):
        raise ValueError("the pose matrix's rotation part is not a rotation")
    return Pose(position=t[:3, 3].copy(), quaternion=quat_from_matrix(t[:3, :3]), frame=frame)


def unity_to_openxr_points(points: np.ndarray) -> np.ndarray:
    """Unity (left-handed: x right, y up, z forward) → OpenXR (right-handed: x right, y up, z backwards)."""
    p = np.array(points, dtype=np.float64, copy=True)
    p[..., 2] *= -1.0
    return p


def unity_to_openxr_quat(xyzw: np.ndarray | list[float]) -> np.ndarray:
    """A Unity rotation (x, y, z, w) → the same physical rotation in OpenXR axes, as (w, x, y, z).

    Mirroring z conjugates the rotation matrix by S = diag(1, 1, −1), which keeps w and z and negates x and y.
    """
    x, y, z, w = (float(v) for v in xyzw)
    return np.array([w, -x, -y, z])
