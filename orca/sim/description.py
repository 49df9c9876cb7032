"""The one kinematic description of the Orcahand v2, from which every shipped model file is generated.

``models/urdf/orcahand_{right,left}.urdf`` and ``models/mjcf/*.xml`` are written from :func:`hand_description` by
``python -m orca.sim.generate``; nothing in them is edited by hand, so URDF kinematics (retargeting), MuJoCo
dynamics (simulation) and the metrics that compare them can never drift apart.

Numbers come from the v2 right-hand URDF joint table (shared/reference/orcahand-kinematics.md, T1): joint origins,
roll-pitch-yaw, axes, link masses.  One deliberate change: the four finger abduction axes are flipped, so that a
positive abduction turns every finger towards the pinky, the convention of orca_core and of ``conf/hand`` (ROMs,
neutral, the ``spread`` pose).  Limits come from the v2 range-of-motion table (degrees, as in
``conf/hand/*.yaml``).  Angles printed there as ±1.5708/±3.1416 are taken as exact π/2 and π, and -0.6109/-1.2217
as exact -35°/-70° (the thumb abduction axis is (0, sin 20°, cos 20°) in the same frame).  Collision and visual
shapes are primitives sized to the links (segment lengths from the same table, widths from the finger pitch), and
each link's inertia is that of its visual shapes at the link's mass.

Frames every model provides (:data:`orca.core.joints.PALM_SITE`, ``TIP_SITES``, ``JOINT_SITES``): ``palm`` (palm
centre, axes in the :class:`~orca.core.types.HandFrame` convention), ``<finger>_tip`` (on the distal link's z axis
at the fingertip) and ``<joint>_site`` at every joint origin.  The left hand is the exact x = 0 mirror of the right.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from functools import cache
from typing import Literal

import numpy as np

from orca.core.joints import FINGERS, JOINT_NAMES, PALM_SITE, TIP_SITES, Side
from orca.sim import transforms as tf

GeomKind = Literal["capsule", "box", "sphere", "cylinder", "mesh"]
PI = math.pi
HALF_PI = math.pi / 2

# Colours (RGBA): printed shells ivory, joints and motor housings charcoal, fingertip pads rose.
SHELL = (0.92, 0.89, 0.84, 1.0)
SHELL_DARK = (0.80, 0.77, 0.72, 1.0)
JOINT = (0.22, 0.23, 0.25, 1.0)
HOUSING = (0.16, 0.17, 0.19, 1.0)
PAD = (0.86, 0.55, 0.52, 1.0)


@dataclass(frozen=True)
class Geom:
    """A primitive in its link's frame, in MuJoCo's conventions.

    ``pose`` places the primitive's own frame (capsules and cylinders lie along its z axis); ``size`` is
    (radius, half-length) for capsules and cylinders, (radius,) for spheres, the three half-extents for boxes.
    """

    kind: GeomKind
    pose: np.ndarray
    size: tuple[float, ...]
    rgba: tuple[float, float, float, float]
    collision: bool = False
    #: rendered (a collision shape that is also the link's look is one geom, not two: fewer geoms, faster steps)
    visible: bool = True
    #: a ``mesh`` geom's file under ``models/meshes/<side>/`` (in the link frame, metres)
    mesh: str | None = None
    #: the collision set (:data:`orca.sim.cad.COLLISION_SETS`) a collision geom of a CAD description belongs to
    cset: str | None = None

    def mirrored(self) -> Geom:
        return replace(self, pose=tf.mirror(self.pose))

    @property
    def volume(self) -> float:
        if self.kind == "capsule":
            r, h = self.size
            return math.pi * r * r * 2 * h + 4 / 3 * math.pi * r**3
        if self.kind == "cylinder":
            r, h = self.size
            return math.pi * r * r * 2 * h
        if self.kind == "sphere":
            return 4 / 3 * math.pi * self.size[0] ** 3
        hx, hy, hz = self.size
        return 8 * hx * hy * hz

    def inertia_about_centre(self, mass: float) -> np.ndarray:
        """Inertia tensor (3×3, kg m²) of a solid of this shape and ``mass``, about its centre, link axes."""
        if self.kind == "box":
            a, b, c = (2 * s for s in self.size)
            local = mass / 12 * np.diag([b * b + c * c, a * a + c * c, a * a + b * b])
        elif self.kind == "sphere":
            local = np.eye(3) * 0.4 * mass * self.size[0] ** 2
        elif self.kind == "cylinder":
            r, h = self.size
            length = 2 * h
            ixx = mass * (3 * r * r + length * length) / 12
            local = np.diag([ixx, ixx, mass * r * r / 2])
        else:  # capsule: a cylinder plus two hemispheres
            r, h = self.size
            length = 2 * h
            vc, vs = math.pi * r * r * length, 4 / 3 * math.pi * r**3
            mc, ms = mass * vc / (vc + vs), mass * vs / (vc + vs)
            izz = mc * r * r / 2 + ms * 2 * r * r / 5
            ixx = mc * (length * length / 12 + r * r / 4) + ms * (
                2 * r * r / 5 + length * length / 4 + 3 * length * r / 8
            )
            local = np.diag([ixx, ixx, izz])
        rot = self.pose[:3, :3]
        return rot @ local @ rot.T


def capsule(
    p0, p1, radius: float, rgba=SHELL, collision: bool = False, kind: GeomKind = "capsule", visible: bool = True
) -> Geom:
    """A capsule (or cylinder) whose segment runs from ``p0`` to ``p1`` (link frame, m)."""
    a, b = np.asarray(p0, dtype=float), np.asarray(p1, dtype=float)
    d = b - a
    length = float(np.linalg.norm(d))
    hint = np.array([0.0, 1.0, 0.0]) if abs(d[1]) < 0.9 * length else np.array([1.0, 0.0, 0.0])
    pose = tf.frame_from_axes((a + b) / 2, d, hint)
    return Geom(kind, pose, (radius, length / 2), rgba, collision, visible)


def box(centre, half, rgba=SHELL, collision: bool = False, rpy=(0.0, 0.0, 0.0), visible: bool = True) -> Geom:
    return Geom("box", tf.transform(centre, rpy), tuple(float(h) for h in half), rgba, collision, visible)


def sphere(centre, radius: float, rgba=SHELL, collision: bool = False) -> Geom:
    return Geom("sphere", tf.translation(centre), (radius,), rgba, collision)


@dataclass(frozen=True)
class Link:
    """A rigid body: mass (kg), shapes, and an inertia computed from the visual shapes."""

    name: str
    mass: float
    geoms: tuple[Geom, ...]
    #: (centre of mass, inertia about it) from the CAD solid (models/meshes/cad.json); None: from the shapes
    cad_inertia: tuple[np.ndarray, np.ndarray] | None = None

    @property
    def visual(self) -> tuple[Geom, ...]:
        return tuple(g for g in self.geoms if g.visible)

    @property
    def collision(self) -> tuple[Geom, ...]:
        return tuple(g for g in self.geoms if g.collision)

    def inertial(self) -> tuple[np.ndarray, np.ndarray]:
        """(centre of mass (3,), inertia about it (3×3)) in the link frame: the CAD solid's when known, else the
        visual solids sharing the mass by volume."""
        if self.cad_inertia is not None:
            return self.cad_inertia[0].copy(), self.cad_inertia[1].copy()
        shapes = [g for g in (self.visual or self.collision) if g.kind != "mesh"]
        vols = np.array([g.volume for g in shapes])
        masses = self.mass * vols / vols.sum()
        centres = np.array([g.pose[:3, 3] for g in shapes])
        com = (masses[:, None] * centres).sum(axis=0) / self.mass
        inertia = np.zeros((3, 3))
        for g, m, c in zip(shapes, masses, centres, strict=True):
            d = c - com
            inertia += g.inertia_about_centre(float(m)) + m * (float(d @ d) * np.eye(3) - np.outer(d, d))
        return com, (inertia + inertia.T) / 2

    def mirrored(self) -> Link:
        cad = None
        if self.cad_inertia is not None:
            m = np.diag([-1.0, 1.0, 1.0])
            cad = (m @ self.cad_inertia[0], m @ self.cad_inertia[1] @ m)
        return replace(self, geoms=tuple(g.mirrored() for g in self.geoms), cad_inertia=cad)


@dataclass(frozen=True)
class Joint:
    """A revolute joint (``name`` canonical) or a fixed one; ``origin`` is the child frame in the parent frame."""

    name: str
    parent: str
    child: str
    origin: np.ndarray
    axis: tuple[float, float, float] = (0.0, 0.0, 1.0)
    lower: float = 0.0
    upper: float = 0.0
    fixed: bool = False

    def mirrored(self) -> Joint:
        ax = tuple(float(v) for v in tf.mirror_axis(self.axis))
        return replace(self, origin=tf.mirror(self.origin), axis=ax)  # type: ignore[arg-type]


@dataclass(frozen=True)
class Frame:
    """A named frame fixed to a link (a URDF link on a fixed joint, an MJCF site)."""

    name: str
    link: str
    pose: np.ndarray

    def mirrored(self) -> Frame:
        return replace(self, pose=tf.mirror(self.pose))


@dataclass(frozen=True)
class HandDescription:
    """One hand: links in tree order (parents first), its 17 joints in canonical order, its named frames."""

    side: Side
    root: str
    links: tuple[Link, ...]
    joints: tuple[Joint, ...]
    frames: tuple[Frame, ...]
    #: body pairs whose shapes overlap by construction (the knuckle housings): no contact between them.
    contact_excludes: tuple[tuple[str, str], ...] = field(default_factory=tuple)
    #: CAD descriptions (:func:`cad_description`): the collision set a model file has on by default; None for the
    #: primitive-only description (one collision set, the shapes sized from the link lengths)
    collision: str | None = None

    @property
    def name(self) -> str:
        return f"orcahand_{self.side}"

    def link(self, name: str) -> Link:
        for link in self.links:
            if link.name == name:
                return link
        raise KeyError(f"no link '{name}' in the {self.side} hand: links are {', '.join(x.name for x in self.links)}")

    def joint_of(self, child: str) -> Joint | None:
        for j in self.joints:
            if j.child == child:
                return j
        return None

    def children(self, parent: str) -> list[Joint]:
        return [j for j in self.joints if j.parent == parent]

    def frames_on(self, link: str) -> list[Frame]:
        return [f for f in self.frames if f.link == link]

    def mirrored(self) -> HandDescription:
        return replace(
            self,
            side="left" if self.side == "right" else "right",
            links=tuple(x.mirrored() for x in self.links),
            joints=tuple(j.mirrored() for j in self.joints),
            frames=tuple(f.mirrored() for f in self.frames),
        )

    # --- forward kinematics (reference implementation the tests check both files against) ------------------
    def link_poses(self, q: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """World (root-frame) 4×4 pose of every link for joint angles ``q`` (17, canonical order; default zero)."""
        qv = np.zeros(len(JOINT_NAMES)) if q is None else np.asarray(q, dtype=float)
        angle = dict(zip(JOINT_NAMES, qv, strict=True))
        poses = {self.root: np.eye(4)}
        for link in self.links:
            j = self.joint_of(link.name)
            if j is None:
                continue
            t = poses[j.parent] @ j.origin
            if not j.fixed:
                t = t @ tf.axis_angle(j.axis, float(angle[j.name]))
            poses[link.name] = t
        return poses

    def frame_poses(self, q: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """World pose of every named frame (palm, tips, joint sites) for joint angles ``q``."""
        poses = self.link_poses(q)
        return {f.name: poses[f.link] @ f.pose for f in self.frames}


# --- the right hand, from the v2 URDF table ------------------------------------------------------------------


@dataclass(frozen=True)
class _FingerSpec:
    abd_xyz: tuple[float, float, float]
    abd_rpy: tuple[float, float, float]
    mcp_xyz: tuple[float, float, float]
    pip_xyz: tuple[float, float, float]
    tip: float
    masses: tuple[float, float, float]  # abduction part, proximal, distal (fingertip assembly)
    radius: float


_FINGERS: dict[str, _FingerSpec] = {
    "index": _FingerSpec((-0.0272, -0.0022, 0.0694), (1.6539, 1.3873, -0.0043), (-0.0192, 0.0, -0.0010),
                         (0.0015, 0.0, 0.0370), 0.0433, (0.0046, 0.0114, 0.0468), 0.0095),
    "middle": _FingerSpec((-0.0057, -0.0040, 0.0785), (HALF_PI, 1.5682, 0.0), (-0.0199, 0.0, -0.0010),
                          (0.0020, 0.0, 0.0400), 0.0453, (0.0049, 0.0127, 0.0467), 0.0095),
    "ring": _FingerSpec((0.0153, -0.0032, 0.0713), (-HALF_PI, 1.4251, -3.0543), (-0.0199, 0.0, -0.0010),
                        (0.0020, 0.0, 0.0400), 0.0453, (0.0049, 0.0127, 0.0467), 0.0095),
    "pinky": _FingerSpec((0.0356, 0.0007, 0.0621), (-1.5295, 1.2029, -2.9120), (-0.0178, 0.0, -0.0010),
                         (0.0010, 0.0, 0.0310), 0.0383, (0.0041, 0.0081, 0.0332), 0.0085),
}  # fmt: skip

_THUMB_TIP = 0.0305
_THUMB_RADIUS = 0.0090
_ROM_DEG: dict[str, tuple[float, float]] = {
    "wrist": (-65, 35), "thumb_cmc": (-45, 33), "thumb_abd": (-18, 55), "thumb_mcp": (-25, 100),
    "thumb_dip": (-15, 107), "index_abd": (-25, 30), "index_mcp": (-25, 100), "index_pip": (-15, 107),
    "middle_abd": (-27, 27), "middle_mcp": (-25, 100), "middle_pip": (-15, 107), "ring_abd": (-27, 27),
    "ring_mcp": (-25, 100), "ring_pip": (-15, 107), "pinky_abd": (-30, 30), "pinky_mcp": (-25, 100),
    "pinky_pip": (-15, 107),
}  # fmt: skip
#: Mass of the forearm structure (the 17 motors and their frame).  The source URDF's 7.42 kg is a placeholder; the
#: forearm is welded to the world or an arm flange, so this only matters to an arm's payload.
_FOREARM_MASS = 0.65


def rom_rad(joint: str) -> tuple[float, float]:
    lo, hi = _ROM_DEG[joint]
    return math.radians(lo), math.radians(hi)


def _revolute(name: str, parent: str, child: str, xyz, rpy, axis) -> Joint:
    lo, hi = rom_rad(name)
    a = np.asarray(axis, dtype=float)
    a = a / np.linalg.norm(a)
    return Joint(name, parent, child, tf.transform(xyz, rpy), tuple(float(v) for v in a), lo, hi)  # type: ignore[arg-type]


def _finger(finger: str, s: _FingerSpec) -> tuple[list[Link], list[Joint], list[Frame]]:
    ap, pp, dp = f"{finger}_ap", f"{finger}_pp", f"{finger}_dp"
    r = s.radius
    mcp = np.asarray(s.mcp_xyz)
    pip = np.asarray(s.pip_xyz)
    links = [
        Link(ap, s.masses[0], (
            capsule(mcp + (0, -0.0085, 0), mcp + (0, 0.0085, 0), 0.0062, JOINT, kind="cylinder"),
            capsule((0.0, 0.0, 0.0), mcp, r * 0.82, SHELL_DARK),
        )),
        Link(pp, s.masses[1], (
            capsule((0.0, 0.0, 0.0), pip, r, SHELL, collision=True),
            capsule(pip + (0, -0.0082, 0), pip + (0, 0.0082, 0), 0.0058, JOINT, kind="cylinder"),
        )),
        Link(dp, s.masses[2], (
            capsule((0.0, 0.0, 0.0), (0.0, 0.0, s.tip - r), r, SHELL, collision=True),
            sphere((-0.0035, 0.0, s.tip - r * 1.05), r * 0.8, PAD),
        )),
    ]  # fmt: skip
    joints = [
        # The source URDF turns positive abduction towards the thumb; orca (like orca_core, whose v2 kinematics put
        # sign -1 on these axes) turns every finger towards the pinky: the axis is flipped here.
        _revolute(f"{finger}_abd", "carpals", ap, s.abd_xyz, s.abd_rpy, (0, 0, -1)),
        _revolute(f"{finger}_mcp", ap, pp, s.mcp_xyz, (0, -HALF_PI, 0), (0, -1, 0)),
        _revolute(f"{finger}_pip", pp, dp, s.pip_xyz, (0, 0, 0), (0, -1, 0)),
    ]
    frames = [Frame(TIP_SITES[finger], dp, tf.translation((0.0, 0.0, s.tip)))]
    return links, joints, frames


def _thumb() -> tuple[list[Link], list[Joint], list[Frame]]:
    r = _THUMB_RADIUS
    tp_end, ap_end, pp_end = (-0.0080, 0.0, -0.0039), (-0.0280, 0.0, 0.0), (0.0010, 0.0, 0.0320)
    links = [
        Link("thumb_tp", 0.0080, (
            capsule((0.0, 0.0, 0.004), (0.0, 0.0, -0.006), 0.0085, JOINT, kind="cylinder"),
            capsule((0.0, 0.0, 0.0), tp_end, 0.0070, SHELL_DARK),
        )),
        Link("thumb_ap", 0.0070, (
            capsule((0.0, 0.0, 0.0), ap_end, r * 0.9, SHELL_DARK, collision=True),
        )),
        Link("thumb_pp", 0.0105, (
            capsule((0.0, 0.0, 0.0), pp_end, r, SHELL, collision=True),
            capsule((0.0, -0.0078, 0.032), (0.0, 0.0078, 0.032), 0.0056, JOINT, kind="cylinder"),
        )),
        Link("thumb_dp", 0.0082, (
            capsule((0.0, 0.0, 0.0), (0.0, 0.0, _THUMB_TIP - r), r, SHELL, collision=True),
            sphere((-0.0035, 0.0, _THUMB_TIP - r * 1.05), r * 0.8, PAD),
        )),
    ]  # fmt: skip
    joints = [
        _revolute("thumb_cmc", "carpals", "thumb_tp", (-0.0284, 0.0110, 0.0306), (0.6615, 0.3861, -1.4329), (0, 0, -1)),
        _revolute("thumb_abd", "thumb_tp", "thumb_ap", tp_end, (math.radians(-70), 0, 0),
                  (0, math.sin(math.radians(20)), math.cos(math.radians(20)))),
        _revolute("thumb_mcp", "thumb_ap", "thumb_pp", ap_end, (-PI, HALF_PI, 0), (0, -1, 0)),
        _revolute("thumb_dip", "thumb_pp", "thumb_dp", pp_end, (0, 0, 0), (0, -1, 0)),
    ]  # fmt: skip
    frames = [Frame(TIP_SITES["thumb"], "thumb_dp", tf.translation((0.0, 0.0, _THUMB_TIP)))]
    return links, joints, frames


# Palm (carpals) frame: origin at the wrist pivot, fingers along +z, palm normal (the side fingers curl to) +y,
# index/thumb side -x on the right hand.
_TOWER_ORIGIN = tf.transform((-0.0100, 0.0523, 0.0), (-HALF_PI, HALF_PI, 0.0))
_WRIST_ORIGIN = tf.transform((0.0, 0.0, 0.0400), (math.radians(-35), 0.0, -HALF_PI))


def _in_tower(t_forearm: np.ndarray) -> np.ndarray:
    """A pose given in the forearm frame, expressed in the (fixed) tower frame."""
    return np.linalg.inv(_TOWER_ORIGIN) @ t_forearm


def _tower_geom(kind: GeomKind, centre, size, rgba, collision=False, axis_x=False) -> Geom:
    pose = tf.translation(centre)
    if axis_x:  # a cylinder along the forearm x axis (the wrist axis)
        pose = pose @ tf.transform(rpy=(0.0, HALF_PI, 0.0))
    return Geom(kind, _in_tower(pose), size, rgba, collision, True)


def _structure() -> tuple[list[Link], list[Joint]]:
    """Forearm (motor housing), wrist tower and carpals (palm): forearm frame y along the arm towards the hand."""
    pivot_y = 0.0523 + 0.0400
    forearm = Link("forearm", _FOREARM_MASS, (
        box((-0.0100, -0.0550, 0.0), (0.0420, 0.0950, 0.0330), HOUSING, collision=True),
        box((-0.0100, -0.0550, 0.0345), (0.0380, 0.0900, 0.0025), SHELL_DARK),
    ))  # fmt: skip
    tower = Link("tower", 0.1857, (
        _tower_geom("box", (-0.0100, 0.0640, 0.0), (0.0300, 0.0160, 0.0220), SHELL_DARK, collision=True),
        _tower_geom("box", (-0.0380, 0.0800, 0.0), (0.0040, 0.0180, 0.0150), SHELL_DARK),
        _tower_geom("box", (0.0180, 0.0800, 0.0), (0.0040, 0.0180, 0.0150), SHELL_DARK),
        _tower_geom("cylinder", (-0.0100, pivot_y, 0.0), (0.0110, 0.0320), JOINT, axis_x=True),
    ))  # fmt: skip
    carpals = Link("carpals", 0.1354, (
        box((0.0040, -0.0010, 0.0380), (0.0430, 0.0115, 0.0290), SHELL, collision=True),
        box((0.0040, -0.0130, 0.0360), (0.0400, 0.0020, 0.0260), SHELL_DARK),
        capsule((-0.0300, -0.0030, 0.0680), (0.0380, -0.0010, 0.0620), 0.0100, SHELL),
        box((0.0000, -0.0010, 0.0070), (0.0200, 0.0100, 0.0080), SHELL_DARK),
    ))  # fmt: skip
    joints = [
        Joint("tower_mount", "forearm", "tower", _TOWER_ORIGIN, fixed=True),
        _revolute("wrist", "tower", "carpals", (0.0, 0.0, 0.0400), (math.radians(-35), 0.0, -HALF_PI), (-1, 0, 0)),
    ]
    return [forearm, tower, carpals], joints


def _palm_frame(joints: list[Joint]) -> np.ndarray:
    """Palm centre: halfway between the wrist pivot and the mean of the four finger MCP joints (zero pose), with
    HandFrame axes: +y towards the middle MCP, +z the palm normal (out of the palm), x = y × z (thumb side)."""
    by_name = {j.name: j for j in joints}
    mcps = []
    for finger in FINGERS[1:]:
        abd = by_name[f"{finger}_abd"].origin
        mcps.append((abd @ by_name[f"{finger}_mcp"].origin)[:3, 3])
    mcp_mean = np.mean(mcps, axis=0)
    middle_mcp = (by_name["middle_abd"].origin @ by_name["middle_mcp"].origin)[:3, 3]
    centre = 0.5 * mcp_mean
    y_axis = middle_mcp / np.linalg.norm(middle_mcp)
    z_hint = np.array([0.0, 1.0, 0.0])  # fingers curl towards +y of the carpals
    z_axis = z_hint - y_axis * float(z_hint @ y_axis)
    z_axis /= np.linalg.norm(z_axis)
    x_axis = np.cross(y_axis, z_axis)
    t = np.eye(4)
    t[:3, :3] = np.column_stack([x_axis, y_axis, z_axis])
    t[:3, 3] = centre
    return t


@cache
def _right() -> HandDescription:
    links, joints = _structure()
    frames: list[Frame] = []
    t_links, t_joints, t_frames = _thumb()
    links += t_links
    joints += t_joints
    frames += t_frames
    for finger in FINGERS[1:]:
        f_links, f_joints, f_frames = _finger(finger, _FINGERS[finger])
        links += f_links
        joints += f_joints
        frames += f_frames
    frames.insert(0, Frame(PALM_SITE, "carpals", _palm_frame(joints)))
    revolute = {j.name: j for j in joints if not j.fixed}
    frames += [Frame(f"{name}_site", revolute[name].child, np.eye(4)) for name in JOINT_NAMES]
    ordered_joints = [j for j in joints if j.fixed] + [revolute[n] for n in JOINT_NAMES]
    excludes = [("forearm", "carpals"), ("carpals", "thumb_ap")] + [("carpals", f"{f}_pp") for f in FINGERS[1:]]
    return HandDescription(
        side="right",
        root="forearm",
        links=tuple(links),
        joints=tuple(ordered_joints),
        frames=tuple(frames),
        contact_excludes=tuple(excludes),
    )


@cache
def hand_description(side: Side = "right") -> HandDescription:
    """The Orcahand v2 description for ``side`` (the left hand is the exact x = 0 mirror of the right)."""
    if side == "right":
        return _right()
    if side == "left":
        return _right().mirrored()
    raise ValueError(f"side must be 'right' or 'left', not {side!r}")


# --- the CAD description: the published meshes, fitted collision sets, CAD inertias ----------------------------

#: extra body pairs the CAD collision sets touch at rest (the knuckle blocks sit against the palm and each other)
_CAD_EXCLUDES: tuple[tuple[str, str], ...] = ()


@cache
def cad_data() -> dict:
    """``models/meshes/cad.json`` (written by ``python -m orca.sim.generate --meshes``)."""
    import json

    from orca.errors import OrcaError
    from orca.paths import models_dir

    path = models_dir() / "meshes" / "cad.json"
    if not path.is_file():
        raise OrcaError(
            f"{path} is missing: derive it with `python -m orca.sim.generate --meshes PATH/TO/orcahand_description`"
        )
    return json.loads(path.read_text())


def _cad_geoms(link: Link, entry: dict) -> tuple[Geom, ...]:
    geoms: list[Geom] = [Geom("mesh", np.eye(4), (), tuple(v["rgba"]), mesh=v["file"]) for v in entry["visual"]]
    geoms += [replace(g, visible=False, cset="legacy") for g in link.collision]
    for p in entry["primitive"]:
        if p["kind"] == "capsule":
            g = capsule(p["from"], p["to"], p["radius"], SHELL, collision=True, visible=False)
        else:
            t = np.eye(4)
            rot = np.asarray(p["rot"], dtype=float).reshape(3, 3)
            if np.linalg.det(rot) < 0:
                rot[:, 2] *= -1
            t[:3, :3], t[:3, 3] = rot, p["centre"]
            g = Geom("box", t, tuple(float(v) for v in p["half"]), SHELL, True, False)
        geoms.append(replace(g, cset="primitive"))
    geoms += [Geom("mesh", np.eye(4), (), SHELL, True, False, mesh=f, cset="convex") for f in entry["convex"]]
    geoms += [Geom("mesh", np.eye(4), (), SHELL, True, False, mesh=v["file"], cset="mesh") for v in entry["visual"]]
    return tuple(geoms)


@cache
def cad_description(side: Side = "right", collision: str = "primitive", inertia: str = "cad") -> HandDescription:
    """The hand with the published CAD: mesh visuals, every collision set (``collision`` on by default, the others
    off in the file and switched at load, :func:`orca.sim.physics.load_model`), and the CAD inertias
    (``inertia="cad"``) or the primitive description's (``"legacy"``: the dynamics the cube plan was tuned on).
    Kinematics, masses, names and frames are those of :func:`hand_description`."""
    from orca.sim.cad import COLLISION_SETS

    if collision not in COLLISION_SETS:
        raise ValueError(f"collision must be one of {', '.join(COLLISION_SETS)}, not {collision!r}")
    if inertia not in ("cad", "legacy"):
        raise ValueError(f"inertia must be 'cad' or 'legacy', not {inertia!r}")
    if side == "left":
        return cad_description("right", collision, inertia).mirrored()
    base = hand_description(side)
    data = cad_data()["links"]
    links = []
    for link in base.links:
        entry = data[link.name]
        cad = (np.asarray(entry["com"], dtype=float), np.asarray(entry["inertia"], dtype=float))
        links.append(replace(link, geoms=_cad_geoms(link, entry), cad_inertia=cad if inertia == "cad" else None))
    if inertia == "legacy":  # the legacy inertia is the one of the legacy visual shapes: keep it exactly
        links = [replace(x, cad_inertia=base.link(x.name).inertial()) for x in links]
    return replace(
        base,
        links=tuple(links),
        collision=collision,
        contact_excludes=tuple(dict.fromkeys(base.contact_excludes + _CAD_EXCLUDES)),
    )
