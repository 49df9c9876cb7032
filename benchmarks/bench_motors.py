"""17-motor read+write loop rate against the emulator with real wire time, vs the wire-time limit, vs orca_core.

Each measurement starts a fresh ``orca emulate --precise`` process (17 Dynamixel motors, return delay 0, the
given baud rate), connects one driver, and runs its per-tick loop (write all 17 goal positions, read the state of
all 17) for ``--seconds``.  The emulator delivers every reply only when its last byte would have crossed the wire
at that baud rate, and counts the bytes of each instruction, so

    wire-time limit (Hz) = baud / (10 bits x bytes per loop)

is exact for what each driver sends; efficiency = measured rate / that limit.  Drivers, interleaved per round:

* ``orca chain``: :meth:`orca.hardware.motors.MotorChain.exchange` (SYNC_WRITE of the goals and a FAST_BULK_READ
  of each motor's 7-byte indirect block: current or load, position, temperature; both in one write);
* ``orca hand``: the full joint-space tick the real sink runs (:meth:`OrcaHand.command`: ROM and limit clamping,
  mapping, thermal/stale/fault checks), with a calibration file built from the emulator's stops;
* ``orca_core``: the peer ``orca_core`` 0.12.0 ``DynamixelClient`` (``write_desired_pos`` +
  ``read_position_velocity_current``: SYNC_WRITE + its own fast sync read of 10 bytes) on the same emulator.

Every driver holds the hand with torque on, at its current position, so the emulator does the same work for all.

Run: ``PYTHONPATH=$PWD python benchmarks/bench_motors.py [--rounds 3 --seconds 3]`` (full run: about 1.5 min on
2 cores; on a shared machine, ``nice -n -10`` in front keeps other jobs from dominating the figures).
``--smoke``: one round, one baud rate, 0.2 s per driver, ~10 s; the figures mean nothing (the test suite runs it).

``--pipeline-s 60`` instead runs the whole ``orca run sink=real`` pipeline at 100 Hz (the default synthetic source
and keyvector retargeter, then the bus alone) and prints its rate and overruns per minute beside the bus ceiling
(the median ``orca hand`` tick) and each node's p50/p99, i.e. what the 10 ms tick spends where; each with the
split-phase bus I/O (``sink.overlap_bus=true``, the default: the wire time overlaps the sleep between ticks) and
with the blocking tick (``false``, what it was before), and each of those without and with ``--cpu-load N`` busy
processes competing for the cores (full run at 60 s: about 10 min).  ``--smoke`` adds one 0.5 s pipeline run per
mode.
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import platform
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

IDS = list(range(1, 18))
LOOP_INSTRUCTIONS = {0x83, 0x8A, 0x82, 0x9A}  # SYNC_WRITE, FAST_SYNC_READ, SYNC_READ, FAST_BULK_READ


class EmulatorProcess:
    def __init__(self, baud: int, seed: int = 1) -> None:
        env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "orca.cli", "emulate", "--precise", "--stats", "--baudrate", str(baud),
             "--seed", str(seed), "--return-delay-us", "0", "hand=dynamixel"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env,
        )  # fmt: skip
        self.port = self.proc.stdout.readline().strip()  # type: ignore[union-attr]
        if not self.port:
            raise RuntimeError(self.proc.stderr.read())  # type: ignore[union-attr]

    def finish(self) -> dict:
        self.proc.send_signal(signal.SIGINT)
        # Generous: on a loaded 2-core machine the emulator can take seconds to be scheduled, drain and print.
        _, err = self.proc.communicate(timeout=60)
        line = [x for x in err.splitlines() if x.startswith("{")][-1]
        return json.loads(line)


def _stops_calibration(port: str, baud: int, path: str) -> None:
    """A calibration file from the emulator's true stops (the loop rate, not calibration, is measured here)."""
    from orca.core.hand_model import load_hand_model
    from orca.hardware.bus import DynamixelBus
    from orca.hardware.calibration_store import CalibrationData

    model = load_hand_model("dynamixel")
    data = CalibrationData.for_model(model)
    bus = DynamixelBus(port, baud)
    bus.open()
    res = bus.sync_read(IDS, 132, 4)
    bus.close()
    from orca.hardware.emulator import specs_from_hand

    for spec in specs_from_hand(model, seed=1):
        # the emulator reports positions in a frame shifted by whole turns: read where each motor is now
        raw = int.from_bytes(res.data[spec.motor_id], "little", signed=True) * 2 * np.pi / 4096
        shift = raw - spec.start  # type: ignore[operator]
        lim = data.limits(spec.motor_id)
        lim.lower, lim.upper = spec.stop_lo + shift, spec.stop_hi + shift
    data.complete = True
    data.save(path)


