"""The live views started on loopback, fed, and read by a client: Foxglove over its WebSocket protocol, Rerun
over its gRPC server's port and into a .rrd."""

import json
import os
import socket
import struct
import subprocess
import time
from pathlib import Path

import numpy as np
import pytest

from orca.config import compose
from orca.core.hand_model import default_hand_model
from orca.core.types import HandFrame, Image, Observation, OrcaJointPositions
from orca.errors import ConfigError
from orca.pipeline import build_pipeline
from orca.pipeline.component import RunContext

pytest.importorskip("foxglove")


def _values(k: int):
    t = 0.01 * k
    q = OrcaJointPositions.from_array(np.full(17, 0.01 * k), rom="clamp")
    img = Image("wrist", np.full((32, 40, 3), k, np.uint8), time=t)
    pts = np.random.default_rng(k).normal(0, 0.03, (21, 3))
    return [
        ("source.hand", HandFrame(landmarks=pts, handedness="right", source_time=t, receive_time=t)),
        ("retargeter.joints", q),
        ("sink.observation", Observation(state=q, images={"wrist": img}, time=t)),
    ]


def _rrd_print(path: Path) -> str:
    import rerun_cli

    cli = Path(rerun_cli.__file__).parent / "rerun"  # the bundled CLI binary (python -m rerun costs seconds)
    return subprocess.run([str(cli), "rrd", "print", str(path)], capture_output=True, text=True, timeout=60, check=True,
                          env={**os.environ, "RERUN_ANALYTICS": "false"}).stdout  # fmt: skip


def _rrd_entities(path: Path) -> set[str]:
    return {line.split(" - ")[1].strip() for line in _rrd_print(path).splitlines()
            if line.startswith("Chunk(") and " - " in line}  # fmt: skip


def test_foxglove_server_streams_the_scene_to_a_client():
    from websockets.sync.client import connect

    from orca.viz.foxglove import FoxgloveView, FoxgloveViewConfig

    view = FoxgloveView(FoxgloveViewConfig(port=0, max_hz=200), RunContext(hand=default_hand_model()))
    view.node_name = "viz"
    view.start()
    try:
        for k in range(3):  # channels are advertised once they exist
            for stream, v in _values(k):
                view.record(stream, v, 0.01 * k)
        time.sleep(0.3)
        with connect(f"ws://127.0.0.1:{view.port}", subprotocols=["foxglove.sdk.v1", "foxglove.websocket.v1"],
                     open_timeout=5) as ws:  # fmt: skip
            channels = {}
            deadline = time.monotonic() + 5
            while time.monotonic() < deadline and not {"/tf", "/camera/wrist", "/joints/state"} <= set(channels):
                msg = json.loads(ws.recv(timeout=5))
                if msg.get("op") == "advertise":
                    channels.update({c["topic"]: c for c in msg["channels"]})
            assert channels["/tf"]["schemaName"] == "foxglove.FrameTransforms"
            assert channels["/camera/wrist"]["schemaName"] == "foxglove.CompressedImage"
            assert channels["/human/landmarks"]["schemaName"] == "foxglove.SceneUpdate"
            ws.send(json.dumps({"op": "subscribe", "subscriptions": [
                {"id": 7, "channelId": channels["/joints/state"]["id"]}]}))  # fmt: skip
            got = None
            for k in range(3, 60):
                for stream, v in _values(k):
                    view.record(stream, v, 0.01 * k)
                try:
                    frame = ws.recv(timeout=0.05)
                except TimeoutError:
                    continue
                if isinstance(frame, bytes) and frame[0] == 1:  # MessageData: op, subscription id, log time, data
                    (sub,) = struct.unpack_from("<I", frame, 1)
                    got = (sub, json.loads(frame[13:]))
                    break
            assert got is not None and got[0] == 7
            assert got[1]["stream"] == "sink.observation" and len([k for k in got[1] if k != "stream"]) == 17
    finally:
        view.stop()
    assert view.stats()["sent"] > 0


def test_foxglove_refuses_a_non_loopback_host():
    with pytest.raises(ConfigError, match="loopback only"):
        build_pipeline(compose(["source=poses", "sink=mock", "viz=foxglove", "viz.host=0.0.0.0"]))


def test_rerun_saves_the_scene_beside_a_file_recorder(tmp_path, capsys):
    rrd, mcap = tmp_path / "live.rrd", tmp_path / "run.mcap"
    r = build_pipeline(compose(["source=synthetic", "sink=mock", "viz=rerun", "viz.mode=save", f"viz.path={rrd}",
                                "recorder=mcap", f"recorder.path={mcap}", "pipeline.deterministic=true",
                                "pipeline.duration_s=0.5"])).run()  # fmt: skip
    assert r.node("viz").extra["logged"] > 0 and mcap.is_file()
    assert f"wrote {rrd}" in capsys.readouterr().err
    out = _rrd_print(rrd)
    for entity, column in [("/hand/state/box", "Boxes3D:centers"),
                           ("/hand/target/cylinder", "Cylinders3D:quaternions"),
                           ("/human/landmarks", "Points3D:positions"),
                           ("/joints/state", "Scalars:scalars")]:  # fmt: skip
        assert any(f"- {entity} -" in line and column in line for line in out.splitlines()), entity


def test_live_views_get_the_runs_latencies_once_a_period(tmp_path):
    rrd = tmp_path / "lat.rrd"
    r = build_pipeline(compose(["source=poses", "sink=mock", "viz=rerun", "viz.mode=save", f"viz.path={rrd}",
                                "pipeline.duration_s=2.5", "pipeline.status=false"])).run()  # fmt: skip
    assert r.ticks > 20  # the report reaches the view once a second (status period)
    assert {"/latency/tick_p99", "/latency/sink"} <= _rrd_entities(rrd)


def test_rerun_streams_to_a_viewer_on_loopback():
    """mode=connect dials the viewer's address: a listener standing in for the viewer sees the connection."""
    from orca.viz.rerun import RerunView, RerunViewConfig

    with socket.socket() as srv:
        srv.bind(("127.0.0.1", 0))
        srv.listen(1)
        srv.settimeout(10)
        port = srv.getsockname()[1]
        view = RerunView(RerunViewConfig(mode="connect", url=f"rerun+http://127.0.0.1:{port}/proxy"),
                         RunContext(hand=default_hand_model()))  # fmt: skip
        view.node_name = "viz"
        view.start()
        try:
            for k in range(3):
                for stream, v in _values(k):
                    view.record(stream, v, 0.01 * k)
            conn, _ = srv.accept()
            conn.settimeout(10)
            assert conn.recv(64)  # the client speaks first (HTTP/2 preface)
            conn.close()  # the "viewer" goes away mid-run: stopping must still succeed
        finally:
            view.stop()
    assert view.stats()["logged"] > 0
