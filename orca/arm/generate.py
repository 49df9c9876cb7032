"""Write the platforms' MJCF and URDF files (``models/arms/``) from the arm specs and the project's hand models.

Run ``python -m orca.arm.generate`` after changing :mod:`orca.arm.spec`, :mod:`orca.arm.platforms` or the hand
models; the files are committed so users never run this, and a test checks they match what this module writes.

MJCF composition is dm_control.mjcf's job: each arm is its own MJCF model (``<side>_arm``) attached at a mount site
of the platform; each hand MJCF (``orca.sim.models.hand_mjcf_path``) is attached at its arm's flange site with the
arm-platform servo gains (hand kp 20, force ±5; arm kp 2000, force ±200).  dm_control scopes names by attachment
(the hand would read ``right_arm/right_hand/...``); the writer lifts the hand's scope to the top
(``right_hand/...``) so hand names do not depend on which arm carries the hand.

URDFs are written with the same names: arm links as cylinders and spheres, with the inertials MuJoCo computes for
the MJCF links (one mass model for both files), and each hand URDF joined at its flange by a fixed joint.
"""

from __future__ import annotations

import argparse
import math
import os
import re
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
import numpy.typing as npt

from orca.arm.platforms import ArmMount, Platform, platforms
from orca.arm.spec import ArmSpec, Quat, quat_to_matrix
from orca.core.joints import Side

if TYPE_CHECKING:
    from dm_control import mjcf

#: servo gains of the arm platforms (orca_arm's figures)
ARM_KP, ARM_FORCE = 2000.0, 200.0
HAND_KP, HAND_FORCE = 20.0, 5.0
#: joint-space damping and reflected motor inertia of the arm joints: keeps kp 2000 well damped at dt 2 ms
ARM_DAMPING, ARM_ARMATURE = 40.0, 0.1
TIMESTEP = 0.002

#: contact bits: arm links touch the world and objects (conaffinity bit 1) but not each other; whether a hand's
#: geoms touch the arm is the hand model's choice (its conaffinity bit 2)
ARM_CONTYPE, ARM_CONAFFINITY = 2, 0
WORLD_CONTYPE, WORLD_CONAFFINITY = 1, 3

ARM_RGBA = (0.92, 0.92, 0.93, 1.0)
JOINT_RGBA = (0.25, 0.25, 0.28, 1.0)
FLANGE_RGBA = (0.15, 0.15, 0.17, 1.0)

HandPath = Callable[[Side], Path]


def _fmt(values: Any) -> str:
    """Numbers as written in the files: 10 significant digits, and round-off below 1e-12 written as 0 (its last bits
    differ between CPUs' math libraries, and the committed files must not depend on the machine that wrote them)."""
    return " ".join(f"{0.0 if abs(float(v)) < 1e-12 else float(v):.10g}" for v in np.ravel(values))


def hand_mount(mount: ArmMount, hand: Any | None = None) -> tuple[np.ndarray, Quat]:
    """Pose (pos, quat) of the hand's root (forearm) frame in the flange frame.

    The rotation makes the hand's forearm axes point along ``mount.hand_axes`` when the arm is at home; the
    translation puts the back end of the forearm housing on the flange (from the hand model's forearm geoms when
    given, else the forearm origin sits on the flange).
    """
    spec = mount.arm
    base = np.eye(4)
    base[:3, :3] = quat_to_matrix(mount.quat)
    flange_world = (base @ spec.forward(np.asarray(spec.home)))[:3, :3]
    desired = np.array(mount.hand_axes, dtype=np.float64).T  # columns: forearm x, y, z in the world
    r = flange_world.T @ desired
    u, _, vt = np.linalg.svd(r)  # re-orthonormalise (inputs are exact; this only removes float noise)
    r = u @ vt
    back = np.zeros(3)
    if hand is not None:
        back = _forearm_back(hand)
    pos = -(r @ back)
    return np.where(np.abs(pos) < 1e-12, 0.0, pos), _matrix_quat(r)


