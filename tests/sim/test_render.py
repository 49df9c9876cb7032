"""Headless renders are not blank and show the hand (segmentation: which geom each pixel sees)."""

from __future__ import annotations

import numpy as np
import pytest


def _hand_fraction(env, camera: str) -> float:
    """Fraction of the image covered by hand geoms (bodies below the forearm), from a segmentation render."""
    import mujoco

    model = env.render_model  # the full scene (visual geoms included)
    data = env._render_mirror().sync(env.data)
    r = mujoco.Renderer(model, 96, 96)
    try:
        r.enable_segmentation_rendering()
        r.update_scene(data, camera=camera)
        seg = r.render()
    finally:
        r.close()
    geom_ids = seg[..., 0]
    kinds = seg[..., 1]
    is_geom = kinds == int(mujoco.mjtObj.mjOBJ_GEOM)
    hand_bodies = {model.body("carpals").id} | {
        b
        for b in range(model.nbody)
        if model.body(b).name.split("_")[0] in ("thumb", "index", "middle", "ring", "pinky")
    }
    hand = np.zeros_like(is_geom)
    for g in np.unique(geom_ids[is_geom]):
        if model.geom_bodyid[g] in hand_bodies:
            hand |= is_geom & (geom_ids == g)
    return float(hand.mean())


@pytest.mark.parametrize("env_id", ["OrcaHandRight-v1", "OrcaHandLeft-v1", "OrcaHandRightCubeOrientation-v1"])
def test_rgb_array_is_not_blank_and_shows_the_hand(env_id):
    import gymnasium as gym

    env = gym.make(env_id, render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 20  # not one flat colour
    images = env.unwrapped.render_cameras(("top", "wrist"))
    for cam, img in images.items():
        assert img.shape == (120, 160, 3)
        assert img.std() > 20, cam
        assert _hand_fraction(env.unwrapped, cam) > 0.08, cam
    assert not np.array_equal(images["top"], images["wrist"])
    env.close()


def test_a_moving_hand_changes_the_picture():
    from orca.sim import OrcaHandRight

    env = OrcaHandRight(render_mode="rgb_array")
    env.reset(seed=0)
    before = env.render().astype(int)
    fist = env.hand_model.named_pose("fist").astype(np.float32)
    for _ in range(60):
        env.step(fist)
    after = env.render().astype(int)
    assert np.abs(after - before).mean() > 2.0
    env.close()


def test_cube_is_visible_with_its_colours():
    from orca.sim import OrcaHandRightCubeOrientation

    env = OrcaHandRightCubeOrientation(render_mode="rgb_array")
    env.reset(seed=0, options={"cube_quat": [1, 0, 0, 0], "settle_steps": 0})  # red face up, seen from the top
    img = env.render_camera("top").astype(int)
    red = (img[..., 0] > 150) & (img[..., 1] < 80) & (img[..., 2] < 80)
    assert red.mean() > 0.005
    env.close()


def test_oversized_render_is_one_clear_error():
    from orca.errors import OrcaError
    from orca.sim import OrcaHandRight

    env = OrcaHandRight(render_mode="rgb_array", width=4000, height=100)
    env.reset()
    with pytest.raises(OrcaError, match="offscreen buffer"):
        env.render()
    with pytest.raises(OrcaError, match="no camera 'side'"):
        OrcaHandRight(render_mode="rgb_array", camera="side").render()
