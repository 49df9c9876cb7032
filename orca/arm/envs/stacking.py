"""``OrcaPandaCubeStacking-v1``: the Panda with the right Orcahand puts the red cube on the blue one.

Two 5 cm cubes lie on the table in front of the robot, 24 cm apart across it, each jittered by up to 3 cm and
turned at random about the vertical.  Success: the red cube rests on the blue one — centres within 2 cm in the
plane, the red cube's bottom on the blue cube's top (±1 cm), the red cube nearly still (< 5 cm/s) and the blue cube
upright (< 10°).  The episode ends on success, fails if either cube leaves the table area, and is truncated after
``max_episode_steps`` (400 × 20 ms = 8 s).

Reward (dense, each term in [0, 1]): ``0.25·reach + 0.25·lift + 0.5·place + 1·success`` with
``reach = 1 − tanh(10·‖palm − red‖)``, ``lift`` = the red cube is more than 2 cm off the table, and
``place = 1 − tanh(10·‖red − (blue + 5 cm up)‖)``.

Observation: the base robot state (see :mod:`orca.arm.envs.base`, 51 values) then red cube position, orientation
and linear velocity (10), blue cube position and orientation (7), red − palm (3) and red − goal (3): 74 values.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from orca.arm.envs.base import ArmTaskEnv, tilt, yaw_quat
from orca.arm.generate import look_at
from orca.pipeline.registry import register

EDGE = 0.05
MASS = 0.1
CENTRE = np.array([0.45, 0.0])
SPACING = 0.24
JITTER = 0.03


@register("env", "OrcaPandaCubeStacking-v1")
class PandaCubeStackingEnv(ArmTaskEnv):
    """Stack the red cube on the blue cube with a Panda and a right Orcahand."""

    platform_name: ClassVar[str] = "panda_right"
    task_text = "put the red cube on the blue cube"
    default_camera: ClassVar[str] = "task"
    default_episode_steps: ClassVar[int] = 400

    def bind_task(self) -> None:
        self._red, self._blue = self.id("body", "red_cube"), self.id("body", "blue_cube")
        self._red_joint, self._blue_joint = self.id("joint", "red_cube"), self.id("joint", "blue_cube")

    def build_task(self, spec: Any) -> None:
        import mujoco

        for name, rgba, y in (
            ("red_cube", (0.85, 0.15, 0.12, 1), -SPACING / 2),
            ("blue_cube", (0.15, 0.3, 0.85, 1), SPACING / 2),
        ):
            body = spec.worldbody.add_body(name=name, pos=[CENTRE[0], y, EDGE / 2])
            body.add_freejoint(name=name)
            body.add_geom(
                name=name,
                type=mujoco.mjtGeom.mjGEOM_BOX,
                size=[EDGE / 2] * 3,
                rgba=list(rgba),
                mass=MASS,
                friction=[1.0, 0.005, 0.0001],
                condim=4,
                contype=1,
                conaffinity=3,
            )
        pos = np.array([1.35, -0.95, 0.95])
        spec.worldbody.add_camera(name="task", pos=pos, xyaxes=look_at(pos, np.array([0.32, 0.0, 0.3])), fovy=45)

    def reset_task(self, rng: np.random.Generator) -> None:
        for joint, y in ((self._red_joint, -SPACING / 2), (self._blue_joint, SPACING / 2)):
            xy = CENTRE + np.array([0.0, y]) + rng.uniform(-JITTER, JITTER, 2)
            self.set_free_body(joint, np.array([xy[0], xy[1], EDGE / 2]), yaw_quat(rng.uniform(-np.pi, np.pi)))

    def _palm(self) -> np.ndarray:
        return self.data.site_xpos[self.robot.arm("right").palm_site]

    def _goal(self) -> np.ndarray:
        return self.data.xpos[self._blue] + np.array([0.0, 0.0, EDGE])

    def task_observation(self) -> np.ndarray:
        red_p, red_q = self.body_pose(self._red)
        blue_p, blue_q = self.body_pose(self._blue)
        red_v = self.data.qvel[self.model.jnt_dofadr[self._red_joint] : self.model.jnt_dofadr[self._red_joint] + 3]
        return np.concatenate([red_p, red_q, red_v, blue_p, blue_q, red_p - self._palm(), red_p - self._goal()])

    def evaluate(self) -> tuple[float, bool, bool, dict[str, Any]]:
        red = self.data.xpos[self._red]
        blue = self.data.xpos[self._blue]
        dadr = self.model.jnt_dofadr[self._red_joint]
        speed = float(np.linalg.norm(self.data.qvel[dadr : dadr + 3]))
        planar = float(np.linalg.norm(red[:2] - blue[:2]))
        stacked_z = abs(float(red[2] - blue[2]) - EDGE)
        success = planar < 0.02 and stacked_z < 0.01 and speed < 0.05 and tilt(self.data.xquat[self._blue]) < 0.175
        failed = any(abs(p[0] - CENTRE[0]) > 0.45 or abs(p[1] - CENTRE[1]) > 0.6 or p[2] < -0.05 for p in (red, blue))
        reach = 1.0 - np.tanh(10.0 * float(np.linalg.norm(self._palm() - red)))
        lifted = float(red[2] > EDGE / 2 + 0.02)
        place = 1.0 - np.tanh(10.0 * float(np.linalg.norm(red - self._goal())))
        reward = 0.25 * reach + 0.25 * lifted + 0.5 * place + (1.0 if success else 0.0)
        info = {"planar_error": planar, "height_error": stacked_z, "lifted": bool(lifted), "success": success}
        return float(reward), bool(success), bool(failed), info
