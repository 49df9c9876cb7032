"""Retargeter ``keyvector`` (the default): the pipeline node around :class:`orca.retarget.Retargeter`.

Inputs ``{"hand": HandFrame}``, outputs ``{"joints": OrcaJointPositions}``.  The hand model (side, range of
motion) comes from the run's ``hand`` group, so ``orca run hand.side=left`` retargets onto the left hand.  A
frame the retargeter rejects (degenerate palm) or a frame during calibration produces no output: the sinks hold
the last command.  Rejections are counted in the run summary.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

from orca.core.types import HandFrame, OrcaJointPositions
from orca.pipeline.component import Inputs, RunContext
from orca.pipeline.component import Retargeter as RetargeterNode
from orca.pipeline.registry import register
from orca.retarget.config import KeyVectorConfig

if TYPE_CHECKING:
    from orca.retarget.retargeter import Retargeter


@register("retargeter", "keyvector")
class KeyVectorRetargeter(RetargeterNode):
    """Human hand landmarks → Orcahand joint positions (key vectors, pinch-aware, Huber, projected LM)."""

    Config = KeyVectorConfig
    config: KeyVectorConfig
    inputs = {"hand": HandFrame}
    outputs = {"joints": OrcaJointPositions}

    def __init__(self, config: KeyVectorConfig, context: RunContext) -> None:
        super().__init__(config, context)
        self._rt: Retargeter | None = None  # built in start(): parsing the URDF is not free
        self._evaluations = 0
        self._solves = 0

    def start(self) -> None:
        from orca.retarget.retargeter import Retargeter

        hand = self.ctx.hand
        self._rt = Retargeter(self.config, side=hand.side, hand_model=hand)

    @property
    def retargeter(self):
        """The underlying :class:`orca.retarget.Retargeter` (after start)."""
        return self._rt

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        frame = inputs.new("hand")
        if frame is None or self._rt is None:
            return None
        rt = self._rt
        before = rt.rejected
        q = rt.retarget_array(frame)
        if q is None:
            return None  # rejected (counted) or calibrating: the sinks hold the last command
        if rt.rejected != before:  # pragma: no cover - retarget_array returns None on a rejection
            return None
        if rt.last_solve is not None:
            self._evaluations += rt.last_solve.evaluations
            self._solves += 1
        return {"joints": rt.to_joints(q)}

    def stats(self) -> dict[str, float]:
        if self._rt is None:
            return {}
        out = self._rt.stats()
        done, _need = self._rt.calibration_progress
        out["calibrated"] = float(self._rt.calibrated)
        out["calibration_frames"] = float(done)
        if self._solves:
            out["evaluations_per_frame"] = self._evaluations / self._solves
        return out
