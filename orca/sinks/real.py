"""Sink ``real``: the Orcahand on its motor bus (:class:`orca.hardware.hand.OrcaHand`), at the scheduler's rate.

Each tick is one SYNC_WRITE of the goals (when a fresh command came) and one sync read of positions, currents
and temperatures.  With ``overlap_bus`` (opt-in: with it the command watchdog's hold is not yet right) the tick never waits for the wire: it collects the reply to
the request the previous tick sent, then sends its goals with the next request (see ``OrcaHand.command``), so
the ~4 ms of wire time at 1 Mbaud overlaps the sleep between ticks instead of lengthening every tick.  Safety on top of the hand's own (thermal hold, fault recovery, stale-read guard): a command
watchdog holds the hand where it is when no fresh command arrives for ``watchdog_s``, and shutdown (end of run,
Ctrl-C, an error elsewhere in the pipeline) holds, then switches torque off.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from pydantic import Field

from orca.core.hand import BaseHand
from orca.pipeline.component import ComponentConfig, Inputs
from orca.pipeline.registry import register
from orca.sinks.hand_sink import HandSink


class RealSinkConfig(ComponentConfig):
    port: str = Field("auto", description="serial port of the motor bus; auto = detect the USB adapter")
    baudrate: int | None = Field(None, gt=0, description="bus baud rate; null = the hand model's")
    calibration_path: str | None = Field(None, description="calibration file; null = ~/.orca/calibration/...")
    watchdog_s: float = Field(0.5, ge=0, description="hold when no fresh command for this long (s); 0 = off")
    thermal_limit_c: float = Field(70.0, gt=0, le=100, description="hold with torque off at this temperature")
    thermal_hysteresis_c: float = Field(10.0, gt=0, description="resume once every motor is this much cooler")
    stale_after_s: float = Field(0.25, gt=0, description="stop when a motor's last good read is older (s)")
    bus_retries: int = Field(2, ge=0, le=10, description="retries of a missing or corrupt reply")
    bus_watchdog_s: float = Field(
        0.1,
        ge=0,
        le=2.54,
        description="Dynamixel: motors stop by themselves this long "
        "after the host goes silent (kill -9, crash, pulled cable); 0 = off",
    )
    fast_read: bool = Field(True, description="Dynamixel FAST_SYNC_READ (firmware v46+), with fallback")
    overlap_bus: bool = Field(
        False,
        description="split-phase ticks: send goals + the read request at the end of a "
        "tick, collect the reply at the next (no wait for the wire; the state is one tick old)",
    )
    max_current_ma: float | None = Field(None, gt=0, description="effort cap per motor (mA); null = the model's")
    move_to_neutral: bool = Field(False, description="move to the neutral pose (clamped, interpolated) at start")
    cameras: dict[str, int | str] | None = Field(
        None, description="cameras published as Image ports: {name: OpenCV index, /dev/video path or URL}"
    )
    camera_width: int = Field(224, ge=16, le=1920, description="published image width (px; centre crop + resize)")
    camera_height: int = Field(224, ge=16, le=1080, description="published image height (px)")
    capture_width: int = Field(640, gt=0, description="resolution requested from each camera (px)")
    capture_height: int = Field(480, gt=0, description="resolution requested from each camera (px)")
    capture_fps: float = Field(30.0, gt=0, description="frame rate requested from each camera")


@register("sink", "real")
class RealSink(HandSink):
    """Drives the real hand; publishes measured joint positions as the observation."""

    Config = RealSinkConfig
    config: RealSinkConfig

    def output_ports(self) -> dict[str, type]:
        from orca.core.types import Image

        return {**super().output_ports(), **{cam: Image for cam in self.config.cameras or {}}}

    def make_hand(self) -> BaseHand:
        from orca.hardware.hand import SINK_OPTIONS, HardwareOptions, OrcaHand

        c = self.config
        options = HardwareOptions(
            thermal_limit_c=c.thermal_limit_c, thermal_hysteresis_c=c.thermal_hysteresis_c,
            stale_after_s=c.stale_after_s, bus_retries=c.bus_retries, fast_read=c.fast_read,
            bus_watchdog_s=c.bus_watchdog_s,
        )  # fmt: skip
        return OrcaHand(
            self.ctx.hand,
            port=c.port,
            baudrate=c.baudrate,
            calibration_path=c.calibration_path,
            options=options,
            option_names=SINK_OPTIONS,
        )

    def start(self) -> None:
        from orca.hardware.safety import CommandWatchdog

        self.cameras = self._open_cameras()  # first: a missing camera is an error before the hand stiffens
        try:
            hand = self.make_hand()
            self.hand = hand
            hand.connect()
        except BaseException:
            self._close_cameras()
            raise
        try:
            hand._require_map()  # type: ignore[attr-defined]  # refuse to stiffen an uncalibrated hand
            if self.config.max_current_ma is not None:
                hand.set_max_current(self.config.max_current_ma)  # type: ignore[attr-defined]
            hand.enable_torque()
            if self.config.move_to_neutral:
                hand.set_neutral_position()
        except BaseException:
            hand.disconnect()
            self._close_cameras()
            raise
        self.last_command = None
        self.commands = 0
        self.watchdog = CommandWatchdog(self.config.watchdog_s)

    def _open_cameras(self) -> list[Any]:
        from orca.hardware.cameras import CameraStream

        c = self.config
        streams: list[Any] = []
        try:
            for name, device in (c.cameras or {}).items():
                cam = CameraStream(name, device, width=c.camera_width, height=c.camera_height,
                                   capture_width=c.capture_width, capture_height=c.capture_height, fps=c.capture_fps)  # fmt: skip
                cam.start()
                streams.append(cam)
        except BaseException:
            for cam in streams:
                cam.stop()
            raise
        return streams

    def _close_cameras(self) -> None:
        for cam in getattr(self, "cameras", []):
            cam.stop()
        self.cameras = []

    def step(self, inputs: Inputs, t: float) -> Mapping[str, Any] | None:
        from orca.core.types import Observation

        cmd = inputs.new("command")
        if cmd is not None:
            self.watchdog.feed()
            self.last_command = cmd
            self.commands += 1
        elif self.watchdog.expired():
            self.hand.hold()
        state = self.hand.command(cmd, overlap=self.config.overlap_bus)  # type: ignore[attr-defined]  # goals + read in one write
        images = {cam.name: cam.latest() for cam in self.cameras}  # the newest frame of each camera
        out: dict[str, Any] = dict(images)
        out["observation"] = Observation(state=state, action=self.last_command, time=t,
                                         task=str(self.ctx.task.get("text", "")), images=images)  # fmt: skip
        return out

    def safe_stop(self) -> None:
        hand = getattr(self, "hand", None)
        if hand is None or not hand.is_connected():
            return
        try:
            hand.hold()
        finally:
            hand.disable_torque()

    def stop(self) -> None:
        self._close_cameras()
        super().stop()

    def stats(self) -> dict[str, float]:
        out = super().stats()
        hand = getattr(self, "hand", None)
        if hand is not None:
            out.update(hand.stats())
        wd = getattr(self, "watchdog", None)
        if wd is not None:
            out["watchdog_trips"] = float(wd.trips)
        for cam in getattr(self, "cameras", []):
            out[f"camera_{cam.name}_frames"] = float(cam.frames)
        return out
