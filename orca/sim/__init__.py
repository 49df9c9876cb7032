"""MuJoCo simulation of the Orcahand: shipped models, ``SimOrcaHand``, Gymnasium environments, rendering.

Importing ``orca.sim`` registers the Gymnasium ids of ``conf/task`` (``OrcaHandRight-v1``, ``OrcaHandLeft-v1``,
``OrcaHandRightCubeOrientation-v1``) and picks the headless EGL backend on Linux unless ``MUJOCO_GL`` is set; it
does not import mujoco, and the names below load on first use.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from orca._lazy import lazy_getattr
from orca.sim._gl import ensure_gl_backend

ensure_gl_backend()

from orca.sim.envs._register import register_gym_envs  # noqa: E402

ENV_IDS: tuple[str, ...] = tuple(register_gym_envs())

_EXPORTS: dict[str, str] = {
    "SimOrcaHand": "orca.sim.hand",
    "OrcaSimEnv": "orca.sim.envs.base",
    "OrcaHandRight": "orca.sim.envs.hand",
    "OrcaHandLeft": "orca.sim.envs.hand",
    "OrcaHandRightCubeOrientation": "orca.sim.envs.cube",
    "OrcaHandLeftCubeOrientation": "orca.sim.envs.cube",
    "hand_urdf_path": "orca.sim.models",
    "hand_mjcf_path": "orca.sim.models",
    "scene_path": "orca.sim.models",
    "hand_description": "orca.sim.description",
}

__all__ = sorted([*_EXPORTS, "ENV_IDS"])

if TYPE_CHECKING:  # pragma: no cover
    from orca.sim.description import hand_description
    from orca.sim.envs.base import OrcaSimEnv
    from orca.sim.envs.cube import OrcaHandLeftCubeOrientation, OrcaHandRightCubeOrientation
    from orca.sim.envs.hand import OrcaHandLeft, OrcaHandRight
    from orca.sim.hand import SimOrcaHand
    from orca.sim.models import hand_mjcf_path, hand_urdf_path, scene_path


__getattr__ = lazy_getattr(__name__, _EXPORTS, globals())
