"""The ``pipeline:`` section of a config (rate, bounds, clock, wiring), validated in one place.

Components validate their own sections with pydantic; this does the same for the run settings, so
``pipeline.duration_s=abc`` is one line naming the key instead of a ``float()`` traceback.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator

from orca.errors import ConfigError

#: the fastest tick the scheduler is asked for: 10 kHz (0.1 ms a tick) is already past what a serial bus or a
#: Python step can keep; a larger number is a typo (``rate_hz=1e12``), not a plan
MAX_RATE_HZ = 10_000.0


class PipelineSettings(BaseModel):
    """What ``conf/config.yaml``'s ``pipeline:`` block may hold."""

    # unknown keys are already refused by Hydra (struct mode); other branches may add settings
    model_config = ConfigDict(extra="ignore")

    rate_hz: float = 100.0
    duration_s: float | None = None
    max_ticks: int | None = None
    deterministic: bool = False
    realtime: bool = False
    wake_on_input: bool = True
    status: bool = True
    output_dir: str = "outputs"
    wiring: dict[str, str] = Field(default_factory=dict)

    @field_validator("rate_hz")
    @classmethod
    def _positive_rate(cls, v: float) -> float:
        if v != v or v in (float("inf"), float("-inf")):
            raise ValueError(f"must be a finite rate (Hz), at most {MAX_RATE_HZ:g}")
        if v <= 0:
            raise ValueError("must be positive")
        if v > MAX_RATE_HZ:
            raise ValueError(f"must be at most {MAX_RATE_HZ:g} Hz (a tick every {1e3 / MAX_RATE_HZ:g} ms)")
        return v

    @field_validator("duration_s", "max_ticks")
    @classmethod
    def _positive_bound(cls, v: float | int | None) -> float | int | None:
        if v is not None and v <= 0:
            raise ValueError("must be positive, or null for no bound")
        return v


def pipeline_settings(section: Mapping[str, Any] | None) -> PipelineSettings:
    """The validated settings, or a ConfigError naming ``pipeline.<key>`` and the fix."""
    from orca.config import validation_message

    raw = {k: v for k, v in dict(section or {}).items() if v is not None or k in ("duration_s", "max_ticks")}
    if raw.get("output_dir") is None:
        raw.pop("output_dir", None)
    try:
        return PipelineSettings.model_validate(raw)
    except ValidationError as e:
        msg = validation_message("pipeline", e, PipelineSettings)
        raise ConfigError(msg.replace("Value error, ", "")) from None
