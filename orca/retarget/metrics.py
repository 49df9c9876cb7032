"""Retargeting quality metrics, shared by the tests and ``benchmarks/bench_retarget.py``.

They compare the robot's keypoints (from forward kinematics of the output) with the human's landmarks, in the
same wrist frame, using definitions that do not favour our own objective:

* **key-vector error** (mm): wrist → fingertip and wrist → PIP (thumb: IP) vectors, robot vs human times one
  global scale (robot hand length / human hand length): the quantity dex-retargeting's vector optimizer minimises;
* **direction cosine**: cosine between robot and human wrist → fingertip directions and distal-segment directions
  (scale-free);
* **pinch distance error** (mm): |robot − human| thumb-tip ↔ fingertip distance, per finger, unscaled (contact is
  contact), the **pinch success** rate: among frames where the human's thumb tip is within ``threshold`` of a
  fingertip, the share where the robot's is too, and **false pinches**: among frames where the human's is more
  than twice ``threshold`` away, the share where the robot's is within it;
* **fraction of joints at a limit**, **mean |jerk|** (rad/s³) and **time per frame** (p50/p99 ms).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from orca.core.joints import FINGERS, JOINT_SITES, TIP_SITES
from orca.retarget.kinematics import HandKinematics
from orca.retarget.objective import RobotGeometry

#: human landmark ↔ robot keypoint pairs of the key-vector metric (tips first, then PIPs / thumb IP)
KEYVECTOR_PAIRS: tuple[tuple[int, str], ...] = (
    (4, TIP_SITES["thumb"]), (8, TIP_SITES["index"]), (12, TIP_SITES["middle"]), (16, TIP_SITES["ring"]),
    (20, TIP_SITES["pinky"]),
    (3, JOINT_SITES["thumb_dip"]), (6, JOINT_SITES["index_pip"]), (10, JOINT_SITES["middle_pip"]),
    (14, JOINT_SITES["ring_pip"]), (18, JOINT_SITES["pinky_pip"]),
)  # fmt: skip
#: distal segments: (human base, human tip), (robot base, robot tip)
DISTAL_PAIRS: tuple[tuple[tuple[int, int], tuple[str, str]], ...] = (
    ((3, 4), (JOINT_SITES["thumb_dip"], TIP_SITES["thumb"])),
    *[((b, b + 2), (JOINT_SITES[f"{f}_pip"], TIP_SITES[f])) for f, b in zip(FINGERS[1:], (6, 10, 14, 18), strict=True)],
)
PINCH_FINGERS: tuple[str, ...] = FINGERS[1:]
_HUMAN_TIPS = np.array([8, 12, 16, 20])


def robot_points_wrist_frame(
    kin: HandKinematics, geo: RobotGeometry, q: np.ndarray, names: Sequence[str]
) -> np.ndarray:
    """Robot keypoints ``names`` for ``q`` (..., 17), wrist-relative, in the canonical wrist frame (..., n, 3)."""
    p = kin.fk(q)[..., kin.index(names), :]
    return (p - geo.wrist) @ geo.rotation


def hand_length(local: np.ndarray) -> np.ndarray:
    """Wrist → middle knuckle → middle tip along the bones (m), for landmarks (..., 21, 3)."""
    chain = local[..., [0, 9, 10, 11, 12], :]
    return np.linalg.norm(np.diff(chain, axis=-2), axis=-1).sum(axis=-1)


def robot_hand_length(kin: HandKinematics, geo: RobotGeometry) -> float:
    """The robot's :func:`hand_length` with the middle finger straight (zero pose)."""
    q = np.zeros(17)
    pts = robot_points_wrist_frame(kin, geo, q, [JOINT_SITES["middle_pip"], TIP_SITES["middle"]])
    knuckle = (geo.knuckle["middle"] - geo.wrist) @ geo.rotation
    chain = np.vstack([np.zeros(3), knuckle, pts])
    return float(np.linalg.norm(np.diff(chain, axis=0), axis=1).sum())


@dataclass(frozen=True)
class Metrics:
    """Summary over a sequence of frames (see the module docstring for definitions)."""

    keyvector_error_mm: float
    tip_error_mm: float
    direction_cosine: float
    pinch_error_mm: dict[str, float]
    pinch_success: dict[str, tuple[int, int]]  # finger -> (frames robot within threshold, frames human within)
    false_pinch: dict[str, tuple[int, int]]  # finger -> (frames robot within threshold, frames human beyond 2×)
    fraction_at_limit: float
    mean_abs_jerk: float
    frames: int

    @property
    def pinch_error_mean_mm(self) -> float:
        return float(np.mean(list(self.pinch_error_mm.values())))

    def as_dict(self) -> dict[str, object]:
        return {
            "keyvector_error_mm": self.keyvector_error_mm,
            "tip_error_mm": self.tip_error_mm,
            "direction_cosine": self.direction_cosine,
            "pinch_error_mm": self.pinch_error_mm,
            "pinch_success": self.pinch_success,
            "false_pinch": self.false_pinch,
            "fraction_at_limit": self.fraction_at_limit,
            "mean_abs_jerk": self.mean_abs_jerk,
            "frames": self.frames,
        }


