"""Fingertip touch sensors for the simulated hand: the same names and units as the real pads.

:func:`add_fingertip_sensors` adds, to a scene's ``MjSpec`` before it compiles, one sphere site per finger over
the fingertip (``<finger>_touch_site``, centred on the distal collision capsule's end cap, radius the capsule's plus
3 mm) and a MuJoCo ``touch`` sensor on it (``<finger>_touch``): the sum of the normal forces of every contact
inside the sphere, in N.  That is the simulated ``fz``; the simulated pads report no shear (``fx = fy = 0``).

Sites have no mass and no contacts, so the dynamics are unchanged; the sensors only cost their evaluation.  Scenes
are left as they are on disk: the sensors are added at load time, and only when asked for (``tactile=True``), so
a model without them is byte-for-byte the model every existing policy was trained on.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from orca.core.joints import FINGERS, TIP_SITES
from orca.errors import OrcaError

#: extra radius of the sensing sphere beyond the fingertip capsule (m): contacts just outside it still count
PAD_MARGIN_M = 0.003
#: sensing sphere radius where the fingertip has no capsule to size it by (a mesh), m
PAD_FALLBACK_RADIUS_M = 0.012
SITE_GROUP = 5


def sensor_name(finger: str) -> str:
    return f"{finger}_touch"


def add_fingertip_sensors(spec: Any) -> None:
    """Add the five ``<finger>_touch`` sites and touch sensors to ``spec`` (an uncompiled ``mujoco.MjSpec``)."""
    import mujoco

    for finger in FINGERS:
        try:
            tip = spec.site(TIP_SITES[finger])
        except Exception:  # noqa: BLE001 - MjSpec.site raises different types across mujoco versions for a missing name
            tip = None
        if tip is None:
            raise OrcaError(f"the scene has no site '{TIP_SITES[finger]}': hand models must name their fingertip sites")
        body = tip.parent
        centre, radius = np.asarray(tip.pos, dtype=float), PAD_FALLBACK_RADIUS_M
        for g in body.geoms:
            if g.type == mujoco.mjtGeom.mjGEOM_CAPSULE and (g.contype or g.conaffinity):
                w, x, y, z = g.quat
                axis = np.array([2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y)])
                ends = [np.asarray(g.pos) + s * g.size[1] * axis for s in (-1.0, 1.0)]
                centre = min(ends, key=lambda e: float(np.linalg.norm(e - np.asarray(tip.pos))))
                radius = float(g.size[0]) + PAD_MARGIN_M
                break
        body.add_site(name=f"{finger}_touch_site", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[radius, 0, 0],
                      pos=centre.tolist(), group=SITE_GROUP, rgba=[0.9, 0.5, 0.2, 0.3])  # fmt: skip
        spec.add_sensor(name=sensor_name(finger), type=mujoco.mjtSensor.mjSENS_TOUCH,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname=f"{finger}_touch_site")  # fmt: skip


class TouchIndex:
    """Where the five touch sensors' values sit in ``data.sensordata`` (FINGERS order)."""

    def __init__(self, model: Any) -> None:
        import mujoco

        adr = []
        for finger in FINGERS:
            i = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SENSOR, sensor_name(finger))
            if i < 0:
                raise OrcaError(f"the model has no '{sensor_name(finger)}' sensor: load it with tactile=True")
            adr.append(int(model.sensor_adr[i]))
        self.adr = np.array(adr, dtype=np.intp)

    def normal(self, data: Any) -> np.ndarray:
        """(5,) fingertip normal forces (N), thumb..pinky."""
        return np.asarray(data.sensordata[self.adr], dtype=np.float64)

    def forces(self, data: Any) -> np.ndarray:
        """(5, 3) ``[0, 0, fz]`` per finger, the layout of :class:`orca.core.types.Tactile`."""
        out = np.zeros((len(FINGERS), 3))
        out[:, 2] = self.normal(data)
        return out
