"""Teleop benchmarks: source-timestamp → sink-command latency (Quest WebSocket path and gRPC link), a 90 Hz
Quest stream through the pipeline (drops counted), MediaPipe per-frame cost on the real video (ours: VIDEO
mode with tracking, against IMAGE mode: detection on every frame), and the video → pipeline throughput.

Latency excludes camera and MediaPipe time by construction: it starts at the sender's timestamp of an already
tracked frame.  The sender's stamp is mapped onto this host's clock by the minimum observed offset (what
``source_time`` holds); on one host the true offset is 0, so the script adds that minimum back to report the full
sender → sink-command time.  Prints figures, never fails.

    .venv/bin/python benchmarks/bench_teleop.py            # full run: about 2 min on 2 cores (with the video)
    .venv/bin/python benchmarks/bench_teleop.py --smoke    # tiny sizes, ~15 s (the test suite runs it)

The video is ``tests/data/human_hand_video.mp4`` beside the checkout (``--video`` picks another); without it
the MediaPipe sections are skipped.  ``--smoke`` never reads it: it writes a tiny hand-less clip instead, so the
MediaPipe and video → pipeline code paths still run.
"""

from __future__ import annotations

import argparse
import asyncio
import os
import tempfile
import threading
import time
from importlib import metadata
from pathlib import Path

import numpy as np
from _machine import machine as _machine  # benchmarks/ is on sys.path when run as a script
from _machine import smoke_banner

from orca.core.types import HandFrame, OrcaJointPositions
from orca.pipeline.component import ComponentConfig, Inputs, Retargeter
from orca.pipeline.registry import register
from orca.sinks.mock import MockSink


def machine() -> str:
    versions = ", ".join(f"{p} {metadata.version(p)}" for p in ("mediapipe", "aiohttp", "grpcio", "protobuf"))
    return _machine(versions)


# --- probes: a trivial retargeter that remembers the frame's stamp, a mock sink that times each command --------
@register("retargeter", "bench_probe")
class Probe(Retargeter):
    """HandFrame → a fixed-size command; keeps the stamp of the frame each command came from."""

    Config = ComponentConfig
    inputs = {"hand": HandFrame}
    outputs = {"joints": OrcaJointPositions}
    last_stamp = 0.0
    last_receive = 0.0

    def step(self, inputs: Inputs, t: float):
        f = inputs.new("hand")
        if f is None:
            return None
        Probe.last_stamp = f.source_time
        Probe.last_receive = f.receive_time
        curl = float(np.clip(f.landmarks[8, 2] * 10, 0, 1.5))
        return {"joints": OrcaJointPositions.from_dict({"index_mcp": curl, "middle_mcp": curl}, rom="clamp")}


@register("sink", "bench_mock")
class TimedSink(MockSink):
    latencies: list[float] = []
    in_pipeline: list[float] = []  # receive_time (decoded, pipeline clock) → command

    def step(self, inputs: Inputs, t: float):
        fresh = inputs.fresh("command")
        out = super().step(inputs, t)
        if fresh:
            TimedSink.latencies.append(time.time() - Probe.last_stamp)
            TimedSink.in_pipeline.append(self.ctx.now() - Probe.last_receive)
        return out


def _pct(xs, q):
    return float(np.percentile(np.asarray(xs) * 1e3, q)) if len(xs) else float("nan")


def default_video() -> Path | None:
    video = Path(__file__).resolve().parents[1] / "tests" / "data" / "human_hand_video.mp4"  # MIT, tests/data/README.md
    return video if video.is_file() else None


def tiny_clip(folder: Path, frames: int = 12) -> Path:
    """A short 320×240 clip with no hand in it: enough for the smoke run to drive MediaPipe and source=video."""
    import cv2

    path = folder / "smoke.mp4"
    w = cv2.VideoWriter(str(path), cv2.VideoWriter_fourcc(*"mp4v"), 30.0, (320, 240))
    for k in range(frames):
        img = np.full((240, 320, 3), 40 + 10 * k, np.uint8)
        cv2.circle(img, (80 + 10 * k, 120), 30, (200, 180, 160), -1)
        w.write(img)
    w.release()
    return path


