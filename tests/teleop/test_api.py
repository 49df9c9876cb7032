"""The teleop Python API (orca.teleop: run, run_local, OrcaHandSink, OrcaHandSimSink; MediaPipePublisher)."""

from __future__ import annotations

import time

import numpy as np
import pytest

import orca.teleop as teleop
from orca.api.teleop import MockHandSink, override
from orca.errors import OrcaError

from .helpers import TEST_RETARGETER, run_while, server_ready, wait_for


def test_public_names_resolve():
    for name in ("run", "run_local", "OrcaHandSink", "OrcaHandSimSink", "MediaPipePublisher"):
        assert getattr(teleop, name) is not None
    from orca.teleop.sources import MediaPipePublisher

    assert MediaPipePublisher is teleop.MediaPipePublisher
    with pytest.raises(AttributeError):
        teleop.NoSuchThing  # noqa: B018


def test_old_module_paths_reexport_the_api_layer():
    """The API moved to orca/api/ (above the components); the paths users and plugins import keep working."""
    import orca.api.publish as publish
    import orca.api.publishers as publishers
    import orca.api.teleop as api_teleop
    import orca.teleop.api as old_api
    import orca.teleop.publisher as old_publisher
    import orca.teleop.sources as old_sources

    for name in old_api.__all__:
        assert getattr(old_api, name) is getattr(api_teleop, name)
    for name in old_publisher.__all__:
        assert getattr(old_publisher, name) is getattr(publish, name)
    for name in old_sources.__all__:
        assert getattr(old_sources, name) is getattr(publishers, name)
    assert teleop.run is api_teleop.run and teleop.OrcaHandSimSink is api_teleop.OrcaHandSimSink


def test_sinks_are_config_overrides():
    assert teleop.OrcaHandSink().overrides() == ["sink=real"]
    assert teleop.OrcaHandSink(hand="feetech", side="left", port="/dev/ttyUSB0").overrides() == [
        "hand=feetech", "sink=real", "sink.port=/dev/ttyUSB0", "hand.side=left"]  # fmt: skip
    assert teleop.OrcaHandSimSink(env_name="left").overrides() == ["sink=sim", "hand.side=left"]
    with pytest.raises(OrcaError, match="'right' or 'left'"):
        teleop.OrcaHandSimSink(env_name="up")
    assert override("source.token", "a b'c") == "source.token='a b\\'c'"
    assert override("x", None) == "x=null" and override("x", True) == "x=true" and override("x", 0.5) == "x=0.5"


def test_run_is_the_grpc_pipeline_and_run_local_the_webcam_one(video_path, model_path, monkeypatch):
    """run()/run_local() compose the pipelines `orca run` would and run them (here until the test has seen
    commands, not for a fixed time: the wrappers' run is intercepted at orca.runner.run_config)."""
    import orca.runner
    from orca.pipeline import build_pipeline
    from orca.teleop.landmarks import hand_frame
    from orca.teleop.link import HandStreamClient
    from orca.teleop.simulate import mediapipe_local

    def drive_grpc(pipeline):
        src = pipeline.nodes["source"]
        assert wait_for(lambda: server_ready(src), 20)
        client = HandStreamClient(f"127.0.0.1:{src.port}")
        client.start()
        try:
            assert client.connected.wait(20)
            for i in range(20):
                client.publish(hand_frame(mediapipe_local(i / 20), "right", source="t", source_time=time.time(),
                                          receive_time=0))  # fmt: skip
                time.sleep(0.02)
            assert wait_for(lambda: pipeline.nodes["sink"].stats()["commands"] >= 5, 20)
        finally:
            client.stop()

    def drive_webcam(pipeline):
        assert wait_for(lambda: pipeline.nodes["sink"].stats().get("commands", 0) >= 5, 60)

    seen = {}

    def fake_run_config(cfg, status=True):
        seen["cfg"] = cfg
        drive = drive_grpc if cfg.source.type == "grpc" else drive_webcam
        return run_while(build_pipeline(cfg), drive)[0]

    monkeypatch.setattr(orca.runner, "run_config", fake_run_config)
    r = teleop.run(MockHandSink(), port=0, retargeter="none", status=False,
                   overrides=["retargeter=none", f"retargeter.type={TEST_RETARGETER}"])  # fmt: skip
    assert seen["cfg"].source.host == "127.0.0.1" and seen["cfg"].sink.type == "mock"
    assert r.node("source").component == "grpc" and r.node("sink").extra["commands"] >= 5
    r = teleop.run_local(MockHandSink(), show_video=False, camera=str(video_path), retargeter="none",
                         status=False, overrides=["retargeter=none", f"retargeter.type={TEST_RETARGETER}"])  # fmt: skip
    assert seen["cfg"].source.preview is False and seen["cfg"].source.camera == str(video_path)
    assert r.node("source").component == "webcam" and r.node("sink").extra["commands"] >= 5


def test_mediapipe_publisher_streams_to_the_robot(video_path, model_path, ctx):
    from orca.sources.grpc import GrpcSource

    robot = GrpcSource(GrpcSource.Config(port=0), ctx)
    robot.start()
    try:
        pub = teleop.MediaPipePublisher(server_address=f"127.0.0.1:{robot.port}", camera=str(video_path))
        stats = pub.run(max_frames=10)
        assert stats["published"] == 10
        assert wait_for(lambda: robot.stats().get("frames", 0) >= 1)
        assert robot.stats()["dropped"] == 0
    finally:
        robot.stop()


def test_sink_object_drives_a_hand_directly_and_steps_a_policy():
    from orca.core.types import OrcaJointPositions

    class Policy:
        def __init__(self):
            self.seen = []

        def select_action(self, observation, task=None):
            self.seen.append((observation.state, task))
            return OrcaJointPositions.from_dict({"index_mcp": 0.4 + 0.1 * len(self.seen)})

    sink = MockHandSink()
    with pytest.raises(OrcaError, match="connect"):
        sink.send(OrcaJointPositions.from_dict({"index_mcp": 0.1}))
    with sink:
        policy = Policy()
        for _ in range(3):
            obs = sink.step_policy(policy, task="rotate the cube")
        assert [t for _, t in policy.seen] == ["rotate the cube"] * 3
        assert np.isclose(obs.state["index_mcp"], 0.7) and obs.action["index_mcp"] == pytest.approx(0.7)
