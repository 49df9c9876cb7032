"""``SimOrcaHand``: the hand interface of :class:`~orca.core.hand.BaseHand`, on a MuJoCo-simulated Orcahand.

Code written for ``MockOrcaHand`` or the real ``OrcaHand`` runs unchanged: ``connect()``, ``init_joints()``,
``set_joint_positions()`` (ROM-clamped, interpolated), named poses, torque on/off.  Commands are position targets
of the 17 simulated servos; the joints get there through physics, so time has to pass:

* interpolated moves (``num_steps > 1``, named poses, ``set_neutral_position``) advance the simulation by
  ``step_size`` between steps, as the real hand's loop waits;
* :meth:`SimOrcaHand.step` advances one control period (``frame_skip`` × 2 ms), :meth:`SimOrcaHand.advance` any
  duration, and the ``sim`` sink advances with the pipeline's clock;
* ``teleport=True`` makes a command set the joints directly (no dynamics), as a kinematic preview.

The simulated servos start on, holding neutral (the state ``init_joints()`` leaves a real hand in); torque off
turns the actuators off (the fingers go limp under gravity and damping), as on the real hand.
"""

from __future__ import annotations

import logging
import math
import time as _time
from collections.abc import Sequence
from typing import Any

import numpy as np

from orca.core.hand import BaseHand
from orca.core.hand_model import HandModel
from orca.core.joints import JOINT_NAMES, Side
from orca.core.types import Observation, Tactile

log = logging.getLogger(__name__)
#: control modes the real hand accepts (OrcaHand.set_control_mode)
CONTROL_MODES = ("current_based_position", "position")


