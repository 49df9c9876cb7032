"""Registration of the sim envs, from ``conf/task`` (the single source of ids): Gymnasium's registry, so that
``gym.make("OrcaHandRight-v1")`` and ``gym.make("orca.sim:OrcaHandRight-v1")`` work, and orca's component registry
(kind ``env``)."""

from __future__ import annotations

from typing import Any


def register_gym_envs() -> list[str]:
    """Register every ``orca.sim`` task's env id with Gymnasium (idempotent); returns the ids."""
    import gymnasium as gym

    from orca.sim.tasks import sim_tasks

    ids = []
    for task in sim_tasks():
        assert task.env_id and task.entry_point
        if task.env_id not in gym.registry:
            gym.register(
                id=task.env_id,
                entry_point=task.entry_point,
                max_episode_steps=task.max_episode_steps,
                kwargs={"task": task.name},
            )
        ids.append(task.env_id)
    return ids


def register_pipeline_envs(module: str, namespace: dict[str, Any]) -> None:
    """Register the classes of ``module`` that a task names as its entry point under kind ``env`` (by env id)."""
    from orca.pipeline.registry import register
    from orca.sim.tasks import sim_tasks

    for task in sim_tasks():
        mod, _, cls_name = (task.entry_point or "").partition(":")
        if mod == module and cls_name in namespace and task.env_id:
            register("env", task.env_id)(namespace[cls_name])
