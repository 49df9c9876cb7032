"""orca's LeRobot plugin (plugins/lerobot_robot_orca): LeRobot's own factories and CLIs see the Orcahand."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from orca.core.joints import JOINT_NAMES

BIN = Path(sys.executable).parent


def _robot(**kw):
    from lerobot_robot_orca import OrcaHand, OrcaHandConfig

    return OrcaHand(OrcaHandConfig(**kw))


def test_lerobot_discovers_the_plugin_by_its_distribution_name():
    """A fresh interpreter: only LeRobot's plugin discovery imports the plugin, then LeRobot's factories build it."""
    code = """
import json, sys
from lerobot.utils.import_utils import register_third_party_plugins
assert "lerobot_robot_orca" not in sys.modules
register_third_party_plugins()
from lerobot.robots.config import RobotConfig
from lerobot.robots.utils import make_robot_from_config
from lerobot.teleoperators.config import TeleoperatorConfig
from lerobot.teleoperators.utils import make_teleoperator_from_config
robot = make_robot_from_config(RobotConfig.get_choice_class("orca_hand")(backend="mock", sim_cameras=[]))
teleop = make_teleoperator_from_config(TeleoperatorConfig.get_choice_class("orca_human_hand")())
print(json.dumps([type(robot).__module__, type(teleop).__module__, list(robot.action_features)]))
"""
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert out.returncode == 0, out.stderr[-2000:]
    robot_mod, teleop_mod, names = json.loads(out.stdout.strip().splitlines()[-1])
    assert robot_mod == "lerobot_robot_orca.orca_hand"
    assert teleop_mod == "lerobot_robot_orca.orca_human_hand"
    assert names == [f"{j}.pos" for j in JOINT_NAMES]


def test_features_are_orcas_contract():
    """Declared features are orca's joints (namespaced <joint>.pos, in orca's order) and its camera shapes: the
    wrist camera and the wrist joint are two features, and LeRobot's own schema builder makes 17-d state."""
    from lerobot.utils.feature_utils import hw_to_dataset_features

    from orca.schema.contract import CameraSpec, ObservationContract

    robot = _robot(sim_cameras=["top", "wrist"], camera_width=96, camera_height=64)
    keys = {f"{j}.pos": float for j in JOINT_NAMES}
    assert robot.observation_features == {**keys, "top": (64, 96, 3), "wrist": (64, 96, 3)}
    contract = ObservationContract(cameras=(CameraSpec("top", 64, 96),))
    assert [k.removesuffix(".pos") for k in robot.action_features] == contract.features()["observation.state"]["names"]
    obs = hw_to_dataset_features(robot.observation_features, "observation")
    act = hw_to_dataset_features(robot.action_features, "action")
    assert obs["observation.state"]["shape"] == act["action"]["shape"] == (17,)
    assert {"observation.images.top", "observation.images.wrist"} <= set(obs)


def test_simulated_hand_follows_actions_in_real_time():
    robot = _robot(sim_cameras=["top"], camera_width=48, camera_height=48)
    robot.connect()
    try:
        obs = robot.get_observation()
        assert set(obs) == set(robot.observation_features)
        assert obs["top"].shape == (48, 48, 3) and obs["top"].dtype == np.uint8
        start = obs["index_mcp.pos"]
        sent = robot.send_action({"index_mcp.pos": 1.2})
        assert sent["index_mcp.pos"] == pytest.approx(1.2)
        assert sent["middle_mcp.pos"] == pytest.approx(obs["middle_mcp.pos"], abs=1e-6)  # joints left out hold
        t0 = time.monotonic()
        while time.monotonic() - t0 < 0.6:
            obs = robot.get_observation()
            time.sleep(0.02)
        assert obs["index_mcp.pos"] - start > 0.5  # physics advanced with the wall clock and the finger followed
        assert robot.hand.sim_time == pytest.approx(time.monotonic() - t0, abs=0.35)
    finally:
        robot.disconnect()
    assert not robot.is_connected


