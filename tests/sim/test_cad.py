"""The CAD models: published meshes as visuals, collision sets switched at load, CAD inertias, the cube task
pinned to the primitives its plan was optimised on."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from orca.core.hand_model import default_hand_model
from orca.errors import OrcaError
from orca.paths import models_dir
from orca.sim.cad import COLLISION_SETS, FIT_BEGIN, FIT_END, fit_table

SETS = COLLISION_SETS


def _stl_vertices(path) -> np.ndarray:
    data = path.read_bytes()
    (n,) = struct.unpack_from("<I", data, 80)
    tri = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count=n, offset=84)
    return tri["v"].astype(np.float64)


def test_meshes_ship_with_their_licence_and_stay_small():
    meshes = models_dir() / "meshes"
    assert "MIT License" in (meshes / "LICENSE").read_text()
    assert "orcahand_description" in (meshes / "README.md").read_text()
    total = sum(p.stat().st_size for p in meshes.rglob("*.stl"))
    assert 0.5e6 < total < 8e6


def test_left_meshes_are_the_mirror_of_the_right():
    right, left = models_dir() / "meshes" / "right", models_dir() / "meshes" / "left"
    names = sorted(p.name for p in right.glob("*.stl"))
    assert names == sorted(p.name for p in left.glob("*.stl")) and names
    for name in names[:: max(len(names) // 8, 1)]:
        r, lft = _stl_vertices(right / name), _stl_vertices(left / name)
        # same triangles, x flipped, winding reversed (outward normals stay outward)
        np.testing.assert_allclose(lft[:, ::-1] * [-1, 1, 1], r, atol=1e-9)


def test_fit_table_in_the_docs_is_the_derived_one():
    from orca.sim.description import cad_data

    doc = (models_dir().parent / "docs" / "sim.md").read_text()
    i, j = doc.index(FIT_BEGIN), doc.index(FIT_END)
    assert doc[i + len(FIT_BEGIN) : j].strip() == fit_table(cad_data()).strip()


@pytest.mark.parametrize("collision", SETS)
def test_every_collision_set_loads_and_is_exclusive(collision):
    from orca.sim.physics import load_model

    m = load_model("hand_right", visuals=False, collision=collision)
    names = [m.geom(i).name for i in range(m.ngeom)]
    hand = [n for n in names if any(f"_{s}_" in n for s in SETS)]
    assert hand and all(f"_{collision}_" in n for n in hand)
    assert all(m.geom_contype[m.geom(n).id] != 0 for n in hand)
    # the physics copy carries no visual mesh (they only show)
    assert not any("_visual_" in n for n in names)


@pytest.mark.parametrize("collision", SETS)
@pytest.mark.parametrize("pose", ["neutral", "open", "spread"])
def test_no_self_contact_in_open_poses_for_every_set(collision, pose):
    import mujoco

    from orca.sim.physics import load_model

    m = load_model("hand_right", visuals=False, collision=collision)
    d = mujoco.MjData(m)
    d.qpos[:17] = default_hand_model().named_pose(pose)
    mujoco.mj_forward(m, d)
    pairs = [(m.geom(c.geom1).name, m.geom(c.geom2).name) for c in d.contact[: d.ncon]]
    assert pairs == []


@pytest.mark.parametrize("collision", SETS)
def test_a_fist_makes_finger_contacts_for_every_set(collision):
    import mujoco

    from orca.sim.physics import load_model

    m = load_model("hand_right", visuals=False, collision=collision)
    d = mujoco.MjData(m)
    d.qpos[:17] = default_hand_model().named_pose("fist")
    mujoco.mj_forward(m, d)
    assert d.ncon > 0


def test_unknown_or_missing_collision_set_is_one_clear_error():
    from orca.sim.physics import load_model

    with pytest.raises(OrcaError, match="one of legacy, primitive, convex, mesh"):
        load_model("hand_right", collision="voxels")


def test_cad_inertias_come_from_the_meshes_at_the_published_masses():
    import mujoco

    from orca.sim.description import cad_description, hand_description

    m = mujoco.MjModel.from_xml_path(str(models_dir() / "mjcf" / "scenes" / "hand_right.xml"))
    legacy = hand_description("right")
    cad = cad_description("right")
    for link in legacy.links:
        b = m.body(link.name)
        assert b.mass[0] == pytest.approx(link.mass)  # the published masses
        com, inertia = cad.link(link.name).inertial()
        np.testing.assert_allclose(b.ipos, com, atol=1e-9)
        np.testing.assert_allclose(np.sort(b.inertia), np.sort(np.linalg.eigvalsh(inertia)), rtol=1e-6)
    # the distal links' centres of mass lie inside their CAD parts, towards the tip
    assert 0.005 < cad.link("index_dp").inertial()[0][2] < 0.04


def test_cube_scenes_keep_the_dynamics_the_plan_was_optimised_on():
    """cube_right's physics copy = the primitive description: same inertias, the same collision primitives."""
    from orca.sim.description import hand_description
    from orca.sim.physics import load_model

    m = load_model("cube_right", visuals=False)
    legacy = hand_description("right")
    for link in legacy.links:
        b = m.body(link.name)
        com, _ = link.inertial()
        np.testing.assert_allclose(b.ipos, com, atol=1e-12)
        assert b.mass[0] == link.mass
        geoms = [m.geom(i) for i in range(m.ngeom) if m.geom_bodyid[i] == b.id]
        assert [int(g.type[0]) for g in geoms] == [
            {"capsule": 3, "box": 6, "sphere": 2, "cylinder": 5}[g.kind] for g in link.collision
        ]


def test_meshes_from_a_folder_that_is_not_the_cad_is_one_clear_error(tmp_path, capsys):
    pytest.importorskip("trimesh", reason="the cad extra is not installed (pip install orca[cad])")
    pytest.importorskip("fast_simplification", reason="the cad extra is not installed (pip install orca[cad])")
    from orca.sim.generate import main

    assert main(["--meshes", str(tmp_path)]) == 2
    assert "not an orcahand_description checkout" in capsys.readouterr().err