WARMUP = 20  # loops before timing starts (the emulator counts their bytes too)


def _loop(tick, seconds: float) -> list[float]:
    """Run ``tick`` for ``seconds`` after a short warm-up; the duration of every call."""
    for _ in range(WARMUP):
        tick()
    laps = []
    end = time.perf_counter() + seconds
    while True:
        t = time.perf_counter()
        if t > end:
            return laps
        tick()
        laps.append(time.perf_counter() - t)


def run_orca_chain(port: str, baud: int, seconds: float) -> list[float]:
    from orca.core.hand_model import load_hand_model
    from orca.core.joints import JOINT_NAMES
    from orca.hardware import control_table as ct
    from orca.hardware.bus import DynamixelBus
    from orca.hardware.motors import MotorChain

    model = load_hand_model("dynamixel")
    bus = DynamixelBus(port, baud)
    bus.open()
    chain = MotorChain(bus, model.motor_ids, [ct.motor_model(model.motor_models.for_joint(j)) for j in JOINT_NAMES])
    chain.ensure_indirect()  # what OrcaHand does at torque-on (torque is off here: EEPROM may be written)
    goals = chain.read_state().position.copy()
    chain.write_goal_positions(goals)
    chain.set_torque(True)  # every driver holds the hand with torque on: the same work for the emulator
    laps = _loop(lambda: chain.exchange(goals), seconds)  # SYNC_WRITE + FAST_SYNC_READ in one write
    bus.close()
    return laps


def run_orca_hand(port: str, baud: int, seconds: float) -> list[float]:
    from orca.hardware.hand import OrcaHand

    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "cal.yaml")
        _stops_calibration(port, baud, path)
        hand = OrcaHand(port=port, baudrate=baud, calibration_path=path)
        hand.connect()
        hand.enable_torque()  # as the real sink does: maps the indirect block, holds where the hand is
        q = hand.get_joint_positions_array()
        laps = _loop(lambda: hand.command(q), seconds)  # what the real sink does each tick
        hand.disconnect()
    return laps


def run_orca_core(port: str, baud: int, seconds: float) -> list[float]:
    import logging

    logging.disable(logging.CRITICAL)
    from orca_core.hardware.dynamixel_client import DynamixelClient

    client = DynamixelClient(IDS, port, baud)
    client.connect()
    pos = np.asarray(client.read_position_velocity_current().position)
    client.write_desired_pos(IDS, pos)
    client.set_torque_enabled(IDS, True)

    def tick() -> None:
        client.write_desired_pos(IDS, pos)
        client.read_position_velocity_current()

    laps = _loop(tick, seconds)
    client.disconnect()
    return laps


#: ``--pipeline-s``: `orca run sink=real` with the default pipeline (synthetic source, keyvector retargeter), and
#: with the bus alone (fixed poses, no retargeter), to show what a 100 Hz tick spends where
PIPELINES = {
    "default (synthetic + keyvector)": [],
    "bus only (poses, no retargeter)": ["source=poses", "retargeter=none"],
}


#: ``--pipeline-s``: the real sink's bus I/O, split phase (the default) and blocking (before)
BUS_MODES = {"split phase": "sink.overlap_bus=true", "blocking": "sink.overlap_bus=false"}


class CpuLoad:
    """``n`` busy processes at normal priority, competing with the pipeline and the emulator for the cores."""

    def __init__(self, n: int) -> None:
        spin = "import os\nparent = os.getppid()\nwhile os.getppid() == parent: pass"  # ends if the benchmark dies
        self.procs = [subprocess.Popen([sys.executable, "-c", spin]) for _ in range(n)]

    def stop(self) -> None:
        for p in self.procs:
            p.kill()
            p.wait()


def run_pipeline(port: str, baud: int, seconds: float, overrides: list[str]) -> dict:
    """`orca run sink=real` at 100 Hz for ``seconds``: rate, overruns per minute, each node's p50/p99."""
    from orca.config import compose
    from orca.pipeline import build_pipeline

    with tempfile.TemporaryDirectory() as d:
        path = os.path.join(d, "cal.yaml")
        _stops_calibration(port, baud, path)
        cfg = compose(["sink=real", f"sink.port={port}", f"sink.baudrate={baud}", f"sink.calibration_path={path}",
                       f"pipeline.duration_s={seconds}", "pipeline.status=false", *overrides])  # fmt: skip
        report = build_pipeline(cfg).run()
    nodes = {n.name: (n.p50_ms, n.p99_ms) for n in report.nodes}
    return {"rate_hz": report.rate_hz, "overruns_per_min": 60 * report.overruns / max(report.duration_s, 1e-9),
            "tick_p50_ms": report.tick_p50_ms, "tick_p99_ms": report.tick_p99_ms, "nodes": nodes}  # fmt: skip


