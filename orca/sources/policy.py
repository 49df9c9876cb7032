"""Source ``policy``: a trained LeRobot policy as a joint-space source (observation in, joint targets out).

It closes the loop through the sink's observation (a feedback input, read one tick late: the pairing datasets are
recorded with), so the same pipeline that teleoperates a hand rolls a policy out on it:
``orca run task=cube sink=sim sink.cameras=[top,wrist] source=policy source.path=outputs/train/.../pretrained_model``.
The policy class (ACT, Diffusion, pi0, ...) comes from the checkpoint through lerobot's factory.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

from pydantic import Field

from orca.core.types import Image, Observation, OrcaJointPositions
from orca.pipeline.component import ComponentConfig, Inputs, Port, RunContext, Source
from orca.pipeline.registry import register


class PolicySourceConfig(ComponentConfig):
    path: str | None = Field(None, description="training output dir, checkpoint, or its pretrained_model folder")
    device: str = Field("auto", description="cpu, cuda, mps; auto = cuda when there is one")
    task_text: str | None = Field(None, description="language instruction; None = the task's text")
    dataset_root: str | None = Field(None, description="the training dataset (names, fps); None = from the checkpoint")


@register("source", "policy")
class PolicySource(Source):
    """Runs a LeRobot policy on the sink's newest observation; outputs 17 joint targets."""

    Config = PolicySourceConfig
    config: PolicySourceConfig
    inputs = {"observation": Port(Observation, feedback=True, doc="the sink's last observation (state, images)")}
    outputs = {"joints": OrcaJointPositions}

    def __init__(self, config: PolicySourceConfig, context: RunContext) -> None:
        super().__init__(config, context)
        if not config.path:
            from orca.errors import ConfigError

            raise ConfigError(
                "source.path: give the trained policy, e.g. source.path=outputs/train/<run>/checkpoints/last/"
                "pretrained_model (`orca train` prints it)"
            )
        self.policy: Any = None
        self._images: dict[str, Image] = {}
        self._reset_t = -math.inf
        self.actions = 0

    def start(self) -> None:
        from orca.learn.policy import LeRobotPolicyAdapter

        assert self.config.path is not None  # __init__ refuses a missing one
        self.policy = LeRobotPolicyAdapter.from_pretrained(
            self.config.path, device=self.config.device, dataset_root=self.config.dataset_root
        )
        self.text = self.config.task_text if self.config.task_text is not None else str(self.ctx.task.get("text", ""))
        self.policy.reset()

    def reset_episode(self, seed: int = 0, t: float = 0.0) -> None:
        """A new episode: clear the policy's action queue and ignore observations from before ``t``."""
        if self.policy is not None:
            self.policy.reset()
        self._images = {}
        self._reset_t = t

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        obs = inputs.new("observation")
        if obs is None or obs.time <= self._reset_t + 1e-9:
            return None
        self._images.update(obs.images)
        joints = self.policy.select_action(obs, task=self.text or None, images=self._images, model=self.ctx.hand)
        self.actions += 1
        return {"joints": joints}

    def stats(self) -> dict[str, float]:
        return {"actions": float(self.actions)}
