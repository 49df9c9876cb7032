"""The hand's wrist frame, computed from landmarks (shared by every source and by the retargeter).

Origin at the wrist landmark; +y towards the middle-finger knuckle; +z the palm normal pointing out of the palm
(the side the fingers curl towards); +x = y × z.  For a right hand +x points to the thumb side; for a left hand the
same definition makes +x point to the little-finger side, so left landmarks are the x-mirror of right ones.
"""

from __future__ import annotations

import math

import numpy as np

WRIST, INDEX_MCP, MIDDLE_MCP, PINKY_MCP = 0, 5, 9, 17


class DegeneratePalmError(ValueError):
    """The wrist and knuckle landmarks are (nearly) collinear, so the palm has no orientation."""


def wrist_frame_rotation(points: np.ndarray, handedness: str = "right", min_area_m2: float = 1e-5) -> np.ndarray:
    """Rotation R (3×3, columns = frame axes in the input frame) of the wrist frame of ``points`` (21, 3).

    Raises :class:`DegeneratePalmError` when the palm triangle (wrist, index and pinky knuckles) is too small or
    flat to define a frame.
    """
    p = np.asarray(points, dtype=np.float64)
    # Scalar arithmetic on the four palm points: every source calls this once per frame, and numpy's per-call
    # overhead on 3-vectors (np.cross, np.linalg.norm) costs several times the arithmetic itself.
    (w0, w1, w2), (i0, i1, i2), (m0, m1, m2), (k0, k1, k2) = p[[WRIST, INDEX_MCP, MIDDLE_MCP, PINKY_MCP]].tolist()
    a0, a1, a2 = i0 - w0, i1 - w1, i2 - w2
    b0, b1, b2 = k0 - w0, k1 - w1, k2 - w2
    # For a right hand (index - wrist) x (pinky - wrist) points out of the palm; a left hand is mirrored.
    if handedness != "right":
        a0, a1, a2, b0, b1, b2 = b0, b1, b2, a0, a1, a2
    n0, n1, n2 = a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0
    nn = math.sqrt(n0 * n0 + n1 * n1 + n2 * n2)
    area = 0.5 * nn
    if not math.isfinite(area) or area < min_area_m2:
        raise DegeneratePalmError(
            f"degenerate palm: the wrist, index and pinky knuckles span {area * 1e4:.2f} cm² (need ≥ "
            f"{min_area_m2 * 1e4:.2f} cm²); the frame is dropped"
        )
    z0, z1, z2 = n0 / nn, n1 / nn, n2 / nn
    y0, y1, y2 = m0 - w0, m1 - w1, m2 - w2
    d = y0 * z0 + y1 * z1 + y2 * z2
    y0, y1, y2 = y0 - d * z0, y1 - d * z1, y2 - d * z2
    ny = math.sqrt(y0 * y0 + y1 * y1 + y2 * y2)
    if ny < 1e-6:
        raise DegeneratePalmError("degenerate palm: the middle knuckle lies on the palm normal; the frame is dropped")
    y0, y1, y2 = y0 / ny, y1 / ny, y2 / ny
    # columns x = y × z, y, z
    return np.array([[y1 * z2 - y2 * z1, y0, z0], [y2 * z0 - y0 * z2, y1, z1], [y0 * z1 - y1 * z0, y2, z2]])


def to_wrist_frame(points: np.ndarray, handedness: str = "right") -> tuple[np.ndarray, np.ndarray]:
    """Express ``points`` (21, 3) in their wrist frame; returns (local points, R) with ``points = wrist + local @ R.T``."""
    p = np.asarray(points, dtype=np.float64)
    r = wrist_frame_rotation(p, handedness)
    return (p - p[WRIST]) @ r, r
