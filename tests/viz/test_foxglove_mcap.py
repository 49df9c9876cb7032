"""recorder=mcap (format=foxglove) read back with the mcap library and decoded with the Foxglove SDK's schemas."""

import json

import numpy as np
import pytest

from orca.config import compose
from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions
from orca.pipeline import build_pipeline
from orca.pipeline.component import RunContext
from orca.record.mcap import McapConfig, McapRecorder
from orca.sources.replay import read_messages
from orca.teleop.mediapipe_hands import HAND_BONES
from orca.viz.mcap_read import iter_decoded

pytest.importorskip("foxglove")


def _read(path):
    """{topic: (schema, channel, [decoded message])}, with protobuf schemas checked against the SDK's."""
    import foxglove.messages as fm
    from mcap.reader import make_reader

    out: dict = {}
    with open(path, "rb") as f:
        for schema, channel, _ in make_reader(f).iter_messages():
            if channel.message_encoding == "protobuf":
                assert schema.encoding == "protobuf"
                sdk = getattr(fm, schema.name.removeprefix("foxglove.")).get_schema()
                assert schema.name == sdk.name and bytes(schema.data) == bytes(sdk.data)
            else:
                assert channel.message_encoding == "json" and schema.encoding == "jsonschema"
            out.setdefault(channel.topic, (schema, channel, []))
    for topic, _, _, value in iter_decoded(path):  # decoded with the schemas stored in the file
        out[topic][2].append(value)
    return out


