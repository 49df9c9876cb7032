"""Human-readable run status: a live one-line status while running, a table at the end."""

from __future__ import annotations

import sys

from orca.pipeline.scheduler import RunReport


def _ms(v: float, digits: int = 2) -> str:
    """``v`` ms, or ``–`` when there is no sample yet (never ``nan``)."""
    return "–" if v != v else f"{v:.{digits}f}"


def _node(n) -> str:
    if n.timed == "wait":  # a blocking source's read time is the wait for its next frame
        return f"{n.name}:{n.component} " + ("no frame yet" if n.calls == 0 else f"wait {_ms(n.p99_ms)}ms")
    return f"{n.name}:{n.component} {_ms(n.p99_ms)}ms"


def status_line(r: RunReport) -> str:
    nodes = "  ".join(_node(n) for n in r.nodes)
    latency = f"latency p50 {_ms(r.latency_p50_ms, 1)} ms" if r.latency_count else "latency – (no command yet)"
    return (
        f"orca | {r.rate_hz:6.1f}/{r.target_rate_hz:g} Hz | {latency} | tick p99 {_ms(r.tick_p99_ms)} ms | "
        f"jitter p99 {_ms(r.jitter_p99_ms)} ms | overruns {r.overruns} | drops {r.drops} | {nodes}"
    )


class LiveStatus:
    """Prints :func:`status_line` in place on a terminal, or one line every few seconds elsewhere."""

    def __init__(self, stream=None, every_n_when_piped: int = 5) -> None:
        self.stream = stream or sys.stderr
        self.tty = self.stream.isatty()
        self.every = every_n_when_piped
        self._n = 0

    def __call__(self, r: RunReport) -> None:
        self._n += 1
        if self.tty:
            self.stream.write("\r\x1b[2K" + status_line(r)[:200])
            self.stream.flush()
        elif self._n % self.every == 0:
            self.stream.write(status_line(r) + "\n")

    def close(self) -> None:
        if self.tty and self._n:
            self.stream.write("\n")
            self.stream.flush()


def print_report(r: RunReport, console=None) -> None:
    from rich.console import Console
    from rich.table import Table

    console = console or Console(stderr=True)
    t = Table(title=f"orca run: {r.ticks} ticks in {r.duration_s:.2f} s ({r.rate_hz:.1f} Hz of {r.target_rate_hz:g})")
    for col in ("node", "component", "calls", "timed", "p50 ms", "p99 ms", "max ms", "drops"):
        t.add_column(col, justify="left" if col in ("node", "component", "timed") else "right", no_wrap=True)
    for n in r.nodes:
        timed = "wait for frame" if n.timed == "wait" else "step"
        t.add_row(n.name, n.component, str(n.calls), timed, _ms(n.p50_ms, 3), _ms(n.p99_ms, 3), _ms(n.max_ms, 3),
                  str(n.drops))  # fmt: skip
    console.print(t)
    if r.latency_count:
        console.print(
            f"latency receive → command: p50 {_ms(r.latency_p50_ms, 1)} ms, p99 {_ms(r.latency_p99_ms, 1)} ms "
            f"over {r.latency_count} commands (from when orca received a frame to when the sink had its command)",
            soft_wrap=True, highlight=False,
        )  # fmt: skip
    for n in r.nodes:
        if n.extra:
            console.print(f"  {n.name} ({n.component}): " + " ".join(f"{k}={v:g}" for k, v in n.extra.items()),
                          soft_wrap=True, highlight=False)  # fmt: skip
    console.print(
        f"tick p50/p99 {_ms(r.tick_p50_ms, 3)}/{_ms(r.tick_p99_ms, 3)} ms, jitter p50/p99 {_ms(r.jitter_p50_ms, 3)}/"
        f"{_ms(r.jitter_p99_ms, 3)} ms, overruns {r.overruns}, input-driven ticks {r.event_ticks}, stopped: "
        f"{r.stop_reason}",
        soft_wrap=True,
    )