def _pipeline(overrides):
    """The pipeline, running in a thread until the returned ``finish()``: the sender decides when a run ends (a fixed
    duration could run out before the sender had finished on a starved machine, and the sender then failed)."""
    from orca.config import compose
    from orca.pipeline import Scheduler, build_pipeline

    cfg = compose([*overrides, "retargeter=none", "retargeter.type=bench_probe", "sink=mock", "sink.type=bench_mock",
                   "pipeline.status=false"])  # fmt: skip
    p = build_pipeline(cfg)
    sched = Scheduler(p.graph, p.rate_hz, deterministic=p.deterministic, clock=p.context.clock, realtime=p.realtime,
                      wake_on_input=p.wake_on_input)  # what Pipeline.run builds, kept to stop it  # fmt: skip
    box: dict = {}

    def target() -> None:
        try:
            box["report"] = sched.run(duration_s=600.0)
        except BaseException as e:  # noqa: BLE001 - re-raised by finish()
            box["error"] = e

    th = threading.Thread(target=target, daemon=True)
    th.start()

    def finish():
        sched.request_stop("the sender finished")
        th.join()
        if "error" in box:
            raise box["error"]
        return box["report"]

    return p, finish


def bench_quest(rate_hz: float, seconds: float, stream_hz: float = 90.0, extra: tuple[str, ...] = ()) -> dict:
    import aiohttp

    from orca.teleop.simulate import webxr_message

    TimedSink.latencies, TimedSink.in_pipeline = [], []
    overrides = ["source=quest", "source.port=0", "source.show_url=false", f"pipeline.rate_hz={rate_hz}", *extra]
    p, finish = _pipeline(overrides)
    src = p.nodes["source"]
    while not (hasattr(src, "server") and src.server._ready.is_set()):
        time.sleep(0.01)
    n = int(seconds * stream_hz)

    async def client():
        async with aiohttp.ClientSession() as s, s.ws_connect(src.ws_url) as ws:
            t0 = time.perf_counter()
            for i in range(n):
                delay = t0 + i / stream_hz - time.perf_counter()
                if delay > 0:
                    await asyncio.sleep(delay)
                await ws.send_str(webxr_message(i / stream_hz, seq=i))
            await asyncio.sleep(0.3)

    asyncio.run(client())
    r = finish()
    s = r.node("source").extra
    lat = np.asarray(TimedSink.latencies[5:]) + s.get("clock_offset_ms", 0.0) / 1e3
    return {"sent": n, "received": s.get("frames", 0), "commands": r.node("sink").extra["commands"],
            "dropped": s["dropped"], "superseded": s.get("superseded", 0), "sched_drops": r.node("source").drops,
            "p50": _pct(lat, 50), "p99": _pct(lat, 99), "pipe50": _pct(TimedSink.in_pipeline[5:], 50),
            "pipe99": _pct(TimedSink.in_pipeline[5:], 99)}  # fmt: skip


def bench_grpc(seconds: float, stream_hz: float = 90.0) -> dict:
    from orca.teleop.landmarks import hand_frame
    from orca.teleop.link import HandStreamClient
    from orca.teleop.simulate import mediapipe_local

    TimedSink.latencies, TimedSink.in_pipeline = [], []
    p, finish = _pipeline(["source=grpc", "source.port=0", "pipeline.rate_hz=250"])
    src = p.nodes["source"]
    while not (hasattr(src, "server") and src.server._server is not None):
        time.sleep(0.01)
    client = HandStreamClient(f"127.0.0.1:{src.port}")
    client.start()
    client.connected.wait(10)
    n = int(seconds * stream_hz)
    t0 = time.perf_counter()
    for i in range(n):
        delay = t0 + i / stream_hz - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
        client.publish(hand_frame(mediapipe_local(0.5 + 0.4 * np.sin(i / 20)), "right", source="bench",
                                  source_time=time.time(), receive_time=0.0))  # fmt: skip
    time.sleep(0.3)
    client.stop()
    r = finish()
    s = r.node("source").extra
    lat = np.asarray(TimedSink.latencies[5:]) + s.get("clock_offset_ms", 0.0) / 1e3
    return {
        "sent": n,
        "received": s.get("frames", 0),
        "commands": r.node("sink").extra["commands"],
        "dropped": s["dropped"],
        "p50": _pct(lat, 50),
        "p99": _pct(lat, 99),
        "pipe50": _pct(TimedSink.in_pipeline[5:], 50),
        "pipe99": _pct(TimedSink.in_pipeline[5:], 99),
    }


