"""sink=arm in a pipeline: a moving synthetic wrist drives the Panda's arm; config errors are one line."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from orca.config import compose
from orca.errors import ConfigError
from orca.pipeline import build_pipeline


def _run(overrides: list[str], ticks: int):
    cfg = compose(["pipeline.deterministic=true", "pipeline.status=false", *overrides])
    pipe = build_pipeline(cfg)
    report = pipe.run(max_ticks=ticks)
    return pipe, report


def test_synthetic_wrist_moves_the_panda():
    pipe, _report = _run(["source=synthetic", "sink=arm", "platform=panda"], 150)
    sink = pipe.nodes["sink"]
    teleop = sink.teleop
    ctrl = teleop.controllers["right"]
    assert ctrl.anchors == 1 and sink.frames > 0
    # the arm left home and follows its IK targets closely (servo lag only)
    q = teleop.robot.arm_q("right")
    assert np.abs(q - teleop.robot.arm("right").home).max() > 0.01
    pos, _ = teleop.robot.control_pose("right")
    assert np.linalg.norm(pos - ctrl.last_target) < 0.01
    obs = sink.observe(0.0)
    assert set(obs.extras) >= {"right_arm.q", "right_arm.target", "right_arm.flange", "right_arm.wrist"}
    assert obs.state.is_complete


def test_joint_source_moves_only_the_hand():
    pipe, _ = _run(["source=poses", "sink=arm", "platform=openarm"], 60)
    sink = pipe.nodes["sink"]
    robot = sink.teleop.robot
    assert sink.commands > 0 and sink.frames == 0
    for side in ("left", "right"):
        np.testing.assert_allclose(robot.arm_q(side), robot.arm(side).home, atol=5e-3)
    assert sink.hand_side == "right"


@pytest.mark.parametrize(("overrides", "message"), [
    (["platform.name=ur5"], "platform.name: .*unknown platform 'ur5'"),
    (["platform.wrist.scale=-1"], "platform.wrist.scale"),
    (["sink.cameras=[nope]"], "sink.cameras: no camera nope"),
])  # fmt: skip
def test_bad_platform_settings_are_one_line_errors(overrides, message):
    with pytest.raises(ConfigError, match=message) as err:
        _run(["source=synthetic", "sink=arm", "platform=panda", *overrides], 2)
    assert "\n" not in str(err.value)


def test_cameras_and_safe_stop():
    pipe, _ = _run(["source=synthetic", "sink=arm", "sink.cameras=[front]", "sink.width=64", "sink.height=48"], 5)
    sink = pipe.nodes["sink"]
    # default platform without the platform group: the Panda with the right hand
    assert sink.platform.name == "panda_right"
    sink.start()
    out = sink.step(_inputs(), 0.0)
    img = out["observation"].images["front"]
    assert img.pixels.shape == (48, 64, 3) and img.pixels.std() > 5
    assert out["front"] is img  # also on its own port, for recorders
    assert set(sink.output_ports()) == {"observation", "front"}
    sink.safe_stop()
    d = sink.teleop.robot.data
    arm = sink.teleop.robot.arm("right")
    np.testing.assert_allclose(d.ctrl[arm.actuators], d.qpos[arm.qadr])
    sink.stop()


def _inputs():
    from orca.pipeline.component import Inputs

    return Inputs({"command": None, "hand": None}, {"command": False, "hand": False})


def test_task_scene_and_task_metrics():
    pipe, _ = _run(["source=synthetic", "sink=arm", "task=panda_stack"], 20)
    sink = pipe.nodes["sink"]
    assert sink.platform.name == "panda_right"
    assert sink.teleop.robot.model is sink.env.model  # the cubes are in the simulated scene
    obs = sink.observe(0.0)
    assert obs.task == "put the red cube on the blue cube"
    assert obs.extras["success"][0] == 0.0 and obs.extras["reward"][0] > 0.0
    # a new seeded episode: the cubes move to that seed's places, the arm goes home, anchors are dropped
    red = sink.env._red
    before = sink.env.data.xpos[red].copy()
    sink.reset_episode(seed=123)
    sink.env._mj.mj_forward(sink.env.model, sink.env.data)
    assert not np.allclose(before, sink.env.data.xpos[red])
    assert not sink.teleop.controllers["right"].anchored
    np.testing.assert_allclose(sink.teleop.robot.arm_q("right"), sink.teleop.robot.arm("right").home)
    again = sink.env.data.xpos[red].copy()
    sink.reset_episode(seed=123)
    sink.env._mj.mj_forward(sink.env.model, sink.env.data)
    np.testing.assert_allclose(sink.env.data.xpos[red], again)
    with pytest.raises(ConfigError, match="runs on the panda_right platform"):
        _run(["source=synthetic", "sink=arm", "task=panda_stack", "platform=openarm"], 2)


def test_synthetic_wrist_retargeter_and_ik_drive_the_whole_panda():
    """The issue's pipeline: a synthetic hand with a moving wrist → keyvector retargeter (fingers) + wrist IK
    (arm) → the Panda platform in simulation."""
    pipe, report = _run(["source=synthetic", "retargeter=keyvector", "sink=arm", "platform=panda"], 250)
    sink = pipe.nodes["sink"]
    robot = sink.teleop.robot
    assert sink.commands > 10 and sink.frames > 10
    arm = robot.arm("right")
    # fingers follow the retargeter's joints...
    cmd = sink.last_command.as_array()
    hand = robot.hand_q("right")
    ok = ~np.isnan(cmd)
    assert np.median(np.abs(hand[ok] - cmd[ok])) < 0.1
    assert np.abs(robot.data.ctrl[arm.hand_actuators] - arm.hand_home).max() > 0.1  # the hand did move
    # ... and the arm its wrist IK targets
    assert np.abs(robot.arm_q("right") - arm.home).max() > 0.01
    pos, _ = robot.control_pose("right")
    assert np.linalg.norm(pos - sink.teleop.controllers["right"].last_target) < 0.01
    assert report.node("sink").calls == 250


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="only Linux decides by DISPLAY")
def test_viewer_without_a_display_is_a_one_line_error(monkeypatch):
    from orca.errors import OrcaError

    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(OrcaError, match="needs a display"):
        _run(["source=synthetic", "sink=arm", "sink.viewer=true"], 2)


def test_task_camera_size_is_the_default():
    pipe, _ = _run(["source=synthetic", "sink=arm", "task=panda_stack", "sink.cameras=[task]"], 2)
    sink = pipe.nodes["sink"]
    sink.start()
    img = sink.observe(0.0).images["task"]
    assert (img.width, img.height) == (224, 224)
    sink.stop()
