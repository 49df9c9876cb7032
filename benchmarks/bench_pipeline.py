"""Foundation benchmarks: scheduler overhead per tick, tick jitter at 100 Hz, `orca --help` wall time, MCAP
write throughput.  Prints figures (no pass/fail).

    .venv/bin/python benchmarks/bench_pipeline.py            # full run: about 15 s on 2 cores
    .venv/bin/python benchmarks/bench_pipeline.py --smoke    # tiny sizes, a few seconds (the test suite runs it)
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from _machine import machine, smoke_banner  # benchmarks/ is on sys.path when run as a script

from orca.core.hand_model import default_hand_model
from orca.core.types import OrcaJointPositions
from orca.pipeline.component import ComponentConfig, Inputs, RunContext, Sink, Source
from orca.pipeline.graph import build_graph
from orca.pipeline.scheduler import Scheduler


class TrivialSource(Source):
    name = "trivial_source"
    outputs = {"joints": OrcaJointPositions}
    value = OrcaJointPositions.from_dict({"index_mcp": 0.1})

    def step(self, inputs: Inputs, t: float):
        return {"joints": self.value}


class TrivialSink(Sink):
    name = "trivial_sink"
    inputs = {"command": OrcaJointPositions}

    def step(self, inputs: Inputs, t: float):
        inputs.new("command")
        return None


def graph(ctx):
    s, k = TrivialSource(ComponentConfig(), ctx), TrivialSink(ComponentConfig(), ctx)
    s.node_name, k.node_name = "source", "sink"
    return build_graph({"source": s, "sink": k})


def bench_overhead(ctx, ticks=20000, rounds=5) -> list[float]:
    out = []
    for _ in range(rounds):
        sched = Scheduler(graph(ctx), 100, deterministic=True)
        t0 = time.perf_counter()
        sched.run(max_ticks=ticks)
        out.append((time.perf_counter() - t0) / ticks * 1e6)
    return out


def bench_jitter(ctx, seconds=5.0, realtime=False):
    return Scheduler(graph(ctx), 100, realtime=realtime).run(duration_s=seconds)


def bench_help(n=7) -> list[float]:
    exe = Path(sys.executable).with_name("orca")
    cmd = [str(exe), "--help"] if exe.exists() else [sys.executable, "-m", "orca.cli", "--help"]
    times = []
    for _ in range(n):
        t0 = time.perf_counter()
        subprocess.run(cmd, capture_output=True, check=True)
        times.append(time.perf_counter() - t0)
    return times


def bench_mcap(n=5000):
    from orca.core.types import HandFrame
    from orca.record.mcap import McapWriter
    from orca.schema.codec import codec_for
    from orca.sources.synthetic import HandPose, landmarks

    hand = HandFrame(landmarks=landmarks(HandPose.open()))
    joints = OrcaJointPositions.from_array(default_hand_model().neutral)
    with tempfile.TemporaryDirectory() as d:
        w = McapWriter(Path(d) / "b.mcap")
        ch, cj = codec_for(hand), codec_for(joints)
        t0 = time.perf_counter()
        for i in range(n):
            w.write("source.hand", ch, hand, i * 0.01)
            w.write("retargeter.joints", cj, joints, i * 0.01)
        w.close()
        dt = time.perf_counter() - t0
        size = (Path(d) / "b.mcap").stat().st_size
    return 2 * n / dt, w.bytes / dt / 1e6, size / 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--smoke", action="store_true", help="tiny sizes, a few seconds; figures mean nothing")
    args = ap.parse_args()
    if args.smoke:
        smoke_banner()
    ticks, rounds, jitter_s, helps, mcap_n = (300, 1, 0.2, 1, 100) if args.smoke else (20000, 5, 5.0, 7, 5000)
    ctx = RunContext(hand=default_hand_model())
    print(f"machine: {machine()}")
    oh = bench_overhead(ctx, ticks, rounds)
    print(
        f"scheduler overhead per tick (2 trivial nodes, deterministic): median {statistics.median(oh):.1f} µs "
        f"(rounds: {', '.join(f'{x:.1f}' for x in oh)}; goal ≤ 20 µs)"
    )
    for rt in (False, True):
        r = bench_jitter(ctx, jitter_s, realtime=rt)
        print(f"tick jitter at 100 Hz for {jitter_s:g} s{' (pipeline.realtime=true)' if rt else ''}: "
              f"p50 {r.jitter_p50_ms:.3f} ms, p99 {r.jitter_p99_ms:.3f} ms, overruns {r.overruns}, "
              f"achieved {r.rate_hz:.2f} Hz (goal p99 ≤ 1 ms)")  # fmt: skip
    print(f"load average during the run: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores")
    h = bench_help(helps)
    print(
        f"`orca --help` wall time: median {statistics.median(h) * 1e3:.0f} ms, min {min(h) * 1e3:.0f} ms "
        "(goal ≤ 500 ms)"
    )
    msgs, mbps, size = bench_mcap(mcap_n)
    print(
        f"MCAP write (HandFrame + joints, JSON, zstd): {msgs:,.0f} messages/s, {mbps:.1f} MB/s of JSON, "
        f"file {size:.2f} MB for {2 * mcap_n:,} messages"
    )


if __name__ == "__main__":
    main()
