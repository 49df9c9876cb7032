"""``OrcaOpenArmBimanualLift-v1``: the OpenArm lifts a box off the table with both Orcahands.

A 12 × 20 × 12 cm, 0.3 kg box stands on a table (top 30 cm up) in front of the robot, between the hands, jittered by
up to 2 cm and turned by up to 10°.  One hand alone cannot lift it from above (it is wider than a grasp), so the
two palms must squeeze it from the sides.  Success: the box is at least 8 cm above the table and tilted less than
20°.  The episode fails if the box falls off the table and is truncated after ``max_episode_steps`` (300 × 20 ms).

Reward: ``0.3·reach + 0.7·lift + 1·success``, ``reach`` = mean over the hands of ``1 − tanh(10·‖palm − side‖)``
(``side``: the middle of the box face nearest that hand), ``lift = clip(rise / 8 cm, 0, 1)``.

Observation: the base robot state of both arms (see :mod:`orca.arm.envs.base`, 102 values), then the box position,
orientation and linear velocity (10), box − left palm (3) and box − right palm (3): 118 values.
"""

from __future__ import annotations

from typing import Any, ClassVar

import numpy as np

from orca.arm.envs.base import ArmTaskEnv, tilt, yaw_quat
from orca.arm.generate import look_at
from orca.pipeline.registry import register

BOX_HALF = np.array([0.06, 0.10, 0.06])
BOX_MASS = 0.3
TABLE_TOP = 0.30
TABLE_CENTRE = np.array([0.62, 0.0])
TABLE_HALF = np.array([0.22, 0.40])
BOX_XY = np.array([0.56, 0.0])
LIFT = 0.08


@register("env", "OrcaOpenArmBimanualLift-v1")
class OpenArmBimanualLiftEnv(ArmTaskEnv):
    """Lift a box with both hands of the OpenArm platform."""

    platform_name: ClassVar[str] = "openarm_bimanual"
    task_text = "lift the box with both hands"
    default_camera: ClassVar[str] = "task"
    default_episode_steps: ClassVar[int] = 300

    def build_task(self, spec: Any) -> None:
        import mujoco

        table = spec.worldbody.add_body(name="table", pos=[TABLE_CENTRE[0], TABLE_CENTRE[1], TABLE_TOP / 2])
        table.add_geom(
            name="table",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=[*TABLE_HALF, TABLE_TOP / 2],
            rgba=[0.55, 0.42, 0.3, 1],
            contype=1,
            conaffinity=3,
            friction=[0.8, 0.005, 0.0001],
        )
        box = spec.worldbody.add_body(name="box", pos=[BOX_XY[0], BOX_XY[1], TABLE_TOP + BOX_HALF[2]])
        box.add_freejoint(name="box")
        box.add_geom(
            name="box",
            type=mujoco.mjtGeom.mjGEOM_BOX,
            size=list(BOX_HALF),
            rgba=[0.9, 0.6, 0.15, 1],
            mass=BOX_MASS,
            friction=[1.2, 0.005, 0.0001],
            condim=4,
            contype=1,
            conaffinity=3,
        )
        pos = np.array([1.45, -0.9, 1.05])
        spec.worldbody.add_camera(name="task", pos=pos, xyaxes=look_at(pos, np.array([0.4, 0.0, 0.42])), fovy=45)

    def bind_task(self) -> None:
        self._box = self.id("body", "box")
        self._box_joint = self.id("joint", "box")
        self._palm = {s: self.robot.arm(s).palm_site for s in ("left", "right")}

    def reset_task(self, rng: np.random.Generator) -> None:
        xy = BOX_XY + rng.uniform(-0.02, 0.02, 2)
        self.set_free_body(
            self._box_joint, np.array([xy[0], xy[1], TABLE_TOP + BOX_HALF[2]]), yaw_quat(rng.uniform(-0.17, 0.17))
        )

    def _sides(self) -> dict[str, np.ndarray]:
        """Middle of the box faces the left (+y) and right (−y) hands should press on, in the world."""
        p = self.data.xpos[self._box]
        r = self.data.xmat[self._box].reshape(3, 3)
        return {"left": p + r[:, 1] * (BOX_HALF[1] + 0.01), "right": p - r[:, 1] * (BOX_HALF[1] + 0.01)}

    def task_observation(self) -> np.ndarray:
        p, q = self.body_pose(self._box)
        dadr = self.model.jnt_dofadr[self._box_joint]
        v = self.data.qvel[dadr : dadr + 3]
        return np.concatenate(
            [p, q, v, p - self.data.site_xpos[self._palm["left"]], p - self.data.site_xpos[self._palm["right"]]]
        )

    def evaluate(self) -> tuple[float, bool, bool, dict[str, Any]]:
        p = self.data.xpos[self._box]
        rise = float(p[2] - (TABLE_TOP + BOX_HALF[2]))
        angle = tilt(self.data.xquat[self._box])
        success = rise > LIFT and angle < np.radians(20)
        off_table = bool(np.any(np.abs(p[:2] - TABLE_CENTRE) > TABLE_HALF))
        failed = p[2] < TABLE_TOP - 0.02 or (off_table and p[2] < TABLE_TOP + BOX_HALF[2])
        sides = self._sides()
        reach = float(
            np.mean(
                [
                    1.0 - np.tanh(10.0 * np.linalg.norm(self.data.site_xpos[self._palm[s]] - sides[s]))
                    for s in ("left", "right")
                ]
            )
        )
        lift = float(np.clip(rise / LIFT, 0.0, 1.0))
        reward = 0.3 * reach + 0.7 * lift + (1.0 if success else 0.0)
        return float(reward), bool(success), bool(failed), {"rise": rise, "tilt": angle, "success": success}