def bench_decode(n: int = 2000) -> dict[str, tuple[float, float]]:
    """Per-message host cost of each wire format → HandFrame (parse, validate, wrist frame), µs p50/p99."""
    from orca.core.hand_model import default_hand_model
    from orca.pipeline.component import RunContext
    from orca.sources.manus import ManusSource
    from orca.teleop._runtime import Counters
    from orca.teleop.hts import HTSParser
    from orca.teleop.landmarks import hand_frame
    from orca.teleop.link import frame_from_proto, frame_to_proto
    from orca.teleop.simulate import hts_lines, manus_frame, mediapipe_local, webxr_message
    from orca.teleop.webxr import EpochCounter, TelemetryDecoder

    def timed(fn):
        ts = []
        for i in range(n):
            t0 = time.perf_counter()
            fn(i)
            ts.append(time.perf_counter() - t0)
        return float(np.percentile(ts, 50) * 1e6), float(np.percentile(ts, 99) * 1e6)

    dec = TelemetryDecoder(Counters(), EpochCounter(), max_rate_hz=1e9, max_age_s=1e9)
    msgs = [webxr_message(i / 90, seq=i, client_wall_ms=1e12 + i) for i in range(n)]
    hts = HTSParser(Counters())
    wrist, lms = hts_lines(0.3).split("\n")
    # the frames are made up front: no age limit, or the later ones would count as stale
    manus = ManusSource(ManusSource.Config(max_age_s=1e9), RunContext(hand=default_hand_model()))
    manus.counters, manus._last_seq = Counters(), {}
    from orca.teleop.webxr import ClockMap

    manus._clock = ClockMap()
    frames = [manus_frame(0.3, sequence=i, t_publish_ns=time.time_ns() + i) for i in range(n)]
    proto = frame_to_proto(hand_frame(mediapipe_local(0.4), "right", source="x", source_time=0, receive_time=0), 1)
    return {
        "WebXR JSON (1 hand, 25 joints + wrist + head)": timed(lambda i: dec.feed(msgs[i], 1e9 + i / 1000, 0.0)),
        "HTS CSV (wrist + 21 landmarks)": timed(
            lambda i: (hts.feed_line(wrist, 0.0, 0.0), hts.feed_line(lms, 0.0, 0.0))
        ),
        "Manus frame v1 (25 typed nodes)": timed(lambda i: manus._decode_orca(frames[i])),
        "gRPC HandFrame (already in the wrist frame)": timed(
            lambda i: frame_from_proto(proto, source_time=0.0, receive_time=0.0, source="grpc")
        ),
    }


def bench_json(n: int = 2000) -> dict[str, tuple[float, float] | None]:
    """The JSON parse alone of the same WebXR messages, µs p50/p99: stdlib ``json`` (what the decoder uses)
    against orjson and msgspec (the ``bench`` extra; None where not installed).  Interleaved per message."""
    import json

    from orca.teleop.simulate import webxr_message

    msgs = [webxr_message(i / 90, seq=i, client_wall_ms=1e12 + i) for i in range(n)]
    parsers: dict[str, object] = {"json (stdlib)": json.JSONDecoder().decode}
    try:
        import orjson

        parsers["orjson"] = orjson.loads
    except ImportError:
        parsers["orjson"] = None
    try:
        import msgspec

        parsers["msgspec (untyped)"] = msgspec.json.Decoder().decode
    except ImportError:
        parsers["msgspec (untyped)"] = None
    live = {k: v for k, v in parsers.items() if v is not None}
    ts: dict[str, list[float]] = {k: [] for k in live}
    for m in msgs:
        for name, fn in live.items():
            t0 = time.perf_counter()
            fn(m)
            ts[name].append(time.perf_counter() - t0)
    return {k: ((float(np.percentile(ts[k], 50) * 1e6), float(np.percentile(ts[k], 99) * 1e6)) if k in ts else None)
            for k in parsers}  # fmt: skip


