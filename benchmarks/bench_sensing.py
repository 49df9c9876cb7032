"""Sensor read rates beside the 17-motor loop, and what the sensing costs that loop, against the emulator.

One ``orca emulate --precise variant=full`` process (17 Dynamixel motors at 1 Mbaud with real wire time, plus the
sensing board on its own pty: the encoder stream at about 466 frames/s and the tactile stream at 50 frames/s) and
the driver in this process.  Interleaved per round, each for ``--seconds``:

* ``OrcaHand``: the plain motor tick (:meth:`OrcaHand.command`: goals + read of all 17 motors);
* ``OrcaHandTouch``: the same tick on the full hand: the sensing link's reader thread demultiplexes both
  streams, every tick trims the targets by the encoder error (the PI joint loop) and reads the newest tactile
  frame, and the returned state is the encoders'.

Printed: tick rate and p50/p99 of each, the host CPU per tick (the driver process, every thread), the sensing streams' frame rates as received during the loop, and the
cost (the difference of the median ticks; the motor loop's target is 100 Hz, a 10 ms tick).

Run: ``PYTHONPATH=$PWD python benchmarks/bench_sensing.py [--rounds 3 --seconds 3]`` (full run: about 1 min on
2 cores).  ``--smoke``: one round, 0.3 s per driver, ~20 s; the figures mean nothing (the test suite runs it).
"""

from __future__ import annotations

import argparse
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))

BAUD = 1_000_000
WARMUP = 20


class EmulatorProcess:
    def __init__(self) -> None:
        env = dict(os.environ, PYTHONPATH=str(HERE.parent))
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "orca.cli", "emulate", "--precise", "--seed", "1", "--return-delay-us", "0",
             "hand=dynamixel", "variant=full"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
        )  # fmt: skip
        self.port = self.proc.stdout.readline().strip()  # type: ignore[union-attr]
        self.sensor_port = self.proc.stdout.readline().strip()  # type: ignore[union-attr]
        if not self.port or not self.sensor_port:
            raise RuntimeError(self.proc.stderr.read())  # type: ignore[union-attr]

    def stop(self) -> None:
        self.proc.send_signal(signal.SIGINT)
        self.proc.communicate(timeout=10)


def _loop(tick, seconds: float) -> list[float]:
    for _ in range(WARMUP):
        tick()
    laps = []
    end = time.perf_counter() + seconds
    while (t := time.perf_counter()) < end:
        tick()
        laps.append(time.perf_counter() - t)
    return laps


def run(driver: str, emu: EmulatorProcess, cal: str, seconds: float) -> dict[str, float]:
    from orca.hardware.hand import OrcaHand
    from orca.hardware.touch_hand import OrcaHandTouch

    if driver == "OrcaHand":
        hand = OrcaHand(port=emu.port, baudrate=BAUD, calibration_path=cal)
    else:
        hand = OrcaHandTouch(port=emu.port, baudrate=BAUD, calibration_path=cal, sensor_port=emu.sensor_port,
                             variant="full")  # fmt: skip
    hand.connect()
    try:
        hand.enable_torque()
        if driver != "OrcaHand" and not hand.loop_active:
            hand.anchor_encoders(settle_s=0.3, sample_s=0.05)
        q = hand.get_joint_positions_array()

        def tick() -> None:
            hand.command(q)
            if driver != "OrcaHand":
                hand.get_tactile_forces()

        enc0 = tac0 = 0
        if driver != "OrcaHand":
            enc0, tac0 = hand.encoders.frames_ok, hand.tactile.frames_ok  # type: ignore[attr-defined]
        t0, cpu0 = time.perf_counter(), time.process_time()
        laps = _loop(tick, seconds)
        span, cpu = time.perf_counter() - t0, time.process_time() - cpu0
        out = {"rate_hz": len(laps) / sum(laps), "p50_ms": 1e3 * float(np.median(laps)),
               "p99_ms": 1e3 * float(np.percentile(laps, 99)),
               # CPU of the driver process (every thread: the sensing reader too) per tick: what the sensing costs
               # the host, unlike wall time hardly moved by other jobs on a shared machine
               "cpu_ms": 1e3 * cpu / (len(laps) + WARMUP)}  # fmt: skip
        if driver != "OrcaHand":
            out["encoder_hz"] = (hand.encoders.frames_ok - enc0) / span  # type: ignore[attr-defined]
            out["tactile_hz"] = (hand.tactile.frames_ok - tac0) / span  # type: ignore[attr-defined]
            out["loop_active"] = float(hand.loop_active)  # type: ignore[attr-defined]
        return out
    finally:
        hand.disconnect()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--smoke", action="store_true", help="1 round, 0.3 s per driver; figures mean nothing")
    args = ap.parse_args()
    from _machine import machine, smoke_banner

    if args.smoke:
        smoke_banner()
        args.rounds, args.seconds = 1, 0.3
    print(machine())
    from bench_motors import _stops_calibration

    emu = EmulatorProcess()
    results: dict[str, list[dict[str, float]]] = {}
    try:
        with tempfile.TemporaryDirectory() as d:
            cal = os.path.join(d, "cal.yaml")
            _stops_calibration(emu.port, BAUD, cal)
            for r in range(args.rounds):
                for driver in ("OrcaHand", "OrcaHandTouch"):
                    res = run(driver, emu, cal, args.seconds)
                    results.setdefault(driver, []).append(res)
                    extra = (f"; encoder {res['encoder_hz']:.0f} frames/s, tactile {res['tactile_hz']:.0f} frames/s"
                             if "encoder_hz" in res else "")  # fmt: skip
                    print(f"round {r + 1} {driver:<14} {res['rate_hz']:7.1f} Hz (p50 {res['p50_ms']:.2f} ms, "
                          f"p99 {res['p99_ms']:.2f} ms, CPU {res['cpu_ms']:.2f} ms/tick){extra}", flush=True)  # fmt: skip
    finally:
        emu.stop()
    med = {k: {m: statistics.median(x[m] for x in v) for m in v[0]} for k, v in results.items()}
    plain, touch = med["OrcaHand"], med["OrcaHandTouch"]
    print()
    print(f"{args.rounds} interleaved rounds of {args.seconds:g} s, medians; 17 Dynamixel motors at 1 Mbaud")
    print("| driver | tick rate | p50 / p99 tick | host CPU / tick | encoder frames/s | tactile frames/s |")
    print("|---|---|---|---|---|---|")
    print(f"| OrcaHand (motors) | {plain['rate_hz']:.0f} Hz | {plain['p50_ms']:.2f} / {plain['p99_ms']:.2f} ms | "
          f"{plain['cpu_ms']:.2f} ms | - | - |")  # fmt: skip
    print(f"| OrcaHandTouch (full: loop + tactile) | {touch['rate_hz']:.0f} Hz | {touch['p50_ms']:.2f} / "
          f"{touch['p99_ms']:.2f} ms | {touch['cpu_ms']:.2f} ms | {touch['encoder_hz']:.0f} | "
          f"{touch['tactile_hz']:.0f} |")  # fmt: skip
    cost = touch["p50_ms"] - plain["p50_ms"]
    verdict = "within" if touch["p99_ms"] < 10.0 else "outside"
    print(f"sensing costs the motor tick {cost:+.2f} ms at p50 and {touch['cpu_ms'] - plain['cpu_ms']:+.2f} ms of host "
          f"CPU; p99 {touch['p99_ms']:.2f} ms is {verdict} the 10 ms (100 Hz) tick")  # fmt: skip


if __name__ == "__main__":
    main()