def _forearm_back(hand: Any) -> np.ndarray:
    """Centre of the back face (−y end) of the root body's box geoms, in the root frame."""
    body = hand.worldbody.body[0]
    lows, xs, zs = [], [], []
    for g in body.geom:
        if g.type == "box" and g.size is not None:
            p = np.zeros(3) if g.pos is None else np.asarray(g.pos, dtype=float)
            lows.append(p[1] - g.size[1])
            xs.append(p[0])
            zs.append(p[2])
    if not lows:
        return np.zeros(3)
    return np.array([float(np.mean(xs)), float(min(lows)), float(np.mean(zs))])


def _matrix_quat(r: np.ndarray) -> Quat:
    import mujoco

    q = np.empty(4)
    mujoco.mju_mat2Quat(q, np.ascontiguousarray(r).reshape(9))
    if q[0] < 0:
        q = -q
    return tuple(float(v) if abs(v) > 1e-12 else 0.0 for v in q)  # type: ignore[return-value]


# --------------------------------------------------------------------------------------------------------------
# link geometry shared by both writers
# --------------------------------------------------------------------------------------------------------------


def link_shapes(spec: ArmSpec) -> list[list[dict[str, Any]]]:
    """Per body (base, link1..N, flange): primitives in that body's frame, each with a mass share.

    Every link gets a joint housing (a cylinder along its axis) and, when the next joint is more than 1 cm away, a
    segment from its origin to the next joint; the link's published mass is split over them by volume.
    """
    bodies: list[list[dict[str, Any]]] = []
    origins = [j.pos for j in spec.joints] + [spec.flange_pos]
    # base: segment up to joint 1
    base_r = spec.base_radius
    bodies.append(_segment_shapes(np.zeros(3), np.asarray(origins[0]), base_r, spec.base_mass, axis=None))
    for i, joint in enumerate(spec.joints):
        nxt = np.asarray(origins[i + 1], dtype=np.float64)
        bodies.append(_segment_shapes(np.zeros(3), nxt, joint.radius, joint.mass, axis=np.asarray(joint.axis)))
    return bodies


def _segment_shapes(
    start: np.ndarray, end: np.ndarray, radius: float, mass: float, axis: np.ndarray | None
) -> list[dict[str, Any]]:
    shapes: list[dict[str, Any]] = []
    if axis is not None:
        a = axis / np.linalg.norm(axis)
        half = 0.9 * radius
        shapes.append(
            {"kind": "cylinder", "from": -half * a, "to": half * a, "radius": 1.05 * radius, "role": "housing"}
        )
    if np.linalg.norm(end - start) > 0.01:
        shapes.append({"kind": "capsule", "from": start, "to": end, "radius": radius, "role": "link"})
    vols = []
    for s in shapes:
        length = float(np.linalg.norm(s["to"] - s["from"]))
        r = s["radius"]
        vols.append(math.pi * r * r * length + (4.0 / 3.0 * math.pi * r**3 if s["kind"] == "capsule" else 0.0))
    total = sum(vols)
    for s, v in zip(shapes, vols, strict=True):
        s["mass"] = mass * v / total
    return shapes


# --------------------------------------------------------------------------------------------------------------
# MJCF
# --------------------------------------------------------------------------------------------------------------


def arm_mjcf(spec: ArmSpec, model_name: str) -> mjcf.RootElement:
    """One arm as its own MJCF model: chain, position servos, a ``flange`` site (z out of the flange)."""
    from dm_control import mjcf

    root = mjcf.RootElement(model=model_name)
    root.compiler.angle = "radian"
    root.default.joint.set_attributes(damping=ARM_DAMPING, armature=ARM_ARMATURE)
    root.default.geom.set_attributes(
        contype=ARM_CONTYPE, conaffinity=ARM_CONAFFINITY, rgba=ARM_RGBA, group=2, condim=3, friction=(0.8, 0.005, 1e-4)
    )
    root.default.position.set_attributes(kp=ARM_KP, forcerange=(-ARM_FORCE, ARM_FORCE), forcelimited=True)
    shapes = link_shapes(spec)
    body = root.worldbody.add("body", name="base")
    _add_mjcf_shapes(body, "base", shapes[0])
    for i, joint in enumerate(spec.joints):
        body = body.add("body", name=f"link{i + 1}", pos=joint.pos, quat=joint.quat, gravcomp=1)
        body.add("joint", name=joint.name, type="hinge", axis=joint.axis, range=joint.range, limited=True)
        _add_mjcf_shapes(body, f"link{i + 1}", shapes[i + 1])
    flange = body.add("body", name="flange_body", pos=spec.flange_pos, quat=spec.flange_quat, gravcomp=1)
    flange.add(
        "geom",
        name="flange_disc",
        type="cylinder",
        size=(0.035, 0.004),
        pos=(0, 0, -0.004),
        rgba=FLANGE_RGBA,
        mass=0.05,
    )
    flange.add("site", name="flange", size=(0.01,), rgba=(1, 0.3, 0.1, 1), group=4)
    for joint in spec.joints:
        root.actuator.add("position", name=joint.name, joint=joint.name, ctrlrange=joint.range, ctrllimited=True)
    return root