def bench_mediapipe(video: Path, rounds: int, max_frames: int | None = None) -> dict:
    import cv2
    import mediapipe as mp
    from mediapipe.tasks.python import BaseOptions, vision

    from orca.teleop.assets import resolve_model

    cap = cv2.VideoCapture(str(video))
    frames = []
    while max_frames is None or len(frames) < max_frames:
        ok, f = cap.read()
        if not ok:
            break
        frames.append(np.ascontiguousarray(f[:, :, ::-1]))
    model = str(resolve_model())

    def make(mode):
        return vision.HandLandmarker.create_from_options(vision.HandLandmarkerOptions(
            base_options=BaseOptions(model_asset_path=model), running_mode=mode, num_hands=1))  # fmt: skip

    times: dict[str, list[float]] = {"video": [], "image": []}
    found = {"video": 0, "image": 0}
    for _ in range(rounds):
        for mode in ("video", "image"):  # interleaved: one full pass each, alternating
            lm = make(vision.RunningMode.VIDEO if mode == "video" else vision.RunningMode.IMAGE)
            for i, rgb in enumerate(frames):
                img = mp.Image(image_format=mp.ImageFormat.SRGB, data=rgb)
                t0 = time.perf_counter()
                res = lm.detect_for_video(img, int(i * 1000 / 30)) if mode == "video" else lm.detect(img)
                times[mode].append(time.perf_counter() - t0)
                found[mode] += bool(res.hand_world_landmarks)
            lm.close()
    n = len(frames) * rounds
    out = {}
    for mode, ts in times.items():
        med = float(np.median(ts))
        out[mode] = {"p50": _pct(ts, 50), "p99": _pct(ts, 99), "fps": 1.0 / med, "found": found[mode] / n}
    out["frames"] = len(frames)
    return out


