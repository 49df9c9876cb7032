"""The cube task's definitions, written once for NumPy and for JAX: observation, reward, success, drop, start pose.

:class:`~orca.sim.envs.cube.OrcaHandRightCubeOrientation` (one CPU MuJoCo) and the batched MJX env
(:mod:`orca.sim.batched.cube`) both call these, so the two cannot drift apart.  Every function takes the array
namespace ``xp`` (``numpy`` or ``jax.numpy``) and works on one env's arrays (the batched env ``vmap``s them).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from orca.core.joints import Side
from orca.sim.tasks import TaskSpec


def cube_observation(qpos: Any, qvel: Any, cube_xmat: Any, xp: Any = np) -> Any:
    """Observation (51): qpos 24 + qvel 23 + the red face's world normal 3 + alignment 1.

    ``cube_xmat`` is the cube body's rotation, row-major (9,): the red normal (local +z) is its third column
    ``[2::3]`` and its world z (the alignment with up) is ``[8]``.
    """
    return xp.concatenate((qpos, qvel, cube_xmat[2::3], cube_xmat[8:9]))


@dataclass(frozen=True)
class CubeTerms:
    """The reward weights and thresholds of one ``conf/task/cube.yaml``."""

    w_align: float
    w_height: float
    w_drop: float
    span: float
    drop_z: float
    cos_success: float

    @classmethod
    def of(cls, task: TaskSpec) -> CubeTerms:
        r = task.reward
        return cls(r.alignment, r.height, r.drop, r.height_span_m, task.drop_height_m, math.cos(task.success_angle))

    def reward(self, alignment: Any, z: Any, dropped: Any, xp: Any = np) -> Any:
        """``w_align (alignment + 1) + w_height clip(z - drop_z, 0, span) / span - w_drop dropped``."""
        height = xp.clip(z - self.drop_z, 0.0, self.span) / self.span
        return self.w_align * (alignment + 1.0) + self.w_height * height - self.w_drop * (dropped * 1.0)

    def success(self, alignment: Any) -> Any:
        """The red face within ``success_angle_deg`` of world up."""
        return alignment >= self.cos_success

    def dropped(self, z: Any) -> Any:
        """The cube centre below ``drop_height_m``."""
        return z < self.drop_z


def cradle_pose(neutral: np.ndarray, lower: np.ndarray, upper: np.ndarray) -> np.ndarray:
    """The cube task's start pose (17, rad): palm level, fingers a little curled, thumb out of the way."""
    from orca.core.joints import JOINT_INDEX
    from orca.sim.scenes import LEVEL_WRIST

    q = np.asarray(neutral, dtype=np.float64).copy()
    q[JOINT_INDEX["wrist"]] = LEVEL_WRIST
    for finger in ("index", "middle", "ring", "pinky"):
        q[JOINT_INDEX[f"{finger}_mcp"]] = math.radians(20)
        q[JOINT_INDEX[f"{finger}_pip"]] = math.radians(25)
    return np.clip(q, lower, upper)


def cube_rest_position(side: Side) -> np.ndarray:
    """Where a reset puts the cube's centre (m, world): over the palm centre, 2 mm above resting on the pads."""
    from orca.sim.scenes import CUBE_EDGE, palm_world

    return palm_world(side) + np.array([0.0, 0.0, 0.012 + CUBE_EDGE / 2 + 0.002])


def yaw_red_down_quat(yaw: Any, xp: Any = np) -> Any:
    """Unit quaternion (w x y z) of the cube turned ``yaw`` about world z with its red face down.

    Equals ``quat(yaw about z) * (0, 1, 0, 0)`` (a half turn about x), written out.
    """
    c, s = xp.cos(yaw / 2), xp.sin(yaw / 2)
    zero = c * 0.0
    return xp.stack((zero, c, s, zero))
