"""Teleop sources inside the real pipeline (what `orca run source=… sink=mock` builds): streams in, commands out,
bad input in the middle of a session dropped and counted while the hand holds its last good command."""

from __future__ import annotations

import asyncio
import json

import aiohttp
import numpy as np

from orca.config import compose
from orca.pipeline import build_pipeline
from orca.teleop.simulate import webxr_message

from .helpers import TEST_RETARGETER, run_while, server_ready, wait_for

PIPE = ["retargeter=none", f"retargeter.type={TEST_RETARGETER}", "sink=mock", "pipeline.status=false"]


def test_quest_session_with_bad_input_keeps_running_and_holds_the_last_command():
    pipeline = build_pipeline(compose(["source=quest", "source.port=0", *PIPE, "pipeline.rate_hz=100"]))
    src, sink = pipeline.nodes["source"], pipeline.nodes["sink"]
    commands: list = []
    held: list = []

    async def operator():
        async with aiohttp.ClientSession() as s:
            async with s.ws_connect(src.ws_url) as ws:
                for i in range(90):  # one second of a 90 Hz session
                    await ws.send_str(webxr_message(i / 90, seq=i))
                    await asyncio.sleep(1 / 90)
                await asyncio.to_thread(wait_for, lambda: src.stats().get("frames", 0) >= 90, 10)
                await asyncio.sleep(0.1)
                commands.append(sink.last_command)
                # then garbage: malformed, NaN, wrong lengths, a flood of junk, and a dropped connection
                await ws.send_str("{oops")
                await ws.send_str(webxr_message(2.0).replace('"timestamp_ms": 2000.0', '"timestamp_ms": Infinity'))
                short = json.loads(webxr_message(2.1))
                short["hands"]["right"]["joints"] = short["hands"]["right"]["joints"][:-1]
                await ws.send_str(json.dumps(short))
                for _ in range(300):
                    await ws.send_str('{"type": "telemetry", "v": 1, "hands": 5}')
            await asyncio.sleep(0.3)
            commands.append(sink.last_command)
            held.append(sink.hand.get_joint_positions_array())  # where the hand is while the session goes on

    def session(_):
        assert wait_for(lambda: server_ready(src), 20)
        asyncio.run(operator())
        assert wait_for(lambda: src.stats().get("disconnects", 0) >= 1, 10)

    report, _ = run_while(pipeline, session)
    s = report.node("source").extra
    assert s["frames"] >= 85 and s["connections"] == 1 and s["disconnects"] == 1
    assert s["dropped_malformed"] >= 1 and s["dropped_nan"] == 1 and s["dropped_shape"] == 1
    assert s["dropped_malformed"] + s.get("dropped_flood", 0) >= 300
    assert report.node("sink").extra["commands"] >= 60
    before, after = commands
    assert before is not None and before == after == sink.last_command  # nothing bad reached the hand
    q = held[0]  # and the hand sits at that command
    np.testing.assert_allclose(q[[sink.hand.model.joints.index(j) for j in before.names]],
                               [before[j] for j in before.names], atol=1e-9)  # fmt: skip
    assert report.stop_reason == "the test's session ended"


def test_video_pipeline_runs_deterministically_to_the_end_of_the_clip(video_path, model_path):
    cfg = compose(["source=video", f"source.path={video_path}", "source.every_nth=20", *PIPE,
                   "pipeline.deterministic=true", "pipeline.duration_s=null"])  # fmt: skip
    report = build_pipeline(cfg).run()
    assert "finished" in report.stop_reason
    s = report.node("source").extra
    assert s["frames"] == 32 and s["published"] >= 31  # 621 frames, one in 20
    assert report.node("sink").extra["commands"] == s["published"]


def test_grpc_source_without_a_publisher_idles_safely():
    pipeline = build_pipeline(compose(["source=grpc", "source.port=0", *PIPE]))
    report = pipeline.run(max_ticks=50)
    s = report.node("source").extra
    assert s["link_up"] == 0.0 and s.get("frames", 0) == 0
    assert report.node("sink").extra["commands"] == 0 and report.ticks == 50


def test_video_drives_the_simulated_hand(video_path, model_path):
    """`orca run source=video … sink=sim`: the teleop chain ends in MuJoCo (headless)."""
    cfg = compose(["source=video", f"source.path={video_path}", "source.every_nth=60", *PIPE[:2], "sink=sim",
                   "pipeline.status=false", "pipeline.deterministic=true", "pipeline.duration_s=null"])  # fmt: skip
    report = build_pipeline(cfg).run()
    sink = report.node("sink").extra
    assert "finished" in report.stop_reason
    assert sink["commands"] == report.node("source").extra["published"] >= 10 and sink["physics_steps"] > 0