def _add_mjcf_shapes(body: Any, stem: str, shapes: list[dict[str, Any]]) -> None:
    for k, s in enumerate(shapes):
        rgba = JOINT_RGBA if s["role"] == "housing" else ARM_RGBA
        body.add(
            "geom",
            name=f"{stem}_{s['role']}{k}",
            type=s["kind"],
            fromto=np.concatenate([s["from"], s["to"]]),
            size=(s["radius"],),
            mass=s["mass"],
            rgba=rgba,
        )


def _scene(root: mjcf.RootElement, platform: Platform) -> None:
    root.compiler.angle = "radian"
    root.compiler.autolimits = True
    root.option.timestep = TIMESTEP
    root.option.integrator = "implicitfast"
    root.option.cone = "elliptic"
    root.option.impratio = 10
    root.size.memory = "20M"
    vis = root.visual
    vis.headlight.set_attributes(ambient=(0.25, 0.25, 0.25), diffuse=(0.3, 0.3, 0.3), specular=(0.05, 0.05, 0.05))
    getattr(vis, "global").set_attributes(offwidth=1280, offheight=960, azimuth=150, elevation=-25)
    vis.quality.shadowsize = 4096
    root.asset.add(
        "texture",
        name="grid",
        type="2d",
        builtin="checker",
        rgb1=(0.62, 0.63, 0.66),
        rgb2=(0.54, 0.55, 0.58),
        width=512,
        height=512,
    )
    root.asset.add("material", name="floor", texture="grid", texrepeat=(8, 8), reflectance=0.0)
    root.asset.add(
        "texture",
        name="sky",
        type="skybox",
        builtin="gradient",
        rgb1=(0.55, 0.65, 0.78),
        rgb2=(0.12, 0.13, 0.16),
        width=256,
        height=256,
    )
    root.worldbody.add(
        "light",
        name="key",
        pos=(1.5, -1.0, 3.0),
        dir=(-0.5, 0.33, -1.0),
        directional=True,
        castshadow=True,
        diffuse=(0.45, 0.45, 0.45),
    )
    root.worldbody.add(
        "light",
        name="fill",
        pos=(-1.5, 1.5, 2.5),
        dir=(0.5, -0.5, -1.0),
        directional=True,
        castshadow=False,
        diffuse=(0.2, 0.2, 0.2),
    )
    root.worldbody.add(
        "geom",
        name="floor",
        type="plane",
        size=(3, 3, 0.05),
        material="floor",
        contype=WORLD_CONTYPE,
        conaffinity=WORLD_CONAFFINITY,
        condim=3,
    )
    if platform.column is not None:
        height, radius, mass = platform.column
        col = root.worldbody.add("body", name="column")
        col.add(
            "geom",
            name="column",
            type="cylinder",
            fromto=(0, 0, 0, 0, 0, height - 0.02),
            size=(radius,),
            rgba=JOINT_RGBA,
            mass=mass,
            contype=ARM_CONTYPE,
            conaffinity=ARM_CONAFFINITY,
        )
        col.add(
            "geom",
            name="shoulders",
            type="box",
            pos=(0, 0, height),
            size=(0.045, 0.035, 0.05),
            rgba=ARM_RGBA,
            mass=0.5,
            contype=ARM_CONTYPE,
            conaffinity=ARM_CONAFFINITY,
        )
    # cameras on the work space in front of the robot (x forward): a three-quarter view, a side view, a top view
    tx, tz = platform.workspace_centre
    for name, pos in (
        ("front", (tx + 1.2, -0.95, tz + 0.55)),
        ("side", (tx, -1.7, tz + 0.35)),
        ("top", (tx + 0.001, 0.0, tz + 1.5)),
    ):
        root.worldbody.add(
            "camera", name=name, pos=pos, xyaxes=look_at(np.asarray(pos), np.array([tx, 0.0, tz])), fovy=45
        )


