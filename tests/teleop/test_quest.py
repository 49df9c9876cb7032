"""source=quest through a real WebSocket: a client sends WebXR telemetry JSON as the page does."""

from __future__ import annotations

import asyncio
import json
import time

import aiohttp
import numpy as np
import pytest

from orca.core.frames import to_wrist_frame
from orca.sources.quest import QuestSource
from orca.teleop.landmarks import hand_frame, webxr_to_mediapipe
from orca.teleop.simulate import OperatorHand, webxr_message

from .helpers import check_hand_frame, read_until, wait_for


@pytest.fixture
def quest(ctx):
    src = QuestSource(QuestSource.Config(port=0, max_rate_hz=1000), ctx)
    src.start()
    yield src
    src.stop()


def _send(url: str, messages: list, *, period: float = 0.0, binary: bytes | None = None) -> None:
    async def go():
        async with aiohttp.ClientSession() as s, s.ws_connect(url) as ws:
            for m in messages:
                await ws.send_str(m)
                if period:
                    await asyncio.sleep(period)
            if binary is not None:
                await ws.send_bytes(binary)
            await asyncio.sleep(0.05)

    asyncio.run(go())


def test_page_and_status_are_served_uncached(quest):
    async def go():
        async with aiohttp.ClientSession() as s:
            for path, kind in (("", "text/html"), ("app.js", "text/javascript"), ("style.css", "text/css")):
                async with s.get(quest.server.base_url + path) as r:
                    assert r.status == 200 and r.content_type == kind
                    assert r.headers["Cache-Control"] == "no-store"
            async with s.get(quest.server.endpoint("status")) as r:
                body = await r.json()
                assert body["source"] == "quest" and body["dropped"] == 0
            async with s.post(quest.server.endpoint("log"), json={"level": "error", "message": "boom"}) as r:
                assert r.status == 204
            async with s.post(quest.server.endpoint("log"), data=b"not json") as r:
                assert r.status == 400

    asyncio.run(go())
    assert quest.stats()["client_error"] == 1 and quest.stats()["dropped_bad_log"] == 1


def test_telemetry_becomes_handframes_with_wrist_pose(quest):
    t = 0.37
    _send(quest.ws_url, [webxr_message(t, sides=("right", "left"))])
    (frame,) = read_until(quest, 1)
    check_hand_frame(frame, source="quest", wrist_pose=True, now_wall=time.time())
    joints, m = OperatorHand("right").world_25(t)
    expect = hand_frame(webxr_to_mediapipe(joints), "right", source="", source_time=0, receive_time=0)
    np.testing.assert_allclose(frame.landmarks, expect.landmarks, atol=2e-5)  # 6-decimal JSON
    np.testing.assert_allclose(frame.wrist_pose.position, m[:3, 3], atol=1e-6)
    assert frame.wrist_pose.frame == "operator"
    # its rotation is the HandFrame's own axes in the world (the same meaning for every device)
    r = to_wrist_frame(webxr_to_mediapipe(joints))[1]
    np.testing.assert_allclose(frame.wrist_pose.matrix()[:3, :3], r, atol=1e-5)
    s = quest.stats()
    assert s["frames"] == 2 and s["other_hand"] == 1  # the left hand is decoded, not published by a right source


def test_a_stream_keeps_only_the_newest_frame(quest):
    msgs = [webxr_message(i / 90, seq=i) for i in range(45)]
    _send(quest.ws_url, msgs)
    assert wait_for(lambda: quest.stats().get("frames", 0) == 45)
    frames = read_until(quest, 1)
    newest = OperatorHand("right").world_25(44 / 90)[1][:3, 3]
    np.testing.assert_allclose(frames[0].wrist_pose.position, newest, atol=1e-6)  # the last one sent
    assert quest.read() is None  # nothing stale replayed
    assert quest.stats()["superseded"] >= 40


def test_session_change_and_recenter_bump_the_epoch(quest):
    wall = time.time() * 1000
    _send(quest.ws_url, [webxr_message(0.0, session_epoch=11, client_wall_ms=wall)])
    assert read_until(quest, 1)[0].epoch == 0
    recenter = json.dumps({"type": "event", "v": 1, "event": "recenter", "session_epoch": 11, "client_wall_ms": wall})
    _send(quest.ws_url, [recenter, webxr_message(0.1, session_epoch=11)])
    assert read_until(quest, 1)[0].epoch == 1
    _send(quest.ws_url, [webxr_message(0.0, session_epoch=12)])  # a new XR session, its clock restarting at 0
    assert read_until(quest, 1)[0].epoch == 2
    assert quest.stats()["event_recenter"] == 1


