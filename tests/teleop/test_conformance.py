"""One convention: every teleop source, fed the same hand, passes the same HandFrame checks.

Network sources get the synthetic operator hand in their own wire format (WebXR JSON, HTS CSV, Manus v1 frame,
Bidex CSV, gRPC) over real sockets, and must agree with each other to the wire format's precision; the camera
sources get the real human-hand video.
"""

from __future__ import annotations

import asyncio
import socket
import time

import aiohttp
import numpy as np
import pytest
import zmq

from orca.core.frames import to_wrist_frame
from orca.pipeline import registry
from orca.teleop.landmarks import hand_frame, webxr_to_mediapipe
from orca.teleop.simulate import OperatorHand, bidex_message, hts_lines, manus_frame, webxr_message

from .helpers import check_hand_frame, read_until

T = 0.8  # the instant of the synthetic motion every network source is fed
TELEOP_SOURCES = ("webcam", "video", "quest", "quest_hts", "manus", "grpc")


def _feed_quest(src):
    async def go():
        async with aiohttp.ClientSession() as s, s.ws_connect(src.ws_url) as ws:
            await ws.send_str(webxr_message(T))
            await asyncio.sleep(0.05)

    asyncio.run(go())


def _feed_hts(src):
    with socket.create_connection(("127.0.0.1", src.port)) as s:
        s.sendall(hts_lines(T).encode() + b"\n")


def _feed_manus(src):
    pub = zmq.Context.instance().socket(zmq.PUB)
    pub.bind(src.endpoint)
    # a real bridge publishes continuously; so does this one until the subscriber has joined and got a frame
    for k in range(200):
        pub.send(manus_frame(T, sequence=k))
        time.sleep(0.02)
        if src.stats().get("frames", 0) >= 1:
            break
    pub.close(0)


def _feed_bidex(src):
    push = zmq.Context.instance().socket(zmq.PUSH)
    push.bind(src.endpoint)
    push.send(bidex_message(T).encode())
    time.sleep(0.2)
    push.close(0)


def _feed_grpc(src):
    from orca.teleop.link import HandStreamClient

    joints, _m = OperatorHand().world_25(T)
    frame = hand_frame(
        webxr_to_mediapipe(joints), "right", source="test", source_time=time.time(), receive_time=0, world=True
    )  # an operator-side source that knows the wrist pose: it crosses the link too
    client = HandStreamClient(f"127.0.0.1:{src.port}")
    client.start()
    client.connected.wait(5)
    client.publish(frame)
    time.sleep(0.2)
    client.stop()


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


NETWORK = {
    "quest": ({"port": 0}, _feed_quest, True, 2e-5),
    "quest_hts": ({"port": 0}, _feed_hts, True, 3e-4),
    "manus": ({}, _feed_manus, True, 1e-6),
    "manus-bidex": ({"protocol": "bidex"}, _feed_bidex, True, 1e-4),
    "grpc": ({"port": 0}, _feed_grpc, True, 1e-6),
}


def test_every_teleop_source_is_registered_with_a_config_file():
    from orca.paths import conf_dir

    known = registry.scan("source")
    for name in TELEOP_SOURCES:
        cls = known[name]
        assert cls.outputs == {"hand": cls.outputs["hand"]} and cls.blocking
        assert (conf_dir() / "source" / f"{name}.yaml").is_file()


@pytest.mark.parametrize("case", list(NETWORK))
def test_network_sources_agree_on_the_same_hand(case, ctx):
    name = case.split("-")[0]
    cfg, feed, has_wrist, tol = NETWORK[case]
    if name == "manus":
        cfg = {**cfg, "endpoint": f"tcp://127.0.0.1:{_free_port()}"}
    cls = registry.get("source", name)
    src = cls(cls.Config(**cfg), ctx)
    src.start()
    try:
        feed(src)
        frames = read_until(src, 1, timeout=5)
    finally:
        src.stop()
    assert len(frames) == 1, src.stats()
    frame = frames[0]
    check_hand_frame(frame, source=name, wrist_pose=has_wrist, now_wall=time.time())
    joints, m = OperatorHand().world_25(T)
    expect = hand_frame(webxr_to_mediapipe(joints), "right", source="", source_time=0, receive_time=0)
    np.testing.assert_allclose(frame.landmarks, expect.landmarks, atol=tol)
    if has_wrist:  # the wrist frame in the operator's world: position and axes agree across devices
        np.testing.assert_allclose(frame.wrist_pose.position, m[:3, 3], atol=1e-4)
        r = to_wrist_frame(webxr_to_mediapipe(joints))[1]
        np.testing.assert_allclose(frame.wrist_pose.matrix()[:3, :3], r, atol=3e-3)
    assert src.stats()["dropped"] == 0


@pytest.mark.parametrize("name", ["webcam", "video"])
def test_camera_sources_give_the_same_convention(name, ctx, video_path, model_path):
    cls = registry.get("source", name)
    params = {"camera": str(video_path)} if name == "webcam" else {"path": str(video_path), "realtime": False}
    src = cls(cls.Config(**params), ctx)
    src.start()
    try:
        frames = read_until(src, 5, timeout=30)
    finally:
        src.stop()
    assert len(frames) == 5
    for f in frames:
        check_hand_frame(f, source=name, now_wall=time.time())
