"""``--robot.type=orca_hand``: which Orcahand (real, simulated, mock), which side and family, which cameras."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from lerobot.cameras import CameraConfig
from lerobot.robots.config import RobotConfig


@RobotConfig.register_subclass("orca_hand")
@dataclass
class OrcaHandConfig(RobotConfig):
    #: "sim": MuJoCo (headless, physics advanced in step with the wall clock); "real": the serial hand;
    #: "mock": orca's MockOrcaHand (no physics, joints go where commanded)
    backend: Literal["sim", "real", "mock"] = "sim"
    #: motor family / hand model: "dynamixel" or "feetech" (a hand config name of orca's conf/hand)
    hand: str = "dynamixel"
    side: Literal["right", "left"] = "right"
    #: real: serial port ("auto" = detect) and baud rate (None = detect)
    port: str = "auto"
    baudrate: int | None = None
    #: sim: the scene, "hand" (the hand alone) or "cube" (the reorientation task's scene)
    scene: Literal["hand", "cube"] = "hand"
    #: sim: cameras rendered into the observation (the scene's "top" and "wrist"), and their image size
    sim_cameras: list[str] = field(default_factory=lambda: ["top", "wrist"])
    camera_width: int = 224
    camera_height: int = 224
    #: real: LeRobot camera configs (OpenCV, RealSense, ...) read into the observation
    cameras: dict[str, CameraConfig] = field(default_factory=dict)
    #: safety: largest change of any joint target per action (rad); None = only the joints' range of motion
    max_relative_target: float | None = None

    def __post_init__(self) -> None:
        super().__post_init__()
        if self.backend == "sim" and self.cameras:
            raise ValueError(
                "orca_hand: --robot.cameras are real cameras, but --robot.backend=sim renders its own: use "
                "--robot.sim_cameras (names of the scene's cameras) or --robot.backend=real"
            )
        bad = [c for c in self.sim_cameras if c not in ("top", "wrist")] if self.backend == "sim" else []
        if bad:
            raise ValueError(f"orca_hand: the simulated scene has no camera '{bad[0]}': use top and/or wrist")
        if self.max_relative_target is not None and self.max_relative_target <= 0:
            raise ValueError("orca_hand: --robot.max_relative_target must be a positive angle in radians")
