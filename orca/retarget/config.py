"""The key-vector retargeter's parameters: one pydantic model for the YAML, the CLI and the Python API.

``conf/retargeter/keyvector.yaml`` carries the defaults (``type: keyvector`` plus these fields); ``orca run
retargeter.huber_delta=0.01`` overrides one; ``Retargeter.from_config(hand="right", huber_delta=0.01)`` does the
same from Python.  Lengths are metres, angles radians, rates Hz.
"""

from __future__ import annotations

from typing import Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator

from orca.pipeline.component import ComponentConfig
from orca.retarget.objective import ObjectiveWeights


class OneEuroConfig(BaseModel):
    """One-Euro filtering of the landmarks (wrist frame, m) before retargeting."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    enabled: bool = True
    min_cutoff: float = Field(1.0, gt=0, description="cutoff at rest (Hz): lower removes more jitter, adds lag")
    beta: float = Field(600.0, ge=0, description="cutoff increase per m/s of landmark speed")
    d_cutoff: float = Field(1.0, gt=0, description="cutoff of the speed estimate (Hz)")


class KeyVectorConfig(ComponentConfig):
    """Parameters of the ``keyvector`` retargeter (defaults: conf/retargeter/keyvector.yaml)."""

    urdf: str | None = Field(None, description="hand URDF; None = the shipped model for the hand's side")
    calibration_frames: int = Field(
        15, ge=0, description="good frames whose median bone lengths set the per-segment scale (0 = robot's own)"
    )
    refine_window: int = Field(
        300,
        ge=0,
        description="then re-estimate from the median of the last this many good frames, every 30 (0 = never)",
    )
    # objective
    scaling: Literal["global", "segment"] = Field(
        "global",
        description="global: human key vectors times the robot/human hand length; segment: every human "
        "bone keeps its direction and takes the robot's bone length, anchored at the robot's knuckles",
    )
    huber_delta: float = Field(0.01, gt=0, description="Huber threshold (m): quadratic below, linear above")
    tip_weight: float = Field(1.0, ge=0)
    intermediate_weight: float = Field(0.5, ge=0, description="PIP joints and the thumb's IP")
    thumb_mcp_weight: float = Field(
        0.3,
        ge=0,
        description="the thumb's MCP (the Orcahand's metacarpal cannot lie in the palm plane as a human's can)",
    )
    direction_weight: float = Field(0.1, ge=0, description="distal segment directions")
    direction_lever: float = Field(0.05, gt=0, description="length (m) that turns a direction error into metres")
    pinch_far_weight: float = Field(0.2, ge=0, description="thumb→fingertip vectors when the human is not pinching")
    pinch_near_weight: float = Field(30.0, ge=0, description="... and when the human's thumb is on the finger")
    pinch_d1: float = Field(0.02, gt=0, description="human thumb-tip distance (m) below which a pinch is full")
    pinch_d2: float = Field(0.05, gt=0, description="... above which there is no pinch")
    smoothness: float = Field(3e-4, ge=0, description="weight of ½‖q − q_prev‖² (m² per rad²)")
    regularisation: float = Field(1e-7, ge=0, description="weight of ½‖q − neutral‖²: settles undetermined joints")
    # solver
    solver: Literal["lm", "lbfgsb", "slsqp"] = Field("lm", description="lm (ours), or scipy's L-BFGS-B / SLSQP")
    max_iterations: int = Field(5, ge=1)
    tolerance: float = Field(1e-3, gt=0, description="stop when no joint moves more than this (rad)")
    ftol: float = Field(1e-2, gt=0, description="... or the cost drops by less than this fraction")
    # filters and wrist
    one_euro: OneEuroConfig = Field(default_factory=OneEuroConfig)
    output_alpha: float = Field(1.0, gt=0, le=1, description="output low-pass y += α(x − y); 1 = off")
    wrist: Literal["forearm", "neutral"] = Field(
        "forearm", description="wrist from the forearm direction when the source gives one, else neutral"
    )
    assumed_fps: float = Field(
        30.0,
        gt=0,
        le=10_000,
        description="frame rate the filters assume when retarget() gets no time t: output depends on inputs only",
    )

    @model_validator(mode="after")
    def _check(self) -> KeyVectorConfig:
        if not self.pinch_d1 < self.pinch_d2:
            raise ValueError(f"pinch_d1 ({self.pinch_d1}) must be below pinch_d2 ({self.pinch_d2})")
        return self

    def weights(self) -> ObjectiveWeights:
        return ObjectiveWeights(
            tip=self.tip_weight,
            intermediate=self.intermediate_weight,
            thumb_mcp=self.thumb_mcp_weight,
            direction=self.direction_weight,
            direction_lever=self.direction_lever,
            pinch_far=self.pinch_far_weight,
            pinch_near=self.pinch_near_weight,
            pinch_d1=self.pinch_d1,
            pinch_d2=self.pinch_d2,
            huber_delta=self.huber_delta,
            smoothness=self.smoothness,
            regularisation=self.regularisation,
        )
