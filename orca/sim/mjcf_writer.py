"""Write a :class:`~orca.sim.description.HandDescription` as MJCF, composed with ``dm_control.mjcf``.

The hand file holds the bodies, joints (canonical names), sites, primitive collision/visual geoms, contact
excludes and one position actuator per joint (named as the joint, canonical order, so ``data.ctrl`` is a joint
target vector in :data:`orca.core.joints.JOINT_NAMES` order).  Scene files (hand env, cube task) are built by
:func:`add_hand` into a scene root, so joint, site and actuator names stay unprefixed there too.

Defaults follow the reference model (kinematics reference §2): joint armature 0.001, damping 0.1; position
actuators kp 2.0 with force range ±1 N m; geom friction (1, 0.005, 0.001), condim 3; timestep 2 ms.  The
reference's 0.001 N m joint friction loss is left out: it is below anything the motors resolve, and it would add a
constraint row per joint to every step.  Visual geoms are in group 2 (rendered, no contacts, no mass); collision
geoms in group 3 (hidden by default), or group 2 where the collision shape is also the link's look.

Contact filtering (contype/conaffinity bits) keeps the collision work to pairs that can touch: the hand's own
links (palm, phalanges) collide with each other and with objects; the forearm and wrist tower only with objects
(no finger reaches them); the floor only with objects.  Scenes give objects :data:`OBJECT_CONTYPE` /
:data:`OBJECT_CONAFFINITY` and the floor :data:`FLOOR_CONTYPE` / :data:`FLOOR_CONAFFINITY`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.sim import transforms as tf
from orca.sim.description import Geom, HandDescription

TIMESTEP = 0.002
KP = 2.0
FORCE_RANGE = (-1.0, 1.0)
VISUAL_GROUP = 2
COLLISION_GROUP = 3
SITE_GROUP = 4
HAND_BIT, OBJECT_BIT, FLOOR_BIT, STRUCTURE_BIT = 1, 2, 4, 8
HAND_CONTYPE, HAND_CONAFFINITY = HAND_BIT, HAND_BIT | OBJECT_BIT
STRUCTURE_CONTYPE, STRUCTURE_CONAFFINITY = STRUCTURE_BIT, OBJECT_BIT
OBJECT_CONTYPE, OBJECT_CONAFFINITY = OBJECT_BIT, HAND_BIT | OBJECT_BIT | FLOOR_BIT | STRUCTURE_BIT
FLOOR_CONTYPE, FLOOR_CONAFFINITY = FLOOR_BIT, OBJECT_BIT
#: The hard stops (MJCF joint range) sit this far outside the range of motion (the actuator ctrlrange, the URDF
#: limits): on the real hand the calibrated ROM lies inside the mechanical travel, and a target at the edge of the
#: ROM must not rest on a limit constraint every step.
HARDSTOP_MARGIN = 0.05
#: links no finger can reach: their shapes only meet objects
STRUCTURE_LINKS = ("forearm", "tower")
#: MJCF precision: 1e-12 m is far below anything physical and keeps files diffable.
PRECISION = 12


def _pose_attrs(t: np.ndarray) -> dict[str, object]:
    attrs: dict[str, object] = {}
    p = t[:3, 3]
    if np.any(np.abs(p) > 0):
        attrs["pos"] = [float(v) for v in p]
    if not np.allclose(t[:3, :3], np.eye(3), atol=0, rtol=0):
        attrs["quat"] = list(tf.matrix_to_quat(t[:3, :3]))
    return attrs


def _add_geom(body, g: Geom, name: str, structure: bool, active: str | None = None) -> None:
    dclass = ("structure" if structure else "collision") if g.collision else "visual"
    if g.cset is not None and g.cset != active:
        dclass = "off"
    extra: dict[str, object] = {"group": VISUAL_GROUP} if g.collision and g.visible else {}
    if g.kind == "mesh":
        body.add(
            "geom",
            name=name,
            dclass=dclass,
            type="mesh",
            mesh=mesh_asset_name(g.mesh),
            rgba=list(g.rgba),
            **_pose_attrs(g.pose),
            **extra,
        )
        return
    body.add(
        "geom",
        name=name,
        dclass=dclass,
        type=g.kind,
        size=list(g.size),
        rgba=list(g.rgba),
        **_pose_attrs(g.pose),
        **extra,
    )


def mesh_asset_name(file: str | None) -> str:
    """The MJCF mesh asset of a ``models/meshes/<side>/`` file (its stem)."""
    assert file is not None
    return file.rsplit(".", 1)[0]


#: the groups collision sets that are off in a file sit in (never drawn, never colliding): switched at load
OFF_GROUP = 5


def geom_name(link: str, g: Geom, i: int) -> str:
    """MJCF geom names: ``<link>_<set>_<i>`` for a CAD collision set's geoms (what :func:`orca.sim.physics.
    load_model` switches on), ``<link>_visual_<i>`` for visuals, ``<link>_collision_<i>`` for
    the primitive description's collision shapes."""
    if g.cset is not None:
        return f"{link}_{g.cset}_{i}"
    if g.kind == "mesh":
        return f"{link}_visual_{i}"
    return f"{link}_{'collision' if g.collision else 'visual'}_{i}"


def add_defaults(root, cad: bool = False) -> None:
    """The hand's default classes (``orca`` and its ``visual``/``collision``/``site`` children; ``off`` for the
    collision sets a CAD model file has off)."""
    d = root.default
    d.joint.set_attributes(armature=0.001, damping=0.1)
    d.position.set_attributes(kp=KP, forcerange=list(FORCE_RANGE))
    d.geom.set_attributes(friction=[1.0, 0.005, 0.001], condim=3)
    vis = d.add("default", dclass="visual")
    vis.geom.set_attributes(contype=0, conaffinity=0, group=VISUAL_GROUP, density=0)
    col = d.add("default", dclass="collision")
    col.geom.set_attributes(group=COLLISION_GROUP, contype=HAND_CONTYPE, conaffinity=HAND_CONAFFINITY)
    structure = d.add("default", dclass="structure")
    structure.geom.set_attributes(group=COLLISION_GROUP, contype=STRUCTURE_CONTYPE, conaffinity=STRUCTURE_CONAFFINITY)
    if cad:
        off = d.add("default", dclass="off")
        off.geom.set_attributes(group=OFF_GROUP, contype=0, conaffinity=0, density=0)
    site = d.add("default", dclass="frame")
    site.site.set_attributes(group=SITE_GROUP, size=[0.004], rgba=[0.9, 0.2, 0.2, 1.0])


def add_hand(
    root,
    desc: HandDescription,
    pos: Sequence[float] = (0.0, 0.0, 0.0),
    quat: Sequence[float] = (1.0, 0.0, 0.0, 0.0),
    parent=None,
) -> object:
    """Add the hand's bodies (root link at ``pos``/``quat`` in ``parent``, default the worldbody), its actuators
    and contact excludes to ``root``.  Returns the hand's root body element."""
    parent = root.worldbody if parent is None else parent
    bodies: dict[str, Any] = {}  # dm_control mjcf elements
    _add_mesh_assets(root, desc)
    for link in desc.links:
        joint = desc.joint_of(link.name)
        if joint is None:
            attrs: dict[str, object] = {}
            if any(abs(v) > 0 for v in pos):
                attrs["pos"] = list(pos)
            if tuple(quat) != (1.0, 0.0, 0.0, 0.0):
                attrs["quat"] = list(quat)
            body = parent.add("body", name=link.name, **attrs)
        else:
            body = bodies[joint.parent].add("body", name=link.name, **_pose_attrs(joint.origin))
            if not joint.fixed:
                body.add(
                    "joint",
                    name=joint.name,
                    type="hinge",
                    axis=list(joint.axis),
                    range=[joint.lower - HARDSTOP_MARGIN, joint.upper + HARDSTOP_MARGIN],
                )
        bodies[link.name] = body
        com, inertia = link.inertial()
        body.add(
            "inertial",
            pos=[float(v) for v in com],
            mass=link.mass,
            fullinertia=[inertia[0, 0], inertia[1, 1], inertia[2, 2], inertia[0, 1], inertia[0, 2], inertia[1, 2]],
        )
        counts: dict[str | None, int] = {}
        for i, g in enumerate(link.geoms):
            k = i if desc.collision is None else counts.get(g.cset or g.kind, 0)
            counts[g.cset or g.kind] = k + 1
            _add_geom(body, g, geom_name(link.name, g, k), link.name in STRUCTURE_LINKS, desc.collision)
        for f in desc.frames_on(link.name):
            body.add("site", name=f.name, dclass="frame", **_pose_attrs(f.pose))
    by_name = {j.name: j for j in desc.joints}
    for name in JOINT_NAMES:
        j = by_name[name]
        root.actuator.add("position", name=name, joint=name, ctrlrange=[j.lower, j.upper])
    for a, b in desc.contact_excludes:
        root.contact.add("exclude", name=f"exclude_{a}_{b}", body1=a, body2=b)
    return bodies[desc.root]


def _add_mesh_assets(root, desc: HandDescription) -> None:
    """One mesh asset per ``models/meshes/<side>/`` file the description uses (read from the committed files)."""
    from orca.paths import models_dir

    files = dict.fromkeys(g.mesh for link in desc.links for g in link.geoms if g.kind == "mesh" and g.mesh)
    folder = models_dir() / "meshes" / desc.side
    for f in files:
        if f is not None:
            root.asset.add("mesh", name=mesh_asset_name(f), file=str(folder / f))


def meshdir(desc: HandDescription, depth: int) -> str | None:
    """The compiler meshdir for a file ``depth`` folders below ``models/mjcf`` (None without meshes)."""
    if not any(g.kind == "mesh" for link in desc.links for g in link.geoms):
        return None
    return "/".join([".."] * (depth + 1) + ["meshes", desc.side])


def wrist_camera(hand_root_body, side: str) -> None:
    """The ``wrist`` camera, fixed to the forearm and looking along it at the palm and fingers (mirrored for the
    left hand, so its image is the mirror image of the right hand's)."""
    eye = np.array([-0.0070, 0.0250, -0.1100])
    target = np.array([-0.0070, 0.1500, 0.0000])  # just beyond the palm centre
    forward = target - eye
    # MuJoCo cameras look along -z with +y up: build that frame, up = forearm -z (away from the palm side).
    z = -forward / np.linalg.norm(forward)
    up = np.array([0.0, 0.0, -1.0])
    x = np.cross(up, z)
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    t = np.eye(4)
    t[:3, :3] = np.column_stack([x, y, z])
    t[:3, 3] = eye
    if side == "left":
        t = tf.mirror(t)
    hand_root_body.add("camera", name="wrist", fovy=70, **_pose_attrs(t))


def new_root(model: str):
    """An empty MJCF root with orca's compiler and physics options."""
    from orca.sim._gl import ensure_gl_backend

    ensure_gl_backend()
    from dm_control import mjcf

    root = mjcf.RootElement(model=model)
    root.compiler.set_attributes(angle="radian", autolimits=True)
    root.option.set_attributes(timestep=TIMESTEP, integrator="implicitfast")
    # The hand is one kinematic tree, so constraint islands never split it: skip their bookkeeping (~5% a step).
    root.option.flag.set_attributes(island="disable")
    return root


def hand_root(desc: HandDescription):
    """The standalone hand model (root link welded at the world origin), with its wrist camera."""
    root = new_root(desc.name)
    add_defaults(root, cad=desc.collision is not None)
    body = add_hand(root, desc)
    wrist_camera(body, desc.side)
    return root


def to_xml(root, mesh_dir: str | None = None) -> str:
    """MJCF text of ``root``: fixed precision, no dm_control class noise; ``mesh_dir`` the compiler's meshdir
    (relative to the file) when the model has meshes."""
    import xml.etree.ElementTree as ET

    tree = ET.fromstring(root.to_xml_string(precision=PRECISION, zero_threshold=1e-15, filename_with_hash=False))
    if mesh_dir is not None:
        compiler = tree.find("compiler")
        assert compiler is not None
        compiler.set("meshdir", mesh_dir)
    # dm_control wraps the defaults in a class named "/": fold it into MuJoCo's top-level default.
    top = tree.find("default")
    inner = top.find("default[@class='/']") if top is not None else None
    if top is not None and inner is not None:
        top.remove(inner)
        top.extend(list(inner))
    for el in tree.iter():
        if el.get("class") == "/":
            del el.attrib["class"]
    ET.indent(tree, space="  ")
    return ET.tostring(tree, encoding="unicode") + "\n"
