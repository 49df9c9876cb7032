"""The observation contract: one mapping from orca observations to LeRobot frames and policy inputs."""

from __future__ import annotations

import numpy as np
import pytest

from orca.core.joints import JOINT_NAMES
from orca.core.types import Image, Observation, OrcaJointPositions
from orca.errors import ConfigError, OrcaError
from orca.schema.contract import ObservationContract, task_fps

CUBE = {"name": "cube", "text": "rotate the cube", "fps": 100, "render_fps": 30, "cameras": ["top", "wrist"],
        "camera_width": 64, "camera_height": 48}  # fmt: skip


def _obs(hand_model, images=(), action=None):
    q = OrcaJointPositions.neutral(hand_model)
    imgs = {c: Image(c, np.full((48, 64, 3), i * 40, np.uint8)) for i, c in enumerate(images)}
    return Observation(state=q, images=imgs, action=action, task="")


def test_features_are_17_canonical_joints_and_one_video_per_camera():
    c = ObservationContract.from_task(CUBE)
    f = c.features()
    assert c.fps == 30  # the camera rate, not the 100 Hz control rate
    assert f["observation.state"]["names"] == list(JOINT_NAMES) == f["action"]["names"]
    assert f["observation.state"]["shape"] == (17,) and f["observation.state"]["dtype"] == "float32"
    assert f["observation.images.top"] == {
        "dtype": "video",
        "shape": (48, 64, 3),
        "names": ["height", "width", "channels"],
    }
    assert set(f) == {"observation.state", "action", "observation.images.top", "observation.images.wrist"}
    assert c.features(video=False)["observation.images.wrist"]["dtype"] == "image"


def test_frame_holds_state_action_images_and_task(hand_model):
    c = ObservationContract.from_task(CUBE)
    action = OrcaJointPositions.from_dict({"index_mcp": 0.4})  # a partial command: other joints hold
    frame = c.frame(_obs(hand_model, ("top", "wrist")), action)
    state = np.asarray(hand_model.neutral, dtype=np.float32)
    np.testing.assert_allclose(frame["observation.state"], state)
    expect = state.copy()
    expect[JOINT_NAMES.index("index_mcp")] = 0.4
    np.testing.assert_allclose(frame["action"], expect, atol=1e-7)
    assert frame["observation.images.wrist"].shape == (48, 64, 3) and frame["observation.images.wrist"][0, 0, 0] == 40
    assert frame["task"] == "rotate the cube"
    # no command yet: the action is the measured state (hold)
    np.testing.assert_allclose(c.frame(_obs(hand_model, ("top", "wrist")), None)["action"], state)


def test_missing_or_resized_camera_is_a_clear_error(hand_model):
    c = ObservationContract.from_task(CUBE)
    with pytest.raises(OrcaError, match="camera 'wrist' is declared but no stream provides it"):
        c.frame(_obs(hand_model, ("top",)), None)
    big = Observation(state=OrcaJointPositions.neutral(hand_model),
                      images={"top": Image("top", np.zeros((96, 128, 3), np.uint8)),
                              "wrist": Image("wrist", np.zeros((48, 64, 3), np.uint8))})  # fmt: skip
    with pytest.raises(OrcaError, match="gives 96x128 images but the contract declares 48x64"):
        c.frame(big, None)
    with pytest.raises(ConfigError, match="camera 'side' is not a camera of the task"):
        ObservationContract.from_task(CUBE, cameras=["side"])


def test_images_may_come_as_separate_streams(hand_model):
    c = ObservationContract.from_task(CUBE)
    streams = {n: Image(n, np.zeros((48, 64, 3), np.uint8)) for n in ("top", "wrist")}
    assert set(c.policy_inputs(_obs(hand_model), streams)) == {
        "observation.state", "observation.images.top", "observation.images.wrist"}  # fmt: skip


def test_policy_output_becomes_clamped_joint_targets(hand_model):
    c = ObservationContract.from_task(CUBE)
    out = np.zeros((1, 20, 17))
    out[0, 0, JOINT_NAMES.index("wrist")] = 10.0  # far outside the ROM
    out[0, 1, :] = 99.0  # later steps of a chunk are not used
    j = c.joints_from_action(out, model=hand_model)
    assert j["wrist"] == pytest.approx(hand_model.upper[0])
    assert j["index_mcp"] == 0.0
    with pytest.raises(OrcaError, match="outputs 6 values"):
        c.joints_from_action(np.zeros(6))
    with pytest.raises(OrcaError, match="NaN"):
        c.joints_from_action(np.full(17, np.nan))


def test_contract_compatibility_names_the_fix():
    policy = ObservationContract.from_task(CUBE)
    ObservationContract.from_task(CUBE).check_compatible(policy)
    small = dict(CUBE, camera_width=32, camera_height=32)
    with pytest.raises(OrcaError, match="trained on 48x64 'top' images"):
        ObservationContract.from_task(small).check_compatible(policy)
    with pytest.raises(OrcaError, match="needs camera 'wrist'"):
        ObservationContract.from_task(CUBE, cameras=["top"]).check_compatible(policy)


def test_contract_round_trips_through_lerobot_features():
    c = ObservationContract.from_task(CUBE)
    back = ObservationContract.from_features(c.features(), fps=30, task="rotate the cube")
    assert back.cameras == c.cameras and back.joint_names == c.joint_names and back.fps == 30


def test_task_fps_prefers_record_then_camera_rate():
    assert task_fps({"fps": 100, "render_fps": 30}) == 30
    assert task_fps({"record_fps": 15, "render_fps": 30}) == 15
    assert task_fps({"fps": 50}) == 50
    assert task_fps({}) == 30
    with pytest.raises(ConfigError, match="whole number"):
        task_fps({"render_fps": 29.97})


def test_contract_reads_lerobot_robot_joint_names_with_the_pos_suffix():
    """Datasets recorded by `lerobot-record --robot.type=orca_hand` name state features '<joint>.pos'."""
    from orca.core.joints import JOINT_NAMES
    from orca.schema.contract import ObservationContract

    feats = {"observation.state": {"dtype": "float32", "shape": [17], "names": [f"{j}.pos" for j in JOINT_NAMES]}}
    assert ObservationContract.from_features(feats, fps=30).joint_names == JOINT_NAMES


def test_old_paths_reexport_the_schemas():
    """The schemas moved below record/ and learn/ (orca/schema/); orca.learn.contract and orca.record.codec, and
    orca.learn's lazy names, keep giving the same objects."""
    import orca.learn
    import orca.learn.contract as old_contract
    import orca.record.codec as old_codec
    from orca.schema import codec, contract

    for name in old_contract.__all__:
        assert getattr(old_contract, name) is getattr(contract, name)
    for name in old_codec.__all__:
        assert getattr(old_codec, name) is getattr(codec, name)
    assert orca.learn.ObservationContract is contract.ObservationContract
    assert orca.learn.CameraSpec is contract.CameraSpec
