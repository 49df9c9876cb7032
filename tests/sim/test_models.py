"""The shipped URDF and MJCF: one kinematics, canonical names, the contract frames, both sides mirrored."""

from __future__ import annotations

import math

import numpy as np
import pytest

from orca.core.hand_model import default_hand_model
from orca.core.joints import JOINT_INDEX, JOINT_NAMES, JOINT_SITES, PALM_SITE, TIP_SITES
from orca.errors import OrcaError

FRAMES = (PALM_SITE, *TIP_SITES.values(), *JOINT_SITES.values())
TIP_OFFSETS = {"thumb": 0.0305, "index": 0.0433, "middle": 0.0453, "ring": 0.0453, "pinky": 0.0383}


def test_committed_models_match_the_description(tmp_path):
    """models/ is exactly what `python -m orca.sim.generate` writes (nobody edited a generated file)."""
    from orca.sim.generate import main

    assert main(["--check"]) == 0


@pytest.mark.parametrize("side", ["right", "left", "right_cad", "left_cad"])
def test_names_and_order(hand_models, side):
    import mujoco

    m, u = hand_models[side]
    assert [m.joint(i).name for i in range(m.njnt)] == list(JOINT_NAMES)
    assert [m.actuator(i).name for i in range(m.nu)] == list(JOINT_NAMES)
    assert list(m.actuator_trnid[:, 0]) == list(range(17))
    assert u.actuated_joint_names == list(JOINT_NAMES)
    for frame in FRAMES:
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, frame) >= 0, frame
        assert frame in u.link_map, frame
    assert m.opt.timestep == pytest.approx(0.002)


@pytest.mark.parametrize("side", ["right", "left"])
def test_limits_and_actuators_follow_the_hand_model(hand_models, side):
    m, u = hand_models[side]
    model = default_hand_model(side)
    np.testing.assert_allclose(m.actuator_ctrlrange, model.rom, atol=1e-9)
    for j, name in enumerate(JOINT_NAMES):
        limit = u.joint_map[name].limit
        assert (limit.lower, limit.upper) == pytest.approx(tuple(model.rom[j]), abs=1e-9)
        lo, hi = m.jnt_range[j]
        assert lo < model.rom[j, 0] and hi > model.rom[j, 1]  # hard stops just outside the ROM
    np.testing.assert_allclose(m.actuator_gainprm[:, 0], 2.0)
    np.testing.assert_allclose(m.actuator_forcerange, np.tile([-1.0, 1.0], (17, 1)))
    np.testing.assert_allclose(m.dof_damping, 0.1)
    np.testing.assert_allclose(m.dof_armature, 0.001)


@pytest.mark.parametrize("side", ["right", "left", "right_cad", "left_cad"])
def test_urdf_forward_kinematics_equals_mujoco_sites(hand_models, side, rng):
    """yourdfpy FK of every contract frame == MuJoCo site pose, for random configurations (<= 1e-6 m)."""
    import mujoco

    m, u = hand_models[side]
    d = mujoco.MjData(m)
    lo, hi = m.actuator_ctrlrange.T
    worst_pos = worst_rot = 0.0
    for _ in range(25):
        q = rng.uniform(lo, hi)
        d.qpos[:] = q
        mujoco.mj_kinematics(m, d)
        u.update_cfg(q)
        for frame in FRAMES:
            t = u.get_transform(frame, u.base_link)
            worst_pos = max(worst_pos, float(np.abs(d.site(frame).xpos - t[:3, 3]).max()))
            worst_rot = max(worst_rot, float(np.abs(d.site(frame).xmat.reshape(3, 3) - t[:3, :3]).max()))
    assert worst_pos <= 1e-6
    assert worst_rot <= 1e-6


def test_left_is_the_exact_mirror_of_the_right(hand_models, rng):
    import mujoco

    (mr, _), (ml, _) = hand_models["right"], hand_models["left"]
    dr, dl = mujoco.MjData(mr), mujoco.MjData(ml)
    for _ in range(10):
        q = rng.uniform(*mr.actuator_ctrlrange.T)
        dr.qpos[:] = q
        dl.qpos[:] = q
        mujoco.mj_kinematics(mr, dr)
        mujoco.mj_kinematics(ml, dl)
        for frame in FRAMES:
            np.testing.assert_allclose(dl.site(frame).xpos, dr.site(frame).xpos * [-1, 1, 1], atol=1e-12)
    np.testing.assert_allclose(ml.body_mass, mr.body_mass)


def test_fingertip_sites_sit_on_the_distal_z_axis():
    from orca.sim.description import hand_description

    desc = hand_description("right")
    for finger, offset in TIP_OFFSETS.items():
        frame = next(f for f in desc.frames if f.name == TIP_SITES[finger])
        assert frame.link == f"{finger}_dp"
        np.testing.assert_allclose(frame.pose[:3, 3], [0.0, 0.0, offset])


def test_joint_origins_match_the_reference_table():
    """Zero-pose joint origins in the palm (carpals) frame, from the kinematics reference (mm)."""
    from orca.sim.description import hand_description

    ref = {"thumb_cmc": (-28.4, 11.0, 30.6), "thumb_dip": (-35.4, 75.1, 52.6), "index_pip": (-37.5, -2.7, 124.6),
           "middle_pip": (-5.9, -5.0, 138.4), "ring_mcp": (18.1, -2.0, 91.0), "pinky_pip": (52.7, 4.7, 107.5)}  # fmt: skip
    desc = hand_description("right")
    poses = desc.link_poses()
    carpals_inv = np.linalg.inv(poses["carpals"])
    frames = desc.frame_poses()
    for joint, xyz in ref.items():
        p = (carpals_inv @ frames[f"{joint}_site"])[:3, 3] * 1000
        np.testing.assert_allclose(p, xyz, atol=0.15, err_msg=joint)


