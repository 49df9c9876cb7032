"""The real hand's 100 Hz tick on a noisy bus: no false trip, no implausible value downstream.

An emulated Dynamixel hand (in this process) is first calibrated by the peer ``orca_core`` (so the motors carry
what orca_core leaves behind), then by orca; then orca drives it like ``orca run sink=real`` does
(:meth:`OrcaHand.command` every 10 ms, a slow open/close sweep) while the emulator drops ``--drop`` of its
replies, corrupts ``--corrupt`` of them, and now and then (``--late-every``) answers so late that the host has
given up and sent its next request.

Printed: ticks, rate, what the bus saw (timeouts, corrupt, rejected late replies), readings refused as
implausible, thermal trips and stale-motor stops (both must be 0 on a cool hand), and the count of implausible
values that reached the caller: a temperature outside [ambient - 1, hottest emulated + 2] °C or a motor position
outside its calibrated range (± 0.3 rad) in a state marked fresh.  A non-zero last figure is a bug.

Run: ``PYTHONPATH=$PWD nice -n 15 python benchmarks/bench_noisy_bus.py --duration-s 600`` (full run: about 11 min
on 2 cores, the orca_core calibration included).  ``--smoke``: 3 s of noisy bus, no orca_core, the same code path;
the figures mean nothing (the test suite runs it).
"""

from __future__ import annotations

import argparse
import math
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from _machine import machine, smoke_banner


def _orca_core_calibration(emu, folder: Path) -> str:
    try:
        import orca_core
        import yaml
    except ImportError:
        return "orca_core not installed: skipped"
    src = Path(orca_core.__file__).parent / "models" / "v2" / "orcahand-right" / "config.yaml"
    cfg = yaml.safe_load(src.read_text())
    cfg.update(port=emu.port, motor_type="dynamixel", baudrate=1_000_000)
    (folder / "config.yaml").write_text(yaml.safe_dump(cfg))
    hand = orca_core.OrcaHand(config_path=str(folder / "config.yaml"))
    ok, msg = hand.connect(interactive=False)
    if not ok:
        return f"orca_core could not connect: {msg}"
    try:
        hand.calibrate(blocking=True)
        hand.enable_torque()
        time.sleep(0.5)
        return f"orca_core calibrated the hand (calibrated={hand.calibrated}) and held it torqued"
    finally:
        hand.disconnect()


def _re_engage(hand) -> None:
    """After a stop (the stale-read guard on a starved host): torque on again, as an operator would."""
    for _ in range(20):
        try:
            hand.enable_torque()
            return
        except Exception as e:  # noqa: BLE001
            print(f"re-engage failed: {e}", flush=True)
            time.sleep(0.2)
    raise RuntimeError("the hand could not be re-engaged 20 times in a row")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration-s", type=float, default=600.0)
    ap.add_argument("--drop", type=float, default=0.05)
    ap.add_argument("--corrupt", type=float, default=0.02)
    ap.add_argument("--late-every", type=int, default=500, help="one reply 0.1 s late every N ticks (0 = never)")
    ap.add_argument("--seed", type=int, default=5)
    ap.add_argument("--skip-orca-core", action="store_true", help="no orca_core calibration first (a starved host)")
    ap.add_argument("--smoke", action="store_true", help="3 s, no orca_core; figures mean nothing")
    args = ap.parse_args()
    if args.smoke:
        smoke_banner()
        args.duration_s, args.skip_orca_core = 3.0, True

    from orca.hardware.emulator import Emulator
    from orca.hardware.hand import OrcaHand

    print(machine("emulator in-process, Dynamixel at 1 Mbaud"))
    folder = Path(tempfile.mkdtemp(prefix="orca-noisy-"))
    with Emulator.for_hand("dynamixel", seed=args.seed, time_scale=8.0) as emu:
        print("orca_core skipped" if args.skip_orca_core else _orca_core_calibration(emu, folder))
        hand = OrcaHand(hand="dynamixel", port=emu.port, calibration_path=folder / "orca" / "calibration.yaml")
        hand.connect()
        hand.calibrate()
        emu.time_scale = 1.0  # real-time physics for the run
        hand.enable_torque()
        lo, hi = hand.map.lower, hand.map.upper  # type: ignore[union-attr]
        model = hand.model
        open_q, fist_q = model.named_pose("open"), model.named_pose("fist")
        emu.drop_rate, emu.corrupt_rate = args.drop, args.corrupt
        ambient = emu.motors[0].p.ambient_c
        ticks = overruns = implausible_out = stale_stops = 0
        hottest = ambient
        period = 0.01
        t0 = next_t = time.perf_counter()
        last_print = t0
        while time.perf_counter() - t0 < args.duration_s:
            s = 0.5 - 0.5 * math.cos(2 * math.pi * (time.perf_counter() - t0) / 8.0)
            if args.late_every and ticks % args.late_every == args.late_every - 1:
                emu.delay_replies(0.1)
            try:
                hand.command(open_q + s * (fist_q - open_q))
            except Exception as e:  # noqa: BLE001 - a stop here is what the benchmark counts
                stale_stops += 1
                print(f"stopped: {e}", flush=True)
                _re_engage(hand)
            st = hand.chain.last  # type: ignore[union-attr]
            f = st.fresh
            hottest = max(hottest, max(m.temperature for m in emu.motors))
            temps, pos = st.temperature_c[f], st.position[f]
            implausible_out += int(((temps < ambient - 1) | (temps > hottest + 2)).sum())
            implausible_out += int(((pos < lo[f] - 0.3) | (pos > hi[f] + 0.3)).sum())
            ticks += 1
            next_t += period
            now = time.perf_counter()
            if now > next_t:
                overruns += 1
                next_t = now
            else:
                time.sleep(next_t - now)
            if now - last_print > 60:
                last_print = now
                print(
                    f"  {now - t0:5.0f} s: {ticks} ticks, trips {hand.thermal.trips}, implausible downstream "
                    f"{implausible_out}, refused {hand.chain.implausible}",
                    flush=True,
                )  # type: ignore[union-attr]
        elapsed = time.perf_counter() - t0
        stats = hand.stats()
        trips = hand.thermal.trips
        hand.disconnect()
    print(
        f"noise: {args.drop:.0%} replies dropped, {args.corrupt:.0%} corrupted, one 0.1 s late every "
        f"{args.late_every} ticks; emulator: {emu.stats.replies_dropped} dropped, {emu.stats.replies_corrupted} "
        f"corrupted of {emu.stats.replies + emu.stats.replies_dropped} replies"
    )
    print(f"ticks                      {ticks} in {elapsed:.0f} s ({ticks / elapsed:.1f} Hz, {overruns} overruns)")
    for key in ("bus_timeouts", "bus_corrupt", "bus_rejected", "bus_retries", "bus_recovered", "implausible_reads"):
        print(f"{key:<26} {stats.get(key, 0):.0f}")
    print(f"hottest emulated motor     {hottest:.1f} °C")
    print(f"thermal trips              {trips}")
    print(f"stale-motor stops          {stale_stops}  (the 0.25 s stale-read guard; a starved host trips it too)")
    print(f"implausible values out     {implausible_out}")


if __name__ == "__main__":
    np.set_printoptions(precision=3)
    main()
