"""orca: the Orcahand as a robot-learning platform.

The public names resolve lazily, so ``import orca`` (and ``orca --help``) stays fast: nothing heavy is imported
until a name is used.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from orca._lazy import lazy_getattr

__version__ = "0.1.0"

_EXPORTS: dict[str, str] = {
    "OrcaJointPositions": "orca.core.types",
    "HandFrame": "orca.core.types",
    "Image": "orca.core.types",
    "Observation": "orca.core.types",
    "Pose": "orca.core.types",
    "HandModel": "orca.core.hand_model",
    "load_hand_model": "orca.core.hand_model",
    "BaseHand": "orca.core.hand",
    "MockOrcaHand": "orca.hands.mock",
    "OrcaHand": "orca.hardware.hand",
    "OrcaHandTouch": "orca.hardware.touch_hand",
    "JOINT_NAMES": "orca.core.joints",
}

__all__ = sorted(_EXPORTS)

if TYPE_CHECKING:  # pragma: no cover
    from orca.core.hand import BaseHand
    from orca.core.hand_model import HandModel, load_hand_model
    from orca.core.joints import JOINT_NAMES
    from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions, Pose
    from orca.hands.mock import MockOrcaHand


__getattr__ = lazy_getattr(__name__, _EXPORTS, globals())
