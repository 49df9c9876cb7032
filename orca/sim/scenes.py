"""The environment scenes, composed with ``dm_control.mjcf`` from the hand description and written to
``models/mjcf/scenes/`` by ``python -m orca.sim.generate``.

Every scene mounts the hand palm-up with the forearm level: with the wrist at :data:`LEVEL_WRIST` (where the palm
lines up with the forearm; the other joints at zero) the palm frame's normal points to world +z and its fingers to
world +x, the palm centre :data:`PALM_HEIGHT` above the floor.  Cameras: ``top`` (world-fixed, above
the palm, fingers pointing up in the image) and ``wrist`` (on the forearm, from the hand model).  The cube scene
adds a 36 mm, 80 g cube on a free joint named ``cube``, its red face on the cube's local +z.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from orca.core.joints import JOINT_NAMES, SIDES, Side
from orca.sim import transforms as tf
from orca.sim.description import hand_description
from orca.sim.mjcf_writer import FLOOR_CONAFFINITY, FLOOR_CONTYPE, OBJECT_CONAFFINITY, OBJECT_CONTYPE

PALM_HEIGHT = 0.16
#: Wrist angle at which the palm is parallel to the forearm (the wrist origin carries a -35° roll).
LEVEL_WRIST = -math.radians(35)
CUBE_EDGE = 0.036
CUBE_MASS = 0.08
CUBE_FRICTION = 1.2
#: Face colours of the cube, by local face normal; +z (red) is the face the task turns up.
CUBE_FACES: dict[str, tuple[tuple[float, float, float], tuple[float, float, float, float]]] = {
    "red": ((0, 0, 1), (0.85, 0.12, 0.10, 1.0)),
    "white": ((0, 0, -1), (0.95, 0.95, 0.95, 1.0)),
    "blue": ((1, 0, 0), (0.15, 0.35, 0.85, 1.0)),
    "green": ((-1, 0, 0), (0.15, 0.65, 0.25, 1.0)),
    "yellow": ((0, 1, 0), (0.95, 0.80, 0.15, 1.0)),
    "orange": ((0, -1, 0), (0.95, 0.50, 0.10, 1.0)),
}


def level_pose() -> np.ndarray:
    """Joint angles (17,) of the mount reference: all zero but the wrist at :data:`LEVEL_WRIST`."""
    q = np.zeros(len(JOINT_NAMES))
    q[JOINT_NAMES.index("wrist")] = LEVEL_WRIST
    return q


def mount_transform(side: Side) -> np.ndarray:
    """World pose of the hand's root (forearm) that puts the palm frame, at :func:`level_pose`, palm-up."""
    desc = hand_description(side)
    palm = desc.frame_poses(level_pose())["palm"]
    desired = np.eye(4)
    # palm y (towards the middle finger) -> world +x, palm z (normal) -> world +z, x = y × z -> world -y
    desired[:3, :3] = np.column_stack([(0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)])
    desired[:3, 3] = (0.0, 0.0, PALM_HEIGHT)
    return desired @ np.linalg.inv(palm)


def palm_world(side: Side) -> np.ndarray:
    """World position of the palm centre at :func:`level_pose`."""
    return np.array([0.0, 0.0, PALM_HEIGHT])


def _stage(root) -> None:
    """Floor, sky, lights and the ``top`` camera (cheap to render: one light without shadows, matte floor)."""
    root.visual.headlight.set_attributes(ambient=[0.35, 0.35, 0.35], diffuse=[0.45, 0.45, 0.45], specular=[0, 0, 0])
    root.visual.quality.set_attributes(shadowsize=0, offsamples=0)
    root.visual.get_children("global").set_attributes(offwidth=640, offheight=480)
    root.asset.add(
        "texture",
        name="sky",
        type="skybox",
        builtin="gradient",
        rgb1=[0.62, 0.72, 0.82],
        rgb2=[0.95, 0.96, 0.98],
        width=32,
        height=32,
    )
    root.asset.add(
        "texture",
        name="grid",
        type="2d",
        builtin="checker",
        rgb1=[0.36, 0.38, 0.42],
        rgb2=[0.30, 0.32, 0.36],
        width=64,
        height=64,
    )
    root.asset.add("material", name="floor", texture="grid", texrepeat=[8, 8], reflectance=0.0)
    root.worldbody.add(
        "geom",
        name="floor",
        type="plane",
        size=[0.6, 0.6, 0.02],
        material="floor",
        contype=FLOOR_CONTYPE,
        conaffinity=FLOOR_CONAFFINITY,
        group=0,
    )
    root.worldbody.add(
        "light",
        name="key",
        pos=[0.1, -0.2, 0.9],
        dir=[-0.1, 0.2, -1.0],
        directional=True,
        castshadow=False,
        diffuse=[0.55, 0.55, 0.55],
        specular=[0.1, 0.1, 0.1],
    )
    palm = palm_world("right")
    eye = palm + np.array([0.015, 0.0, 0.33])
    rot = np.column_stack([(0.0, -1.0, 0.0), (1.0, 0.0, 0.0), (0.0, 0.0, 1.0)])
    root.worldbody.add("camera", name="top", pos=list(eye), quat=list(tf.matrix_to_quat(rot)), fovy=45)