def _feed(tmp_path, **cfg):
    from orca.core.hand_model import default_hand_model

    path = tmp_path / "v.mcap"
    rec = McapRecorder(McapConfig(path=str(path), **cfg), RunContext(hand=default_hand_model()))
    rec.node_name = "recorder"
    rng = np.random.default_rng(0)
    rec.start()
    import logging

    logging.getLogger("orca.viz.test").warning("a warning during the run")
    frames = [rng.integers(0, 255, (48, 64, 3), dtype=np.uint8) for _ in range(3)]
    for k in range(6):
        t = 1.0 + 0.01 * k
        q = OrcaJointPositions.from_dict({"index_mcp": 0.1 * k, "wrist": 0.05})
        img = Image("top", frames[k // 2], time=0.5 + k // 2)  # a new camera frame every other tick
        obs = Observation(state=OrcaJointPositions.from_array(np.full(17, 0.02 * k), rom="clamp"),
                          images={"top": img}, time=t)  # fmt: skip
        pts = rng.normal(0, 0.03, (21, 3))
        rec.record("source.hand", HandFrame(landmarks=pts, handedness="right", source_time=t, receive_time=t), t)
        rec.record("retargeter.joints", q, t)
        rec.record("sink.top", img, t)
        rec.record("sink.observation", obs, t)
    rec.stop()
    return path, frames, rec


def test_topics_schemas_and_content(tmp_path, capsys):
    import cv2

    path, frames, rec = _feed(tmp_path, image_format="png")
    err = capsys.readouterr().err
    assert f"writing {path}" in err and f"wrote {path}" in err and "messages" in err
    topics = _read(path)
    assert {t: s.name for t, (s, _, _) in topics.items()} == {
        "source.hand": "orca.HandFrame", "retargeter.joints": "orca.JointPositions",
        "sink.observation": "orca.Observation", "/tf": "foxglove.FrameTransforms",
        "/hand/model": "foxglove.SceneUpdate", "/human/landmarks": "foxglove.SceneUpdate",
        "/camera/top": "foxglove.CompressedImage", "/joints/state": "orca.JointValues",
        "/joints/target": "orca.JointValues", "/log": "foxglove.Log",
    }  # fmt: skip
    (log,) = topics["/log"][2]
    assert log.message == "a warning during the run" and log.name == "orca.viz.test" and log.level == 3  # WARNING
    # each camera frame once (the sink's port and its observation carry the same frame), losslessly in PNG
    imgs = topics["/camera/top"][2]
    assert [m.format for m in imgs] == ["png"] * 3
    for m, px in zip(imgs, frames, strict=True):
        back = cv2.imdecode(np.frombuffer(m.data, np.uint8), cv2.IMREAD_COLOR)[:, :, ::-1]
        assert np.array_equal(back, px)
    # the hand model: one entity per link for the state and for the ghost, in frames the transforms provide
    from orca.viz.scene import load_scene

    scene = load_scene("right")
    model = topics["/hand/model"][2]
    ids = {e.id for m in model for e in m.entities}
    assert ids >= {f"state/{lk}" for lk in {v.link for v in scene.visuals}}
    assert any(e.id.startswith("target/") and e.cubes and e.cubes[0].color.a < 0.5 for m in model for e in m.entities)
    tf_children = {t.child_frame_id for m in topics["/tf"][2] for t in m.transforms}
    assert {f"state/{lk}" for lk in scene.links} <= tf_children and "human" in tf_children
    # the target pose: index_mcp rotates by the commanded angle; unset joints keep the neutral pose
    joint = next(j for j in scene.joints if j.name == "index_mcp")
    last = [t for m in topics["/tf"][2] for t in m.transforms if t.child_frame_id == f"target/{joint.child}"][-1]
    from scipy.spatial.transform import Rotation

    rel = Rotation.from_matrix(joint.origin[:3, :3]).inv() * Rotation.from_quat(
        [last.rotation.x, last.rotation.y, last.rotation.z, last.rotation.w])  # fmt: skip
    assert np.isclose(abs(rel.magnitude()), 0.5, atol=1e-6)
    # landmarks: 21 spheres and every MediaPipe bone as a line segment, in the human frame
    lm = topics["/human/landmarks"][2][-1].entities[0]
    assert lm.frame_id == "human" and len(lm.spheres) == 21 and len(lm.lines[0].points) == 2 * len(HAND_BONES)
    # joints plottable by name
    st = topics["/joints/state"][2]
    assert len(st) == 6 and np.isclose(st[-1]["index_mcp"], 0.1) and st[-1]["stream"] == "sink.observation"
    assert topics["/joints/target"][2][-1]["index_mcp"] == pytest.approx(0.5)
    # orca JSON observation carries no pixels (images only once, on /camera/top)
    assert "data" not in json.dumps(topics["sink.observation"][2][0])
    assert rec.stats()["dropped"] == 0


def test_jpeg_is_smaller_than_legacy_base64_json(tmp_path):
    fox, _, _ = _feed(tmp_path)
    legacy_dir = tmp_path / "legacy"
    legacy_dir.mkdir()
    legacy, _, _ = _feed(legacy_dir, format="json", compression="none")
    topics = _read(fox)
    assert all(m.format == "jpeg" for m in topics["/camera/top"][2])
    assert "/tf" not in _read(legacy)
    assert fox.stat().st_size < legacy.stat().st_size / 2  # each frame once, compressed, versus twice in base64


@pytest.mark.parametrize("fmt", ["foxglove", "json"])
def test_replay_plays_the_new_and_the_legacy_files(tmp_path, fmt):
    path = tmp_path / "run.mcap"
    cfg = compose(["source=synthetic", "sink=mock", "recorder=mcap", f"recorder.path={path}", f"recorder.format={fmt}",
                   "pipeline.deterministic=true", "pipeline.duration_s=1"])  # fmt: skip
    build_pipeline(cfg).run()
    _, hands = read_messages(path, "source.hand")
    out = tmp_path / "again.mcap"
    cfg = compose(["source=replay", f"source.path={path}", "sink=mock", "recorder=mcap", f"recorder.path={out}",
                   "pipeline.deterministic=true", "pipeline.duration_s=null"])  # fmt: skip
    r = build_pipeline(cfg).run()
    assert r.stop_reason == "source 'replay' finished"
    _, again = read_messages(out, "source.hand")
    assert [m[2] for m in again] == [m[2] for m in hands]


def test_layout_opens_the_3d_view_cameras_and_plots_on_topics_the_recorder_writes():
    from pathlib import Path

    from orca.viz import foxglove_msgs as fm

    layout = json.loads((Path(__file__).resolve().parents[2] / "docs" / "foxglove_layout.json").read_text())
    panels = layout["configById"]
    assert {p.split("!")[0] for p in panels} >= {"3D", "Image", "Plot"}
    assert set(panels["3D!hand"]["topics"]) == {fm.MODEL, fm.LANDMARKS}
    assert {panels[p]["imageMode"]["imageTopic"] for p in panels if p.startswith("Image!")} == {
        fm.camera_topic("top"), fm.camera_topic("wrist")}  # fmt: skip
    from orca.core.joints import JOINT_NAMES

    for p in panels["Plot!joints"]["paths"]:
        topic, field = p["value"].split(".")
        assert topic in (fm.JOINTS_STATE, fm.JOINTS_TARGET) and field in JOINT_NAMES
    placed = json.dumps(layout["layout"])
    assert all(f'"{p}"' in placed for p in panels)


def test_a_failing_writer_stops_the_run_with_one_line(tmp_path):
    import time

    from orca.core.hand_model import default_hand_model
    from orca.errors import OrcaError

    rec = McapRecorder(McapConfig(path=str(tmp_path / "f.mcap"), chunk_size=1024),
                       RunContext(hand=default_hand_model()))  # fmt: skip
    rec.start()
    rec._writer._fh.close()  # the file goes away under the writer (a disk error)
    q = OrcaJointPositions.from_dict({"wrist": 0.1})
    with pytest.raises(OrcaError, match="writing .*f.mcap failed"):
        for k in range(200):
            rec.record("source.joints", q, 0.01 * k)
            time.sleep(0.005)
    with pytest.raises(OrcaError, match="failed"):
        rec.stop()
