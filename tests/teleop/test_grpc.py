"""The operator → robot link: gRPC publisher and source, in one process and across two."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import grpc
import numpy as np
import pytest

from orca.errors import OrcaError
from orca.sources.grpc import GrpcSource
from orca.teleop import link
from orca.teleop.landmarks import hand_frame
from orca.teleop.proto import hand_stream_pb2_grpc
from orca.teleop.simulate import mediapipe_local

from .helpers import TEST_RETARGETER, check_hand_frame, read_until, wait_for

ROOT = Path(__file__).resolve().parents[2]


def _frame(curl=0.4, side="right", t=None):
    lm = mediapipe_local(curl) * ([1, 1, 1] if side == "right" else [-1, 1, 1])
    return hand_frame(lm, side, source="webcam", source_time=time.time() if t is None else t, receive_time=0.0)


@pytest.fixture
def robot(ctx):
    src = GrpcSource(GrpcSource.Config(port=0, token="s3cret"), ctx)
    src.start()
    yield src
    src.stop()


def test_frames_cross_the_link_with_their_values(robot):
    client = link.HandStreamClient(f"127.0.0.1:{robot.port}", token="s3cret")
    client.start()
    try:
        assert client.connected.wait(5)
        sent = _frame(0.7)
        client.publish(sent)
        (got,) = read_until(robot, 1)
    finally:
        client.stop()
    check_hand_frame(got, source="grpc:webcam", now_wall=time.time())
    np.testing.assert_allclose(got.landmarks, sent.landmarks, atol=1e-6)  # float32 on the wire
    assert abs(got.source_time - sent.source_time) < 0.05  # same host: the clock map is (nearly) the identity
    assert robot.stats()["link_up"] == 1.0


def test_wrong_token_is_refused_with_a_clear_error(robot):
    client = link.HandStreamClient(f"127.0.0.1:{robot.port}", token="guess")
    client.start()
    try:
        assert wait_for(lambda: client.error is not None, 5)
        with pytest.raises(OrcaError, match="refused the token"):
            client.publish(_frame())
    finally:
        client.stop()
    assert robot.stats()["dropped_unauthorised"] >= 1


def test_heartbeats_keep_the_link_up_and_the_client_reconnects(ctx):
    src = GrpcSource(GrpcSource.Config(port=0, link_timeout_s=0.5), ctx)
    src.start()
    port = src.port
    client = link.HandStreamClient(f"127.0.0.1:{port}", heartbeat_s=0.05, reconnect_s=0.1)
    client.start()
    try:
        assert wait_for(lambda: src.stats().get("heartbeats", 0) >= 3, 5)
        assert src.stats()["link_up"] == 1.0
        src.stop()  # the robot restarts …
        src = GrpcSource(GrpcSource.Config(port=port), ctx)
        src.start()  # … on the same port; the client finds it again by itself
        assert wait_for(lambda: src.stats().get("streams", 0) >= 1, 10)
        client.publish(_frame())
        check_hand_frame(read_until(src, 1)[0])
        assert client.counters.get("connects") >= 2
    finally:
        client.stop()
        src.stop()


def test_invalid_and_late_frames_are_dropped(robot):
    pb = link._pb()
    channel = grpc.insecure_channel(f"127.0.0.1:{robot.port}")
    stub = hand_stream_pb2_grpc.HandStreamStub(channel)
    good = link.frame_to_proto(_frame(), 1)
    now = time.time_ns()
    short = pb.HandFrame(landmarks=[0.0] * 60, handedness="right")
    nan = pb.HandFrame(landmarks=[float("nan")] * 63, handedness="right")
    wrong_side = pb.HandFrame(landmarks=list(good.landmarks), handedness="middle")
    envelopes = [
        pb.Envelope(sent_time_ns=now, frame=good),
        pb.Envelope(sent_time_ns=now + 1000, frame=short),
        pb.Envelope(sent_time_ns=now + 2000, frame=nan),
        pb.Envelope(sent_time_ns=now + 3000, frame=wrong_side),
        pb.Envelope(sent_time_ns=now - 2_000_000_000, frame=good),  # 2 s older than the first: late
        pb.Envelope(sent_time_ns=now + 4000),  # no body
    ]
    summary = stub.Stream(iter(envelopes), metadata=((link.TOKEN_KEY, "s3cret"),), timeout=5)
    channel.close()
    assert summary.frames_received == 1 and summary.frames_dropped == 5
    s = robot.stats()
    assert s["dropped_invalid"] == 3 and s["dropped_stale"] == 1 and s["dropped_malformed"] == 1
    with pytest.raises(grpc.RpcError) as e:  # and oversized messages never reach the servicer
        ch = grpc.insecure_channel(f"127.0.0.1:{robot.port}")
        big = pb.Envelope(sent_time_ns=now, frame=pb.HandFrame(landmarks=[0.0] * 10_000))
        hand_stream_pb2_grpc.HandStreamStub(ch).Stream(iter([big]), metadata=((link.TOKEN_KEY, "s3cret"),), timeout=5)
    assert e.value.code() == grpc.StatusCode.RESOURCE_EXHAUSTED


def test_address_parsing_errors_are_one_line():
    assert link.parse_address("10.0.0.2:6000") == ("10.0.0.2", 6000)
    assert link.parse_address("robot.local") == ("robot.local", 50051)
    with pytest.raises(OrcaError, match="HOST:PORT"):
        link.parse_address("robot:abc")
    with pytest.raises(OrcaError, match="out of range"):
        link.parse_address("robot:70000")


def test_server_that_cannot_listen_says_why(ctx, robot):
    """A taken port, an unknown host and a foreign address each get their own reason and fix (not gRPC's log)."""
    cases = [
        ({"port": robot.port}, "Address already in use): pass another source.port="),
        ({"host": "no-such-host.invalid"}, "cannot resolve source.host=no-such-host.invalid"),
        ({"host": "192.0.2.1", "port": 0}, "set source.host= to an address of this machine"),
    ]
    for params, message in cases:
        src = GrpcSource(GrpcSource.Config(**params), ctx)
        with pytest.raises(OrcaError, match=re.escape(message)):
            src.start()
        src.stop()


def test_generated_code_matches_the_proto(tmp_path):
    """The shipped *_pb2.py must be what grpc_tools makes of the shipped .proto (no drift)."""
    pytest.importorskip("grpc_tools", reason="grpcio-tools (a dev dependency) is not installed")
    proto = "orca/teleop/proto/hand_stream.proto"
    subprocess.run([sys.executable, "-m", "grpc_tools.protoc", "-I.", f"--python_out={tmp_path}",
                    f"--grpc_python_out={tmp_path}", proto], cwd=ROOT, check=True)  # fmt: skip
    for name in ("hand_stream_pb2.py", "hand_stream_pb2_grpc.py"):
        fresh = (tmp_path / "orca/teleop/proto" / name).read_text()
        shipped = (ROOT / "orca/teleop/proto" / name).read_text()
        versions = ("Protobuf Python Version", "GRPC_GENERATED_VERSION")  # the generator's own version stamps
        fresh_lines = [ln for ln in fresh.splitlines() if not any(v in ln for v in versions)]
        shipped_lines = [ln for ln in shipped.splitlines() if not any(v in ln for v in versions)]
        assert fresh_lines == shipped_lines, f"{name} is stale: regenerate it (see orca/teleop/link.py)"


@pytest.mark.slow
def test_publisher_and_pipeline_in_two_processes(tmp_path):
    """`orca publish` in one process → `source=grpc` → retargeter → mock sink in this one: every frame the
    publisher sent arrives, and each becomes a command."""
    import re
    import threading

    from orca.config import compose
    from orca.pipeline import Scheduler, build_pipeline

    cfg = compose(["source=grpc", "source.port=0", "source.token=tok", "retargeter=none", f"retargeter.type={TEST_RETARGETER}",
                   "sink=mock", "pipeline.status=false", "pipeline.rate_hz=200"])  # fmt: skip
    pipeline = build_pipeline(cfg)
    sched = Scheduler(pipeline.graph, pipeline.rate_hz)
    box: dict = {}
    th = threading.Thread(target=lambda: box.setdefault("report", sched.run(duration_s=120)))
    th.start()
    src, sink = pipeline.nodes["source"], pipeline.nodes["sink"]
    try:
        assert wait_for(lambda: hasattr(src, "server") and src.server._server is not None, 20)
        env = dict(os.environ, PYTHONPATH=str(ROOT))
        pub = subprocess.run(
            [sys.executable, "-m", "orca.cli", "publish", "source=synthetic", f"to=127.0.0.1:{src.port}",
             "token=tok", "--duration", "3", "-q"],
            cwd=tmp_path, env=env, capture_output=True, text=True, timeout=120,
        )  # fmt: skip
        assert pub.returncode == 0, pub.stderr
        sent = int(re.search(r"sent (\d+)", pub.stderr).group(1))
        assert sent >= 10, pub.stderr
        assert wait_for(lambda: src.stats().get("frames", 0) >= sent, 10)
        assert wait_for(lambda: sink.stats().get("commands", 0) >= 1, 10)
    finally:
        sched.request_stop("test done")
        th.join(20)
    report = box["report"]
    s = report.node("source").extra
    assert s["frames"] == sent and s["dropped"] == 0 and s["streams_closed"] == 1
    assert report.node("sink").extra["commands"] >= 1 and sink.last_command is not None


def test_publish_command_errors_name_the_fix():
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    for args, msg in ((["publish", "source=synthetic"], "pass to=HOST:PORT"),
                      (["publish", "to=x:1", "sink=mock"], "only source.* overrides"),
                      (["publish", "source=poses", "to=127.0.0.1:1"], "gives no HandFrames")):  # fmt: skip
        p = subprocess.run([sys.executable, "-m", "orca.cli", *args], env=env, capture_output=True, text=True,
                           timeout=60, cwd=ROOT)  # fmt: skip
        assert p.returncode == 2 and msg in p.stderr and "Traceback" not in p.stderr, p.stderr
