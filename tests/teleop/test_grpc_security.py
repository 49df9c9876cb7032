"""The operator link's defences: TLS (and client certificates), a token off loopback, streams that cannot lock
the operator out, and an operator clock that steps."""

from __future__ import annotations

import queue
import shutil
import subprocess
import threading
import time
from pathlib import Path

import grpc
import pytest

from orca.errors import OrcaError
from orca.sources.grpc import GrpcSource
from orca.teleop import link
from orca.teleop.landmarks import hand_frame
from orca.teleop.proto import hand_stream_pb2_grpc
from orca.teleop.simulate import mediapipe_local

from .helpers import check_hand_frame, read_until, wait_for


def _frame():
    return hand_frame(mediapipe_local(0.4), "right", source="webcam", source_time=time.time(), receive_time=0.0)


def _openssl(*args: str) -> None:
    subprocess.run(["openssl", *args], check=True, capture_output=True, timeout=60)


@pytest.fixture(scope="module")
def pki(tmp_path_factory) -> dict[str, Path]:
    """A CA, a server certificate for 127.0.0.1/localhost and a client certificate, all signed by that CA."""
    if shutil.which("openssl") is None:
        pytest.skip("openssl is not installed: cannot make test certificates")
    d = tmp_path_factory.mktemp("pki")
    p = {n: d / f"{n}.pem" for n in ("ca", "ca_key", "server", "server_key", "client", "client_key", "other_ca",
                                     "other_ca_key", "rogue", "rogue_key")}  # fmt: skip
    for ca, key in (("ca", "ca_key"), ("other_ca", "other_ca_key")):
        _openssl("req", "-x509", "-newkey", "rsa:2048", "-nodes", "-days", "1", "-subj", f"/CN=orca test {ca}",
                 "-keyout", str(p[key]), "-out", str(p[ca]))  # fmt: skip
    ext = d / "san.ext"
    ext.write_text("subjectAltName=IP:127.0.0.1,DNS:localhost\n")
    for name, ca in (("server", "ca"), ("client", "ca"), ("rogue", "other_ca")):
        csr = d / f"{name}.csr"
        _openssl("req", "-newkey", "rsa:2048", "-nodes", "-subj", f"/CN={name}", "-keyout", str(p[f"{name}_key"]),
                 "-out", str(csr))  # fmt: skip
        _openssl("x509", "-req", "-in", str(csr), "-CA", str(p[ca]), "-CAkey", str(p[f"{ca}_key"]), "-CAcreateserial",
                 "-days", "1", "-extfile", str(ext), "-out", str(p[name]))  # fmt: skip
    return p


def _publish_one(robot: GrpcSource, **client) -> link.HandStreamClient:
    c = link.HandStreamClient(f"127.0.0.1:{robot.port}", **client)
    c.start()
    try:
        if c.connected.wait(2.5):
            c.publish(_frame())
            wait_for(lambda: robot.stats().get("frames", 0) >= 1, 3)
    finally:
        c.stop()
    return c


def test_tls_server_certificate(ctx, pki):
    robot = GrpcSource(GrpcSource.Config(port=0, certfile=str(pki["server"]), keyfile=str(pki["server_key"])), ctx)
    robot.start()
    try:
        plain = _publish_one(robot)  # a clear-text client cannot talk to a TLS server
        assert robot.stats().get("frames", 0) == 0 and not plain.counters.get("sent")
        _publish_one(robot, ca=str(pki["ca"]))
        check_hand_frame(read_until(robot, 1)[0], source="grpc:webcam")
    finally:
        robot.stop()


def test_tls_client_certificates_when_asked_for(ctx, pki):
    cfg = GrpcSource.Config(
        port=0, certfile=str(pki["server"]), keyfile=str(pki["server_key"]), client_ca=str(pki["ca"])
    )
    robot = GrpcSource(cfg, ctx)
    robot.start()
    try:
        _publish_one(robot, ca=str(pki["ca"]))  # no client certificate
        _publish_one(robot, ca=str(pki["ca"]), certfile=str(pki["rogue"]), keyfile=str(pki["rogue_key"]))
        assert robot.stats().get("frames", 0) == 0
        _publish_one(robot, ca=str(pki["ca"]), certfile=str(pki["client"]), keyfile=str(pki["client_key"]))
        assert robot.stats()["frames"] == 1
    finally:
        robot.stop()


