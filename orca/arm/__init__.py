"""Full manipulation platforms: the Orcahand on a Franka Panda or an OpenArm, their IK and wrist control.

The shipped model files are plain paths (importing this module is cheap: no MuJoCo, no dm_control)::

    import mujoco, orca.arm
    model = mujoco.MjModel.from_xml_path(orca.arm.PANDA_RIGHT_MJCF)   # Panda + right hand: 7 + 17 = 24 actuators

Importing ``orca.arm`` also registers the arm tasks with Gymnasium (``gym.make("OrcaPandaCubeStacking-v1")``).
"""

from __future__ import annotations

import orca.sim  # noqa: F401 - picks MuJoCo's headless GL backend before anything imports mujoco
from orca._lazy import lazy_getattr
from orca.paths import models_dir

_ARMS = models_dir() / "arms"

#: Franka Panda + right Orcahand (24 actuators)
PANDA_RIGHT_MJCF: str = str(_ARMS / "panda_right.xml")
#: two Pandas + left and right Orcahands (48 actuators)
PANDA_BIMANUAL_MJCF: str = str(_ARMS / "panda_bimanual.xml")
#: OpenArm v10 (two 7-DoF arms) + left and right Orcahands (48 actuators)
OPENARM_BIMANUAL_MJCF: str = str(_ARMS / "openarm_bimanual.xml")
PANDA_RIGHT_URDF: str = str(_ARMS / "panda_right.urdf")
PANDA_BIMANUAL_URDF: str = str(_ARMS / "panda_bimanual.urdf")
OPENARM_BIMANUAL_URDF: str = str(_ARMS / "openarm_bimanual.urdf")

_EXPORTS = {
    "ArmRobot": "orca.arm.robot",
    "DLSIK": "orca.arm.ik",
    "IKConfig": "orca.arm.ik",
    "WristController": "orca.arm.wrist",
    "WristControlConfig": "orca.arm.wrist",
    "get_platform": "orca.arm.platforms",
    "platforms": "orca.arm.platforms",
    "PandaCubeStackingEnv": "orca.arm.envs.stacking",
    "OpenArmBimanualLiftEnv": "orca.arm.envs.bimanual",
}

__all__ = [
    "PANDA_RIGHT_MJCF", "PANDA_BIMANUAL_MJCF", "OPENARM_BIMANUAL_MJCF",
    "PANDA_RIGHT_URDF", "PANDA_BIMANUAL_URDF", "OPENARM_BIMANUAL_URDF",
    *sorted(_EXPORTS),
]  # fmt: skip


__getattr__ = lazy_getattr(__name__, _EXPORTS, globals())


def _register_gym() -> None:
    from orca.arm.envs import register_gym_envs

    register_gym_envs()


_register_gym()