class SimOrcaHand(BaseHand):
    """A simulated Orcahand: same calls as ``OrcaHand``/``MockOrcaHand``, joints moved by MuJoCo physics."""

    def __init__(
        self,
        model: HandModel | None = None,
        *,
        hand: str = "dynamixel",
        side: Side = "right",
        scene: str | None = None,
        frame_skip: int = 5,
        teleport: bool = False,
        realtime: bool = False,
        viewer: bool = False,
        tactile: bool = False,
        collision: str | None = None,
    ) -> None:
        super().__init__(model, hand=hand, side=side)
        #: fingertip touch sensors (:mod:`orca.sim.sensors`): off by default, so the model is the plain scene
        self.tactile = tactile
        self._touch: Any = None
        self.scene = scene or f"hand_{self.model.side}"
        #: the hand's collision set (legacy | primitive | convex | mesh); None: the scene's default
        self.collision = collision
        self.frame_skip = int(frame_skip)
        self.teleport = teleport
        self.realtime = realtime
        self.viewer_enabled = viewer
        self.mj_model: Any = None  # physics (visual-only geoms dropped, see orca.sim.physics)
        self.mj_data: Any = None
        self._mirror: Any = None
        self._viewer: Any = None
        self._renderers: dict[tuple[int, int], Any] = {}
        self._carry = 0.0
        self._mode = "current_based_position"
        self._effort: np.ndarray = np.ones(len(JOINT_NAMES))  # fraction of the force range each servo may use
        self._motor_torque = np.ones(len(JOINT_NAMES), dtype=bool)
        self._force_range: np.ndarray | None = None
        self._temp_c: np.ndarray | None = None
        self._temp_t = 0.0
        self._calibration: Any = None
        from orca.hardware.control_table import motor_model

        self._is_load = np.array(
            [motor_model(self.model.motor_models.for_joint(j)).current_unit_ma is None for j in JOINT_NAMES]
        )

    # --- BaseHand primitives ---------------------------------------------------------------------------------
    def _connect(self) -> None:
        import mujoco

        from orca.sim.physics import HandIndex, load_model

        if self.mj_model is None:
            self._mj = mujoco
            self.mj_model = load_model(self.scene, visuals=False, collision=self.collision, tactile=self.tactile)
            self.mj_data = mujoco.MjData(self.mj_model)
            self.index = HandIndex.of(self.mj_model)
            self._force_range = self.mj_model.actuator_forcerange[self.index.ctrl].copy()
            if self.tactile:
                from orca.sim.sensors import TouchIndex

                self._touch = TouchIndex(self.mj_model)
            self.reset()
            # the simulated servos start on, holding neutral (the state init_joints() leaves a real hand in)
            self._torque = True
        if self.viewer_enabled and self._viewer is None:
            from orca.sim.viewer import open_passive_viewer

            mirror = self.render_mirror()
            self._viewer = open_passive_viewer(mirror.model, mirror.sync(self.mj_data))

    def _disconnect(self) -> None:
        for r in self._renderers.values():
            r.close()
        self._renderers.clear()
        if self._viewer is not None:
            self._viewer.close()
            self._viewer = None

    def _read_positions(self) -> np.ndarray:
        self._require_sim()
        return self.mj_data.qpos[self.index.qpos].copy()

    def _write_positions(self, q: np.ndarray) -> None:
        self._require_sim()
        target = np.clip(np.asarray(q, dtype=np.float64), self.model.lower, self.model.upper)
        self.mj_data.ctrl[self.index.ctrl] = target
        if self.teleport:
            self.mj_data.qpos[self.index.qpos] = target
            self.mj_data.qvel[self.index.qvel] = 0.0
            self._mj.mj_forward(self.mj_model, self.mj_data)

    def _set_torque(self, enabled: bool) -> None:
        self._require_sim()
        flag = int(self._mj.mjtDisableBit.mjDSBL_ACTUATION)
        if enabled:
            # hold where the joints are, like the real hand does when torque comes on
            self.mj_data.ctrl[self.index.ctrl] = np.clip(self._read_positions(), self.index.lower, self.index.upper)
            self.mj_model.opt.disableflags &= ~flag
        else:
            self.mj_model.opt.disableflags |= flag

    def _sleep(self, seconds: float) -> None:
        self.advance(seconds)

    def _require_sim(self) -> None:
        if self.mj_data is None:
            self._require_connected()
            raise RuntimeError("SimOrcaHand: the simulation is not loaded; call connect() first")

    # --- simulation ---------------------------------------------------------------------------------------------
    @property
    def timestep(self) -> float:
        return float(self.mj_model.opt.timestep) if self.mj_model is not None else 0.002

    @property
    def sim_time(self) -> float:
        """Simulated seconds since the last reset."""
        return float(self.mj_data.time) if self.mj_data is not None else 0.0

    def reset(self, pose: np.ndarray | None = None) -> None:
        """Back to ``pose`` (default neutral) at rest: positions set directly, velocities zero, targets = pose."""
        if self.mj_model is None:
            self.connect()
            return
        q = self.model.neutral if pose is None else self._target_array(pose) if self._connected else np.asarray(pose)
        self._mj.mj_resetData(self.mj_model, self.mj_data)
        q = np.clip(np.asarray(q, dtype=np.float64), self.model.lower, self.model.upper)
        self.mj_data.qpos[self.index.qpos] = q
        self.mj_data.ctrl[self.index.ctrl] = q
        self._mj.mj_forward(self.mj_model, self.mj_data)
        self._carry = 0.0

    def reset_timing(self) -> None:
        """Drop the fraction of a physics step that :meth:`advance` carries over (a restarted clock)."""
        self._carry = 0.0

    def step(self, n: int = 1) -> None:
        """Advance ``n`` control periods (``frame_skip`` physics steps each)."""
        self._require_sim()
        self._physics(n * self.frame_skip)

    def advance(self, seconds: float) -> int:
        """Advance the simulation by ``seconds`` (whole physics steps; the remainder carries over).  Returns the
        number of physics steps taken."""
        self._require_sim()
        if seconds <= 0:
            return 0
        total = seconds + self._carry
        n = int(total / self.timestep + 1e-9)
        self._carry = total - n * self.timestep
        if n:
            self._physics(n)
        return n

    def _physics(self, n: int) -> None:
        import time

        start = time.perf_counter()
        self._mj.mj_step(self.mj_model, self.mj_data, n)
        if self._viewer is not None:
            self._mirror.sync(self.mj_data)
            self._viewer.sync()
        if self.realtime:
            left = n * self.timestep - (time.perf_counter() - start)
            if left > 0:
                time.sleep(left)

    # --- readings the real hand does not have ------------------------------------------------------------------------
    def get_joint_velocities(self) -> np.ndarray:
        """(17,) joint velocities (rad/s), canonical order."""
        self._require_sim()
        return self.mj_data.qvel[self.index.qvel].copy()

    def get_joint_torques(self) -> np.ndarray:
        """(17,) actuator torques (N m) the simulated servos apply, canonical order."""
        self._require_sim()
        return self.mj_data.actuator_force[self.index.ctrl].copy()

    def get_joint_targets(self) -> np.ndarray:
        """(17,) the position targets the servos are tracking (rad)."""
        self._require_sim()
        return self.mj_data.ctrl[self.index.ctrl].copy()

    def get_tactile_forces(self) -> Tactile:
        """Fingertip forces (N) from the simulated touch sensors, the layout of the real pads (fz only: the
        simulated pads report no shear).  Needs ``tactile=True``."""
        from orca.errors import OrcaError

        self._require_sim()
        if self._touch is None:
            raise OrcaError("this SimOrcaHand has no touch sensors: create it with tactile=True (sink.tactile=true)")
        return Tactile(self._touch.forces(self.mj_data), time=self.sim_time, source="sim")

    def observe(self, time: float | None = None, task: str = "") -> Observation:
        """The hand's state as an :class:`~orca.core.types.Observation` (extras: ``qvel``, ``torque``; ``tactile``
        with the touch sensors on)."""
        return Observation(
            state=self.get_joint_position(),
            time=self.sim_time if time is None else time,
            task=task,
            extras={"qvel": self.get_joint_velocities(), "torque": self.get_joint_torques()},
            tactile=self.get_tactile_forces() if self._touch is not None else None,
        )

    def render_mirror(self):
        """The full scene posed like the physics (:class:`orca.sim.physics.RenderMirror`), made on first use."""
        self._require_sim()
        if self._mirror is None:
            from orca.sim.physics import RenderMirror

            self._mirror = RenderMirror(self.scene, self.collision)
        return self._mirror

    def renderer(self, width: int = 224, height: int = 224):
        """The cached :class:`orca.sim.render.CameraRenderer` for this image size."""
        from orca.sim.render import CameraRenderer

        key = (int(width), int(height))
        if key not in self._renderers:
            self._renderers[key] = CameraRenderer(self.render_mirror().model, *key)
        return self._renderers[key]

    def render(self, camera: str = "top", width: int = 224, height: int = 224) -> np.ndarray:
        """An RGB image (H, W, 3 uint8) from one of the scene's cameras (``top``, ``wrist``), headless."""
        r = self.renderer(width, height)
        return r.render(self._mirror.sync(self.mj_data), camera)

    def render_cameras(self, cameras: tuple[str, ...], width: int = 224, height: int = 224) -> dict[str, np.ndarray]:
        """Images of several cameras at one size (the scene is posed once)."""
        r = self.renderer(width, height)
        return r.render_many(self._mirror.sync(self.mj_data), cameras)

    def site_positions(self, names: tuple[str, ...] | None = None) -> dict[str, np.ndarray]:
        """World positions (m) of named sites (default: palm and fingertips)."""
        from orca.core.joints import PALM_SITE, TIP_SITES

        self._require_sim()
        out = {}
        for name in names or (PALM_SITE, *TIP_SITES.values()):
            out[name] = self.mj_data.site(name).xpos.copy()
        return out

    # --- the real hand's motor calls (OrcaHand's names, signatures and units) ---------------------------------
    # The simulation has no tendons: a "motor" is the joint's servo, its position the joint angle (rad), motor ids
    # the hand model's.  Currents come from the actuator forces (the force limit stands for the motor's current
    # at 100 % PWM, the emulator's ceiling), temperatures from the motor emulator's thermal model driven by them.
    def is_calibrated(self) -> bool:
        """Always True: the simulated joints are their own encoders."""
        return True

    def calibrate(self, **kwargs: Any) -> Any:
        """No-op (the simulated hand needs no calibration); says so and returns the adopted calibration (None)."""
        log.info(
            "SimOrcaHand.calibrate(): a simulated hand needs no calibration (joint angles are exact); nothing done"
        )
        return self._calibration

    def set_calibration(self, data: Any) -> None:
        """Kept for ``OrcaHand`` compatibility; the simulation reads joint angles directly."""
        self._calibration = data

    def tension(self, **kwargs: Any) -> Any:
        """No-op: simulated tendons need no tensioning (says so)."""
        log.info("SimOrcaHand.tension(): simulated joints have no tendons to tension; nothing done")
        return None

    def init_joints(self, move_to_neutral: bool = True, force_calibrate: bool = False) -> None:
        """Connect, (no calibration needed, even when forced), torque on, then neutral."""
        if force_calibrate:
            self.calibrate()
        super().init_joints(move_to_neutral)

    def _ids_to_index(self, motor_ids: Sequence[int]) -> list[int]:
        ids = list(self.model.motor_ids)
        try:
            return [ids.index(int(i)) for i in motor_ids]
        except ValueError:
            from orca.errors import OrcaError

            raise OrcaError(f"motor ids {list(motor_ids)} are not all this hand's ({ids})") from None

    def enable_torque(self, motor_ids: Sequence[int] | None = None) -> list[int]:  # type: ignore[override]
        """Torque on (all servos, or ``motor_ids``), holding where the joints are; returns the ids that did not
        confirm (none in simulation)."""
        if motor_ids is None:
            self._motor_torque[:] = True
            super().enable_torque()
            return []
        self._require_sim()
        k = self._ids_to_index(motor_ids)
        ctrl = self.index.ctrl[k]
        self.mj_data.ctrl[ctrl] = np.clip(
            self.mj_data.qpos[self.index.qpos[k]], self.index.lower[k], self.index.upper[k]
        )
        self._motor_torque[k] = True
        if not self._torque:
            super().enable_torque()
        self._apply_effort()
        return []

    def disable_torque(self, motor_ids: Sequence[int] | None = None) -> list[int]:  # type: ignore[override]
        """Torque off (all servos, or ``motor_ids``: those joints go limp); returns the ids that did not confirm."""
        if motor_ids is None:
            self._motor_torque[:] = False
            super().disable_torque()
            return []
        self._require_sim()
        self._motor_torque[self._ids_to_index(motor_ids)] = False
        self._apply_effort()
        return []

    def _apply_effort(self) -> None:
        if self._force_range is None:
            return
        scale = self._effort * self._motor_torque
        self.mj_model.actuator_forcerange[self.index.ctrl] = self._force_range * scale[:, None]

    def set_max_current(self, current_ma: float | Sequence[float]) -> None:
        """Effort cap per servo (mA, as on the real hand): the force limit scales with it (the emulator's 910 mA
        ceiling = the full force range)."""
        vals = np.broadcast_to(np.asarray(current_ma, dtype=np.float64), (len(JOINT_NAMES),))
        self._require_sim()
        self._effort = np.clip(vals / self._hw_max_ma(), 0.0, 1.0)
        self._apply_effort()

    def set_control_mode(self, mode: str) -> None:
        """``current_based_position`` (default) or ``position``: the same position servo in simulation."""
        if mode not in CONTROL_MODES:
            from orca.errors import OrcaError

            raise OrcaError(f"control mode must be one of {', '.join(CONTROL_MODES)}, not {mode!r}")
        self._mode = mode

    @staticmethod
    def _hw_max_ma() -> float:
        from orca.hardware.emulator.motor import PhysicsParams

        return float(PhysicsParams(0.0, 0.0).hw_max_ma)

    def _load(self) -> np.ndarray:
        self._require_sim()
        limit = np.abs(self._force_range[:, 1]) if self._force_range is not None else np.ones(len(JOINT_NAMES))
        return self.mj_data.actuator_force[self.index.ctrl] / np.maximum(limit, 1e-9)

    def _temperatures(self) -> np.ndarray:
        """The emulator's thermal model (heating with current², exponential cooling to ambient), advanced to now
        with the present currents."""
        from orca.hardware.emulator.motor import PhysicsParams

        p = PhysicsParams(0.0, 0.0)
        now = self.sim_time
        if self._temp_c is None or now < self._temp_t:
            self._temp_c, self._temp_t = np.full(len(JOINT_NAMES), p.ambient_c), now
        dt = now - self._temp_t
        i = np.nan_to_num(np.abs(self._load()) * p.hw_max_ma)
        self._temp_c = (
            p.ambient_c + (self._temp_c - p.ambient_c) * math.exp(-dt / p.cool_tau_s) + p.heat_per_ma2_s * i * i * dt
        )
        self._temp_t = now
        return self._temp_c.copy()

    def read_state(self, goals_rad: np.ndarray | None = None) -> Any:
        """One read of every servo (with ``goals_rad``, motor frame = joint angles, written first), as
        :class:`orca.hardware.motors.MotorState`."""
        from orca.core.motor_state import MotorState

        if goals_rad is not None:
            self.write_motor_pos(list(self.model.motor_ids), list(np.asarray(goals_rad, dtype=np.float64)))
        load = self._load()
        n = len(JOINT_NAMES)
        return MotorState(
            t=_time.monotonic(), position=self.mj_data.qpos[self.index.qpos].copy(),
            velocity=self.mj_data.qvel[self.index.qvel].copy(),
            current_ma=np.where(self._is_load, np.nan, load * self._hw_max_ma()), load=load,
            temperature_c=self._temperatures(), voltage_v=np.full(n, 12.0), error=np.zeros(n, dtype=np.int64),
            fresh=np.ones(n, dtype=bool), age_s=np.zeros(n),
        )  # fmt: skip

    def _by_id(self, arr: np.ndarray, as_dict: bool) -> np.ndarray | dict[int, float]:
        return dict(zip(self.model.motor_ids, (float(v) for v in arr), strict=True)) if as_dict else arr.copy()

    def get_motor_pos(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor positions (rad; in simulation the joint angles), canonical order or by motor id."""
        return self._by_id(self.read_state().position, as_dict)

    def get_motor_current(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor currents (mA) from the actuator forces; NaN for a load-reporting motor (XC430 wrist)."""
        return self._by_id(self.read_state().current_ma, as_dict)

    def get_motor_load(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Load (signed fraction of the servo's force limit)."""
        return self._by_id(self.read_state().load, as_dict)

    def get_motor_temp(self, as_dict: bool = False) -> np.ndarray | dict[int, float]:
        """Motor temperatures (°C) from the thermal model."""
        return self._by_id(self.read_state().temperature_c, as_dict)

    def write_motor_pos(self, motor_ids: Sequence[int], positions_rad: Sequence[float]) -> None:
        """Motor-space goals (rad = joint angles here), clamped into the range of motion."""
        self._require_sim()
        k = self._ids_to_index(motor_ids)
        q = np.asarray(positions_rad, dtype=np.float64)
        if q.shape != (len(k),) or not np.all(np.isfinite(q)):
            from orca.errors import OrcaError

            raise OrcaError(f"write_motor_pos needs one finite position (rad) per motor id, got {positions_rad!r}")
        self.mj_data.ctrl[self.index.ctrl[k]] = np.clip(q, self.index.lower[k], self.index.upper[k])

    def command(self, pose: Any, *, overlap: bool = False) -> Any:
        """The real-time tick: command ``pose`` (ROM-clamped), advance one control period, read the joints back.

        ``overlap`` is the real hand's split-phase bus tick; with no bus here it changes nothing."""
        from orca.core.types import OrcaJointPositions

        if pose is not None:
            self._write_positions(self._target_array(pose))
        self.step()
        return OrcaJointPositions.from_array(self._read_positions(), model=self.model, rom="clamp")

    def wait_until_cool(self, timeout_s: float = 600.0, poll_s: float = 0.5) -> None:
        """Returns at once: the simulated hand has no thermal hold (temperatures are reported, never enforced)."""

    def stats(self) -> dict[str, float]:
        """Counters like ``OrcaHand.stats()`` (simulated: no bus; the physics steps and simulated seconds)."""
        return {"sim_time_s": self.sim_time, "thermal_trips": 0.0, "fault_recoveries": 0.0, "commands_held": 0.0}

    def __repr__(self) -> str:
        state = "connected" if self._connected else "not connected"
        return f"SimOrcaHand(side={self.model.side}, scene={self.scene}, {state})"


__all__ = ["JOINT_NAMES", "SimOrcaHand"]
