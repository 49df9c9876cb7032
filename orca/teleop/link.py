"""The operator → robot network link: HandFrames over gRPC (``orca/teleop/proto/hand_stream.proto``).

The robot runs :class:`HandStreamServer` (inside ``source=grpc``); the operator runs :class:`HandStreamClient`
(inside ``orca publish`` and :class:`orca.api.publishers.MediaPipePublisher`).  The client keeps one latest-value
slot: when the network is slower than the tracker, older frames are overwritten, never queued.  It sends a
heartbeat when it has nothing new for ``heartbeat_s`` and reconnects forever with a short back-off, so either
side can restart.  The server binds loopback unless told otherwise, checks a shared token (metadata
``x-orca-token``; required off loopback), maps the operator's clock onto its own (re-anchoring when that clock
steps), and drops late, malformed or unauthorised frames, counting each.  With a certificate it serves TLS, and
with ``client_ca`` it also requires a client certificate signed by that CA.  It is a one-operator link: a new
authorised stream closes streams that have gone quiet (and, when the server is nearly full, the quietest
one), so clients that open streams and send nothing cannot hold every server thread.

Regenerate the code after editing the proto (grpcio-tools, from the repo root)::

    python -m grpc_tools.protoc -I. --python_out=. --pyi_out=. --grpc_python_out=. orca/teleop/proto/hand_stream.proto
"""

from __future__ import annotations

import hmac
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np

from orca.core.types import HandFrame, Pose
from orca.errors import OrcaError
from orca.teleop._runtime import Counters, LatestSlot, is_loopback
from orca.teleop.webxr import ClockMap

TOKEN_KEY = "x-orca-token"
MAX_MESSAGE_BYTES = 16 * 1024
MAX_STREAMS = 8  # server threads = concurrent streams; one is always kept free for a newcomer


def _read_pem(path: str | None, key: str) -> bytes | None:
    if not path:
        return None
    try:
        return Path(path).expanduser().read_bytes()
    except OSError as e:
        raise OrcaError(f"cannot read {key}={path} ({e.strerror}): pass a PEM file") from None


def _pb():
    from orca.teleop.proto import hand_stream_pb2

    return hand_stream_pb2


def parse_address(address: str, default_port: int = 50051) -> tuple[str, int]:
    """``"host:port"`` / ``"host"`` / ``":port"`` → (host, port), with a one-line error naming the fix."""
    host, sep, port = address.rpartition(":") if ":" in address else (address, "", "")
    if not sep:
        host, port = address, str(default_port)
    host = host.strip("[]") or "127.0.0.1"
    try:
        p = int(port)
    except ValueError:
        raise OrcaError(f"'{address}' is not HOST:PORT (e.g. 192.168.1.20:50051)") from None
    if not 0 <= p <= 65535:
        raise OrcaError(f"port {p} in '{address}' is out of range: use 1-65535")
    return host, p


def _bind_problem(host: str, port: int) -> str | None:
    """Why a server could not listen on ``host:port`` (unresolvable host, port taken), or None if it can."""
    import socket

    try:
        infos = socket.getaddrinfo(host, port, type=socket.SOCK_STREAM, flags=socket.AI_PASSIVE)
    except socket.gaierror as e:
        return f"cannot resolve source.host={host} ({e.strerror}): use an address of this machine, e.g. 0.0.0.0"
    family, kind, proto, _, addr = infos[0]
    with socket.socket(family, kind, proto) as probe:
        probe.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)  # as gRPC does: TIME_WAIT is no conflict
        try:
            probe.bind(addr)
        except OSError as e:
            import errno

            fix = {
                errno.EADDRNOTAVAIL: "set source.host= to an address of this machine (0.0.0.0 = all)",
                errno.EACCES: "ports below 1024 need root: pass source.port=50051 or above",
            }.get(e.errno or 0, "pass another source.port=")
            return f"cannot listen on {host}:{port} ({e.strerror}): {fix}"
    return None


