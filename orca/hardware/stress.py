"""The durability test: cycle all 17 joints between open and closed over their full ROM and watch the heat.

Each cycle moves every joint from its lower to its upper ROM limit (inset by ``margin`` of the span so the
tendons are not driven into the stops on every cycle) over ``move_s``, dwells ``dwell_s``, and back.  Temperatures
are polled at ``poll_hz`` (2 Hz by default) into a CSV; the test aborts, torque off, as soon as any motor reaches
``abort_c`` (70 °C by default).  A plot of every motor's temperature over time goes next to the CSV.
"""

from __future__ import annotations

import csv
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from orca.core.joints import JOINT_NAMES
from orca.errors import OrcaError
from orca.hardware.link import PortLostError

if TYPE_CHECKING:
    from orca.hardware.hand import OrcaHand


@dataclass
class StressReport:
    cycles_done: int = 0
    cycles_planned: int = 0
    aborted: bool = False
    reason: str = ""
    max_temperature_c: float = float("nan")
    hottest_joint: str = ""
    duration_s: float = 0.0
    csv_path: Path | None = None
    plot_path: Path | None = None
    rows: list[list[float]] = field(default_factory=list)
    #: the stop signal that interrupted the run (SIGINT, SIGTERM, SIGHUP, SIGQUIT), 0 if none
    signal: int = 0


def stress_test(
    hand: OrcaHand,  # connected, calibrated
    *,
    cycles: int = 10,
    move_s: float = 1.0,
    dwell_s: float = 1.0,
    poll_hz: float = 2.0,
    abort_c: float = 70.0,
    margin: float = 0.03,
    rate_hz: float = 50.0,
    csv_path: str | Path | None = None,
    plot_path: str | Path | None = None,
    progress: Callable[[int, int, float], None] | None = None,
) -> StressReport:
    """Run the durability cycle; returns the report (and writes the CSV and the plot when paths are given)."""
    lo, hi = hand.model.lower, hand.model.upper
    span = hi - lo
    open_q, closed_q = lo + margin * span, hi - margin * span
    report = StressReport(cycles_planned=cycles)
    header = ["t_s", "cycle", "phase", *[f"{j}_c" for j in JOINT_NAMES]]
    t0 = time.monotonic()
    next_poll = t0
    period = 1.0 / poll_hz

    def poll(cycle: int, phase: float) -> bool:
        nonlocal next_poll
        now = time.monotonic()
        if now < next_poll:
            return False
        next_poll = now + period
        temps = hand.read_state().temperature_c
        report.rows.append([now - t0, cycle, phase, *[float(x) for x in temps]])
        hottest = int(np.nanargmax(temps))
        if float(temps[hottest]) >= abort_c:
            report.aborted = True
            report.reason = f"{JOINT_NAMES[hottest]} reached {temps[hottest]:.0f} °C (limit {abort_c:.0f} °C)"
            return True
        return False

    def move(a: np.ndarray, b: np.ndarray, seconds: float, cycle: int, phase: float) -> bool:
        steps = max(1, int(seconds * rate_hz))
        for s in range(1, steps + 1):
            hand.set_joint_positions(a + (b - a) * (s / steps))
            if poll(cycle, phase):
                return True
            time.sleep(1.0 / rate_hz)
        return False

    def dwell(seconds: float, cycle: int, phase: float) -> bool:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            if poll(cycle, phase):
                return True
            time.sleep(min(0.05, period))
        return False

    try:
        hand.enable_torque()
        start = np.clip(hand.get_joint_positions_array(), lo, hi)
        if move(start, open_q, move_s, 0, 0.0):
            raise _Abort
        for c in range(1, cycles + 1):
            if (move(open_q, closed_q, move_s, c, 1.0) or dwell(dwell_s, c, 1.0)
                    or move(closed_q, open_q, move_s, c, 0.0) or dwell(dwell_s, c, 0.0)):  # fmt: skip
                raise _Abort
            report.cycles_done = c
            if progress is not None:
                progress(c, cycles, float(np.nanmax(report.rows[-1][3:])) if report.rows else float("nan"))
    except _Abort:
        pass
    except KeyboardInterrupt as e:
        signum = getattr(e, "signum", 0)  # orca.signals.StopSignal names the signal
        report.aborted, report.reason = True, f"interrupted ({e})" if signum else "interrupted (Ctrl-C)"
        report.signal = signum
    except (OrcaError, PortLostError) as e:
        report.aborted, report.reason = True, str(e)
    finally:
        try:
            hand.disable_torque()
        except (OrcaError, OSError):
            pass
    report.duration_s = time.monotonic() - t0
    if report.rows:
        temps = np.array([r[3:] for r in report.rows])
        j = int(np.nanargmax(np.nanmax(temps, axis=0)))
        report.max_temperature_c, report.hottest_joint = float(np.nanmax(temps)), JOINT_NAMES[j]
    if csv_path is not None:
        report.csv_path = Path(csv_path)
        report.csv_path.parent.mkdir(parents=True, exist_ok=True)
        with open(report.csv_path, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(header)
            w.writerows([[f"{r[0]:.3f}", int(r[1]), int(r[2]), *[f"{x:.1f}" for x in r[3:]]] for r in report.rows])
    if plot_path is not None and report.rows:
        report.plot_path = Path(plot_path)
        plot_temperatures(report, report.plot_path, abort_c)
    return report


class _Abort(Exception):
    pass


def plot_temperatures(report: StressReport, path: Path, abort_c: float) -> None:
    """Every motor's temperature over the run, with the abort line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = np.array(report.rows)
    t = rows[:, 0]
    fig, ax = plt.subplots(figsize=(9, 4.5), dpi=110)
    cmap = plt.get_cmap("tab20")
    for k, j in enumerate(JOINT_NAMES):
        ax.plot(t, rows[:, 3 + k], color=cmap(k % 20), lw=1.3, label=j)
    ax.axhline(abort_c, color="crimson", ls="--", lw=1.2, label=f"abort {abort_c:.0f} °C")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("motor temperature (°C)")
    status = f"aborted: {report.reason}" if report.aborted else f"{report.cycles_done} cycles completed"
    ax.set_title(f"orca stress: {status}", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=6.5, ncol=2, loc="upper left", bbox_to_anchor=(1.01, 1.0))
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