def look_at(pos: np.ndarray, target: np.ndarray, up: npt.ArrayLike = (0.0, 0.0, 1.0)) -> np.ndarray:
    """MuJoCo camera ``xyaxes`` for a camera at ``pos`` looking at ``target`` (cameras look along their −z)."""
    z = pos - target
    z = z / np.linalg.norm(z)
    x = np.cross(np.asarray(up, dtype=np.float64), z)
    if np.linalg.norm(x) < 1e-9:  # looking straight down: keep image-up along +x (forward)
        x = np.cross(np.array([1.0, 0.0, 0.0]), z)
    x = x / np.linalg.norm(x)
    y = np.cross(z, x)
    return np.round(np.concatenate([x, y]), 6)


def platform_mjcf(platform: Platform, hand_path: HandPath | None) -> mjcf.RootElement:
    """The platform as one dm_control model (hands attached when ``hand_path`` is given)."""
    from dm_control import mjcf

    root = mjcf.RootElement(model=platform.name)
    _scene(root, platform)
    for mount in platform.mounts:
        arm = arm_mjcf(mount.arm, mount.prefix)
        if hand_path is not None:
            hand = mjcf.from_path(str(hand_path(mount.side)))
            _prepare_hand(hand, mount.hand_prefix)
            site = arm.find("site", "flange")
            pos, quat = hand_mount(mount, hand)
            frame_site = site.parent.add("site", name="hand_mount", pos=pos, quat=quat, size=(0.005,), group=5)
            frame_site.attach(hand)
        mount_site = root.worldbody.add(
            "site", name=f"{mount.prefix}_mount", pos=mount.pos, quat=mount.quat, size=(0.005,), group=5
        )
        mount_site.attach(arm)
    return root


def _prepare_hand(hand: mjcf.RootElement, name: str) -> None:
    """Rename the hand model, give its servos the arm-platform gains, drop scene parts a hand file may carry."""
    hand.model = name
    for act in hand.find_all("actuator"):
        if act.tag == "position":
            act.kp = HAND_KP
            act.forcerange = (-HAND_FORCE, HAND_FORCE)
            act.forcelimited = True
    # The arm's controller carries the hand's rigid housing (forearm and tower: the bodies before the first joint)
    # as a known payload, as a real arm is configured with its end-effector load; fingers keep their weight.
    rigid = list(hand.worldbody.body)
    while rigid:
        body = rigid.pop()
        if not body.joint:
            body.gravcomp = 1
            rigid.extend(body.body)
    for light in hand.find_all("light"):
        light.remove()
    for cam in hand.find_all("camera"):
        cam.remove()
    for key in list(hand.keyframe.all_children()):
        key.remove()


_SCOPE = re.compile(r"\b(left|right)_arm/((?:left|right)_hand/)")


def _lift_hand_scope(xml: str) -> str:
    """``right_arm/right_hand/x`` → ``right_hand/x``: hand names independent of the arm that carries them."""
    return _SCOPE.sub(r"\2", xml)


def compile_platform_xml(platform: Platform, hand_path: HandPath | None) -> tuple[str, dict[str, bytes]]:
    """The platform MJCF text (with a ``home`` keyframe) and the assets it references (file name → bytes)."""
    import mujoco

    root = platform_mjcf(platform, hand_path)
    xml = _lift_hand_scope(root.to_xml_string(precision=10, zero_threshold=1e-12))
    assets = dict(root.get_assets())
    model = mujoco.MjModel.from_xml_string(xml, assets)
    xml = _add_home_key(xml, model, platform, with_hands=hand_path is not None)
    return xml, assets


