"""Gymnasium tasks on the arm platforms (ids from ``conf/task``, like every orca task).

A task file whose ``entry_point`` lies in ``orca.arm.envs`` declares an arm task: :func:`register_gym_envs` (run on
``import orca.arm``) registers its ``env_id`` with Gymnasium, passing ``task=<name>`` so the env reads its rates and
lengths from the same file, and each task module registers its class with orca's registry (kind ``env``).
Entry points are strings: registering imports neither MuJoCo nor the task modules.
"""

from __future__ import annotations

from functools import cache
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from orca.sim.tasks import TaskSpec


@cache
def arm_tasks() -> dict[str, TaskSpec]:
    """``env_id`` → task spec, for every ``conf/task`` file whose env lives in ``orca.arm.envs``."""
    from orca.paths import conf_dir
    from orca.sim.tasks import load_task

    out = {}
    for path in sorted((conf_dir() / "task").glob("*.yaml")):
        task = load_task(path.stem)
        if task.env_id and (task.entry_point or "").startswith("orca.arm.envs."):
            out[task.env_id] = task
    return out


def register_gym_envs() -> list[str]:
    """Register the arm tasks with Gymnasium (idempotent); returns their ids."""
    import gymnasium

    for env_id, task in arm_tasks().items():
        if env_id not in gymnasium.registry:
            gymnasium.register(
                id=env_id,
                entry_point=task.entry_point,
                max_episode_steps=task.max_episode_steps,
                kwargs={"task": task.name},
            )
    return list(arm_tasks())
