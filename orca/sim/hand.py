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

from typing import Any

import numpy as np

from orca.core.hand import BaseHand
from orca.core.hand_model import HandModel
from orca.core.joints import JOINT_NAMES, Side
from orca.core.types import Observation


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
    ) -> None:
        super().__init__(model, hand=hand, side=side)
        self.scene = scene or f"hand_{self.model.side}"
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

    # --- BaseHand primitives ---------------------------------------------------------------------------------
    def _connect(self) -> None:
        import mujoco

        from orca.sim.physics import HandIndex, load_model

        if self.mj_model is None:
            self._mj = mujoco
            self.mj_model = load_model(self.scene, visuals=False)
            self.mj_data = mujoco.MjData(self.mj_model)
            self.index = HandIndex.of(self.mj_model)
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

    def observe(self, time: float | None = None, task: str = "") -> Observation:
        """The hand's state as an :class:`~orca.core.types.Observation` (extras: ``qvel``, ``torque``)."""
        return Observation(
            state=self.get_joint_position(),
            time=self.sim_time if time is None else time,
            task=task,
            extras={"qvel": self.get_joint_velocities(), "torque": self.get_joint_torques()},
        )

    def render_mirror(self):
        """The full scene posed like the physics (:class:`orca.sim.physics.RenderMirror`), made on first use."""
        self._require_sim()
        if self._mirror is None:
            from orca.sim.physics import RenderMirror

            self._mirror = RenderMirror(self.scene)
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

    def __repr__(self) -> str:
        state = "connected" if self._connected else "not connected"
        return f"SimOrcaHand(side={self.model.side}, scene={self.scene}, {state})"


__all__ = ["SimOrcaHand", "JOINT_NAMES"]