def _add_home_key(xml: str, model: Any, platform: Platform, with_hands: bool) -> str:
    """Append ``<keyframe><key name="home">``: arms at their home posture, hands at their neutral pose."""
    import mujoco

    from orca.core.hand_model import default_hand_model

    qpos = model.qpos0.copy()
    ctrl = np.zeros(model.nu)
    for mount in platform.mounts:
        targets = dict(zip(mount.joint_names, mount.arm.home, strict=True))
        if with_hands:
            neutral = default_hand_model(mount.side).neutral
            targets.update(zip(mount.hand_joint_names, neutral, strict=True))
        for name, value in targets.items():
            jid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            if jid < 0:
                raise RuntimeError(f"platform {platform.name}: joint {name} is missing from the composed model")
            lo, hi = model.jnt_range[jid]
            qpos[model.jnt_qposadr[jid]] = float(np.clip(value, lo, hi)) if model.jnt_limited[jid] else value
        for a in range(model.nu):
            jid = model.actuator_trnid[a, 0]
            ctrl[a] = qpos[model.jnt_qposadr[jid]]
    key = f'  <keyframe>\n    <key name="home" qpos="{_fmt(qpos)}" ctrl="{_fmt(ctrl)}"/>\n  </keyframe>\n</mujoco>'
    return xml.rstrip().removesuffix("</mujoco>").rstrip() + "\n" + key + "\n"


# --------------------------------------------------------------------------------------------------------------
# URDF
# --------------------------------------------------------------------------------------------------------------


def _quat_rpy(q: Quat) -> tuple[float, float, float]:
    r = quat_to_matrix(q)
    return _matrix_rpy(r)


def _matrix_rpy(r: np.ndarray) -> tuple[float, float, float]:
    cp = math.hypot(r[0, 0], r[1, 0])
    pitch = math.atan2(-r[2, 0], cp)
    if cp > 1e-12:
        return math.atan2(r[2, 1], r[2, 2]), pitch, math.atan2(r[1, 0], r[0, 0])
    return math.atan2(-r[1, 2], r[1, 1]), pitch, 0.0


def _origin(parent: ET.Element, xyz: Any, rpy: Any = (0, 0, 0)) -> None:
    ET.SubElement(parent, "origin", xyz=_fmt(xyz), rpy=_fmt(rpy))


def _shape_origin(s: dict[str, Any]) -> tuple[np.ndarray, tuple[float, float, float], float]:
    a, b = np.asarray(s["from"], dtype=float), np.asarray(s["to"], dtype=float)
    d = b - a
    length = float(np.linalg.norm(d))
    z = d / length
    # rotation taking +z to the segment direction
    v = np.cross([0, 0, 1.0], z)
    c = float(z[2])
    if np.linalg.norm(v) < 1e-12:
        r = np.eye(3) if c > 0 else np.diag([1.0, -1.0, -1.0])
    else:
        k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
        r = np.eye(3) + k + k @ k * (1.0 / (1.0 + c))
    return (a + b) / 2, _matrix_rpy(r), length


def _urdf_link(
    robot: ET.Element, name: str, shapes: list[dict[str, Any]], inertial: dict[str, Any] | None, color: str
) -> None:
    link = ET.SubElement(robot, "link", name=name)
    if inertial is not None:
        ine = ET.SubElement(link, "inertial")
        _origin(ine, inertial["pos"], inertial["rpy"])
        ET.SubElement(ine, "mass", value=f"{inertial['mass']:.10g}")
        i = inertial["diag"]
        ET.SubElement(
            ine, "inertia", ixx=f"{i[0]:.10g}", ixy="0", ixz="0", iyy=f"{i[1]:.10g}", iyz="0", izz=f"{i[2]:.10g}"
        )
    for s in shapes:
        center, rpy, length = _shape_origin(s)
        for tag in ("visual", "collision"):
            el = ET.SubElement(link, tag)
            _origin(el, center, rpy)
            geo = ET.SubElement(el, "geometry")
            ET.SubElement(geo, "cylinder", radius=f"{s['radius']:.10g}", length=f"{length:.10g}")
            if tag == "visual":
                ET.SubElement(el, "material", name=color)
        if s["kind"] == "capsule":  # cap the ends so the URDF looks like the MJCF capsule
            for end in (s["from"], s["to"]):
                el = ET.SubElement(link, "visual")
                _origin(el, end)
                ET.SubElement(ET.SubElement(el, "geometry"), "sphere", radius=f"{s['radius']:.10g}")
                ET.SubElement(el, "material", name=color)