def test_positive_abduction_turns_fingers_towards_the_pinky():
    """orca's convention (conf/hand): +abd moves every finger's tip towards the pinky side."""
    from orca.sim.description import hand_description

    desc = hand_description("right")
    pinky_dir = desc.frame_poses()["pinky_mcp_site"][:3, 3] - desc.frame_poses()["index_mcp_site"][:3, 3]
    for finger in ("index", "middle", "ring", "pinky"):
        q = np.zeros(17)
        q[JOINT_INDEX[f"{finger}_abd"]] = 0.3
        moved = desc.frame_poses(q)[TIP_SITES[finger]][:3, 3] - desc.frame_poses()[TIP_SITES[finger]][:3, 3]
        assert float(moved @ pinky_dir) > 0, finger


def test_flexion_curls_fingers_towards_the_palm_normal():
    from orca.sim.description import hand_description

    desc = hand_description("right")
    palm = desc.frame_poses()[PALM_SITE]
    normal = palm[:3, 2]
    for finger in ("index", "middle", "ring", "pinky"):
        q = np.zeros(17)
        q[JOINT_INDEX[f"{finger}_mcp"]] = 1.0
        tip = desc.frame_poses(q)[TIP_SITES[finger]][:3, 3] - palm[:3, 3]
        assert float(tip @ normal) > 0.03, finger


def test_palm_frame_follows_the_handframe_convention():
    """+y towards the middle MCP, +z out of the palm, +x = y × z points to the thumb side on the right hand."""
    from orca.sim.description import hand_description

    for side in ("right", "left"):
        frames = hand_description(side).frame_poses()
        palm = frames[PALM_SITE]
        r = palm[:3, :3]
        np.testing.assert_allclose(r.T @ r, np.eye(3), atol=1e-12)
        assert np.linalg.det(r) == pytest.approx(1.0)
        to_middle = frames["middle_mcp_site"][:3, 3] - palm[:3, 3]
        assert to_middle @ r[:, 1] > 0.9 * np.linalg.norm(to_middle)
        thumb_side = frames["thumb_cmc_site"][:3, 3] - frames["pinky_abd_site"][:3, 3]
        assert (thumb_side @ r[:, 0] > 0) == (side == "right")


def test_masses_and_inertias_are_physical(hand_models):
    m, _ = hand_models["right"]
    hand = m.body_subtreemass[m.body("carpals").id]
    assert hand == pytest.approx(0.1354 + 0.271, abs=0.01)  # palm + fingers (reference: fingers ≈ 0.271 kg)
    for b in range(1, m.nbody):
        if m.body_mass[b] > 0:
            i = m.body_inertia[b]
            assert np.all(i > 0) and i[0] + i[1] >= i[2] - 1e-12 and i[1] + i[2] >= i[0] - 1e-12


@pytest.mark.parametrize("pose", ["neutral", "open", "spread"])
def test_no_self_contact_in_open_poses(pose):
    import mujoco

    from orca.sim.physics import load_model

    m = load_model("hand_right")
    d = mujoco.MjData(m)
    d.qpos[:17] = default_hand_model().named_pose(pose)
    mujoco.mj_forward(m, d)
    pairs = [(m.geom(c.geom1).name, m.geom(c.geom2).name) for c in d.contact[: d.ncon]]
    assert pairs == []


def test_fingers_collide_with_each_other():
    """Self-collision is on between fingers: pushing the thumb through the index makes contacts."""
    import mujoco

    from orca.sim.physics import load_model

    m = load_model("hand_right")
    d = mujoco.MjData(m)
    d.qpos[:17] = default_hand_model().named_pose("fist")
    mujoco.mj_forward(m, d)
    names = {m.body(m.geom_bodyid[c.geom1]).name.split("_")[0] for c in d.contact[: d.ncon]}
    assert "thumb" in names


def test_model_paths_and_errors():
    from orca.sim.models import hand_mjcf_path, hand_urdf_path, scene_path

    assert hand_urdf_path("left").name == "orcahand_left.urdf"
    assert hand_mjcf_path("right").suffix == ".xml"
    assert scene_path("cube_right").is_file()
    with pytest.raises(OrcaError, match="right' or 'left"):
        hand_urdf_path("middle")  # type: ignore[arg-type]
    with pytest.raises(OrcaError, match="available scenes"):
        scene_path("kitchen")


def test_scene_mount_puts_the_palm_up():
    import mujoco

    from orca.sim.physics import load_model
    from orca.sim.scenes import PALM_HEIGHT, level_pose

    m = load_model("cube_right")
    d = mujoco.MjData(m)
    d.qpos[:17] = level_pose()
    mujoco.mj_kinematics(m, d)
    palm = d.site(PALM_SITE)
    np.testing.assert_allclose(palm.xpos, [0, 0, PALM_HEIGHT], atol=1e-9)
    np.testing.assert_allclose(palm.xmat.reshape(3, 3)[:, 2], [0, 0, 1], atol=1e-9)
    assert math.isclose(float(m.body("cube").mass[0]), 0.08)
