"""Write a :class:`~orca.sim.description.HandDescription` as URDF, through yourdfpy's model classes.

URDF has no capsule, so a capsule is written as its cylinder plus two end spheres (the same solid).  A CAD
description's meshes are referenced relative to the file (``../meshes/<side>/``); of its collision sets the URDF
carries the default one.  Named frames
(palm, fingertips, joint sites) become massless links on fixed joints called ``<frame>_joint``.
Joint effort is the simulator's force range (1 N m); the velocity limit is nominal (orca never rate-limits on it).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from orca.sim import transforms as tf
from orca.sim.description import Geom, HandDescription


def _geometries(g: Geom, side: str = "right"):
    import yourdfpy as yd

    if g.kind == "mesh":
        return [(g.pose, yd.Geometry(mesh=yd.Mesh(filename=f"../meshes/{side}/{g.mesh}")))]
    if g.kind == "box":
        return [(g.pose, yd.Geometry(box=yd.Box(size=np.array(g.size) * 2)))]
    if g.kind == "sphere":
        return [(g.pose, yd.Geometry(sphere=yd.Sphere(radius=g.size[0])))]
    r, h = g.size
    parts = [(g.pose, yd.Geometry(cylinder=yd.Cylinder(radius=r, length=2 * h)))]
    if g.kind == "capsule":
        for sign in (-1.0, 1.0):
            parts.append((g.pose @ tf.translation((0.0, 0.0, sign * h)), yd.Geometry(sphere=yd.Sphere(radius=r))))
    return parts


def _colour_name(rgba: tuple[float, ...]) -> str:
    return "rgba_" + "_".join(f"{round(c * 100):d}" for c in rgba)


def build_robot(desc: HandDescription):
    """The yourdfpy ``Robot`` for ``desc``."""
    import yourdfpy as yd

    materials: dict[str, object] = {}
    links = []
    for link in desc.links:
        com, inertia = link.inertial()
        # 12 significant digits: the sums behind an inertia differ in their last bits between CPUs' math libraries,
        # and the committed files must not depend on the machine that wrote them
        inertia = np.array([[float(f"{v:.12g}") for v in row] for row in np.asarray(inertia, dtype=float)])
        origin = tf.translation(com)
        visuals, collisions = [], []
        for i, g in enumerate(link.geoms):
            if g.collision and g.cset is not None and g.cset != desc.collision:
                continue  # URDF has one collision set: the description's default
            for k, (pose, geometry) in enumerate(_geometries(g, desc.side)):
                if g.collision:
                    collisions.append(
                        yd.Collision(name=f"{link.name}_collision_{i}_{k}", origin=pose, geometry=geometry)
                    )
                if g.visible:
                    name = _colour_name(g.rgba)
                    materials.setdefault(name, yd.Material(name=name, color=yd.Color(rgba=np.array(g.rgba))))
                    visuals.append(
                        yd.Visual(
                            name=f"{link.name}_visual_{i}_{k}",
                            origin=pose,
                            geometry=geometry,
                            material=yd.Material(name=name),
                        )
                    )
        links.append(
            yd.Link(
                name=link.name,
                inertial=yd.Inertial(origin=origin, mass=link.mass, inertia=inertia),
                visuals=visuals,
                collisions=collisions,
            )
        )
    joints = []
    for j in desc.joints:
        if j.fixed:
            joints.append(yd.Joint(name=j.name, type="fixed", parent=j.parent, child=j.child, origin=j.origin))
        else:
            joints.append(
                yd.Joint(
                    name=j.name,
                    type="revolute",
                    parent=j.parent,
                    child=j.child,
                    origin=j.origin,
                    axis=np.array(j.axis),
                    limit=yd.Limit(effort=1.0, velocity=10.0, lower=j.lower, upper=j.upper),
                    dynamics=yd.Dynamics(damping=0.1, friction=0.001),
                )
            )
    for f in desc.frames:
        links.append(yd.Link(name=f.name))
        joints.append(yd.Joint(name=f"{f.name}_joint", type="fixed", parent=f.link, child=f.name, origin=f.pose))
    return yd.Robot(name=desc.name, links=links, joints=joints, materials=list(materials.values()))


def write_urdf(desc: HandDescription, path: Path) -> None:
    """Write ``desc`` to ``path`` (atomically: a reader never sees half a file)."""
    import logging
    import os

    import yourdfpy as yd

    # yourdfpy tries to resolve mesh paths against the working directory while building; they are relative to the file
    logging.getLogger("yourdfpy.urdf").setLevel(logging.ERROR)
    urdf = yd.URDF(
        robot=build_robot(desc),
        build_scene_graph=False,
        build_collision_scene_graph=False,
        load_meshes=False,
        load_collision_meshes=False,
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(path.suffix + ".tmp")
    urdf.write_xml_file(str(tmp))
    os.replace(tmp, path)