def _cube(root, side: Side) -> None:
    h = CUBE_EDGE / 2
    start = palm_world(side) + np.array([0.0, 0.0, 0.012 + h + 0.002])
    body = root.worldbody.add("body", name="cube", pos=list(start), quat=[0.0, 1.0, 0.0, 0.0])
    body.add("freejoint", name="cube")
    body.add(
        "geom",
        name="cube",
        type="box",
        size=[h, h, h],
        mass=CUBE_MASS,
        friction=[CUBE_FRICTION, 0.005, 0.0001],
        rgba=[0.55, 0.55, 0.58, 1.0],
        group=0,
        condim=3,
        priority=1,
        contype=OBJECT_CONTYPE,
        conaffinity=OBJECT_CONAFFINITY,
    )
    plate = 0.0012
    for colour, (normal, rgba) in CUBE_FACES.items():
        n = np.asarray(normal, dtype=float)
        half = np.where(np.abs(n) > 0, plate, h * 0.86)
        body.add(
            "geom",
            name=f"cube_{colour}",
            type="box",
            size=list(half),
            pos=list(n * (h - plate + 0.0002)),
            rgba=list(rgba),
            contype=0,
            conaffinity=0,
            group=2,
            density=0,
        )
    body.add("site", name="cube_centre", size=[0.003], group=4)
    body.add("site", name="red_face", pos=[0.0, 0.0, h], size=[0.003], group=4)


#: the collision set each scene has on by default (``hand.collision`` / ``collision=`` switch it at load).  The cube
#: scenes keep the primitives (and inertias) the cube plan (models/plans/cube_right.npz) was optimised on.
SCENE_COLLISION = {"hand": "primitive", "cube": "legacy"}


def scene_description(kind: str, side: Side):
    """The CAD hand description a scene uses: the cube task's dynamics pinned to the primitive description's."""
    from orca.sim.description import cad_description

    if kind not in SCENE_COLLISION:
        raise ValueError(f"unknown scene kind {kind!r}: choose hand or cube")
    return cad_description(side, SCENE_COLLISION[kind], "legacy" if kind == "cube" else "cad")


def build_scene(kind: str, side: Side):
    """The MJCF root of scene ``kind`` (``hand`` or ``cube``) for ``side``."""
    from orca.sim.mjcf_writer import add_defaults, add_hand, new_root, wrist_camera

    desc = scene_description(kind, side)
    root = new_root(f"{kind}_{side}")
    add_defaults(root, cad=True)
    _stage(root)
    mount = mount_transform(side)
    body = add_hand(root, desc, pos=[float(v) for v in mount[:3, 3]], quat=list(tf.matrix_to_quat(mount[:3, :3])))
    wrist_camera(body, side)
    if kind == "cube":
        _cube(root, side)
    elif kind != "hand":
        raise ValueError(f"unknown scene kind {kind!r}: choose hand or cube")
    return root


SCENES: tuple[tuple[str, Side], ...] = (*(("hand", s) for s in SIDES), ("cube", "right"), ("cube", "left"))


def write_scenes(out: Path) -> list[Path]:
    """Write every scene under ``out/mjcf/scenes``; returns the paths."""
    import os

    from orca.sim.mjcf_writer import meshdir, to_xml

    written = []
    for kind, side in SCENES:
        path = out / "mjcf" / "scenes" / f"{kind}_{side}.xml"
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp")
        tmp.write_text(to_xml(build_scene(kind, side), meshdir(scene_description(kind, side), 1)))
        os.replace(tmp, path)
        written.append(path)
    return written