def test_bad_actions_are_refused_and_steps_capped():
    robot = _robot(backend="mock", max_relative_target=0.1)
    robot.connect()
    try:
        before = robot.get_observation()
        with pytest.raises(ValueError, match="not an Orcahand joint"):
            robot.send_action({"index_knuckle.pos": 0.3})
        with pytest.raises(ValueError, match=r"write 'index_mcp.pos'"):
            robot.send_action({"index_mcp": 0.3})
        with pytest.raises(ValueError, match="NaN"):
            robot.send_action({"index_mcp.pos": float("nan")})
        sent = robot.send_action({"index_mcp.pos": before["index_mcp.pos"] + 1.0})
        assert sent["index_mcp.pos"] == pytest.approx(before["index_mcp.pos"] + 0.1)  # max_relative_target
    finally:
        robot.disconnect()
    robot = _robot(backend="mock")
    robot.connect()
    try:
        sent = robot.send_action({"ring_mcp.pos": 99.0})
        assert sent["ring_mcp.pos"] == pytest.approx(robot.hand.model.upper[JOINT_NAMES.index("ring_mcp")])  # ROM clamp
    finally:
        robot.disconnect()


def test_config_mistakes_name_the_fix():
    from lerobot.cameras.opencv import OpenCVCameraConfig

    with pytest.raises(ValueError, match="sim_cameras"):
        _robot(cameras={"top": OpenCVCameraConfig(index_or_path=0, width=64, height=48, fps=30)})
    with pytest.raises(ValueError, match="no camera 'side'"):
        _robot(sim_cameras=["side"])


def test_human_hand_teleoperator_retargets_the_synthetic_hand():
    from lerobot_robot_orca import OrcaHumanHand, OrcaHumanHandConfig

    teleop = OrcaHumanHand(OrcaHumanHandConfig(source="synthetic"))
    teleop.connect()
    try:
        actions = []
        t0 = time.monotonic()
        while time.monotonic() - t0 < 3.0:
            actions.append([teleop.get_action()[f"{j}.pos"] for j in JOINT_NAMES])
            time.sleep(1 / 30)
        assert teleop.frames > 30
    finally:
        teleop.disconnect()
    arr = np.array(actions)
    assert np.all(np.isfinite(arr))
    assert np.ptp(arr[:, JOINT_NAMES.index("index_mcp")]) > 0.3  # the synthetic hand opens and closes


@pytest.mark.slow
def test_lerobot_record_cli_records_the_orcahand(tmp_path):
    """`lerobot-record` (LeRobot's CLI, unchanged) with the plugin's robot and teleoperator → a valid dataset, with
    both simulated cameras: the wrist camera and the wrist joint must not collide (17-d state beside 17-d action)."""
    root = tmp_path / "ds"
    cmd = [str(BIN / "lerobot-record"), "--robot.type=orca_hand", "--robot.sim_cameras=[top,wrist]",
           "--robot.camera_width=64", "--robot.camera_height=48", "--teleop.type=orca_human_hand",
           "--dataset.repo_id=local/orca-lerobot-record", f"--dataset.root={root}",
           "--dataset.single_task=move the fingers", "--dataset.num_episodes=1", "--dataset.episode_time_s=2",
           "--dataset.reset_time_s=0", "--dataset.push_to_hub=false", "--dataset.fps=10",
           "--display_data=false", "--play_sounds=false"]  # fmt: skip
    out = subprocess.run(cmd, capture_output=True, text=True, timeout=240, env={**os.environ, "MUJOCO_GL": "egl"})
    assert out.returncode == 0, out.stderr[-3000:]

    from lerobot.datasets.lerobot_dataset import LeRobotDataset

    ds = LeRobotDataset("local/orca-lerobot-record", root=root)
    assert ds.meta.robot_type == "orca_hand" and ds.fps == 10 and ds.num_episodes == 1
    names = [f"{j}.pos" for j in JOINT_NAMES]
    assert ds.features["observation.state"]["names"] == names and ds.features["observation.state"]["shape"] == (17,)
    assert ds.features["action"]["names"] == names and ds.features["action"]["shape"] == (17,)
    assert ds.num_frames >= 5
    frame = ds[ds.num_frames - 1]
    assert tuple(frame["observation.state"].shape) == (17,) and tuple(frame["action"].shape) == (17,)
    assert tuple(frame["observation.images.top"].shape) == (3, 48, 64)
    assert tuple(frame["observation.images.wrist"].shape) == (3, 48, 64)
    assert frame["task"] == "move the fingers"