def pipelines(baud: int, seconds: float, cpu_load: int, pipelines: dict[str, list[str]] | None = None,
              ceiling_s: float = 3.0) -> None:  # fmt: skip
    ceiling = measure("orca hand", baud, ceiling_s)
    print(
        f"bus ceiling at {baud / 1e6:g} Mbaud (orca hand tick, median): {1e3 / ceiling['p50_ms']:.0f} Hz "
        f"(p50 {ceiling['p50_ms']:.2f} ms, p99 {ceiling['p99_ms']:.2f} ms)"
    )
    print(f"{seconds:g} s per row at 100 Hz; CPU load = {cpu_load} busy processes beside the pipeline and the emulator")
    print()
    print("| pipeline | bus I/O | CPU load | rate | overruns / min | tick p50 / p99 | node p50 / p99 (ms) |")
    print("|---|---|---|---|---|---|---|")
    for load in sorted({0, cpu_load}):
        for name, overrides in (pipelines or PIPELINES).items():
            for mode, flag in BUS_MODES.items():  # interleaved, so a change in the machine's load hits both
                emu = EmulatorProcess(baud)
                busy = CpuLoad(load)
                try:
                    r = run_pipeline(emu.port, baud, seconds, [*overrides, flag])
                finally:
                    busy.stop()
                    emu.finish()
                nodes = ", ".join(f"{k} {a:.2f} / {b:.2f}" for k, (a, b) in r["nodes"].items())
                print(f"| {name} | {mode} | {load or 'none'} | {r['rate_hz']:.1f} Hz | {r['overruns_per_min']:.0f} | "
                      f"{r['tick_p50_ms']:.2f} / {r['tick_p99_ms']:.2f} ms | {nodes} |", flush=True)  # fmt: skip


DRIVERS = {"orca chain": run_orca_chain, "orca hand": run_orca_hand, "orca_core 0.12.0": run_orca_core}


