"""Loading a scene into MuJoCo and finding the hand in it: the code the envs, SimOrcaHand and the sink share.

Scenes name the 17 hand joints and actuators exactly as :data:`orca.core.joints.JOINT_NAMES`; :class:`HandIndex`
turns names into qpos/qvel/ctrl addresses once so per-step code is plain array indexing.

Physics runs on a lean copy of the scene: the purely visual geoms (no contacts, no mass) are dropped, because
MuJoCo places every geom on every step and these are two thirds of them (about 8% of a hand env step).  The
dynamics are identical.  Images come from a :class:`RenderMirror`, the full scene posed from the physics state
only when a frame is drawn.
"""

from __future__ import annotations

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


def load_model(scene: str | Path, *, visuals: bool = True, tactile: bool = False) -> Any:
    """Compile a scene (name or MJCF path); ``visuals=False`` drops the geoms that only show (the physics copy);
    ``tactile=True`` adds the fingertip touch sensors (:mod:`orca.sim.sensors`)."""
    from orca.sim._gl import ensure_gl_backend

    ensure_gl_backend()
    import mujoco

    path = scene_file(scene)
    try:
        if visuals and not tactile:
            return mujoco.MjModel.from_xml_path(str(path))
        spec = mujoco.MjSpec.from_file(str(path))
        if not visuals:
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

    def __init__(self, scene: str | Path) -> None:
        import mujoco

        self._mj = mujoco
        self.model = load_model(scene)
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
