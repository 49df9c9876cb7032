"""The arms' kinematics, written from their published descriptions (no meshes, no downloads).

An :class:`ArmSpec` is a serial chain: for each joint, the pose of the child link frame in the parent link frame,
the joint axis in the child frame, and the joint's published limits.  The MJCF and URDF generators
(:mod:`orca.arm.generate`) turn a spec into simple capsule geometry, so the shipped files stay small and the
kinematics stay exactly the published ones.

* **Franka Emika Panda**: the manufacturer's Denavit-Hartenberg table in Craig's (modified) convention,
  ``T_i = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i)``, the flange 0.107 m beyond joint 7, the
  published joint position limits and velocity limits, and the link masses identified by Gaz et al. (RA-L 2019).
* **OpenArm v10** (Enactic): the published joint layout of the v10 description (joint origins, axes and limits per
  side, link masses), with the end-effector mount where the published gripper attaches.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from orca.core.joints import Side

Vec3 = tuple[float, float, float]
Quat = tuple[float, float, float, float]  # (w, x, y, z)

IDENTITY: Quat = (1.0, 0.0, 0.0, 0.0)


def quat_axis_angle(axis: Vec3, angle: float) -> Quat:
    """Unit quaternion (w, x, y, z) of a rotation of ``angle`` rad about ``axis``."""
    a = np.asarray(axis, dtype=np.float64)
    a = a / np.linalg.norm(a)
    s = math.sin(angle / 2.0)
    return (math.cos(angle / 2.0), float(a[0] * s), float(a[1] * s), float(a[2] * s))


def quat_mul(p: Quat, q: Quat) -> Quat:
    """Hamilton product ``p ⊗ q`` (apply q, then p)."""
    pw, px, py, pz = p
    qw, qx, qy, qz = q
    return (
        pw * qw - px * qx - py * qy - pz * qz,
        pw * qx + px * qw + py * qz - pz * qy,
        pw * qy - px * qz + py * qw + pz * qx,
        pw * qz + px * qy - py * qx + pz * qw,
    )


def quat_rpy(roll: float, pitch: float, yaw: float) -> Quat:
    """URDF ``rpy`` (fixed-axis X, then Y, then Z) as a quaternion."""
    return quat_mul(
        quat_axis_angle((0, 0, 1), yaw), quat_mul(quat_axis_angle((0, 1, 0), pitch), quat_axis_angle((1, 0, 0), roll))
    )


def quat_to_matrix(q: Quat) -> np.ndarray:
    w, x, y, z = q
    return np.array(
        [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    )


def _clean(v: float) -> float:
    """Round away float noise (1e-17 from cos(pi/2)) so generated files are stable and readable."""
    r = round(v, 12)
    return 0.0 if r == 0.0 else r


@dataclass(frozen=True)
class ArmJoint:
    """One revolute joint and the link it moves."""

    name: str
    #: origin of the child link frame in the parent link frame (m)
    pos: Vec3
    #: orientation of the child link frame in the parent link frame
    quat: Quat
    #: rotation axis in the child link frame (unit)
    axis: Vec3
    #: published position limits (rad)
    range: tuple[float, float]
    #: published maximum joint speed (rad/s)
    velocity: float
    #: published maximum joint torque (N m)
    effort: float
    #: mass of the link this joint moves (kg)
    mass: float
    #: radius of the capsule drawn for that link (m): drawing and contact only
    radius: float


@dataclass(frozen=True)
class ArmSpec:
    """A serial arm: base, joints proximal to distal, and the flange where a hand mounts."""

    name: str
    joints: tuple[ArmJoint, ...]
    #: flange frame (z out of the flange) in the last link's frame
    flange_pos: Vec3
    flange_quat: Quat
    base_mass: float
    base_radius: float
    #: a comfortable posture inside the limits, hand in front of the base (rad)
    home: tuple[float, ...]
    #: where the numbers come from
    source: str
    #: teleop limits for the hand's wrist pivot: reach from the shoulder (m), a box about the base (world axes, m)
    reach: float = 1.0
    workspace_min: Vec3 = (0.1, -0.7, 0.12)
    workspace_max: Vec3 = (1.0, 0.7, 1.0)

    @property
    def dof(self) -> int:
        return len(self.joints)

    @property
    def lower(self) -> np.ndarray:
        return np.array([j.range[0] for j in self.joints])

    @property
    def upper(self) -> np.ndarray:
        return np.array([j.range[1] for j in self.joints])

    @property
    def velocity(self) -> np.ndarray:
        return np.array([j.velocity for j in self.joints])

    def forward(self, q: np.ndarray) -> np.ndarray:
        """4×4 flange pose in the arm's base frame at joint positions ``q``: the spec's own FK, for checks."""
        t = np.eye(4)
        for joint, angle in zip(self.joints, np.asarray(q, dtype=np.float64), strict=True):
            step = np.eye(4)
            step[:3, :3] = quat_to_matrix(joint.quat)
            step[:3, 3] = joint.pos
            rot = np.eye(4)
            rot[:3, :3] = quat_to_matrix(quat_axis_angle(joint.axis, float(angle)))
            t = t @ step @ rot
        flange = np.eye(4)
        flange[:3, :3] = quat_to_matrix(self.flange_quat)
        flange[:3, 3] = self.flange_pos
        return t @ flange


# --------------------------------------------------------------------------------------------------------------
# Franka Emika Panda
# --------------------------------------------------------------------------------------------------------------

#: Craig (modified) DH rows (a_{i-1} [m], d_i [m], alpha_{i-1} [rad]) of joints 1..7, then the flange.
PANDA_DH: tuple[tuple[float, float, float], ...] = (
    (0.0, 0.333, 0.0),
    (0.0, 0.0, -math.pi / 2),
    (0.0, 0.316, math.pi / 2),
    (0.0825, 0.0, math.pi / 2),
    (-0.0825, 0.384, -math.pi / 2),
    (0.0, 0.0, math.pi / 2),
    (0.088, 0.0, math.pi / 2),
)
PANDA_FLANGE_D = 0.107
#: published joint position limits (rad)
PANDA_LIMITS: tuple[tuple[float, float], ...] = (
    (-2.8973, 2.8973),
    (-1.7628, 1.7628),
    (-2.8973, 2.8973),
    (-3.0718, -0.0698),
    (-2.8973, 2.8973),
    (-0.0175, 3.7525),
    (-2.8973, 2.8973),
)
PANDA_VELOCITY = (2.1750, 2.1750, 2.1750, 2.1750, 2.6100, 2.6100, 2.6100)  # rad/s
PANDA_EFFORT = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)  # N m
PANDA_MASS = (4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522)  # kg, Gaz et al. 2019
PANDA_RADIUS = (0.060, 0.060, 0.055, 0.055, 0.050, 0.045, 0.040)
#: the "ready" posture of Franka's examples: flange pointing down in front of the base
PANDA_HOME = (0.0, -math.pi / 4, 0.0, -3 * math.pi / 4, 0.0, math.pi / 2, math.pi / 4)


def dh_craig_to_joint(a: float, d: float, alpha: float) -> tuple[Vec3, Quat]:
    """Child frame of one Craig DH row at theta = 0: RotX(alpha) TransX(a) TransZ(d), as (pos, quat)."""
    # The translation d is along the *rotated* z axis: RotX(alpha) applied to (0, 0, d).
    pos = (_clean(a), _clean(-math.sin(alpha) * d), _clean(math.cos(alpha) * d))
    q = quat_axis_angle((1, 0, 0), alpha)
    return pos, tuple(_clean(c) for c in q)  # type: ignore[return-value]


def panda_spec() -> ArmSpec:
    joints = []
    for i, (a, d, alpha) in enumerate(PANDA_DH):
        pos, quat = dh_craig_to_joint(a, d, alpha)
        joints.append(
            ArmJoint(
                name=f"joint{i + 1}",
                pos=pos,
                quat=quat,
                axis=(0.0, 0.0, 1.0),
                range=PANDA_LIMITS[i],
                velocity=PANDA_VELOCITY[i],
                effort=PANDA_EFFORT[i],
                mass=PANDA_MASS[i],
                radius=PANDA_RADIUS[i],
            )
        )
    return ArmSpec(
        name="panda",
        joints=tuple(joints),
        flange_pos=(0.0, 0.0, PANDA_FLANGE_D),
        flange_quat=IDENTITY,
        base_mass=2.814271,
        base_radius=0.065,
        home=PANDA_HOME,
        source="Franka Emika Panda: published Craig DH parameters, joint and velocity limits; Gaz et al. 2019 masses",
    )


# --------------------------------------------------------------------------------------------------------------
# OpenArm v10
# --------------------------------------------------------------------------------------------------------------

_HALF_PI = math.pi / 2
#: (origin xyz in parent link, rpy, axis, range, effort N m, mass kg) for the RIGHT arm, joints 1..7.
_OPENARM_RIGHT = (
    ((0.0, 0.0, 0.0625), (0.0, 0.0, 0.0), (0, 0, 1), (-1.396263, 3.490659), 54.0, 1.1416685),
    ((-0.0301, 0.0, 0.06), (_HALF_PI, 0.0, 0.0), (-1, 0, 0), (-0.1745327, 3.3161253), 54.0, 0.2775093),
    ((0.0301, 0.0, 0.06625), (0.0, 0.0, 0.0), (0, 0, 1), (-1.570796, 1.570796), 28.0, 1.0738633),
    ((0.0, 0.0315, 0.15375), (0.0, 0.0, 0.0), (0, 1, 0), (0.0, 2.443461), 28.0, 1.3699337),
    ((0.0, -0.0315, 0.0955), (0.0, 0.0, 0.0), (0, 0, 1), (-1.570796, 1.570796), 10.0, 0.5506588),
    ((0.0375, 0.0, 0.1205), (0.0, 0.0, 0.0), (1, 0, 0), (-0.785398, 0.785398), 10.0, 0.3540203),
    ((-0.0375, 0.0, 0.0), (0.0, 0.0, 0.0), (0, 1, 0), (-1.570796, 1.570796), 10.0, 0.5499771),
)
OPENARM_RADIUS = (0.045, 0.040, 0.040, 0.038, 0.035, 0.032, 0.032)
#: joint speed limit used for IK; the published 8-45 rad/s are motor ratings, not safe teleop speeds
OPENARM_VELOCITY = (3.0, 3.0, 3.0, 3.0, 4.0, 4.0, 4.0)
#: link8 offset and the published end-effector mount (where the OpenArm gripper attaches), in link7's frame
OPENARM_FLANGE = (0.0, 0.0205 - 0.025, 0.1001)
#: shoulders on the published body column: arm base (link0) pose in the body frame, per side
OPENARM_SHOULDER: dict[str, tuple[Vec3, tuple[float, float, float]]] = {
    "right": ((0.0, -0.031, 0.698), (_HALF_PI, 0.0, 0.0)),
    "left": ((0.0, 0.031, 0.698), (-_HALF_PI, 0.0, 0.0)),
}
OPENARM_BODY_MASS = 13.89


def openarm_spec(side: Side) -> ArmSpec:
    """One OpenArm v10 arm.  The left arm is the published mirror: joint 1 and 2 ranges, joint 2's frame, joint 7's
    axis."""
    joints = []
    for i, (xyz, rpy, axis, rng, effort, mass) in enumerate(_OPENARM_RIGHT):
        if side == "left":
            if i == 0:
                rng = (-rng[1], -rng[0])
            elif i == 1:
                rpy = (-rpy[0], rpy[1], rpy[2])
                rng = (-rng[1], -rng[0])
            elif i == 6:
                axis = (0, -1, 0)
        joints.append(
            ArmJoint(
                name=f"joint{i + 1}",
                pos=tuple(float(v) for v in xyz),  # type: ignore[arg-type]
                quat=tuple(_clean(c) for c in quat_rpy(*rpy)),  # type: ignore[arg-type]
                axis=tuple(float(v) for v in axis),  # type: ignore[arg-type]
                range=rng,
                velocity=OPENARM_VELOCITY[i],
                effort=effort,
                mass=mass,
                radius=OPENARM_RADIUS[i],
            )
        )
    # Home: upper arm down, elbow at 90 degrees so the forearm points forward; joint 2 opens the arm slightly.
    j2 = 0.1 if side == "right" else -0.1
    return ArmSpec(
        name="openarm",
        joints=tuple(joints),
        flange_pos=OPENARM_FLANGE,
        flange_quat=IDENTITY,
        base_mass=1.1432285,
        base_radius=0.045,
        home=(0.0, j2, 0.0, math.pi / 2, 0.0, 0.0, 0.0),
        source="OpenArm v10 (Enactic): published joint origins, axes, limits and link masses",
        reach=0.78,
        workspace_min=(0.05, -0.6, -0.6),
        workspace_max=(0.85, 0.6, 0.35),
    )
