"""``OrcaHandRightCubeOrientation-v1`` / ``OrcaHandLeftCubeOrientation-v1``: turn a cube lying on the palm-up hand
until its red face points up.

Observation (51): qpos 24 (hand 17 + cube free joint 7: position, quaternion w x y z) + qvel 23 (hand 17 + cube 6)
+ the red face's world normal (3) + alignment (1) = cos(angle between that normal and world up).

Reward per step (weights in ``conf/task/cube.yaml``)::

    alignment_w * (alignment + 1) + height_w * clip(z - drop_height, 0, span) / span - drop_w * dropped

Terminated on success (red face within ``success_angle_deg`` of up) or on a drop (cube centre below
``drop_height_m``); truncated after ``max_episode_steps`` (200).  Control at 100 Hz (2 ms × 5).

Resets are seeded (``reset(seed=...)``) and shaped through ``options``:
``hand_qpos`` (17 rad), ``hand_noise_rad``, ``cube_pos`` (3, m), ``cube_quat`` (4, w x y z), ``cube_velocity`` (6),
``cube_xy_jitter_m``, ``cube_yaw`` (``"random"``, ``"fixed"`` or an angle in rad), ``initial_red_face``
(``"down"``/``"random"``), ``settle_steps``.  Defaults come from the task's ``reset`` block;
:meth:`OrcaHandRightCubeOrientation.nominal_reset_options` turns every random part off.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from orca.errors import OrcaError
from orca.sim.envs._register import register_pipeline_envs
from orca.sim.envs.base import OrcaSimEnv
from orca.sim.envs.cube_terms import CubeTerms, cradle_pose, cube_observation, cube_rest_position


def _quat_mul(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    w1, x1, y1, z1 = a
    w2, x2, y2, z2 = b
    return np.array([
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ])  # fmt: skip


#: red face (+z of the cube) pointing down
RED_DOWN = np.array([0.0, 1.0, 0.0, 0.0])


class OrcaHandRightCubeOrientation(OrcaSimEnv):
    """In-hand reorientation of a 36 mm, 80 g cube on the palm-up right hand (``conf/task/cube.yaml``)."""

    default_task = "cube"
    reset_keys = frozenset({
        "hand_qpos", "hand_noise_rad", "cube_pos", "cube_quat", "cube_velocity", "cube_xy_jitter_m", "cube_yaw",
        "initial_red_face", "settle_steps",
    })  # fmt: skip

    def _setup(self) -> None:
        mj = self._mj
        self._cube_body = mj.mj_name2id(self.model, mj.mjtObj.mjOBJ_BODY, "cube")
        joint = mj.mj_name2id(self.model, mj.mjtObj.mjOBJ_JOINT, "cube")
        if self._cube_body < 0 or joint < 0:
            raise OrcaError(
                f"scene '{self.task.scene}' has no body/free joint named 'cube': use scene cube_{self.task.side}"
            )
        if not self.index.contiguous or self.model.nq != 24 or self.model.nv != 23:
            raise OrcaError(f"scene '{self.scene}' must hold the hand (first, 17 joints) and the cube only (nq 24)")
        self._cube_qpos = int(self.model.jnt_qposadr[joint])
        self._cube_qvel = int(self.model.jnt_dofadr[joint])
        self._cube_rest = cube_rest_position(self.task.side)
        self.terms = CubeTerms.of(self.task)  # shared with the batched env (orca.sim.batched.cube)
        self._cos_success = self.terms.cos_success
        self._drop_z = self.terms.drop_z
        self._xmat = self.data.xmat[self._cube_body]
        self._xpos = self.data.xpos[self._cube_body]

    def _randomized_object(self) -> int | None:
        return self._cube_body

    # --- reset -----------------------------------------------------------------------------------------------
    def nominal_hand_pose(self) -> np.ndarray:
        """A cradle: palm level (the mount reference wrist angle), fingers a little curled, thumb out of the way."""
        return cradle_pose(self.hand_model.neutral, self._lo64, self._hi64)

    def nominal_reset_options(self) -> dict[str, Any]:
        """Options for a reset with nothing random: cradle pose, cube centred on the palm, red face straight down."""
        return {"hand_noise_rad": 0.0, "cube_xy_jitter_m": 0.0, "cube_yaw": "fixed", "initial_red_face": "down"}

    def sample_randomized_reset_options(self, rng: np.random.Generator | None = None) -> dict[str, Any]:
        """Explicit options drawn from ``rng`` (default the env's seeded RNG): a hand pose, a cube pose."""
        g = rng if rng is not None else self.np_random
        spec = self.task.reset
        q = self.nominal_hand_pose() + g.normal(0.0, spec.hand_noise_rad, size=self._lo.shape)
        pos = self._cube_rest + np.array([*g.uniform(-spec.cube_xy_jitter_m, spec.cube_xy_jitter_m, 2), 0.0])
        return {"hand_qpos": np.clip(q, self._lo64, self._hi64), "hand_noise_rad": 0.0, "cube_pos": pos,
                "cube_quat": self._cube_orientation(g, "random", spec.initial_red_face)}  # fmt: skip

    def _default_hand_noise(self) -> float:
        return self.task.reset.hand_noise_rad

    def _cube_orientation(self, g: np.random.Generator, yaw_mode: Any, face: str) -> np.ndarray:
        if face == "random":
            q = g.normal(size=4)
            return q / np.linalg.norm(q)
        if face != "down":
            raise OrcaError(f"reset option initial_red_face must be 'down' or 'random', not {face!r}")
        if yaw_mode == "random":
            yaw = float(g.uniform(-math.pi, math.pi))
        elif yaw_mode == "fixed":
            yaw = 0.0
        else:
            try:
                yaw = float(yaw_mode)
            except (TypeError, ValueError):
                raise OrcaError(
                    f"reset option cube_yaw must be 'random', 'fixed' or radians, not {yaw_mode!r}"
                ) from None
        return _quat_mul(np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)]), RED_DOWN)

    def _reset_state(self, options: dict[str, Any]) -> None:
        spec = self.task.reset
        g = self.np_random
        q = self._hand_start(options)
        d = self.data
        d.qpos[self._hand_q] = q
        d.ctrl[self._hand_c] = q
        if options.get("cube_pos") is not None:
            pos = np.asarray(options["cube_pos"], dtype=np.float64).reshape(3)
        else:
            jitter = float(options.get("cube_xy_jitter_m", spec.cube_xy_jitter_m))
            pos = self._cube_rest + np.array([*g.uniform(-jitter, jitter, 2), 0.0])
        if options.get("cube_quat") is not None:
            quat: np.ndarray = np.asarray(options["cube_quat"], dtype=np.float64).reshape(4)
            n = float(np.linalg.norm(quat))
            if not 0.5 < n < 1.5:
                raise OrcaError("reset option cube_quat must be a unit quaternion (w, x, y, z)")
            quat = quat / n
        else:
            quat = self._cube_orientation(
                g, options.get("cube_yaw", spec.cube_yaw), str(options.get("initial_red_face", spec.initial_red_face))
            )
        a = self._cube_qpos
        d.qpos[a : a + 3] = pos
        d.qpos[a + 3 : a + 7] = quat
        if options.get("cube_velocity") is not None:
            d.qvel[self._cube_qvel : self._cube_qvel + 6] = np.asarray(
                options["cube_velocity"], dtype=np.float64
            ).reshape(6)
        self._mj.mj_forward(self.model, d)
        settle = int(options.get("settle_steps", spec.settle_steps))
        if settle > 0:
            self._mj_step(self.model, d, settle)
            d.time = 0.0

    # --- observation, reward ------------------------------------------------------------------------------------
    def red_normal(self) -> np.ndarray:
        """World direction (3,) the red face points to."""
        x = self._xmat
        return np.array((x[2], x[5], x[8]))

    def _obs(self) -> np.ndarray:
        return cube_observation(self.data.qpos, self.data.qvel, self._xmat)

    def evaluate(self) -> dict[str, float | bool]:
        """Alignment, angle (rad), height, success and drop of the current state (used by step and tests)."""
        alignment = float(self._xmat[8])
        z = float(self._xpos[2])
        return {
            "alignment": alignment,
            "angle": math.acos(max(-1.0, min(1.0, alignment))),
            "height": z,
            "success": alignment >= self._cos_success,
            "dropped": z < self._drop_z,
        }

    def reward_of(self, alignment: float, z: float, dropped: bool) -> float:
        return float(self.terms.reward(alignment, z, dropped))

    def _reward_done(self) -> tuple[float, bool, dict[str, Any]]:
        e = self.evaluate()
        reward = self.reward_of(e["alignment"], e["height"], bool(e["dropped"]))
        e["is_success"] = e["success"]
        return reward, bool(e["success"] or e["dropped"]), e


class OrcaHandLeftCubeOrientation(OrcaHandRightCubeOrientation):
    """The same task on the palm-up left hand (``conf/task/cube_left.yaml``): its scene is the y = 0 mirror of the
    right's (the left hand is the x = 0 mirror of the right in its own frame, mounted so the thumbs face), with
    the same cube, friction, dynamics and reward.  No plan or demonstrations ship for it (models/plans is
    right-handed)."""

    default_task = "cube_left"


register_pipeline_envs(__name__, globals())
