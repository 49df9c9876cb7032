"""Loading a scene into MuJoCo and finding the hand in it: the code the envs, SimOrcaHand and the sink share.

Scenes name the 17 hand joints and actuators exactly as :data:`orca.core.joints.JOINT_NAMES`; :class:`HandIndex`
turns names into qpos/qvel/ctrl addresses once so per-step code is plain array indexing.

Physics runs on a lean copy of the scene: the purely visual geoms (no contacts, no mass) are dropped, because
MuJoCo places every geom on every step and these are two thirds of them (about 8% of a hand env step).  The
dynamics are identical.  Images come from a :class:`RenderMirror`, the full scene posed from the physics state
only when a frame is drawn.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError


def scene_file(scene: str | Path) -> Path:
    """A scene name from ``models/mjcf/scenes`` (``hand_right``, ``cube_right``...) or an MJCF path, as a path."""
    from orca.sim.models import scene_path

    path = Path(scene) if str(scene).endswith(".xml") else scene_path(str(scene))
    if not path.is_file():
        raise OrcaError(f"scene file {path} does not exist: give a scene name or an existing MJCF path")
    return path


_SET_GEOM = re.compile(r"^(?P<link>.+)_(?P<set>legacy|primitive|convex|mesh)_\d+$")


def _pruned_xml(path: Path, visuals: bool, collision: str | None) -> str:
    """The scene's MJCF text without what this load does not need: the collision sets that stay off (and, with
    ``visuals=False``, the geoms that only show), the meshes nobody uses then; the chosen set switched on.  Text
    edits, not MjSpec deletes (those cost ~2 ms each, ~0.5 s for a CAD scene)."""
    import xml.etree.ElementTree as ET

    from orca.sim.cad import COLLISION_SETS
    from orca.sim.mjcf_writer import STRUCTURE_LINKS

    if collision is not None and collision not in COLLISION_SETS:
        raise OrcaError(f"hand collision must be one of {', '.join(COLLISION_SETS)}, not {collision!r}")
    root = ET.parse(path).getroot()
    have: set[str] = set()
    for parent in list(root.iter()):
        for geom in [c for c in parent if c.tag == "geom"]:
            m = _SET_GEOM.match(geom.get("name", ""))
            cls = geom.get("class")
            if m is not None:
                have.add(m.group("set"))
                on = cls != "off" if collision is None else m.group("set") == collision
                if not on:
                    parent.remove(geom)
                    continue
                geom.set("class", "structure" if m.group("link") in STRUCTURE_LINKS else "collision")
            elif not visuals and (
                cls == "visual"
                or (geom.get("contype") == "0" and geom.get("conaffinity") == "0" and geom.get("density") == "0")
            ):
                parent.remove(geom)
    if collision is not None and collision not in have:
        raise OrcaError(
            f"this scene has no '{collision}' collision set (it has {', '.join(sorted(have)) or 'none'}): "
            "use a generated CAD scene (models/mjcf/scenes) or leave the collision option unset"
        )
    used = {g.get("mesh") for g in root.iter("geom")}
    for asset in root.iter("asset"):
        for mesh in [c for c in asset if c.tag == "mesh" and c.get("name") not in used]:
            asset.remove(mesh)
    compiler = root.find("compiler")
    if compiler is not None and compiler.get("meshdir"):
        compiler.set("meshdir", str((path.parent / compiler.get("meshdir", "")).resolve()))
    else:
        for mesh in root.iter("mesh"):
            if mesh.get("file") and not Path(mesh.get("file", "")).is_absolute():
                mesh.set("file", str((path.parent / mesh.get("file", "")).resolve()))
    return ET.tostring(root, encoding="unicode")


def _text_prunable(path: Path) -> bool:
    """A scene whose only external files are meshes (every generated scene): it can be compiled from text."""
    import xml.etree.ElementTree as ET

    root = ET.parse(path).getroot()
    return root.find(".//include") is None and not any(el.get("file") for el in root.iter() if el.tag != "mesh")


def load_model(scene: str | Path, *, visuals: bool = True, collision: str | None = None, tactile: bool = False) -> Any:
    """Compile a scene (name or MJCF path); ``visuals=False`` drops the geoms that only show (the physics copy);
    ``collision`` switches the hand's collision set (None: the scene's default, see docs/sim.md).  The collision
    sets left off are never compiled.  ``tactile=True`` adds the fingertip touch sensors (:mod:`orca.sim.sensors`)."""
    from orca.sim._gl import ensure_gl_backend

    ensure_gl_backend()
    import mujoco

    path = scene_file(scene)
    try:
        if _text_prunable(path):
            spec = mujoco.MjSpec.from_string(_pruned_xml(path, visuals, collision))
        elif collision is not None:
            raise OrcaError(f"{path} includes other files: the collision option works on generated scenes only")
        else:
            spec = mujoco.MjSpec.from_file(str(path))
        if not visuals:  # whatever else only shows (geoms whose defaults make them visual), as before
            for geom in [g for g in spec.geoms if g.contype == 0 and g.conaffinity == 0 and g.density == 0]:
                spec.delete(geom)
        if tactile:
            from orca.sim.sensors import add_fingertip_sensors

            add_fingertip_sensors(spec)
        return spec.compile()
    except ValueError as e:
        raise OrcaError(f"MuJoCo cannot load {path}: {str(e).splitlines()[0]}") from None


class RenderMirror:
    """The full (visual) scene, posed from a physics model's state whenever a frame is drawn.

    Both models come from the same file and differ only in visual geoms, so their bodies, joints and cameras are
    the same and a state copies across as-is.
    """

    def __init__(self, scene: str | Path, collision: str | None = None) -> None:
        import mujoco

        self._mj = mujoco
        self.model = load_model(scene, collision=collision)
        self.data = mujoco.MjData(self.model)

    def sync(self, data: Any) -> Any:
        """Pose the mirror like ``data`` (positions, mocap, time) and return the mirror's data."""
        d = self.data
        d.qpos[:] = data.qpos
        d.qvel[:] = data.qvel
        if d.mocap_pos.size:
            d.mocap_pos[:] = data.mocap_pos
            d.mocap_quat[:] = data.mocap_quat
        d.time = data.time
        self._mj.mj_kinematics(self.model, d)
        self._mj.mj_camlight(self.model, d)
        return d


@dataclass(frozen=True)
class HandIndex:
    """Addresses of the hand's joints and actuators in a compiled model, canonical order."""

    qpos: np.ndarray
    qvel: np.ndarray
    ctrl: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    #: True when the hand's qpos, qvel and ctrl are the first 17 entries in canonical order (slices, no gathers)
    contiguous: bool

    @classmethod
    def of(cls, model: Any) -> HandIndex:
        import mujoco

        qpos, qvel, ctrl = [], [], []
        for name in JOINT_NAMES:
            j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, name)
            a = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_ACTUATOR, name)
            if j < 0 or a < 0:
                raise OrcaError(f"the model has no joint/actuator named '{name}': scenes must use orca's joint names")
            qpos.append(int(model.jnt_qposadr[j]))
            qvel.append(int(model.jnt_dofadr[j]))
            ctrl.append(a)
        q, v, c = (np.array(x, dtype=np.intp) for x in (qpos, qvel, ctrl))
        rng = model.actuator_ctrlrange[c]
        n = len(JOINT_NAMES)
        contiguous = bool(np.array_equal(q, np.arange(n)) and np.array_equal(v, np.arange(n))
                          and np.array_equal(c, np.arange(n)))  # fmt: skip
        return cls(q, v, c, rng[:, 0].copy(), rng[:, 1].copy(), contiguous)
