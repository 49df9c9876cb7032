"""Pictures of the environments for the docs, drawn by the envs' own headless renderer.

python -m orca.sim.pictures docs/img        # writes sim_<env>.png (a 3/4 view + the top and wrist cameras)
"""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import Any

import numpy as np


def _free_camera(lookat, distance: float, azimuth: float, elevation: float):
    import mujoco

    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FREE
    cam.lookat[:] = lookat
    cam.distance, cam.azimuth, cam.elevation = distance, azimuth, elevation
    return cam


def env_picture(env_id: str, pose: str | None = None, width: int = 640, height: int = 480) -> np.ndarray:
    """One image: a 3/4 view of ``env_id`` after a seeded reset (optionally moved to a named ``pose``), with its
    ``top`` and ``wrist`` camera images beside it."""
    import gymnasium as gym

    import orca.sim  # noqa: F401
    from orca.sim.scenes import palm_world

    env: Any = gym.make(env_id, render_mode="rgb_array").unwrapped  # an OrcaSimEnv: its private renderers are used
    env.reset(seed=0)
    if pose is not None:
        target = env.hand_model.named_pose(pose)
        if hasattr(env, "_cube_body"):  # keep the cube task's level palm
            target[0] = env.nominal_hand_pose()[0]
        for _ in range(60):
            env.step(target.astype(np.float32))
    mirror = env._render_mirror()
    data = mirror.sync(env.data)
    side = env.task.side
    lookat = palm_world(side) + np.array([0.02, 0.0, 0.0])
    big = env._renderer_for(width, height)
    view = big.render(data, _free_camera(lookat, 0.36, 205.0 if side == "right" else 155.0, -38.0)).copy()
    small = env._renderer_for(height // 2, height // 2)
    cams = [small.render(data, c).copy() for c in ("top", "wrist")]
    env.close()
    return np.concatenate([view, np.concatenate(cams, axis=0)], axis=1)


PICTURES = {
    "sim_hand_right.png": ("OrcaHandRight-v1", None),
    "sim_hand_left.png": ("OrcaHandLeft-v1", "spread"),
    "sim_cube.png": ("OrcaHandRightCubeOrientation-v1", None),
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="render the docs pictures of the sim envs")
    parser.add_argument("out", type=Path, help="folder (docs/img)")
    args = parser.parse_args(argv)
    from PIL import Image

    args.out.mkdir(parents=True, exist_ok=True)
    for name, (env_id, pose) in PICTURES.items():
        Image.fromarray(env_picture(env_id, pose)).save(args.out / name)
        print(args.out / name)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