def frame_to_proto(frame: HandFrame, sequence: int):
    pb = _pb()
    msg = pb.HandFrame(
        landmarks=np.asarray(frame.landmarks, dtype=np.float32).reshape(-1).tolist(),
        handedness=frame.handedness,
        source_time_ns=int(frame.source_time * 1e9),
        epoch=frame.epoch,
        source=frame.source,
        sequence=sequence,
    )
    if frame.wrist_pose is not None:
        (px, py, pz), (qw, qx, qy, qz) = frame.wrist_pose.position, frame.wrist_pose.quaternion
        msg.wrist_pose.CopyFrom(pb.Pose(px=px, py=py, pz=pz, qw=qw, qx=qx, qy=qy, qz=qz, frame=frame.wrist_pose.frame))
    return msg


def frame_from_proto(msg, *, source_time: float, receive_time: float, source: str) -> HandFrame:
    """A validated :class:`HandFrame`; ``ValueError`` for anything that is not one (wrong length, NaN, …)."""
    lm = np.asarray(msg.landmarks, dtype=np.float64)
    if lm.shape != (63,):
        raise ValueError(f"a frame carries 63 landmark values, got {lm.shape[0]}")
    wrist = None
    if msg.HasField("wrist_pose"):
        w = msg.wrist_pose
        wrist = Pose(
            position=np.array([w.px, w.py, w.pz]),
            quaternion=np.array([w.qw, w.qx, w.qy, w.qz]),
            frame=w.frame or "operator",
        )
    return HandFrame(
        landmarks=lm.reshape(21, 3),
        handedness=msg.handedness,
        source_time=source_time,
        receive_time=receive_time,
        wrist_pose=wrist,
        source=f"{source}:{msg.source}" if msg.source else source,
        epoch=int(msg.epoch),
    )


class HandStreamServer:
    """The robot side: accepts client streams, validates frames, hands the good ones to ``on_frame``."""

    def __init__(
        self,
        on_frame: Callable[[HandFrame], None],
        *,
        host: str = "127.0.0.1",
        port: int = 50051,
        token: str | None = None,
        counters: Counters | None = None,
        max_age_s: float = 0.25,
        source: str = "grpc",
        monotonic: Callable[[], float] = time.monotonic,
        certfile: str | None = None,
        keyfile: str | None = None,
        client_ca: str | None = None,
        idle_s: float = 1.0,
    ) -> None:
        self.on_frame = on_frame
        self.host, self.port, self.token = host, port, token
        self.certfile, self.keyfile, self.client_ca = certfile, keyfile, client_ca
        self.idle_s = idle_s
        self._streams: dict[int, list] = {}  # id → [context, last envelope (monotonic)]
        self._streams_lock = threading.Lock()
        self.counters = counters or Counters()
        self.max_age_s = max_age_s
        self.source = source
        self.monotonic = monotonic
        self._server = None
        self.last_clock: ClockMap | None = None  # the newest stream's clock map (its offset is a stat)
        self.last_heard: float | None = None  # monotonic time of the last envelope (frame or heartbeat)

    def start(self) -> None:
        from concurrent import futures

        import grpc

        from orca.teleop.proto import hand_stream_pb2_grpc

        credentials = self._credentials()
        server = grpc.server(
            futures.ThreadPoolExecutor(max_workers=MAX_STREAMS, thread_name_prefix="orca-grpc"),
            options=[("grpc.max_receive_message_length", MAX_MESSAGE_BYTES), ("grpc.so_reuseport", 0)],
            maximum_concurrent_rpcs=MAX_STREAMS,
        )
        hand_stream_pb2_grpc.add_HandStreamServicer_to_server(_Servicer(self), server)
        problem = _bind_problem(self.host, self.port)  # gRPC would only log its reason to stderr and return 0
        if problem:
            raise OrcaError(problem)
        if not self.token and not is_loopback(self.host):
            raise OrcaError(
                f"source.host={self.host} without source.token: anyone on the network could drive the hand; pass "
                f"source.token=<secret> (the publisher passes the same token=)"
            )
        try:
            address = f"{self.host}:{self.port}"
            if credentials is None:
                bound = server.add_insecure_port(address)
            else:
                bound = server.add_secure_port(address, credentials)
        except RuntimeError:
            bound = 0
        if bound == 0:
            raise OrcaError(f"cannot listen on {self.host}:{self.port} (in use?): pass another source.port=")
        self.port = bound
        server.start()
        self._server = server

    @property
    def tls(self) -> bool:
        return bool(self.certfile)

    def _credentials(self):
        """TLS server credentials from the PEM files, or None for clear text."""
        import grpc

        if not self.certfile:
            if self.client_ca:
                raise OrcaError("source.client_ca needs TLS: pass source.certfile= (and source.keyfile=) too")
            return None
        cert = _read_pem(self.certfile, "source.certfile")
        key = _read_pem(self.keyfile, "source.keyfile") if self.keyfile else cert
        ca = _read_pem(self.client_ca, "source.client_ca")
        try:
            return grpc.ssl_server_credentials([(key, cert)], root_certificates=ca, require_client_auth=ca is not None)
        except (RuntimeError, ValueError, TypeError) as e:
            raise OrcaError(f"source.certfile/keyfile are not a PEM certificate and key ({e})") from None

    def _admit(self, context) -> int:
        """Register a new authorised stream; close the quiet ones (and the quietest when nearly full)."""
        now = self.monotonic()
        with self._streams_lock:
            quiet = [k for k, (_, last) in self._streams.items() if now - last > self.idle_s]
            if len(self._streams) - len(quiet) >= MAX_STREAMS - 2 and self._streams:
                quiet.append(min(self._streams, key=lambda k: self._streams[k][1]))
            for k in set(quiet):
                ctx, _ = self._streams.pop(k)
                ctx.cancel()
                self.counters.add("streams_evicted")
            key = id(context)
            self._streams[key] = [context, now]
        return key

    def _heard(self, key: int, now: float) -> None:
        self.last_heard = now
        entry = self._streams.get(key)
        if entry is not None:
            entry[1] = now

    def _leave(self, key: int) -> None:
        with self._streams_lock:
            self._streams.pop(key, None)

    def stop(self, grace_s: float = 0.5) -> None:
        if self._server is not None:
            self._server.stop(grace_s).wait(grace_s + 1.0)
            self._server = None

    def authorised(self, metadata) -> bool:
        if not self.token:
            return True
        given = dict(metadata or ()).get(TOKEN_KEY, "")
        return hmac.compare_digest(str(given).encode(), self.token.encode())


