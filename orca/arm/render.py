"""Pictures of the platforms and tasks (headless), for the docs and for a quick look at a model.

``python -m orca.arm.render --out docs/img`` writes ``arm_<platform>.png`` for each platform (at home, hands at
their neutral pose) and ``arm_task_<id>.png`` for each task (after a seeded reset).
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

import orca.sim  # noqa: F401 - headless GL backend before mujoco loads


def render_platform(
    name: str, camera: str = "front", width: int = 800, height: int = 600, settle_s: float = 0.3
) -> np.ndarray:
    """An RGB picture of a platform at home, after ``settle_s`` of simulated time."""
    import mujoco

    from orca.arm.robot import ArmRobot

    robot = ArmRobot(name)
    robot.reset_home()
    robot.step(max(1, int(settle_s / robot.model.opt.timestep)))
    with mujoco.Renderer(robot.model, height, width) as renderer:
        renderer.update_scene(robot.data, camera=camera)
        return renderer.render().copy()


def render_task(env_id: str, width: int = 800, height: int = 600, seed: int = 0) -> np.ndarray:
    import gymnasium as gym

    import orca.arm  # noqa: F401 - registers the ids

    env = gym.make(env_id, render_mode="rgb_array", width=width, height=height)
    try:
        env.reset(seed=seed)
        home_action = env.unwrapped.home_action  # type: ignore[attr-defined]  # an ArmTaskEnv (orca.arm's ids)
        for _ in range(10):
            env.step(home_action())
        return np.asarray(env.render()).copy()
    finally:
        env.close()


def main(argv: list[str] | None = None) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from orca.arm.envs import arm_tasks
    from orca.arm.platforms import platforms

    parser = argparse.ArgumentParser(description="Render the arm platforms and tasks to PNG files.")
    parser.add_argument("--out", type=Path, default=Path("docs/img"))
    parser.add_argument("--width", type=int, default=800)
    parser.add_argument("--height", type=int, default=600)
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    for name in platforms():
        path = args.out / f"arm_{name}.png"
        plt.imsave(path, render_platform(name, width=args.width, height=args.height))
        print(f"wrote {path}")
    for env_id, task in arm_tasks().items():
        path = args.out / f"arm_task_{task.name}.png"
        plt.imsave(path, render_task(env_id, width=args.width, height=args.height))
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
