"""orca's LeRobot plugin: ``--robot.type=orca_hand`` and ``--teleop.type=orca_human_hand`` in LeRobot's CLIs.

LeRobot's ``register_third_party_plugins()`` (first thing in ``lerobot-record``, ``-teleoperate``, ``-replay``,
``-calibrate``, ...) imports this distribution by name; importing it registers the two config classes with
LeRobot's draccus registries, and LeRobot's device factory finds the device classes here by name (``OrcaHandConfig``
→ ``OrcaHand``).  The devices are thin: all behaviour is orca's (``orca.SimOrcaHand``/``orca.OrcaHand``, orca's
sources and retargeter), and the feature keys are ``<joint>.pos`` in orca's joint order, so a dataset recorded by
``lerobot-record`` has the same ``observation.state``/``action`` layout as one recorded by ``orca record``.
"""

from lerobot_robot_orca.config_orca_hand import OrcaHandConfig
from lerobot_robot_orca.config_orca_human_hand import OrcaHumanHandConfig
from lerobot_robot_orca.orca_hand import OrcaHand
from lerobot_robot_orca.orca_human_hand import OrcaHumanHand

__all__ = ["OrcaHand", "OrcaHandConfig", "OrcaHumanHand", "OrcaHumanHandConfig"]
