"""``OrcaHandTouch``: the Orcahand with its sensing board (fingertip sensors, joint encoders, or both).

Motor control is :class:`~orca.hardware.hand.OrcaHand`'s, unchanged.  On top of it:

* **tactile** (touch, full): ``get_tactile_forces()`` returns the newest fingertip forces as a
  :class:`~orca.core.types.Tactile` (N, thumb..pinky); ``get_tactile_taxels()`` the per-taxel forces once the
  stream runs with ``taxels=True``; ``zero_tactile_sensors()`` takes the unloaded baseline.  The names follow
  orca_core's touch hand.
* **joint encoders** (joint, full): ``get_joint_position()`` reports the encoder angle of every joint with a live
  encoder (the joint itself, past the tendon), the motor-derived angle elsewhere; commands go through the PI trim
  of :mod:`orca.hardware.sensing.joint_loop` (``get_loop_correction()``, ``set_pid_gains()``,
  ``rebase_loop()``).  The trim is computed in the control tick (``command()``, ``set_joint_positions()``), in
  the same bus transaction as ever: no second thread writes to the motors.  The encoders need anchors
  (``anchor_encoders()``, once per hand; stored beside the motor calibration).

``variant="auto"`` asks the board (provisioned code, then probing, :mod:`orca.hardware.sensing.detect`).
"""

from __future__ import annotations

import logging
import time
from pathlib import Path
from typing import Any

import numpy as np

from orca.core.joints import FINGERS, JOINT_NAMES
from orca.core.types import OrcaJointPositions, Tactile
from orca.errors import OrcaError
from orca.hardware.hand import OrcaHand
from orca.hardware.link import PortLostError
from orca.hardware.sensing import joint_encoders as je
from orca.hardware.sensing import joint_loop as jl
from orca.hardware.sensing import protocol as p
from orca.hardware.sensing.encoder_calibration import EncoderCalibration, encoder_calibration_path
from orca.hardware.sensing.encoders import EncoderClient
from orca.hardware.sensing.link import SensingLink
from orca.hardware.sensing.tactile import TactileClient

log = logging.getLogger("orca.hardware")

VARIANTS = ("auto", "touch", "joint", "full")


class SensingUnavailableError(OrcaError):
    """The call needs a sensor this hand (variant) does not have or has not connected."""