class _Servicer:
    """The generated servicer's one method, kept apart so the server's lifecycle stays readable."""

    def __init__(self, server: HandStreamServer) -> None:
        self.s = server

    def Stream(self, request_iterator: Iterator[Any], context: Any) -> Iterator[Any]:  # (the proto's method name)
        import grpc

        s, pb = self.s, _pb()
        if not s.authorised(context.invocation_metadata()):
            s.counters.drop("unauthorised")
            context.abort(grpc.StatusCode.UNAUTHENTICATED, f"missing or wrong {TOKEN_KEY}: pass the robot's token")
        s.counters.add("streams")
        key = s._admit(context)
        clock = ClockMap()
        s.last_clock = clock
        received = dropped = 0
        last_seq: int | None = None
        try:
            for env in request_iterator:
                now = s.monotonic()
                s._heard(key, now)
                body = env.WhichOneof("body")
                if body == "heartbeat":
                    s.counters.add("heartbeats")
                    continue
                if body != "frame":
                    s.counters.drop("malformed")
                    dropped += 1
                    continue
                steps = clock.steps
                source_time, late = clock.update(env.sent_time_ns * 1e-9, time.time(), late_limit_s=s.max_age_s)
                if clock.steps != steps:
                    s.counters.add("clock_steps")  # the operator's clock jumped: mapped afresh, not dropped for minutes
                if late > s.max_age_s:
                    s.counters.drop("stale")
                    dropped += 1
                    continue
                # the sender's capture time, moved onto this host's clock by the same offset as the envelope
                shift = source_time - env.sent_time_ns * 1e-9
                try:
                    frame = frame_from_proto(env.frame, source_time=env.frame.source_time_ns * 1e-9 + shift,
                                             receive_time=now, source=s.source)  # fmt: skip
                except ValueError:
                    s.counters.drop("invalid")
                    dropped += 1
                    continue
                if last_seq is not None and env.frame.sequence != last_seq + 1:
                    s.counters.add("sequence_gaps")
                last_seq = env.frame.sequence
                received += 1
                s.counters.add("frames")
                s.on_frame(frame)
        except grpc.RpcError:
            s.counters.add("stream_errors")  # the client went away mid-stream
        finally:
            s._leave(key)
            s.counters.add("streams_closed")
        return pb.StreamSummary(frames_received=received, frames_dropped=dropped)


