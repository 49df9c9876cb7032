"""The pictures in docs/hardware.md, made by orca's own code against the emulator.

* ``hardware_calibration.png``: every motor's position during a full calibration (normalised to its true hard
  stops), with the limits the calibration recorded;
* ``hardware_stress_temperature.png``: ``orca stress`` on an emulated hand that heats quickly, aborting at 70 °C.

Run: ``PYTHONPATH=$PWD python benchmarks/figures_hardware.py [--out docs/img]``.
"""

from __future__ import annotations

import argparse
import tempfile
import threading
import time
from pathlib import Path

import numpy as np


def calibration_figure(out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from orca.core.joints import JOINT_NAMES
    from orca.hardware.emulator import Emulator
    from orca.hardware.hand import OrcaHand

    with Emulator.for_hand("dynamixel", seed=3, time_scale=1.0) as emu, tempfile.TemporaryDirectory() as d:
        hand = OrcaHand(port=emu.port, calibration_path=Path(d) / "cal.yaml")
        hand.connect()
        ids = hand.motor_ids
        samples: list[tuple[float, list[float]]] = []
        stop = threading.Event()

        def sample() -> None:
            t0 = time.monotonic()
            while not stop.is_set():
                snap = emu.snapshot()
                samples.append((time.monotonic() - t0, [snap[i]["theta"] for i in ids]))
                time.sleep(0.01)

        th = threading.Thread(target=sample, daemon=True)
        steps: list[tuple[float, int]] = []
        t_start = time.monotonic()
        th.start()
        data = hand.calibrate(progress=lambda e: steps.append((time.monotonic() - t_start, e.step))
                              if e.kind == "step_started" else None)  # fmt: skip
        stop.set()
        th.join()
        hand.disconnect()
        truth = {i: (emu.motor(i).p.stop_lo, emu.motor(i).p.stop_hi) for i in ids}
        errors = []
        for i in ids:
            lo, hi = emu.stops_reported(i)
            lim = data.motors[i]
            errors += [abs(lim.lower - lo), abs(lim.upper - hi)]
    t = np.array([s[0] for s in samples])
    theta = np.array([s[1] for s in samples])
    fig, ax = plt.subplots(figsize=(10, 5.2), dpi=110)
    cmap = plt.get_cmap("tab20")
    for k, (j, i) in enumerate(zip(JOINT_NAMES, ids, strict=True)):
        lo, hi = truth[i]
        ax.plot(t, (theta[:, k] - lo) / (hi - lo), color=cmap(k % 20), lw=1.2, label=j)
    ax.axhline(0, color="k", lw=0.8, ls=":")
    ax.axhline(1, color="k", lw=0.8, ls=":")
    for ts, n in steps:
        ax.axvline(ts, color="0.85", lw=0.6, zorder=0)
        ax.text(ts, 1.12, str(n), fontsize=6, color="0.4", ha="left")
    ax.set_ylim(-0.15, 1.2)
    ax.set_xlabel("time (s)")
    ax.set_ylabel("motor position, 0 = lower stop, 1 = upper stop")
    ax.set_title(
        f"orca calibrate on the emulator: 16 steps, worst limit error {max(errors) * 1000:.1f} mrad "
        "(torque released at each stop: the tendon relaxes onto it)", fontsize=9,
    )  # fmt: skip
    ax.grid(alpha=0.25)
    ax.legend(fontsize=6.5, ncol=1, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    fig.savefig(out / "hardware_calibration.png")
    plt.close(fig)
    print(f"wrote {out / 'hardware_calibration.png'} (worst error {max(errors):.4f} rad)")


def stress_figure(out: Path) -> None:
    from orca.hardware.emulator import Emulator
    from orca.hardware.hand import OrcaHand
    from orca.hardware.stress import stress_test

    with tempfile.TemporaryDirectory() as d, Emulator.for_hand("dynamixel", seed=3, time_scale=4.0) as emu:
        hand = OrcaHand(port=emu.port, calibration_path=Path(d) / "cal.yaml")
        hand.connect()
        hand.calibrate()
        for m in emu.motors:  # then a hand that heats quickly (worn gears, a warm room), so the abort shows
            m.p.heat_per_ma2_s, m.p.cool_tau_s = 1.2e-4, 120.0
        report = stress_test(hand, cycles=60, move_s=0.4, dwell_s=0.6, csv_path=Path(d) / "stress.csv",
                             plot_path=out / "hardware_stress_temperature.png")  # fmt: skip
        hand.disconnect()
    print(f"wrote {report.plot_path}: {report.cycles_done} cycles, {report.reason or 'completed'}")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default="docs/img")
    args = ap.parse_args()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    calibration_figure(out)
    stress_figure(out)


if __name__ == "__main__":
    main()