class OrcaHandTouch(OrcaHand):
    """An Orcahand with a sensing board.

    >>> hand = OrcaHandTouch(port="/dev/ttyUSB0", sensor_port="/dev/ttyACM1")   # doctest: +SKIP
    >>> hand.connect(); hand.get_tactile_forces().normal
    """

    def __init__(
        self,
        *args: Any,
        sensor_port: str = "auto",
        variant: str = "auto",
        sensor_baudrate: int | None = None,
        finger_to_sensor_id: dict[str, int] | None = None,
        tactile_taxels: bool = False,
        closed_loop: bool = True,
        **kwargs: Any,
    ) -> None:
        super().__init__(*args, **kwargs)
        if variant not in VARIANTS:
            raise OrcaError(f"variant={variant!r}: use one of {', '.join(VARIANTS)}")
        self.sensor_port = sensor_port
        self.variant = variant
        self.sensor_baudrate = sensor_baudrate
        self.finger_to_sensor_id = finger_to_sensor_id
        self.tactile_taxels = tactile_taxels
        self.closed_loop = closed_loop
        self.link: SensingLink | None = None
        self.tactile: TactileClient | None = None
        self.encoders: EncoderClient | None = None
        self.detection: Any = None
        self.loop = jl.JointTrim()
        self.loop_active = False
        self.loop_fallback: str | None = None
        self._loop_t = 0.0
        self._loop_stats = {"ticks": 0, "held": 0, "base_only": 0}

    # --- connection --------------------------------------------------------------------------------------------
    @property
    def encoder_calibration_path(self) -> Path:
        return encoder_calibration_path(self.calibration_path)

    def _resolve_sensing(self) -> tuple[str, str, int]:
        """(variant, port, baud) from the arguments, asking the board for whatever is ``auto``."""
        from orca.hardware.sensing.detect import detect_sensing

        if self.sensor_port in ("auto", "", None):
            from orca.hardware.detect import list_ports

            # USB serial ports only (a sensing board is a USB CDC or adapter), never the motor bus
            candidates = [pi.device for pi in list_ports() if pi.device != self.port and pi.vid is not None]
        else:
            candidates = [self.sensor_port]
        if self.variant != "auto" and self.sensor_port not in ("auto", "", None):
            baud = self.sensor_baudrate or (p.TACTILE_BAUDRATE if self.variant == "touch" else p.SENSING_BAUDRATE)
            return self.variant, self.sensor_port, baud
        found = detect_sensing(candidates)
        self.detection = found
        if found.missing or found.undeclared:
            self._event(f"sensing board: {found.describe()}")
        variant = self.variant if self.variant != "auto" else found.variant
        if variant == "none" or found.port is None:
            raise SensingUnavailableError(
                f"no sensing board answers on {', '.join(candidates) or 'any serial port'}: plug in the sensing USB "
                "cable, pass sensor_port= (`orca doctor` lists the ports), or use OrcaHand for a motors-only hand"
            )
        return variant, found.port, self.sensor_baudrate or found.baudrate or p.SENSING_BAUDRATE

    def _connect(self) -> None:
        super()._connect()
        try:
            self._connect_sensing()
        except BaseException:
            self._teardown_sensing()
            super()._disconnect()
            raise

    def connect_sensors_only(self) -> tuple[bool, str]:
        """The sensing board alone (motors unpowered, bring-up): the tactile and encoder reads work."""
        self._connect_sensing()
        return True, f"{self.variant} sensing on {self.link.port if self.link else '?'}"

    def _connect_sensing(self) -> None:
        variant, port, baud = self._resolve_sensing()
        self.variant = variant
        has_tactile, has_encoders = p.VARIANT_CAPS[variant]
        self.link = SensingLink(port, baud).open()
        if has_encoders:
            cal = None
            if self.encoder_calibration_path.exists():
                cal = EncoderCalibration.load(self.encoder_calibration_path)
                if cal.side != self.model.side:
                    raise OrcaError(
                        f"the encoder anchors in {self.encoder_calibration_path} are for a {cal.side} hand, this is "
                        f"a {self.model.side} one: re-anchor with hand.anchor_encoders()"
                    )
            self.encoders = EncoderClient(self.link, cal)
            self.encoders.start()
            self.encoders.wait_first()
        if has_tactile:
            self.tactile = TactileClient(self.link, self.finger_to_sensor_id)
            self.tactile.start(taxels=self.tactile_taxels)
            self.tactile.wait_first()
        self._engage_loop()

    def _teardown_sensing(self) -> None:
        self.loop_active = False
        if self.tactile is not None:
            self.tactile.stop()
        if self.encoders is not None:
            self.encoders.stop()
        if self.link is not None:
            self.link.close()
        self.link = self.tactile = self.encoders = None

    def _disconnect(self) -> None:
        try:
            super()._disconnect()
        finally:
            self._teardown_sensing()

    # --- tactile -------------------------------------------------------------------------------------------------
    def _require_link(self) -> None:
        if self.link is not None and self.link.lost is not None:
            raise PortLostError(
                f"lost the sensing board's port {self.link.port} ({self.link.lost}): plug it back in and reconnect"
            )

    def _require_tactile(self) -> TactileClient:
        self._require_link()
        if self.tactile is None:
            raise SensingUnavailableError(
                f"this hand has no tactile sensors connected (variant {self.variant}): connect() a touch or full hand"
            )
        return self.tactile

    def get_tactile_forces(self) -> Tactile | None:
        """The newest fingertip forces (N), or None before the first frame."""
        return self._require_tactile().latest()

    def get_tactile_taxels(self) -> dict[str, np.ndarray] | None:
        """Per-taxel ``(n, 3)`` forces per finger (N, each in its taxel's axes); needs the taxel stream on
        (``start_tactile_stream(taxels=True)`` or ``tactile_taxels=True``)."""
        client = self._require_tactile()
        if not client.taxels:
            raise SensingUnavailableError("the taxel stream is off: call start_tactile_stream(taxels=True) first")
        r = client.latest()
        return None if r is None else dict(r.taxels)

    def get_tactile_data(self) -> Tactile | None:
        """Resultants and taxels from one frame."""
        return self._require_tactile().latest()

    def start_tactile_stream(self, resultant: bool = True, taxels: bool = False, min_sensors: int = 1) -> None:
        self._require_tactile().start(resultant=resultant, taxels=taxels, min_fingers=min_sensors)

    def stop_tactile_stream(self) -> None:
        self._require_tactile().stop()

    def zero_tactile_sensors(self, num_samples: int = 50, timeout_s: float | None = None) -> dict[str, np.ndarray]:
        """Take the unloaded pads' readings as their zero (do not touch the fingertips meanwhile)."""
        offsets = self._require_tactile().zero(num_samples, timeout_s)
        return {f: offsets[i] for i, f in enumerate(FINGERS) if np.isfinite(offsets[i]).all()}

    def clear_tactile_zero(self) -> None:
        self._require_tactile().clear_zero()

    def get_tactile_configuration(self) -> dict[str, Any] | None:
        if self.tactile is None:
            return None
        return {"fingers": list(self.tactile.fingers), "taxel_counts": dict(self.tactile.taxel_counts),
                "slots": dict(self.tactile.slots)}  # fmt: skip

    def get_tactile_stats(self) -> dict[str, float]:
        c = self._require_tactile()
        return {"frames_ok": c.frames_ok, "frames_bad": c.frames_bad, "rate_hz": c.rate_hz()}

    # --- joint encoders --------------------------------------------------------------------------------------
    def _require_encoders(self) -> EncoderClient:
        self._require_link()
        if self.encoders is None:
            raise SensingUnavailableError(
                f"this hand has no joint encoders connected (variant {self.variant}): connect() a joint or full hand"
            )
        return self.encoders

    def get_encoder_counts(self) -> np.ndarray:
        """Raw 14-bit counts per joint (JOINT_NAMES order), for diagnostics and anchoring."""
        return self._require_encoders().wait_first().counts.copy()

    def get_measured_joints(self) -> dict[str, float]:
        """The encoder angle (rad) of every joint with a valid reading."""
        q, valid = self._require_encoders().joint_positions()
        return {j: float(v) for j, v, ok in zip(JOINT_NAMES, q, valid, strict=True) if ok}

    def anchor_encoders(self, settle_s: float = 1.0, sample_s: float = 0.2) -> EncoderCalibration:
        """Anchor every encoder at its joint's flexion stop (ROM upper): fingers and wrist first with the thumb at
        neutral, then the thumb with the fingers at neutral (so they never meet), torque on, then back to neutral.
        Needs the motor calibration; saved to :attr:`encoder_calibration_path`."""
        enc = self._require_encoders()
        self._require_map()
        was_active, self.loop_active = self.loop_active, False
        neutral = np.asarray(self.model.named_pose("neutral"), dtype=np.float64)
        upper = self.model.upper
        thumb = np.array([j.startswith("thumb") for j in JOINT_NAMES])
        counts = np.zeros(len(JOINT_NAMES), dtype=np.int64)
        try:
            self.enable_torque()
            for group in (~thumb, thumb):
                self.set_joint_positions(np.where(group, upper, neutral), num_steps=50, step_size=0.02)
                time.sleep(settle_s)
                counts[group] = enc.sample_counts(sample_s)[group]
            self.set_joint_positions(neutral, num_steps=50, step_size=0.02)
        finally:
            self.loop_active = was_active
        cal = EncoderCalibration.from_sample(self.model.side, counts, upper)
        cal.save(self.encoder_calibration_path)
        enc.calibration = cal
        self._engage_loop()
        return cal

    def calibrate_joint_encoder_manual(self, joint: str, joint_angle: float) -> int:
        """Re-anchor one joint that sits at a known angle (rad); returns its new anchor count."""
        enc = self._require_encoders()
        if enc.calibration is None:
            raise SensingUnavailableError("anchor all encoders first (hand.anchor_encoders())")
        i = JOINT_NAMES.index(joint)
        cal = enc.calibration
        counts = cal.counts.copy()
        now = enc.sample_counts(0.1)[i]
        delta = int(round(je.polarity(cal.side)[i] * (float(joint_angle) - cal.angles[i]) / je.RAD_PER_COUNT))
        counts[i] = (int(now) - delta) % p.ENCODER_COUNTS_PER_REV
        cal = EncoderCalibration.from_sample(cal.side, counts, cal.angles)
        cal.save(self.encoder_calibration_path)
        enc.calibration = cal
        self.rebase_loop()
        return int(cal.counts[i])

    # --- the closed loop ----------------------------------------------------------------------------------------
    def _engage_loop(self) -> None:
        enc = self.encoders
        self.loop_active = bool(self.closed_loop and enc is not None and enc.calibration is not None)
        self.loop_fallback = None
        self.loop.reset()
        self._loop_t = time.monotonic()

    def rebase_loop(self) -> None:
        """Forget the banked integral (after the hand was moved by hand with torque off, say)."""
        self._engage_loop()

    def set_pid_gains(self, kp: Any = None, ki: Any = None, correction_max: Any = None) -> None:
        """Loop gains: Kp (rad/rad), Ki (1/s), the correction clamp (rad); scalars or per-joint arrays."""
        self.loop.set_gains(kp, ki, correction_max)

    def get_pid_gains(self) -> dict[str, np.ndarray]:
        return {"kp": self.loop.kp.copy(), "ki": self.loop.ki.copy(), "correction_max": self.loop.cmax.copy()}

    def get_loop_correction(self) -> dict[str, float]:
        return {j: float(c) for j, c in zip(JOINT_NAMES, self.loop.correction, strict=True)}

    def get_loop_stats(self) -> dict[str, Any]:
        return {**self._loop_stats, "active": self.loop_active, "fallback": self.loop_fallback}

    def _encoder_angles(self) -> np.ndarray | None:
        """(17,) encoder angles, NaN where invalid; None if there is no usable encoder reading."""
        enc = self.encoders
        if enc is None or enc.calibration is None:
            return None
        r = enc.latest()
        if r is None:
            return None
        if r.age_s > jl.STOP_LOOP_AFTER_S:
            return None
        return enc.joint_positions(r)[0]

    def _trimmed(self, target: np.ndarray) -> np.ndarray:
        """``target`` plus the loop's correction (the loop's freshness tiers decide how much of it)."""
        if not self.loop_active:
            return target
        now = time.monotonic()
        dt, self._loop_t = now - self._loop_t, now
        r = self.encoders.latest() if self.encoders is not None else None
        age = r.age_s if r is not None else float("inf")
        self._loop_stats["ticks"] += 1
        if age > jl.STOP_LOOP_AFTER_S:
            self.loop_active = False
            self.loop_fallback = f"encoder stream silent for {age:.1f} s"
            self.loop.reset()
            self._event(f"joint loop off: {self.loop_fallback}; motors hold on their own encoders (rebase_loop() "
                        "re-engages it)")  # fmt: skip
            return target
        if age > jl.DROP_TRIM_AFTER_S:
            self._loop_stats["base_only"] += 1
            return target
        self.loop.hold_integral = age > jl.HOLD_INTEGRAL_AFTER_S
        self._loop_stats["held"] += int(self.loop.hold_integral)
        assert self.encoders is not None and r is not None
        measured = self.encoders.joint_positions(r)[0]
        return target + self.loop.step(target, measured, dt)

    def _read_positions(self) -> np.ndarray:
        q = super()._read_positions()
        enc = self._encoder_angles()
        return q if enc is None else np.where(np.isfinite(enc), enc, q)

    def _write_positions(self, q: np.ndarray) -> None:
        super()._write_positions(self._trimmed(np.asarray(q, dtype=np.float64)))

    def command(self, pose: Any, *, overlap: bool = False) -> Any:
        """The control tick with the loop: the target is trimmed by the encoder error before it goes out; the
        returned measurement is the encoders' where they read.  ``overlap``: OrcaHand's split-phase bus tick."""
        if pose is not None and self.loop_active:
            pose = self._trimmed(self._target_array(pose))
        measured = super().command(pose, overlap=overlap)
        enc = self._encoder_angles()
        if enc is None:
            return measured
        q = np.where(np.isfinite(enc), enc, measured.as_array())
        return OrcaJointPositions.from_array(q, model=self.model, rom="clamp")
