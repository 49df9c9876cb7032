"""Sink ``real_touch``: the real Orcahand with its sensing board (touch, joint or full), on top of sink ``real``.

Everything of :mod:`orca.sinks.real` (one bus transaction per tick, command watchdog, safe shutdown), with
:class:`~orca.hardware.touch_hand.OrcaHandTouch` as the hand: the observation's state is the joint encoders' where
the hand has them (and commands go through the closed joint loop), and a hand with fingertip sensors publishes
their newest forces as ``Observation.tactile`` and on a ``tactile`` port (what ``recorder=mcap`` and, with
``task.tactile: true``, ``recorder=lerobot`` store).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

from pydantic import Field

from orca.core.hand import BaseHand
from orca.pipeline.component import Inputs
from orca.pipeline.registry import register
from orca.sinks.real import RealSink, RealSinkConfig


class RealTouchSinkConfig(RealSinkConfig):
    sensor_port: str = Field("auto", description="sensing board port; auto = ask every serial port but the motors'")
    variant: str = Field("auto", pattern="^(auto|touch|joint|full)$",
                         description="auto = the board's provisioned code, else probing")  # fmt: skip
    closed_loop: bool = Field(True, description="encoder hands: trim the joint targets by the encoder error (PI)")


@register("sink", "real_touch")
class RealTouchSink(RealSink):
    """The real hand with fingertip sensors and/or joint encoders."""

    Config = RealTouchSinkConfig
    config: RealTouchSinkConfig

    def output_ports(self) -> dict[str, type]:
        from orca.core.types import Tactile

        return {**super().output_ports(), "tactile": Tactile}

    def make_hand(self) -> BaseHand:
        from orca.hardware.hand import HardwareOptions
        from orca.hardware.touch_hand import OrcaHandTouch

        c = self.config
        options = HardwareOptions(
            thermal_limit_c=c.thermal_limit_c, thermal_hysteresis_c=c.thermal_hysteresis_c,
            stale_after_s=c.stale_after_s, bus_retries=c.bus_retries, fast_read=c.fast_read,
            bus_watchdog_s=c.bus_watchdog_s,
        )  # fmt: skip
        return OrcaHandTouch(
            self.ctx.hand, port=c.port, baudrate=c.baudrate, calibration_path=c.calibration_path, options=options,
            sensor_port=c.sensor_port, variant=c.variant, closed_loop=c.closed_loop,
        )  # fmt: skip

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        out = dict(super().step(inputs, t) or {})
        hand: Any = self.hand
        if hand.tactile is not None:
            tactile = hand.get_tactile_forces()
            if tactile is not None:
                out["observation"] = dataclasses.replace(out["observation"], tactile=tactile)
                out["tactile"] = tactile
        return out

    def stats(self) -> dict[str, float]:
        out = super().stats()
        hand: Any = getattr(self, "hand", None)
        if hand is not None and hand.tactile is not None:
            out["tactile_hz"] = float(hand.tactile.rate_hz())
        if hand is not None and hand.encoders is not None:
            out["encoder_hz"] = float(hand.encoders.rate_hz())
            out["loop_active"] = float(hand.loop_active)
        return out
