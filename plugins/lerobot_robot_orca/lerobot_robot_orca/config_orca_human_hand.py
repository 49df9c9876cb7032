"""``--teleop.type=orca_human_hand``: any orca hand-tracking source, retargeted onto the Orcahand's 17 joints."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from lerobot.teleoperators.config import TeleoperatorConfig


@TeleoperatorConfig.register_subclass("orca_human_hand")
@dataclass
class OrcaHumanHandConfig(TeleoperatorConfig):
    #: an orca source giving HandFrames: synthetic (no hardware), webcam, video, quest, quest_hts, manus, grpc
    source: str = "synthetic"
    #: ``source.*`` overrides, as on orca's command line, e.g. ["device=1"] or ["path=hand.mp4"]
    source_overrides: list[str] = field(default_factory=list)
    #: the robot hand retargeted onto (match --robot.hand and --robot.side)
    hand: str = "dynamixel"
    side: Literal["right", "left"] = "right"