def _inertials(model: Any, prefix: str) -> dict[str, dict[str, Any]]:
    """Body inertials of ``prefix/…`` bodies from the compiled MJCF (so the URDF carries the same mass model)."""
    import mujoco

    out = {}
    for b in range(model.nbody):
        name = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, b) or ""
        if name.startswith(prefix + "/"):
            out[name.split("/", 1)[1]] = {
                "mass": float(model.body_mass[b]),
                "pos": model.body_ipos[b].copy(),
                "rpy": _quat_rpy(tuple(model.body_iquat[b])),
                "diag": model.body_inertia[b].copy(),
            }
    return out


def platform_urdf(
    platform: Platform, model: Any, hand_urdf: HandPath | None, hand_mjcf: HandPath | None, out_dir: Path
) -> str:
    """The platform URDF: a ``world`` root, each arm fixed at its mount, each hand fixed at its flange."""
    robot = ET.Element("robot", name=platform.name)
    for name, rgba in (("arm_white", ARM_RGBA), ("arm_dark", JOINT_RGBA)):
        mat = ET.SubElement(robot, "material", name=name)
        ET.SubElement(mat, "color", rgba=_fmt(rgba))
    ET.SubElement(robot, "link", name="world")
    if platform.column is not None:
        height, radius, mass = platform.column
        col = {
            "kind": "cylinder",
            "from": np.zeros(3),
            "to": np.array([0, 0, height - 0.02]),
            "radius": radius,
            "role": "housing",
        }
        _urdf_link(
            robot,
            "column",
            [col],
            {"mass": mass, "pos": (0, 0, height / 2), "rpy": (0, 0, 0), "diag": _cyl_inertia(mass, radius, height)},
            "arm_dark",
        )
        j = ET.SubElement(robot, "joint", name="column_fixed", type="fixed")
        ET.SubElement(j, "parent", link="world")
        ET.SubElement(j, "child", link="column")
    for mount in platform.mounts:
        p, spec = mount.prefix, mount.arm
        inertials = _inertials(model, p)
        shapes = link_shapes(spec)
        _urdf_link(robot, f"{p}/base", shapes[0], inertials.get("base"), "arm_white")
        j = ET.SubElement(robot, "joint", name=f"{p}/mount", type="fixed")
        _origin(j, mount.pos, _quat_rpy(mount.quat))
        ET.SubElement(j, "parent", link="world")
        ET.SubElement(j, "child", link=f"{p}/base")
        parent = f"{p}/base"
        for i, joint in enumerate(spec.joints):
            link = f"{p}/link{i + 1}"
            _urdf_link(robot, link, shapes[i + 1], inertials.get(f"link{i + 1}"), "arm_white")
            j = ET.SubElement(robot, "joint", name=f"{p}/{joint.name}", type="revolute")
            _origin(j, joint.pos, _quat_rpy(joint.quat))
            ET.SubElement(j, "parent", link=parent)
            ET.SubElement(j, "child", link=link)
            ET.SubElement(j, "axis", xyz=_fmt(joint.axis))
            ET.SubElement(
                j,
                "limit",
                lower=f"{joint.range[0]:.10g}",
                upper=f"{joint.range[1]:.10g}",
                effort=f"{joint.effort:.10g}",
                velocity=f"{joint.velocity:.10g}",
            )
            parent = link
        flange = f"{p}/flange"
        ET.SubElement(robot, "link", name=flange)
        j = ET.SubElement(robot, "joint", name=f"{p}/flange_fixed", type="fixed")
        _origin(j, spec.flange_pos, _quat_rpy(spec.flange_quat))
        ET.SubElement(j, "parent", link=parent)
        ET.SubElement(j, "child", link=flange)
        if hand_urdf is not None and hand_mjcf is not None:
            _append_hand_urdf(robot, hand_urdf(mount.side), hand_mjcf(mount.side), mount, flange, out_dir)
    ET.indent(robot, space="  ")
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


