"""Domain randomisation of a sim env (:class:`orca.sim.tasks.RandomizeSpec`): physics and rendering parameters
drawn at every reset from the env's seeded RNG, applied on top of the nominal values kept at construction.

Off by default (``randomize.enabled: false`` in every ``conf/task``): then nothing is drawn, so resets and the
RNG stream are exactly those of an env without it.  Physics: sliding friction of every geom, the task object's
mass and size, the servos' gain and force limit, joint damping, an action latency of whole control periods.
Rendering: every camera's pose jittered, the lights' brightness.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from orca.sim.tasks import RandomizeSpec


@dataclass
class Draw:
    """One reset's randomisation (what :meth:`Randomizer.sample` drew), for logs and tests."""

    friction: float = 1.0
    object_mass: float = 1.0
    object_size: float = 1.0
    actuator_gain: float = 1.0
    actuator_force: float = 1.0
    joint_damping: float = 1.0
    action_latency_steps: int = 0
    camera: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict)  # name -> (dpos, quat)
    light: float = 1.0


def _u(rng: np.random.Generator, r: tuple[float, float]) -> float:
    return float(rng.uniform(r[0], r[1])) if r[1] > r[0] else float(r[0])


def _small_rotation(rng: np.random.Generator, max_angle: float) -> np.ndarray:
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    a = float(rng.uniform(-max_angle, max_angle))
    return np.concatenate([[np.cos(a / 2)], np.sin(a / 2) * axis])


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
                     w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2])  # fmt: skip


class Randomizer:
    """Keeps a physics model's nominal parameters and applies a :class:`Draw` to it (and to a render model)."""

    def __init__(
        self,
        spec: RandomizeSpec,
        model: Any,
        hand_ctrl: np.ndarray,
        hand_dof: np.ndarray,
        object_body: int | None = None,
    ) -> None:
        self.spec = spec
        self.model = model
        self.ctrl, self.dof = hand_ctrl, hand_dof
        self.object_body = object_body
        m = model
        self._friction = m.geom_friction.copy()
        self._gain = m.actuator_gainprm[hand_ctrl, 0].copy()
        self._bias = m.actuator_biasprm[hand_ctrl, 1].copy()
        self._force = m.actuator_forcerange[hand_ctrl].copy()
        self._damping = m.dof_damping[hand_dof].copy()
        if object_body is not None:
            self._mass = float(m.body_mass[object_body])
            self._inertia = m.body_inertia[object_body].copy()
            self._object_geoms = np.flatnonzero(m.geom_bodyid == object_body)
            self._geom = {
                g: (m.geom_size[g].copy(), m.geom_pos[g].copy(), float(m.geom_rbound[g]), m.geom_aabb[g].copy())
                for g in self._object_geoms
            }
        self.draw = Draw()
        self._queue: deque[np.ndarray] = deque()
        self._render_nominal: dict[int, Any] = {}

    def sample(self, rng: np.random.Generator, cameras: list[str]) -> Draw:
        s = self.spec
        lat = int(rng.integers(s.action_latency_steps[0], s.action_latency_steps[1] + 1))
        d = Draw(
            _u(rng, s.friction),
            _u(rng, s.object_mass),
            _u(rng, s.object_size),
            _u(rng, s.actuator_gain),
            _u(rng, s.actuator_force),
            _u(rng, s.joint_damping),
            lat,
        )
        for cam in cameras:
            d.camera[cam] = (rng.uniform(-s.camera_pos_m, s.camera_pos_m, 3), _small_rotation(rng, s.camera_rot_rad))
        d.light = _u(rng, s.light)
        return d

    def apply(self, draw: Draw) -> None:
        """Set the physics model's parameters to nominal × ``draw`` (every call starts from nominal)."""
        m = self.model
        self.draw = draw
        m.geom_friction[:, 0] = self._friction[:, 0] * draw.friction
        m.actuator_gainprm[self.ctrl, 0] = self._gain * draw.actuator_gain
        m.actuator_biasprm[self.ctrl, 1] = self._bias * draw.actuator_gain
        m.actuator_forcerange[self.ctrl] = self._force * draw.actuator_force
        m.dof_damping[self.dof] = self._damping * draw.joint_damping
        if self.object_body is not None:
            b, k = self.object_body, draw.object_size
            m.body_mass[b] = self._mass * draw.object_mass
            m.body_inertia[b] = self._inertia * draw.object_mass * k * k
            for g, (size, pos, rbound, aabb) in self._geom.items():
                m.geom_size[g] = size * k
                m.geom_pos[g] = pos * k
                m.geom_rbound[g] = rbound * k
                m.geom_aabb[g] = aabb * k

    def reset_latency(self, ctrl: np.ndarray) -> None:
        """Fill the action queue with the reset's targets (the first actions wait behind them)."""
        self._queue = deque([ctrl.copy() for _ in range(self.draw.action_latency_steps)])

    def delay(self, action: np.ndarray) -> np.ndarray:
        """The action to apply now: ``action`` itself without latency, else the one ``latency`` steps old."""
        if not self._queue:
            return action
        self._queue.append(np.array(action, dtype=np.float64))
        return self._queue.popleft()

    def apply_render(self, model: Any, object_name: str | None = None) -> None:
        """Camera jitter, light brightness and the object's size on a render model (nominal kept per model)."""
        import mujoco

        key = id(model)
        if key not in self._render_nominal:
            geoms = []
            if object_name is not None:
                b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, object_name)
                geoms = list(np.flatnonzero(model.geom_bodyid == b)) if b >= 0 else []
            self._render_nominal[key] = (
                model.cam_pos.copy(),
                model.cam_quat.copy(),
                model.light_diffuse.copy(),
                model.light_ambient.copy(),
                model.vis.headlight.diffuse.copy(),
                model.vis.headlight.ambient.copy(),
                {g: (model.geom_size[g].copy(), model.geom_pos[g].copy()) for g in geoms},
            )
        pos, quat, diffuse, ambient, hd, ha, geoms = self._render_nominal[key]
        d = self.draw
        model.cam_pos[:] = pos
        model.cam_quat[:] = quat
        for name, (dp, dq) in d.camera.items():
            c = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, name)
            if c >= 0:
                model.cam_pos[c] = pos[c] + dp
                model.cam_quat[c] = _quat_mul(quat[c], dq)
        model.light_diffuse[:] = np.clip(diffuse * d.light, 0, 1)
        model.light_ambient[:] = np.clip(ambient * d.light, 0, 1)
        model.vis.headlight.diffuse[:] = np.clip(hd * d.light, 0, 1)
        model.vis.headlight.ambient[:] = np.clip(ha * d.light, 0, 1)
        for g, (size, gpos) in geoms.items():
            model.geom_size[g] = size * d.object_size
            model.geom_pos[g] = gpos * d.object_size
