"""source=manus through a fake bridge on real ZeroMQ sockets: the typed v1 frame and the Bidex CSV."""

from __future__ import annotations

import time

import numpy as np
import pytest
import zmq

from orca.sources.manus import ManusSource
from orca.teleop import manus as M
from orca.teleop.landmarks import hand_frame, webxr_to_mediapipe
from orca.teleop.simulate import MANUS_NODES, OperatorHand, bidex_message, manus_frame

from .helpers import check_hand_frame, read_until, wait_for


def _expected(t: float, side: str = "right"):
    joints, m = OperatorHand(side).world_25(t)
    return hand_frame(webxr_to_mediapipe(joints), side, source="", source_time=0, receive_time=0), m  # type: ignore[arg-type]


@pytest.fixture
def bridge():
    """The fake bridge: a PUB socket bound where the real one would be (on a free port)."""
    sock = zmq.Context.instance().socket(zmq.PUB)
    port = sock.bind_to_random_port("tcp://127.0.0.1")
    yield sock, f"tcp://127.0.0.1:{port}"
    sock.close(0)


def _start(ctx, **cfg):
    src = ManusSource(ManusSource.Config(**cfg), ctx)
    src.start()
    return src


def _joined(pub, src) -> dict[str, float]:
    """Publish until the subscriber has a frame (a SUB joins some time after connecting); the counts then."""
    for k in range(400):
        pub.send(manus_frame(0.0, glove_id=99, sequence=k))
        if read_until(src, 1, timeout=0.05):
            time.sleep(0.1)  # let the rest of the warm-up burst arrive before counting from here
            return src.stats()
    raise AssertionError("the fake bridge's subscriber never joined")


def _delta(after: dict, before: dict) -> dict:
    return {k: v - before.get(k, 0.0) for k, v in after.items()}


def test_frame_round_trip_and_layout_is_documented():
    data = manus_frame(0.2, sequence=5, glove_id=3)
    assert len(data) == M.HEADER.size + M.NODE.size * len(MANUS_NODES) + 4 * 20
    assert M.HEADER.size == 32 and M.NODE.size == 40
    f = M.decode_frame(data)
    assert f.side == "right" and f.sequence == 5 and f.glove_id == 3 and f.world and f.ergonomics.shape == (20,)
    for field in ("magic", "version", "glove_id", "t_publish_ns", "n_nodes", "chain u8", "joint u8"):
        assert field in M.__doc__  # the module docstring is the wire spec


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_nodes_are_mapped_by_type_not_by_position(ctx, bridge, seed):
    pub, endpoint = bridge
    src = _start(ctx, endpoint=endpoint)
    try:
        _joined(pub, src)
        pub.send(manus_frame(0.6, seed=seed))  # node order and ids shuffled differently each time
        (frame,) = read_until(src, 1)
    finally:
        src.stop()
    check_hand_frame(frame, source="manus", wrist_pose=True, now_wall=time.time())
    expect, m = _expected(0.6)
    np.testing.assert_allclose(frame.landmarks, expect.landmarks, atol=1e-6)
    np.testing.assert_allclose(frame.wrist_pose.position, m[:3, 3], atol=1e-6)


def test_bad_frames_are_dropped_and_counted(ctx, bridge):
    pub, endpoint = bridge
    src = _start(ctx, endpoint=endpoint)
    base = _joined(pub, src)
    good = manus_frame(0.1, sequence=1)
    nan = bytearray(good)
    nan[M.HEADER.size + 12 : M.HEADER.size + 16] = np.float32(np.nan).tobytes()
    no_wrist = bytearray(good)
    for i in range(len(MANUS_NODES)):  # relabel every hand-chain node as "other"
        off = M.HEADER.size + i * M.NODE.size + 8
        if no_wrist[off] == M.CHAINS["hand"]:
            no_wrist[off] = M.CHAINS["other"]
    v2 = bytearray(good)
    v2[4:6] = (2).to_bytes(2, "little")
    try:
        for data in (b"", b"XXXX" + good[4:], bytes(v2), good[:-7], bytes(nan), bytes(no_wrist), b"short"):
            pub.send(data)
        pub.send(good)
        pub.send(manus_frame(0.0, sequence=2, t_publish_ns=1))  # older than the last frame: out of order
        # another glove of the same bridge whose frame was published 2 s ago: late against the bridge's clock
        pub.send(manus_frame(0.2, glove_id=8, t_publish_ns=time.time_ns() - 2_000_000_000))
        assert wait_for(lambda: _delta(src.stats(), base).get("messages", 0) == 10)
        s = _delta(src.stats(), base)
    finally:
        src.stop()
    assert s["dropped_short"] == 2 and s["dropped_magic"] == 1 and s["dropped_version"] == 1
    assert s["dropped_length"] == 1 and s["dropped_nan"] == 1 and s["dropped_missing_nodes"] == 1
    assert s["dropped_out_of_order"] == 1 and s["dropped_stale"] == 1 and s["frames"] == 1


def test_version_error_names_the_fix():
    data = bytearray(manus_frame(0.0))
    data[4:6] = (7).to_bytes(2, "little")
    with pytest.raises(M.FrameError, match="rebuild the bridge"):
        M.decode_frame(bytes(data))


