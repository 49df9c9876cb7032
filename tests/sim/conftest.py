"""Shared fixtures of the simulation tests: compiled models are cached per session (compiling is the slow part)."""

from __future__ import annotations

import numpy as np
import pytest

import orca.sim  # noqa: F401  (picks the headless GL backend before mujoco is imported, registers the envs)


@pytest.fixture(scope="session")
def hand_models():
    """{side: (mujoco.MjModel, yourdfpy.URDF)} of the shipped hand files (``<side>_cad``: the CAD ones)."""
    import mujoco
    import yourdfpy

    from orca.sim.models import hand_cad_mjcf_path, hand_cad_urdf_path, hand_mjcf_path, hand_urdf_path

    out = {}
    for side in ("right", "left"):
        for key, mjcf, urdf in (
            (side, hand_mjcf_path, hand_urdf_path),
            (f"{side}_cad", hand_cad_mjcf_path, hand_cad_urdf_path),
        ):
            m = mujoco.MjModel.from_xml_path(str(mjcf(side)))
            u = yourdfpy.URDF.load(
                str(urdf(side)), load_meshes=False, build_collision_scene_graph=False, load_collision_meshes=False
            )
            out[key] = (m, u)
    return out


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(1234)