def bench_video_pipeline(video: Path, max_frames: int | None = None) -> dict:
    from orca.config import compose
    from orca.pipeline import build_pipeline

    cfg = compose(["source=video", f"source.path={video}", "source.realtime=false",
                   f"source.max_frames={'null' if max_frames is None else max_frames}",
                   "retargeter=none", "retargeter.type=bench_probe", "sink=mock", "pipeline.status=false",
                   "pipeline.rate_hz=200", "pipeline.duration_s=null"])  # fmt: skip
    t0 = time.perf_counter()
    r = build_pipeline(cfg).run()
    wall = time.perf_counter() - t0
    s = r.node("source").extra
    # counters that stayed at zero are absent from the stats (no hand in the clip: nothing published)
    return {"frames": s.get("frames", 0), "published": s.get("published", 0),
            "commands": r.node("sink").extra["commands"], "fps": s.get("frames", 0) / wall, "mp_p50": s.get("mediapipe_ms_p50", float("nan"))}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0, help="length of each streamed run")
    ap.add_argument("--rounds", type=int, default=2, help="interleaved MediaPipe passes over the video")
    ap.add_argument("--video", type=Path, default=None, help="the clip for the MediaPipe sections "
                    "(default: tests/data/human_hand_video.mp4)")  # fmt: skip
    ap.add_argument("--smoke", action="store_true", help="tiny sizes, ~15 s, a generated clip; figures mean nothing")
    args = ap.parse_args()
    decode_n, max_frames = 2000, None
    tmp = tempfile.TemporaryDirectory(prefix="bench_teleop_")
    video = args.video
    if args.smoke:
        smoke_banner()
        args.seconds, args.rounds, decode_n, max_frames = 0.3, 1, 100, 8
        video = video or tiny_clip(Path(tmp.name))
    else:
        video = video or default_video()
    print(f"machine: {machine()}")
    print(f"\n## Quest WebSocket 90 Hz stream → pipeline → mock sink ({args.seconds:g} s each)")
    print(f"load average before: {os.getloadavg()[0]:.2f}")
    print(
        "| pipeline rate | sent | received | commands | dropped (bad) | superseded | latency p50 / p99 | "
        "of which waiting in the pipeline p50 / p99 |"
    )
    print("|---|---|---|---|---|---|---|---|")
    runs = [
        (100, ("pipeline.wake_on_input=false",), "100 Hz, fixed ticks only"),
        (100, (), "100 Hz, wake on input (default)"),
        (100, ("pipeline.realtime=true",), "100 Hz, wake on input + realtime"),
        (250, ("pipeline.wake_on_input=false",), "250 Hz, fixed ticks only"),
    ]
    for rate, extra, label in runs:
        q = bench_quest(rate, args.seconds, extra=extra)
        print(f"| {label} | {q['sent']} | {q['received']:.0f} | {q['commands']:.0f} | {q['dropped']:.0f} | "
              f"{q['superseded'] + q['sched_drops']:.0f} | {q['p50']:.2f} / {q['p99']:.2f} ms | "
              f"{q['pipe50']:.2f} / {q['pipe99']:.2f} ms |")  # fmt: skip
    print("\n## Host cost per message (parse + validate + wrist frame), µs")
    print("| wire format | p50 | p99 |")
    print("|---|---|---|")
    for name, (p50, p99) in bench_decode(decode_n).items():
        print(f"| {name} | {p50:.0f} | {p99:.0f} |")
    print("\n## WebXR JSON: the parse alone (same messages, interleaved), µs")
    print("| JSON decoder | p50 | p99 |")
    print("|---|---|---|")
    for name, r in bench_json(decode_n).items():
        print(f"| {name} | {r[0]:.1f} | {r[1]:.1f} |" if r else f"| {name} | not installed (the bench extra) | |")
    g = bench_grpc(args.seconds)
    print(f"\n## gRPC link 90 Hz (publisher → source=grpc → pipeline 250 Hz → mock sink, {args.seconds:g} s)")
    print(f"sent {g['sent']}, received {g['received']:.0f}, commands {g['commands']:.0f}, dropped {g['dropped']:.0f}, "
          f"latency p50 {g['p50']:.2f} ms, p99 {g['p99']:.2f} ms (in the pipeline: p50 {g['pipe50']:.2f}, "
          f"p99 {g['pipe99']:.2f} ms)")  # fmt: skip
    if video is not None and video.is_file():
        m = bench_mediapipe(video, args.rounds, max_frames)
        print(f"\n## MediaPipe HandLandmarker on {video.name} ({m['frames']} frames × {args.rounds}, interleaved)")
        print("| mode | ms/frame p50 | p99 | fps (1/median) | hand found |")
        print("|---|---|---|---|---|")
        for mode, label in (("video", "VIDEO, tracking (orca)"), ("image", "IMAGE, detect every frame")):
            x = m[mode]
            print(f"| {label} | {x['p50']:.2f} | {x['p99']:.2f} | {x['fps']:.1f} | {100 * x['found']:.1f} % |")
        print(f"ratio IMAGE/VIDEO median time: {m['image']['p50'] / m['video']['p50']:.2f}×")
        v = bench_video_pipeline(video, max_frames)
        print(
            f"\n## source=video → retargeter → mock sink, as fast as it goes: {v['fps']:.1f} frames/s "
            f"({v['frames']:.0f} frames, {v['published']:.0f} with a hand, {v['commands']:.0f} commands, "
            f"MediaPipe p50 {v['mp_p50']:.1f} ms)"
        )
    else:
        print(f"\n(no video{f' at {video}' if video else ''}: MediaPipe figures skipped; pass --video)")
    tmp.cleanup()


if __name__ == "__main__":
    main()