@pytest.mark.parametrize("layout", ["windows", "linux"])
def test_bidex_csv_in_both_node_layouts(ctx, layout):
    push = zmq.Context.instance().socket(zmq.PUSH)
    port = push.bind_to_random_port("tcp://127.0.0.1")
    src = _start(ctx, protocol="bidex", bidex_layout=layout, endpoint=f"tcp://127.0.0.1:{port}",
                 glove_ids={"right": "6BB82CE1", "left": "b8852964"})  # fmt: skip
    try:
        two = (
            bidex_message(0.3, serial="b8852964", side="left", layout=layout)
            + ","
            + bidex_message(0.3, serial="6bb82ce1", layout=layout)
        )
        push.send(two.encode())
        (frame,) = read_until(src, 1)
        push.send(bidex_message(0.3, serial="ffffffff", layout=layout).encode())
        push.send(b"1,2,3")
        push.send(bidex_message(0.3, layout=layout).replace("0.", "nan", 1).encode())
        assert wait_for(lambda: src.stats().get("messages", 0) == 4)
        s = src.stats()
    finally:
        src.stop()
        push.close(0)
    check_hand_frame(frame, source="manus", wrist_pose=True)
    np.testing.assert_allclose(frame.landmarks, _expected(0.3)[0].landmarks, atol=1e-4)
    assert s["other_hand"] == 1 and s["dropped_unknown_glove"] == 1 and s["dropped_shape"] == 1
    assert s.get("dropped_nan", 0) + s.get("dropped_malformed", 0) == 1


def test_bidex_single_glove_without_ids_is_the_configured_hand(ctx):
    push = zmq.Context.instance().socket(zmq.PUSH)
    port = push.bind_to_random_port("tcp://127.0.0.1")
    src = _start(ctx, protocol="bidex", hand="left", endpoint=f"tcp://127.0.0.1:{port}")
    try:
        push.send(bidex_message(0.1, side="left").encode())
        (frame,) = read_until(src, 1)
    finally:
        src.stop()
        push.close(0)
    check_hand_frame(frame, handedness="left")


def test_the_bridge_encoder_and_the_python_decoder_agree(tmp_path):
    """Compile the bridge's frame encoder (no Manus SDK needed) and decode its output here."""
    import shutil
    import subprocess
    from pathlib import Path

    cxx = shutil.which("g++") or shutil.which("c++") or shutil.which("clang++")
    if cxx is None:
        pytest.skip("no C++ compiler on this machine: the bridge's encoder cannot be checked")
    src = Path(__file__).resolve().parents[2] / "bridges" / "manus" / "tests" / "frame_selftest.cpp"
    exe = tmp_path / "frame_selftest"
    subprocess.run([cxx, "-std=c++17", "-Wall", "-Werror", "-o", str(exe), str(src)], check=True, timeout=120)
    f = M.decode_frame(subprocess.run([str(exe)], check=True, capture_output=True, timeout=10).stdout)
    assert f.side == "left" and f.glove_id == 0xC0FFEE and f.sequence == 4242
    assert f.t_publish_ns == 1765700000123456789 and f.world
    assert f.chains.tolist() == [M.CHAINS[c] for c in ("hand", "thumb", "index", "pinky")]
    assert f.joints.tolist() == [M.JOINTS[j] for j in ("none", "metacarpal", "tip", "distal")]
    assert f.node_ids.tolist() == [1000, 1001, 1002, 1003] and f.parent_ids.tolist() == [0, 1000, 1000, 1000]
    np.testing.assert_allclose(f.positions[:, 2], [1, 1 / 2, 1 / 3, 1 / 4], rtol=1e-6)
    np.testing.assert_allclose(f.ergonomics, 1.5 * np.arange(20))


@pytest.mark.parametrize("protocol", ["orca", "bidex"])
def test_one_oversize_message_is_dropped_and_counted_and_the_stream_goes_on(ctx, protocol):
    """A message over 64 KB (a bridge bug, a hostile peer) is one dropped message, not a dead link."""
    ctx_z = zmq.Context.instance()
    sock = ctx_z.socket(zmq.PUB if protocol == "orca" else zmq.PUSH)
    sock.setsockopt(zmq.SNDTIMEO, 2000)  # a PUSH with no peer left would block for ever
    port = sock.bind_to_random_port("tcp://127.0.0.1")
    src = _start(ctx, endpoint=f"tcp://127.0.0.1:{port}", protocol=protocol)
    try:
        if protocol == "orca":
            base = _joined(sock, src)
        else:
            sock.send_string(bidex_message(0.0))
            assert read_until(src, 1)
            base = src.stats()
        sock.send(b"\x00" * (64 * 1024 + 1))
        for k in range(300):
            msg = manus_frame(0.1, sequence=1000 + k, t_publish_ns=time.time_ns()) if protocol == "orca" else (
                bidex_message(0.1).encode())  # fmt: skip
            sock.send(msg)
            time.sleep(0.001)
        assert wait_for(lambda: _delta(src.stats(), base).get("messages", 0) >= 301, 10), _delta(src.stats(), base)
        s = _delta(src.stats(), base)
    finally:
        src.stop()
        sock.close(0)
    assert s["dropped_oversize"] == 1
    assert s["frames"] == 300, s