def measure(name: str, baud: int, seconds: float) -> dict:
    emu = EmulatorProcess(baud)
    try:
        laps = np.array(DRIVERS[name](emu.port, baud, seconds))
    finally:
        stats = emu.finish()
    per = stats["bytes_by_instruction"]
    loops = len(laps) + WARMUP  # with the warm-up, which the emulator counted too
    loop_bytes = sum(sum(v) for k, v in per.items() if int(k) in LOOP_INSTRUCTIONS) / loops
    limit_hz = baud / (10 * loop_bytes)
    rate = len(laps) / laps.sum()
    return {"rate_hz": rate, "bytes_per_loop": loop_bytes, "limit_hz": limit_hz, "efficiency": rate / limit_hz,
            "p50_ms": float(np.percentile(laps, 50) * 1e3), "p99_ms": float(np.percentile(laps, 99) * 1e3),
            "median_efficiency": (1 / np.median(laps)) / limit_hz}  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--seconds", type=float, default=3.0)
    ap.add_argument("--bauds", default="1000000,3000000")
    ap.add_argument("--drivers", default=",".join(DRIVERS))
    ap.add_argument("--plot", default="", help="also save a bar chart here (e.g. docs/img/hardware_loop_rate.png)")
    ap.add_argument("--smoke", action="store_true", help="1 round, 1 Mbaud, 0.2 s per driver; figures mean nothing")
    ap.add_argument("--pipeline-s", type=float, default=0.0,
                    help="instead: run `orca run sink=real` at 100 Hz this long per pipeline (overruns per minute "
                         "beside the bus ceiling) at the first --bauds rate")  # fmt: skip
    ap.add_argument("--cpu-load", type=int, default=2, help="--pipeline-s: also run each row beside this many busy "
                    "processes (0 = only without)")  # fmt: skip
    args = ap.parse_args()
    if args.smoke:
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        from _machine import smoke_banner

        smoke_banner()
        args.rounds, args.seconds, args.bauds = 1, 0.2, "1000000"
    bauds = [int(b) for b in args.bauds.split(",")]
    if args.pipeline_s:
        from _machine import machine

        print(machine())
        pipelines(bauds[0], args.pipeline_s, args.cpu_load)
        return
    drivers = args.drivers.split(",")
    results: dict[tuple[int, str], list[dict]] = {}
    for r in range(args.rounds):
        for baud in bauds:
            for name in drivers:  # interleaved: A B C, A B C, ...
                res = measure(name, baud, args.seconds)
                results.setdefault((baud, name), []).append(res)
                print(f"round {r + 1} {baud:>8} {name:<18} {res['rate_hz']:7.1f} Hz  "
                      f"({res['bytes_per_loop']:.0f} B/loop, limit {res['limit_hz']:.0f} Hz, "
                      f"{100 * res['efficiency']:.0f} %; p50 {res['p50_ms']:.2f} ms, p99 {res['p99_ms']:.2f} ms)",
                      flush=True)  # fmt: skip
    cpu = next(
        (
            ln.split(":", 1)[1].strip()
            for ln in Path("/proc/cpuinfo").read_text().splitlines()
            if ln.startswith("model name")
        ),
        "?",
    )
    import orca_core

    print()
    print(f"machine: {cpu}, {os.cpu_count()} cores, load average {os.getloadavg()[0]:.1f}; "
          f"{platform.python_version()}; orca_core {getattr(orca_core, '__version__', '0.12.0')}; "
          f"{datetime.date.today().isoformat()}")  # fmt: skip
    print(f"{args.rounds} interleaved rounds of {args.seconds:g} s per driver and baud rate; medians")
    print()
    print(
        "| baud | driver | bytes/loop | wire-time limit | loop rate | of limit | p50 / p99 loop | "
        "rate at p50 (of limit) | vs orca_core |"
    )
    print("|---|---|---|---|---|---|---|---|---|")
    for baud in bauds:
        peer = results.get((baud, "orca_core 0.12.0"))
        for name in drivers:
            rs = results[(baud, name)]
            rate = statistics.median(x["rate_hz"] for x in rs)
            eff = statistics.median(x["efficiency"] for x in rs)
            p50 = statistics.median(x["p50_ms"] for x in rs)
            p99 = statistics.median(x["p99_ms"] for x in rs)
            meff = statistics.median(x["median_efficiency"] for x in rs)
            ratio = "-"
            if peer and name != "orca_core 0.12.0":
                ratio = f"{statistics.median(a['rate_hz'] / b['rate_hz'] for a, b in zip(rs, peer, strict=True)):.2f}x"
            print(f"| {baud / 1e6:g} M | {name} | {rs[0]['bytes_per_loop']:.0f} | {rs[0]['limit_hz']:.0f} Hz | "
                  f"{rate:.0f} Hz | {100 * eff:.0f} % | {p50:.2f} / {p99:.2f} ms | {1e3 / p50:.0f} Hz ({100 * meff:.0f} %) "
                  f"| {ratio} |")  # fmt: skip

    if args.plot:
        plot(results, bauds, drivers, Path(args.plot))
    if args.smoke:  # the pipeline mode too, tiny
        print()
        pipelines(bauds[0], 0.5, 0, {"bus only": PIPELINES["bus only (poses, no retargeter)"]}, ceiling_s=0.2)


def plot(results: dict, bauds: list[int], drivers: list[str], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(bauds), figsize=(4.6 * len(bauds), 3.8), dpi=110)
    for ax, baud in zip(np.atleast_1d(axes), bauds, strict=True):
        rates = [statistics.median(x["rate_hz"] for x in results[(baud, d)]) for d in drivers]
        p50 = [1e3 / statistics.median(x["p50_ms"] for x in results[(baud, d)]) for d in drivers]
        limits = [results[(baud, d)][0]["limit_hz"] for d in drivers]
        x = np.arange(len(drivers))
        ax.bar(x - 0.2, rates, 0.4, label="loop rate (mean)", color="#3b7dd8")
        ax.bar(x + 0.2, p50, 0.4, label="rate at median loop time", color="#8fb8ee")
        for k, lim in enumerate(limits):
            ax.plot(
                [k - 0.42, k + 0.42], [lim, lim], color="crimson", lw=2, label="wire-time limit" if k == 0 else None
            )
        ax.set_xticks(x, [d.replace(" 0.12.0", "\n0.12.0") for d in drivers], fontsize=8)
        ax.set_title(f"17 motors, read + write, {baud / 1e6:g} Mbaud", fontsize=9)
        ax.set_ylabel("Hz")
        ax.grid(axis="y", alpha=0.3)
    np.atleast_1d(axes)[0].legend(fontsize=7, loc="lower left", framealpha=0.95)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