def _cyl_inertia(mass: float, r: float, h: float) -> tuple[float, float, float]:
    ixx = mass * (3 * r * r + h * h) / 12.0
    return ixx, ixx, mass * r * r / 2.0


def _append_hand_urdf(
    robot: ET.Element, path: Path, hand_mjcf: Path, mount: ArmMount, flange: str, out_dir: Path
) -> None:
    """Copy the hand URDF's links and joints in under ``<side>_hand/``, meshes re-pointed relative to ``out_dir``."""
    hand = ET.parse(path).getroot()
    prefix = mount.hand_prefix + "/"
    links = {el.attrib["name"] for el in hand.findall("link")}
    children = {c.attrib["link"] for el in hand.findall("joint") if (c := el.find("child")) is not None}
    roots = sorted(links - children)
    if len(roots) != 1:
        raise RuntimeError(f"{path}: expected one root link, found {roots}")
    existing = {m.get("name") for m in robot.findall("material")}
    for mat in hand.findall("material"):
        mat.set("name", prefix + mat.get("name", ""))
        if mat.get("name") not in existing:
            robot.append(mat)
    for el in hand.iter("material"):
        if el.get("name") and not el.get("name", "").startswith(prefix):
            el.set("name", prefix + el.get("name", ""))
    for mesh in hand.iter("mesh"):
        fn = mesh.get("filename", "")
        if fn and not fn.startswith(("package://", "file://", "/")):
            mesh.set("filename", os.path.relpath((path.parent / fn).resolve(), out_dir.resolve()))
    for el in hand.findall("link"):
        el.set("name", prefix + el.get("name", ""))
        robot.append(el)
    for el in hand.findall("joint"):
        el.set("name", prefix + el.get("name", ""))
        for tag in ("parent", "child"):
            sub = el.find(tag)
            if sub is not None:
                sub.set("link", prefix + sub.get("link", ""))
        mimic = el.find("mimic")
        if mimic is not None:
            mimic.set("joint", prefix + mimic.get("joint", ""))
        robot.append(el)
    from dm_control import mjcf

    pos, quat = hand_mount(mount, mjcf.from_path(str(hand_mjcf)))
    j = ET.SubElement(robot, "joint", name=f"{mount.prefix}/hand_mount", type="fixed")
    _origin(j, pos, _quat_rpy(quat))
    ET.SubElement(j, "parent", link=flange)
    ET.SubElement(j, "child", link=prefix + roots[0])


# --------------------------------------------------------------------------------------------------------------
# entry point
# --------------------------------------------------------------------------------------------------------------


def hand_paths() -> tuple[HandPath, HandPath]:
    """The project's hand MJCF and URDF locators (the sim package owns the hand models)."""
    from orca.sim import models as sim_models

    return sim_models.hand_mjcf_path, sim_models.hand_urdf_path


def render_files(out_dir: Path) -> dict[str, bytes]:
    """Everything ``models/arms/`` should hold: file name → content."""
    import mujoco

    mjcf_path, urdf_path = hand_paths()
    files: dict[str, bytes] = {}
    for platform in platforms().values():
        xml, assets = compile_platform_xml(platform, mjcf_path)
        for name, data in assets.items():
            files[name] = data
        files[f"{platform.name}.xml"] = xml.encode()
        model = mujoco.MjModel.from_xml_string(xml, assets)
        files[f"{platform.name}.urdf"] = platform_urdf(platform, model, urdf_path, mjcf_path, out_dir).encode()
    return files


def write(out_dir: Path) -> list[Path]:
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for name, data in render_files(out_dir).items():
        path = out_dir / name
        tmp = path.with_suffix(path.suffix + ".tmp")
        tmp.write_bytes(data)
        os.replace(tmp, path)
        written.append(path)
    return written


def main(argv: list[str] | None = None) -> None:
    from orca.paths import models_dir

    parser = argparse.ArgumentParser(description="Regenerate the arm platform models in models/arms/.")
    parser.add_argument("--out", type=Path, default=models_dir() / "arms", help="output folder")
    args = parser.parse_args(argv)
    for path in write(args.out):
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