def pinch_distances(robot_tips_thumb_first: np.ndarray) -> np.ndarray:
    """(..., 4) thumb-tip ↔ index/middle/ring/pinky tip distances from (..., 5, 3) tips, thumb first."""
    t = robot_tips_thumb_first
    return np.linalg.norm(t[..., 1:, :] - t[..., :1, :], axis=-1)


def human_pinch_distances(local: np.ndarray) -> np.ndarray:
    """(..., 4) thumb-tip ↔ index/middle/ring/pinky tip distances of landmarks (..., 21, 3)."""
    return np.linalg.norm(local[..., _HUMAN_TIPS, :] - local[..., 4:5, :], axis=-1)


def evaluate(
    kin: HandKinematics,
    geo: RobotGeometry,
    q: np.ndarray,
    local: np.ndarray,
    dt: float,
    scale: float | None = None,
    lower: np.ndarray | None = None,
    upper: np.ndarray | None = None,
    pinch_threshold: float = 0.015,
    limit_tolerance: float = np.deg2rad(1.0),
) -> Metrics:
    """Metrics of joint trajectories ``q`` (N, 17) against human landmarks ``local`` (N, 21, 3, wrist frame).

    ``scale`` is the robot/human size ratio for the key-vector error (default: robot hand length over the
    median human hand length); ``dt`` the frame period (s) for the jerk.
    """
    q = np.asarray(q, dtype=np.float64)
    local = np.asarray(local, dtype=np.float64)
    if scale is None:
        scale = robot_hand_length(kin, geo) / float(np.median(hand_length(local)))
    names = [n for _, n in KEYVECTOR_PAIRS]
    robot = robot_points_wrist_frame(kin, geo, q, names)
    human = local[:, [i for i, _ in KEYVECTOR_PAIRS], :] * scale
    err = np.linalg.norm(robot - human, axis=-1)
    cos_tip = _cos(robot[:, :5], local[:, [4, 8, 12, 16, 20]])
    rb = robot_points_wrist_frame(kin, geo, q, [n for _, (a, b) in DISTAL_PAIRS for n in (a, b)])
    rd = rb[:, 1::2] - rb[:, 0::2]
    hd = local[:, [b for (_, b), _ in DISTAL_PAIRS]] - local[:, [a for (a, _), _ in DISTAL_PAIRS]]
    cos_dir = _cos(rd, hd)
    rp = pinch_distances(robot[:, :5])
    hp = human_pinch_distances(local)
    pinch_err = {f: float(np.mean(np.abs(rp[:, i] - hp[:, i]))) * 1e3 for i, f in enumerate(PINCH_FINGERS)}
    success, false = {}, {}
    for i, f in enumerate(PINCH_FINGERS):
        m = hp[:, i] < pinch_threshold
        success[f] = (int(np.sum(rp[m, i] < pinch_threshold)), int(np.sum(m)))
        apart = hp[:, i] > 2 * pinch_threshold
        false[f] = (int(np.sum(rp[apart, i] < pinch_threshold)), int(np.sum(apart)))
    lo = kin.lower if lower is None else lower
    hi = kin.upper if upper is None else upper
    at_limit = float(np.mean((q[:, 1:] <= lo[1:] + limit_tolerance) | (q[:, 1:] >= hi[1:] - limit_tolerance)))
    return Metrics(
        keyvector_error_mm=float(err.mean()) * 1e3,
        tip_error_mm=float(err[:, :5].mean()) * 1e3,
        direction_cosine=float(np.mean(np.concatenate([cos_tip.ravel(), cos_dir.ravel()]))),
        pinch_error_mm=pinch_err,
        pinch_success=success,
        false_pinch=false,
        fraction_at_limit=at_limit,
        mean_abs_jerk=mean_abs_jerk(q, dt),
        frames=int(q.shape[0]),
    )


def _cos(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    na = np.linalg.norm(a, axis=-1)
    nb = np.linalg.norm(b, axis=-1)
    return np.einsum("...i,...i->...", a, b) / np.maximum(na * nb, 1e-12)


def mean_abs_jerk(q: np.ndarray, dt: float) -> float:
    """Mean |d³q/dt³| (rad/s³) by third finite differences over joints and frames."""
    q = np.asarray(q, dtype=np.float64)
    if q.shape[0] < 4:
        return 0.0
    return float(np.mean(np.abs(np.diff(q, n=3, axis=0)))) / dt**3


def time_stats(seconds: Sequence[float]) -> dict[str, float]:
    """p50 / p99 / mean of per-frame times, in ms."""
    t = np.asarray(seconds, dtype=np.float64) * 1e3
    return {"p50_ms": float(np.median(t)), "p99_ms": float(np.percentile(t, 99)), "mean_ms": float(t.mean())}
