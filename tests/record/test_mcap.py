import numpy as np
import pytest

from orca.config import compose
from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions, Pose
from orca.pipeline import build_pipeline
from orca.schema.codec import CODECS, codec_for
from orca.sources.replay import read_messages


def _values():
    from orca.sources.synthetic import HandPose, landmarks

    j = OrcaJointPositions.from_dict({"index_mcp": 0.3, "wrist": -0.2})
    h = HandFrame(landmarks=landmarks(HandPose.open()), handedness="left", source_time=1.5, receive_time=1.6,
                  wrist_pose=Pose([0.1, 1.0, -0.3], [0.9, 0.1, 0.2, 0.3], frame="operator"), source="x", epoch=2,
                  forearm=[0.0, 0.9, 0.1])  # fmt: skip
    img = Image(camera="top", pixels=np.arange(4 * 5 * 3, dtype=np.uint8).reshape(4, 5, 3))
    obs = Observation(state=j, action=j, task="rotate the cube", images={"top": img}, extras={"cube": [1.0, 2.0]})
    return j, h, img, obs


def test_every_stream_type_round_trips():
    j, h, img, obs = _values()
    assert codec_for(j).decode_bytes(codec_for(j).encode_bytes(j, 1.0)) == j
    h2 = codec_for(h).decode_bytes(codec_for(h).encode_bytes(h, 1.0))
    assert np.allclose(h2.landmarks, h.landmarks) and h2.handedness == "left" and h2.epoch == 2
    assert np.allclose(h2.wrist_pose.quaternion, h.wrist_pose.quaternion) and np.allclose(h2.forearm, h.forearm)
    img2 = codec_for(img).decode_bytes(codec_for(img).encode_bytes(img, 1.0))
    assert np.array_equal(img2.pixels, img.pixels)
    o2 = codec_for(obs).decode_bytes(codec_for(obs).encode_bytes(obs, 2.0))
    assert o2.state == j and o2.task == "rotate the cube" and o2.extras["cube"].tolist() == [1.0, 2.0]
    assert {c.schema_name for c in CODECS} >= {"orca.HandFrame", "foxglove.RawImage"}


def _record(tmp_path, extra=()):
    path = tmp_path / "run.mcap"
    cfg = compose(["source=poses", "retargeter=none", "sink=mock", "recorder=mcap", f"recorder.path={path}",
                   "recorder.chunk_size=4096", "pipeline.deterministic=true",
                   "pipeline.duration_s=2", *extra])  # fmt: skip
    build_pipeline(cfg).run()
    return path


def test_recording_has_schemas_and_every_stream(tmp_path):
    path = _record(tmp_path)
    from mcap.reader import make_reader

    with open(path, "rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        # the pipeline's own streams (what replay plays); the viewer's topics start with '/' (tests/viz)
        topics = {c.topic: summary.schemas[c.schema_id].name for c in summary.channels.values()
                  if not c.topic.startswith("/")}  # fmt: skip
        assert topics == {"source.joints": "orca.JointPositions", "sink.observation": "orca.Observation"}
        counts = summary.statistics.channel_message_counts
        by_topic = {summary.channels[c].topic: n for c, n in counts.items() if summary.channels[c].topic in topics}
    assert by_topic == {"source.joints": 100, "sink.observation": 200}  # poses at 50 Hz, sink at 100 Hz, 2 s


def test_replay_reproduces_the_recorded_stream(tmp_path):
    path = _record(tmp_path)
    _, msgs = read_messages(path, "source.joints")
    recorded = [codec_for(OrcaJointPositions.from_dict({"wrist": 0})).decode_bytes(m[2]) for m in msgs]
    out = tmp_path / "replayed.mcap"
    cfg = compose(["source=replay", f"source.path={path}", "retargeter=none", "sink=mock", "recorder=mcap", f"recorder.path={out}",
                   "pipeline.deterministic=true", "pipeline.duration_s=null"])  # fmt: skip
    report = build_pipeline(cfg).run()
    assert report.stop_reason == "source 'replay' finished"
    _, msgs2 = read_messages(out, "source.joints")
    replayed = [codec_for(recorded[0]).decode_bytes(m[2]) for m in msgs2]
    assert replayed == recorded  # original timing at 1x: every message, in order
    # timing: the replayed stream keeps the 50 Hz spacing of the original
    t = np.array([m[1] for m in msgs2]) * 1e-9
    assert np.allclose(np.diff(t), 0.02, atol=1e-6)


def test_replay_as_fast_as_possible_and_killed_recordings(tmp_path):
    path = _record(tmp_path)
    cut = tmp_path / "killed.mcap"
    data = path.read_bytes()
    cut.write_bytes(data[: int(len(data) * 0.7)])  # a recording whose process was killed: no summary, no footer
    topics, msgs = read_messages(cut)
    assert "source.joints" in topics and len(msgs) > 0
    cfg = compose(["source=replay", f"source.path={path}", "source.speed=0", "retargeter=none", "sink=mock",
                   "pipeline.deterministic=true",
                   "pipeline.duration_s=null"])  # fmt: skip
    r = build_pipeline(cfg).run()
    assert r.ticks == 100  # one message per tick


def test_replay_bad_inputs(tmp_path):
    from orca.errors import OrcaError

    junk = tmp_path / "junk.mcap"
    junk.write_bytes(b"not an mcap at all")
    with pytest.raises(OrcaError, match="not a readable MCAP file"):
        build_pipeline(compose(["source=replay", f"source.path={junk}"]))
    path = _record(tmp_path)
    with pytest.raises(OrcaError, match="'x.y' is not a playable stream of run.mcap; it has source.joints"):
        build_pipeline(compose(["source=replay", f"source.path={path}", "source.stream=x.y"]))
