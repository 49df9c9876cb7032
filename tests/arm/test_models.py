"""The shipped platform files: compile with the expected actuators and names, URDFs agree, files are current."""

from __future__ import annotations

import numpy as np
import pytest

import orca.arm
from orca.core.joints import JOINT_NAMES, TIP_SITES

CASES = [
    ("panda_right", orca.arm.PANDA_RIGHT_MJCF, orca.arm.PANDA_RIGHT_URDF, ("right",), 24),
    ("panda_bimanual", orca.arm.PANDA_BIMANUAL_MJCF, orca.arm.PANDA_BIMANUAL_URDF, ("left", "right"), 48),
    ("openarm_bimanual", orca.arm.OPENARM_BIMANUAL_MJCF, orca.arm.OPENARM_BIMANUAL_URDF, ("left", "right"), 48),
]


@pytest.mark.parametrize(("name", "mjcf", "urdf", "sides", "nu"), CASES)
def test_mjcf_compiles_with_expected_actuators(name, mjcf, urdf, sides, nu):
    import mujoco

    m = mujoco.MjModel.from_xml_path(mjcf)
    assert m.nu == nu and m.nq == nu  # one position servo per joint, no free joints
    names = {m.actuator(i).name for i in range(m.nu)}
    for side in sides:
        assert {f"{side}_arm/joint{i}" for i in range(1, 8)} <= names
        assert {f"{side}_hand/{j}" for j in JOINT_NAMES} <= names
        for site in ("palm", *TIP_SITES.values()):
            assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{side}_hand/{site}") >= 0
        assert mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, f"{side}_arm/flange") >= 0
    # arm-platform servo gains: arm kp 2000 / ±200, hand kp 20 / ±5
    for i in range(m.nu):
        arm = "_arm/" in m.actuator(i).name
        assert m.actuator_gainprm[i, 0] == pytest.approx(2000.0 if arm else 20.0)
        assert m.actuator_forcerange[i, 1] == pytest.approx(200.0 if arm else 5.0)
    # the home key holds still: servos at their targets, nothing falls
    d = mujoco.MjData(m)
    mujoco.mj_resetDataKeyframe(m, d, m.key("home").id)
    mujoco.mj_step(m, d, nstep=250)
    arm_q = [m.joint(f"{s}_arm/joint{i}").qposadr[0] for s in sides for i in range(1, 8)]
    np.testing.assert_allclose(d.qpos[arm_q], m.key_qpos[0][arm_q], atol=3e-3)  # fingers weigh on the servos


@pytest.mark.parametrize(("name", "mjcf", "urdf", "sides", "nu"), CASES)
def test_urdf_loads_in_yourdfpy_and_matches_mjcf(name, mjcf, urdf, sides, nu):
    import mujoco
    import yourdfpy

    robot = yourdfpy.URDF.load(urdf, load_meshes=False)
    m = mujoco.MjModel.from_xml_path(mjcf)
    d = mujoco.MjData(m)
    assert len(robot.actuated_joint_names) == nu
    assert set(robot.actuated_joint_names) == {m.joint(i).name for i in range(m.njnt)}
    rng = np.random.default_rng(0)
    for _ in range(3):
        cfg = {}
        for j in robot.actuated_joint_names:
            jid = m.joint(j).id
            lo, hi = m.jnt_range[jid]
            cfg[j] = float(rng.uniform(lo, hi))
            d.qpos[m.jnt_qposadr[jid]] = cfg[j]
        mujoco.mj_kinematics(m, d)
        robot.update_cfg(cfg)
        for side in sides:
            for site in ("palm", "index_tip", "thumb_tip"):
                t = robot.get_transform(f"{side}_hand/{site}", "world")
                sid = m.site(f"{side}_hand/{site}").id
                np.testing.assert_allclose(t[:3, 3], d.site_xpos[sid], atol=1e-6)
                np.testing.assert_allclose(t[:3, :3], d.site_xmat[sid].reshape(3, 3), atol=1e-6)


def test_committed_files_are_what_the_generator_writes(tmp_path):
    """models/arms/ is generated: regenerating must reproduce it byte for byte (else run the generator)."""
    from orca.arm.generate import render_files
    from orca.paths import models_dir

    arms = models_dir() / "arms"
    files = render_files(arms)
    assert sorted(files) == sorted(p.name for p in arms.iterdir() if p.is_file())
    stale = [name for name, data in files.items() if (arms / name).read_bytes() != data]
    assert not stale, f"{stale} are out of date: run python -m orca.arm.generate"


def test_paths_are_plain_and_importing_is_light():
    import subprocess
    import sys

    code = (
        "import sys, orca.arm; assert 'mujoco' not in sys.modules and 'dm_control' not in sys.modules; "
        "print(orca.arm.PANDA_RIGHT_MJCF)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip().endswith("models/arms/panda_right.xml")