class HandStreamClient:
    """The operator side: ``publish(frame)`` from any thread; a background thread streams the newest one."""

    def __init__(
        self,
        target: str,
        *,
        token: str | None = None,
        heartbeat_s: float = 0.1,
        reconnect_s: float = 0.5,
        counters: Counters | None = None,
        ca: str | None = None,
        certfile: str | None = None,
        keyfile: str | None = None,
        tls: bool | None = None,
    ) -> None:
        host, port = parse_address(target)
        self.target = f"{host}:{port}"
        self.token = token
        # TLS when asked for, or when a CA / client certificate is given (ca=None then trusts the system's roots)
        self.tls = bool(ca or certfile) if tls is None else tls
        self._ca = _read_pem(ca, "ca")
        self._cert = _read_pem(certfile, "certfile")
        self._key = _read_pem(keyfile, "keyfile") if keyfile else self._cert
        self.heartbeat_s, self.reconnect_s = heartbeat_s, reconnect_s
        self.counters = counters or Counters()
        self._slot: LatestSlot[HandFrame] = LatestSlot(self.counters)
        self._running = False
        self._sequence = 0
        self._thread: threading.Thread | None = None
        self.error: str | None = None
        self.connected = threading.Event()

    def start(self) -> None:
        self._running = True
        self._thread = threading.Thread(target=self._run, name="orca-grpc-client", daemon=True)
        self._thread.start()

    def publish(self, frame: HandFrame) -> None:
        if self.error is not None:
            raise OrcaError(self.error)
        self._slot.put(frame)

    def stop(self) -> None:
        self._running = False
        self._slot.close()
        call = getattr(self, "_call", None)
        if call is not None:
            call.cancel()
        if self._thread is not None:
            self._thread.join(timeout=3.0)

    def _envelopes(self) -> Iterator:
        pb = _pb()
        while self._running:
            frame = self._slot.take(timeout=self.heartbeat_s)
            if not self._running:
                return
            if frame is None:
                self.counters.add("heartbeats")
                yield pb.Envelope(sent_time_ns=time.time_ns(), heartbeat=pb.Heartbeat())
                continue
            self._sequence += 1
            self.counters.add("sent")
            yield pb.Envelope(sent_time_ns=time.time_ns(), frame=frame_to_proto(frame, self._sequence))

    def _run(self) -> None:
        import grpc

        from orca.teleop.proto import hand_stream_pb2_grpc

        metadata = ((TOKEN_KEY, self.token),) if self.token else ()
        while self._running:
            options = [("grpc.max_send_message_length", MAX_MESSAGE_BYTES)]
            if self.tls:
                creds = grpc.ssl_channel_credentials(self._ca, self._key if self._cert else None, self._cert)
                channel = grpc.secure_channel(self.target, creds, options=options)
            else:
                channel = grpc.insecure_channel(self.target, options=options)
            try:
                grpc.channel_ready_future(channel).result(timeout=self.reconnect_s * 4)
                self.connected.set()
                self.counters.add("connects")
                stub = hand_stream_pb2_grpc.HandStreamStub(channel)
                self._call = stub.Stream.future(self._envelopes(), metadata=metadata)
                self._call.result()
            except grpc.FutureTimeoutError:
                self.counters.add("connect_timeouts")
            except grpc.FutureCancelledError:
                self.counters.add("cancelled")  # stop() ended the stream
            except grpc.RpcError as e:
                code = e.code() if hasattr(e, "code") else None
                if code == grpc.StatusCode.UNAUTHENTICATED:
                    self.error = f"the robot at {self.target} refused the token: pass the token it was started with"
                    self._running = False
                elif code != grpc.StatusCode.CANCELLED:
                    self.counters.add("disconnects")
            finally:
                self.connected.clear()
                self._call = None
                channel.close()
            if self._running:
                time.sleep(self.reconnect_s)