def test_bad_certificate_paths_are_one_line(ctx, tmp_path):
    robot = GrpcSource(GrpcSource.Config(port=0, certfile=str(tmp_path / "none.pem")), ctx)
    with pytest.raises(OrcaError, match="source.certfile"):
        robot.start()
    with pytest.raises(OrcaError, match="ca="):
        link.HandStreamClient("127.0.0.1:1", ca=str(tmp_path / "none.pem"))


def test_a_network_interface_needs_a_token(ctx):
    with pytest.raises(OrcaError, match=r"source.host=0.0.0.0 without source.token.*source.token="):
        GrpcSource(GrpcSource.Config(host="0.0.0.0", port=0), ctx).start()


def _idle_stream(port: int, token: str | None, opened: list) -> None:
    """Open a stream and send nothing until told (an idle client holding a server thread)."""
    stop: queue.Queue = queue.Queue()
    opened.append(stop)
    channel = grpc.insecure_channel(f"127.0.0.1:{port}")
    md = ((link.TOKEN_KEY, token),) if token else ()

    def nothing():
        stop.get()
        return
        yield

    try:
        hand_stream_pb2_grpc.HandStreamStub(channel).Stream(nothing(), metadata=md, timeout=20)
    except grpc.RpcError:
        pass
    finally:
        channel.close()


@pytest.mark.parametrize("token", [None, "s3cret"])
def test_idle_streams_do_not_lock_the_operator_out(ctx, token):
    robot = GrpcSource(GrpcSource.Config(port=0, token=token), ctx)
    robot.start()
    opened: list = []
    idlers = [threading.Thread(target=_idle_stream, args=(robot.port, None, opened), daemon=True) for _ in range(6)]
    try:
        for t in idlers:
            t.start()
        time.sleep(1.0)  # every idle stream is open (or refused) by now
        _publish_one(robot, token=token)
        assert robot.stats().get("frames", 0) == 1, robot.stats()
    finally:
        for q in opened:
            q.put(None)
        robot.stop()


def test_a_step_in_the_operator_clock_drops_frames_only_briefly(ctx):
    robot = GrpcSource(GrpcSource.Config(port=0), ctx)
    robot.start()
    pb = link._pb()
    good = link.frame_to_proto(_frame(), 1)

    def envelopes():
        for i in range(150):  # 3 s at 50 Hz; the operator's clock jumps back a minute (an NTP step) after 0.4 s
            step = -60_000_000_000 if i >= 20 else 0
            yield pb.Envelope(sent_time_ns=time.time_ns() + step, frame=good)
            time.sleep(0.02)

    channel = grpc.insecure_channel(f"127.0.0.1:{robot.port}")
    try:
        hand_stream_pb2_grpc.HandStreamStub(channel).Stream(envelopes(), timeout=20)
    finally:
        channel.close()
        robot.stop()
    s = robot.stats()
    assert s["frames"] >= 100, s  # a few frames dropped while the step is recognised, not the rest of the stream
    assert s["clock_steps"] == 1


def test_orca_publish_over_tls_with_a_client_certificate(ctx, pki):
    import os
    import sys

    root = Path(__file__).resolve().parents[2]
    cfg = GrpcSource.Config(port=0, token="tok", certfile=str(pki["server"]), keyfile=str(pki["server_key"]),
                            client_ca=str(pki["ca"]))  # fmt: skip
    robot = GrpcSource(cfg, ctx)
    robot.start()
    try:
        p = subprocess.run([sys.executable, "-m", "orca.cli", "publish", "source=synthetic", f"to=127.0.0.1:{robot.port}",
                            "token=tok", f"ca={pki['ca']}", f"certfile={pki['client']}", f"keyfile={pki['client_key']}",
                            "--duration", "2", "-q"], env=dict(os.environ, PYTHONPATH=str(root)), capture_output=True,
                           text=True, timeout=120)  # fmt: skip
        assert p.returncode == 0, p.stderr
        assert robot.stats().get("frames", 0) >= 5, (robot.stats(), p.stderr)
    finally:
        robot.stop()
