"""Source ``poses``: joint-space named poses played in sequence, with smooth transitions.

Useful to exercise a hand (real or simulated) without any human input: open/close cycles, a fist, a point.
Pose names come from the hand model (``named_poses_deg`` in ``conf/hand/*.yaml``) plus ``neutral``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np
from pydantic import Field, field_validator

from orca.core.types import OrcaJointPositions
from orca.errors import ConfigError
from orca.pipeline.component import ComponentConfig, Inputs, RunContext, Source
from orca.pipeline.registry import register


class PosesConfig(ComponentConfig):
    rate_hz: float | None = Field(50.0, gt=0, description="targets per second (Hz); None = every pipeline tick")
    sequence: list[str] = Field(["neutral", "fist", "open", "point", "spread"], min_length=1)
    hold_s: float = Field(0.3, ge=0, description="time at each pose (s)")
    transition_s: float = Field(0.5, gt=0, description="time to move between poses (s), cosine-eased")
    cycles: int | None = Field(None, ge=1, description="stop after this many passes; None = forever")

    @field_validator("sequence")
    @classmethod
    def _names(cls, v: list[str]) -> list[str]:
        return [s.strip() for s in v]


@register("source", "poses")
class PosesSource(Source):
    """Plays ``sequence`` pose by pose; outputs full 17-joint targets."""

    Config = PosesConfig
    config: PosesConfig
    outputs = {"joints": OrcaJointPositions}

    def __init__(self, config: PosesConfig, context: RunContext) -> None:
        super().__init__(config, context)
        model = context.hand
        known = ("neutral", *model.named_poses_deg)
        bad = [n for n in config.sequence if n not in known]
        if bad:
            raise ConfigError(f"source.sequence: unknown pose {bad[0]!r}; the hand model knows {', '.join(known)}")
        self._poses = np.stack([model.named_pose(n) for n in config.sequence])
        self._t0: float | None = None
        self._done = False

    def pose_at(self, elapsed: float) -> tuple[np.ndarray, bool]:
        """Target (17,) at ``elapsed`` seconds and whether the requested cycles are over."""
        segment = self.config.hold_s + self.config.transition_s
        n = len(self._poses)
        k = int(elapsed // segment)
        if self.config.cycles is not None and k >= n * self.config.cycles:
            return self._poses[-1].copy(), True
        a, b = self._poses[k % n], self._poses[(k + 1) % n]
        within = elapsed - k * segment
        if within <= self.config.hold_s:
            return a.copy(), False
        s = (within - self.config.hold_s) / self.config.transition_s
        w = 0.5 - 0.5 * math.cos(math.pi * min(s, 1.0))
        return a + (b - a) * w, False

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        if self._t0 is None:
            self._t0 = t
        q, self._done = self.pose_at(t - self._t0)
        return {"joints": OrcaJointPositions.from_array(q, model=self.ctx.hand, rom="clamp")}

    def finished(self) -> bool:
        return self._done