def test_out_of_order_and_late_frames_are_dropped(quest):
    now = time.time() * 1000
    _send(quest.ws_url, [
        webxr_message(1.0, client_wall_ms=now),
        webxr_message(0.5, client_wall_ms=now + 1),           # older XR time within the same session
        webxr_message(1.0, client_wall_ms=now + 2),           # duplicate
        webxr_message(1.1, client_wall_ms=now - 400),         # sent 400 ms before a message that already came
    ])  # fmt: skip
    assert wait_for(lambda: quest.stats().get("messages", 0) == 4)
    s = quest.stats()
    assert s["frames"] == 1 and s["dropped_out_of_order"] == 2 and s["dropped_stale"] == 1


def test_bad_input_is_dropped_and_counted_and_the_server_keeps_serving(quest):
    good = json.loads(webxr_message(0.2))
    nan_text = webxr_message(0.3).replace('"timestamp_ms": 300.0', '"timestamp_ms": NaN')
    short = dict(
        good,
        timestamp_ms=400.0,
        hands={"right": dict(good["hands"]["right"], joints=good["hands"]["right"]["joints"][:21])},
    )
    null_joint = json.loads(webxr_message(0.5))
    null_joint["hands"]["right"]["joints"][3][1] = None
    flat = dict(good, timestamp_ms=600.0, hands={"right": dict(good["hands"]["right"], joints=[0.0] * 75)})
    bad_side = dict(good, timestamp_ms=700.0, hands={"middle": good["hands"]["right"]})
    collapsed = json.loads(webxr_message(0.8))
    collapsed["hands"]["right"]["joints"] = [[0.1, 1.0, -0.3]] * 25
    _send(quest.ws_url, [
        "{not json", "[]", '{"type": 3}', json.dumps({"type": "telemetry", "v": 2}), json.dumps({"type": "gossip"}),
        nan_text, json.dumps(short), json.dumps(null_joint), json.dumps(flat), json.dumps(bad_side),
        json.dumps(collapsed), json.dumps({"type": "event", "v": 1, "event": "explode"}),
    ], binary=b"\x00\x01")  # fmt: skip
    assert wait_for(lambda: quest.stats().get("disconnects", 0) >= 1)
    s = quest.stats()
    assert s["dropped_malformed"] == 5 and s["dropped_version"] == 1 and s["dropped_unknown_type"] == 1
    assert s["dropped_nan"] == 1 and s["dropped_shape"] == 2 and s["dropped_degenerate"] == 1
    assert s["dropped_unknown_event"] == 1 and s["dropped_binary"] == 1
    assert s.get("frames", 0) == 0
    _send(quest.ws_url, [webxr_message(2.0, session_epoch=99)])  # and it still works
    check_hand_frame(read_until(quest, 1)[0])


def test_oversize_messages_and_floods_are_refused(ctx):
    src = QuestSource(QuestSource.Config(port=0, max_message_bytes=4096, max_rate_hz=50), ctx)
    src.start()
    try:
        _send(src.ws_url, ["x" * 10_000])
        assert wait_for(lambda: src.stats().get("disconnects", 0) >= 1)
        t0 = time.time() * 1000
        _send(src.ws_url, [webxr_message(i / 1000, seq=i, client_wall_ms=t0 + i) for i in range(300)])
        assert wait_for(lambda: src.stats().get("messages", 0) + src.stats().get("dropped_flood", 0) >= 300)
        s = src.stats()
        assert s["dropped_flood"] > 200 and s["frames"] < 100
        assert s["connection_errors"] >= 1 or s["dropped_oversize"] >= 1
    finally:
        src.stop()


def test_busy_port_is_one_clear_line(quest, ctx):
    from orca.errors import OrcaError

    other = QuestSource(QuestSource.Config(port=quest.server.port), ctx)
    with pytest.raises(OrcaError, match="pass another source.port"):
        other.start()


def test_https_for_wifi_headsets(ctx, tmp_path):
    import shutil
    import ssl
    import subprocess

    from orca.errors import OrcaError

    if shutil.which("openssl") is None:
        pytest.skip("openssl is not installed: cannot make a test certificate")
    cert, key = tmp_path / "cert.pem", tmp_path / "key.pem"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj", "/CN=localhost",
                    "-keyout", str(key), "-out", str(cert)], check=True, capture_output=True, timeout=60)  # fmt: skip
    src = QuestSource(QuestSource.Config(port=0, certfile=str(cert), keyfile=str(key)), ctx)
    src.start()
    try:
        assert src.url.startswith("https://localhost:") and src.ws_url.startswith("wss://localhost:")
        tls = ssl.create_default_context(cafile=str(cert))

        async def go():
            async with aiohttp.ClientSession() as s:
                async with s.get(src.url, ssl=tls) as r:
                    assert r.status == 200
                async with s.ws_connect(src.ws_url, ssl=tls) as ws:
                    await ws.send_str(webxr_message(0.1))
                    await asyncio.sleep(0.05)

        asyncio.run(go())
        check_hand_frame(read_until(src, 1)[0])
    finally:
        src.stop()
    bad = QuestSource(QuestSource.Config(port=0, certfile=str(tmp_path / "missing.pem")), ctx)
    with pytest.raises(OrcaError, match="certfile"):
        bad.start()
