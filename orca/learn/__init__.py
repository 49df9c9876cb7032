"""Learning on LeRobot: the observation contract, training, the policy adapter and closed-loop evaluation.

Names resolve lazily so ``import orca.learn`` stays cheap (torch and lerobot load on first use).
"""

from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

_EXPORTS: dict[str, str] = {
    "LeRobotPolicyAdapter": "orca.learn.policy",
    "ObservationContract": "orca.schema.contract",
    "CameraSpec": "orca.schema.contract",
    "evaluate": "orca.learn.evaluate",
    "EvalReport": "orca.learn.evaluate",
    "train": "orca.learn.train",
    "TrainSettings": "orca.learn.train",
    "wilson_interval": "orca.learn.stats",
}

__all__ = sorted(_EXPORTS)

if TYPE_CHECKING:  # pragma: no cover
    from orca.learn.evaluate import EvalReport, evaluate
    from orca.learn.policy import LeRobotPolicyAdapter
    from orca.learn.stats import wilson_interval
    from orca.learn.train import TrainSettings, train
    from orca.schema.contract import CameraSpec, ObservationContract


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module 'orca.learn' has no attribute {name!r}")
    value = getattr(import_module(module), name)
    globals()[name] = value
    return value
