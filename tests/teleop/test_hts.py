"""source=quest_hts: the Hand Tracking Streamer's CSV over real TCP and UDP sockets."""

from __future__ import annotations

import socket
import time

import numpy as np
import pytest

from orca.core.frames import to_wrist_frame
from orca.sources.quest_hts import QuestHTSSource
from orca.teleop._runtime import Counters
from orca.teleop.hts import HTSParser
from orca.teleop.landmarks import hand_frame, webxr_to_mediapipe
from orca.teleop.simulate import OperatorHand, hts_lines

from .helpers import check_hand_frame, read_until, wait_for


def _expected(t: float, side: str = "right"):
    joints, m = OperatorHand(side).world_25(t)
    return hand_frame(webxr_to_mediapipe(joints), side, source="", source_time=0, receive_time=0), m  # type: ignore[arg-type]


@pytest.mark.parametrize("transport", ["tcp", "udp"])
def test_csv_stream_becomes_handframes(ctx, transport):
    src = QuestHTSSource(QuestHTSSource.Config(transport=transport, port=0), ctx)
    src.start()
    try:
        kind = socket.SOCK_STREAM if transport == "tcp" else socket.SOCK_DGRAM
        with socket.socket(socket.AF_INET, kind) as s:
            s.connect(("127.0.0.1", src.port))
            s.send(hts_lines(0.25).encode() + b"\n")
            (frame,) = read_until(src, 1)
    finally:
        src.stop()
    check_hand_frame(frame, source="quest_hts", wrist_pose=True, now_wall=time.time())
    expect, m = _expected(0.25)
    np.testing.assert_allclose(frame.landmarks, expect.landmarks, atol=3e-4)  # 4-decimal CSV
    np.testing.assert_allclose(frame.wrist_pose.position, m[:3, 3], atol=1e-4)  # Unity z mirrored back
    # the wrist root pose composed with the wrist-relative landmarks: the HandFrame's axes in the world
    r = to_wrist_frame(webxr_to_mediapipe(OperatorHand().world_25(0.25)[0]))[1]
    np.testing.assert_allclose(frame.wrist_pose.matrix()[:3, :3], r, atol=3e-3)


def test_left_hand_and_split_tcp_writes(ctx):
    src = QuestHTSSource(QuestHTSSource.Config(port=0, hand="left"), ctx)
    src.start()
    try:
        with socket.create_connection(("127.0.0.1", src.port)) as s:
            data = (hts_lines(0.5, "right") + "\n" + hts_lines(0.5, "left") + "\n").encode()
            for i in range(0, len(data), 97):  # TCP may cut lines anywhere
                s.send(data[i : i + 97])
                time.sleep(0.002)
            (frame,) = read_until(src, 1)
    finally:
        src.stop()
    check_hand_frame(frame, handedness="left", source="quest_hts")
    np.testing.assert_allclose(frame.landmarks, _expected(0.5, "left")[0].landmarks, atol=3e-4)
    assert src.stats()["other_hand"] == 1


def test_headers_with_frame_and_time_and_head_pose_lines():
    c = Counters()
    p = HTSParser(c)
    wrist, lms = hts_lines(0.1).split("\n")
    t_ns = time.time_ns()
    lms = lms.replace("Right landmarks:", f"Right landmarks | f = 42 | t = {t_ns}:")
    assert p.feed_line("Head pose:, 0, 1.6, 0, 0, 0, 0, 1", time.time(), 0.0) is None
    assert p.feed_line(wrist, time.time(), 0.0) is None
    f = p.feed_line(lms, time.time(), 0.0)
    assert f is not None and f.wrist_pose is not None
    assert abs(f.source_time - t_ns * 1e-9) < 0.1
    assert c.get("head_poses") == 1 and c.get("frames") == 1
    # a landmarks line without its wrist line gives a frame with no wrist pose
    assert p.feed_line(lms, time.time(), 0.0).wrist_pose is None


def test_bad_lines_are_dropped_and_counted(ctx):
    src = QuestHTSSource(QuestHTSSource.Config(port=0, max_line_bytes=2048), ctx)
    src.start()
    try:
        good = hts_lines(0.3)
        lms = good.split("\n")[1]
        bad = [
            b"hello", b"Right landmarks:, 1, 2, 3", b"Right wrist:, 1, 2", lms.replace("0.", "x.", 1).encode(),
            ("Right landmarks:, nan" + ", 0" * 62).encode(), b"\xff\xfe:, 1", b"Right landmarks:, " + b"1, " * 2000,
            ("Right landmarks:" + ", 0" * 63).encode(), b"Middle landmarks:, 1",
        ]  # fmt: skip
        with socket.create_connection(("127.0.0.1", src.port)) as s:
            s.sendall(b"\n".join(bad) + b"\n")
        assert wait_for(lambda: src.stats().get("disconnects", 0) == 1)
        s = src.stats()
        assert s["dropped_malformed"] == 4 and s["dropped_shape"] == 2 and s["dropped_nan"] == 1
        assert s["dropped_oversize"] == 1 and s["dropped_degenerate"] == 1 and s.get("frames", 0) == 0
        with socket.create_connection(("127.0.0.1", src.port)) as s2:  # still serving
            s2.sendall(good.encode() + b"\n")
            check_hand_frame(read_until(src, 1)[0])
    finally:
        src.stop()
