"""The one scheduler: ticks the graph at a fixed rate, measures every node, and stops in a safe order.

Each tick reads the newest value on every stream, runs the nodes in graph order (sources, retargeters, sinks),
then lets recorders tap the streams that changed.  Blocking sources run ``read()`` on threads of their own and
write a latest-value slot: when a producer outpaces the loop the older value is dropped (and counted), never
queued, so latency cannot build up.  A tick that runs past its period counts as an overrun, and the schedule
skips ahead instead of bursting to catch up.

Every value on a stream carries its origin: when orca received it (a HandFrame's ``receive_time``, else the
moment a source handed it over), passed on by each node to what it computes from it.  When a sink steps on a
fresh command, ``now − origin`` is the receive → motor-command latency, summarised in the report.

Deterministic mode swaps in a simulated clock that advances one period per tick with no sleeping, and reads
blocking sources inline, so a run is reproducible and as fast as the machine allows.

Shutdown (end of run, Ctrl-C, SIGTERM, SIGHUP, SIGQUIT, or a node error): sinks go to their safe state first, then blocking
threads are told to stop, then every node is stopped in reverse start order (recorders last, so they flush the
final values).
"""

from __future__ import annotations

import math
import signal
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

from orca.errors import OrcaError
from orca.pipeline.component import Clock, Component, Inputs, Kind, Recorder
from orca.pipeline.graph import Graph
from orca.pipeline.timing import LatencyRing, RealClock, SimClock, sleep_until


class PipelineError(OrcaError):
    """A node failed while the pipeline ran (the pipeline was stopped safely first)."""


@dataclass
class _Slot:
    value: Any = None
    seq: int = 0
    time: float = float("nan")
    origin: float = float("nan")  # when orca received what this value was computed from (scheduler clock)


#: a ``receive_time`` further back than this is from another clock (a replayed file), not this run's
_MAX_PLAUSIBLE_AGE_S = 60.0


class _ThreadSlot:
    """Latest-value slot written by a blocking source's thread."""

    __slots__ = ("drops", "error", "lock", "published", "seq", "time", "values")

    def __init__(self) -> None:
        self.lock = threading.Lock()
        self.values: dict[str, Any] = {}
        self.time = float("nan")  # when read() returned the newest values
        self.seq = 0
        self.published = 0
        self.drops = 0
        self.error: BaseException | None = None


@dataclass
class NodeStats:
    name: str
    component: str
    kind: str
    calls: int
    p50_ms: float
    p99_ms: float
    max_ms: float
    drops: int
    extra: dict[str, float] = field(default_factory=dict)
    #: what p50/p99/max time: "step" (the node's work) or "wait" (a blocking source's read: mostly the wait
    #: for the next frame, not a latency)
    timed: str = "step"


@dataclass
class RunReport:
    ticks: int
    duration_s: float
    rate_hz: float
    target_rate_hz: float
    overruns: int
    event_ticks: int
    jitter_p50_ms: float
    jitter_p99_ms: float
    tick_p50_ms: float
    tick_p99_ms: float
    stop_reason: str
    nodes: list[NodeStats]
    #: receive → motor command: from when orca received a frame to when a sink's step on the command it
    #: became returned (NaN before the first command)
    latency_p50_ms: float = float("nan")
    latency_p99_ms: float = float("nan")
    latency_count: int = 0

    def node(self, name: str) -> NodeStats:
        for n in self.nodes:
            if n.name == name:
                return n
        raise KeyError(name)

    @property
    def drops(self) -> int:
        return sum(n.drops for n in self.nodes)


class Scheduler:
    """Runs a validated :class:`~orca.pipeline.graph.Graph`."""

    def __init__(
        self,
        graph: Graph,
        rate_hz: float = 100.0,
        *,
        deterministic: bool = False,
        clock: Clock | None = None,
        spin_s: float = 0.001,
        on_status: Callable[[RunReport], None] | None = None,
        status_period_s: float = 1.0,
        realtime: bool = False,
        wake_on_input: bool = True,
    ) -> None:
        if not rate_hz > 0:
            raise OrcaError(f"pipeline.rate_hz must be positive, got {rate_hz}")
        self.graph = graph
        self.rate_hz = float(rate_hz)
        self.period = 1.0 / self.rate_hz
        self.deterministic = deterministic
        self.clock: Clock = clock or (SimClock() if deterministic else RealClock())
        self.spin_s = spin_s
        self.on_status = on_status
        self.status_period_s = status_period_s
        self.realtime = realtime
        self.realtime_active = False
        #: run an extra tick as soon as a blocking source publishes, instead of waiting for the next scheduled
        #: one: a teleop frame reaches the sink in well under a period (its latency no longer includes the wait)
        self.wake_on_input = wake_on_input
        self._wake = threading.Event()
        self._event_ticks = 0

        self._slots: dict[str, _Slot] = {s: _Slot() for s in graph.streams()}
        self._inputs = {n: graph.inputs_of(n) for n in graph.order}
        self._seen: dict[tuple[str, str], int] = {}  # (node, stream) -> last seq the node consumed
        self._latency = {n: LatencyRing() for n in graph.order}
        self._command_latency = LatencyRing()
        self._calls = dict.fromkeys(graph.order, 0)
        self._next_due = dict.fromkeys(graph.order, -math.inf)
        self._periods = {n: self._node_period(graph.nodes[n]) for n in graph.order}
        self._thread_slots: dict[str, _ThreadSlot] = {}
        self._threads: list[threading.Thread] = []
        self._stop = threading.Event()
        self._stop_reason = ""
        self._tick_times = LatencyRing()
        self._jitter = LatencyRing()
        self._overruns = 0
        self._ticks = 0
        self._t_start = 0.0
        self._t_now = 0.0
        self._started: list[str] = []
        #: recorders that show the run's figures live (a viewer's latency plot) get the report once a period
        self._report_to = [c for c in graph.nodes.values() if callable(getattr(c, "on_report", None))]

    # --- public --------------------------------------------------------------------------------------------
    def request_stop(self, reason: str = "stop requested") -> None:
        if not self._stop.is_set():
            self._stop_reason = reason
            self._stop.set()

    def run(self, *, max_ticks: int | None = None, duration_s: float | None = None) -> RunReport:
        """Run until ``max_ticks``, ``duration_s``, a finished source or a stop signal (SIGINT, SIGTERM, SIGHUP,
        SIGQUIT); returns the report."""
        restore = self._install_signals()
        restore_priority = self._raise_priority() if self.realtime and not self.deterministic else (lambda: None)
        error: BaseException | None = None
        try:
            self._start_all()
            self._loop(max_ticks, duration_s)
        except BaseException as e:  # noqa: BLE001 - every failure goes through the safe shutdown below
            error = e
            if not self._stop_reason:
                self._stop_reason = f"error: {e}"
        finally:
            self._shutdown()
            restore()
            restore_priority()
        if error is not None:
            if isinstance(error, KeyboardInterrupt):
                return self.report()
            if isinstance(error, OrcaError):
                raise error
            raise PipelineError(f"{self._stop_reason}") from error
        return self.report()

    def report(self) -> RunReport:
        elapsed = max(self._t_now - self._t_start, 1e-12)
        nodes = []
        for n in self.graph.order:
            comp = self.graph.nodes[n]
            ring = self._latency[n]
            ts = self._thread_slots.get(n)
            try:
                extra = {k: float(v) for k, v in comp.stats().items()}
            except Exception:  # noqa: BLE001 - a stats() bug must not hide the run's report
                extra = {}
            nodes.append(
                NodeStats(
                    name=n, component=comp.name, kind=comp.kind.value, calls=self._calls[n],
                    p50_ms=ring.percentile(50) * 1e3, p99_ms=ring.percentile(99) * 1e3, max_ms=ring.max * 1e3,
                    drops=ts.drops if ts else 0, extra=extra, timed="wait" if comp.blocking else "step",
                )
            )  # fmt: skip
        return RunReport(
            ticks=self._ticks,
            duration_s=elapsed if self._ticks else 0.0,
            rate_hz=(self._ticks - 1) / elapsed if self._ticks > 1 else 0.0,
            target_rate_hz=self.rate_hz,
            overruns=self._overruns,
            event_ticks=self._event_ticks,
            jitter_p50_ms=self._jitter.percentile(50) * 1e3,
            jitter_p99_ms=self._jitter.percentile(99) * 1e3,
            tick_p50_ms=self._tick_times.percentile(50) * 1e3,
            tick_p99_ms=self._tick_times.percentile(99) * 1e3,
            stop_reason=self._stop_reason or "running",
            nodes=nodes,
            latency_p50_ms=self._command_latency.percentile(50) * 1e3,
            latency_p99_ms=self._command_latency.percentile(99) * 1e3,
            latency_count=self._command_latency.count,
        )

    # --- the loop ------------------------------------------------------------------------------------------
    def _loop(self, max_ticks: int | None, duration_s: float | None) -> None:
        clock = self.clock
        t0 = clock.time()
        self._t_start = self._t_now = t0
        next_status = t0 + self.status_period_s
        k = 0
        while not self._stop.is_set():
            scheduled = t0 + k * self.period
            if self.deterministic:
                assert isinstance(clock, SimClock)
                clock.set(scheduled)
                start = scheduled
            else:
                start = self._wait_until(scheduled) if clock.time() < scheduled else clock.time()
            if duration_s is not None and start - t0 >= duration_s - 1e-9:
                self.request_stop(f"duration {duration_s:g} s reached")
                break
            self._jitter.add(start - scheduled)
            self._tick(start)
            self._ticks += 1
            end = clock.time()
            self._t_now = start
            self._tick_times.add(end - start)
            if max_ticks is not None and self._ticks >= max_ticks:
                self.request_stop(f"{max_ticks} ticks done")
                break
            for n in self.graph.order:
                if self.graph.nodes[n].kind is Kind.SOURCE and self.graph.nodes[n].finished():
                    self.request_stop(f"source '{self.graph.nodes[n].name}' finished")
            if not self.deterministic and end - scheduled > self.period:
                self._overruns += 1
                k = int((end - t0) / self.period) + 1  # skip the missed ticks instead of bursting
            else:
                k += 1
            if (self.on_status is not None or self._report_to) and not self.deterministic and end >= next_status:
                next_status = end + self.status_period_s
                report = self.report()
                for comp in self._report_to:
                    comp.on_report(report)  # type: ignore[attr-defined]
                if self.on_status is not None:
                    self.on_status(report)

    def _wait_until(self, deadline: float) -> float:
        """Sleep until ``deadline``; with ``wake_on_input``, run a tick whenever a blocking source publishes."""
        clock = self.clock.time
        if not (self.wake_on_input and self._threads):
            return sleep_until(deadline, self.spin_s, clock)
        while not self._stop.is_set():
            remaining = deadline - clock()
            if remaining <= self.spin_s:
                break
            if self._wake.wait(remaining - self.spin_s):
                self._wake.clear()
                now = clock()
                if deadline - now > self.spin_s:  # not worth it right before a scheduled tick
                    self._event_ticks += 1
                    self._tick(now)
                    self._t_now = now
        return sleep_until(deadline, self.spin_s, clock)

    def _tick(self, t: float) -> None:
        graph = self.graph
        for name in graph.order:
            comp = graph.nodes[name]
            if comp.blocking:
                self._publish_thread_values(name, comp, t)
                continue
            if isinstance(comp, Recorder):
                self._tap(name, comp, t)
            if t + 1e-9 < self._next_due[name]:
                continue
            inputs = self._gather(name)
            if comp.run_on == "fresh" and not inputs.any_fresh:
                continue
            origin = self._fresh_origin(name, inputs)
            self._next_due[name] = self._advance_due(self._next_due[name], self._periods[name], t)
            t_start = time.perf_counter()
            try:
                out = comp.step(inputs, t)
            except OrcaError:
                raise
            except Exception as e:
                raise PipelineError(f"{comp.kind.value} '{comp.name}' failed: {type(e).__name__}: {e}") from e
            self._latency[name].add(time.perf_counter() - t_start)
            self._calls[name] += 1
            if comp.kind is Kind.SINK and origin == origin:  # (not NaN)
                self._command_latency.add(max(self.clock.time() - origin, 0.0))
            if out:
                self._write(name, out, t, origin)

    def _fresh_origin(self, name: str, inputs: Inputs) -> float:
        """The newest origin among the inputs that are fresh this tick (NaN when none has one)."""
        best = float("nan")
        for e in self._inputs[name]:
            if inputs.fresh(e.dst_port):
                o = self._slots[e.stream].origin
                if o == o and not best >= o:
                    best = o
        return best

    @staticmethod
    def _origin_of(value: Any, fallback: float) -> float:
        """When orca received ``value``: its ``receive_time`` if it is one of this run's, else ``fallback``."""
        rt = getattr(value, "receive_time", None)
        if isinstance(rt, (int, float)) and fallback - _MAX_PLAUSIBLE_AGE_S <= rt <= fallback + 1e-3:
            return float(rt)
        return fallback

    @staticmethod
    def _advance_due(due: float, period: float, t: float) -> float:
        if period <= 0:
            return -math.inf
        nxt = due + period
        return nxt if nxt > t else t + period

    def _gather(self, name: str) -> Inputs:
        values: dict[str, Any] = {}
        fresh: dict[str, bool] = {}
        for e in self._inputs[name]:
            slot = self._slots[e.stream]
            key = (name, e.stream)
            values[e.dst_port] = slot.value
            is_new = slot.seq > self._seen.get(key, 0)
            fresh[e.dst_port] = is_new
            if is_new:
                self._seen[key] = slot.seq
        return Inputs(values, fresh)

    def _write(self, name: str, out: Mapping[str, Any], t: float, origin: float = float("nan"),
               handed_over: float | None = None) -> None:  # fmt: skip
        """Publish a node's outputs; ``origin`` is its fresh inputs' (NaN for a source: then each value's own
        receive time, or ``handed_over``/``t`` when it has none)."""
        for port, value in out.items():
            if value is None:
                continue
            slot = self._slots.get(f"{name}.{port}")
            if slot is None:
                comp = self.graph.nodes[name]
                raise PipelineError(
                    f"{comp.kind.value} '{comp.name}' returned an undeclared output '{port}' "
                    f"(declared: {', '.join(comp.output_ports())})"
                )
            slot.value = value
            slot.seq += 1
            slot.time = t
            slot.origin = (
                origin if origin == origin else self._origin_of(value, t if handed_over is None else handed_over)
            )

    def _tap(self, name: str, rec: Recorder, t: float) -> None:
        for stream in self.graph.taps.get(name, ()):
            slot = self._slots[stream]
            key = (name, stream)
            if slot.seq > self._seen.get(key, 0):
                self._seen[key] = slot.seq
                t_start = time.perf_counter()
                rec.record(stream, slot.value, slot.time)
                self._latency[name].add(time.perf_counter() - t_start)

    # --- blocking sources ----------------------------------------------------------------------------------
    def _publish_thread_values(self, name: str, comp: Component, t: float) -> None:
        if self.deterministic:  # inline: reproducible, never waits on a thread
            if t + 1e-9 < self._next_due[name]:
                return
            self._next_due[name] = self._advance_due(self._next_due[name], self._periods[name], t)
            t_start = time.perf_counter()
            out = comp.read()
            self._latency[name].add(time.perf_counter() - t_start)
            self._calls[name] += 1
            if out:
                self._write(name, dict(out), t)
            return
        ts = self._thread_slots[name]
        with ts.lock:
            if ts.error is not None:
                err = ts.error
                ts.error = None
                raise PipelineError(f"source '{comp.name}' failed: {type(err).__name__}: {err}") from err
            if ts.seq == ts.published:
                return
            missed = ts.seq - ts.published - 1
            if missed > 0:
                ts.drops += missed
            ts.published = ts.seq
            values = dict(ts.values)
            handed_over = ts.time
        self._write(name, values, t, handed_over=handed_over if handed_over == handed_over else None)

    def _reader(self, name: str, comp: Component) -> None:
        ts = self._thread_slots[name]
        while not self._stop.is_set():
            t_start = time.perf_counter()
            try:
                out = comp.read()
            except Exception as e:  # noqa: BLE001 - handed to the loop, which stops safely
                if self._stop.is_set():
                    return
                with ts.lock:
                    ts.error = e
                return
            if not out:
                continue
            self._latency[name].add(time.perf_counter() - t_start)
            with ts.lock:
                ts.values = dict(out)
                ts.time = self.clock.time()
                ts.seq += 1
                self._calls[name] += 1
            self._wake.set()

    # --- lifecycle -----------------------------------------------------------------------------------------
    def _node_period(self, comp: Component) -> float:
        r = getattr(comp.config, "rate_hz", None)
        return 1.0 / r if r else 0.0

    def _start_order(self) -> list[str]:
        rank = {Kind.RECORDER: 0, Kind.SINK: 1, Kind.ENV: 1, Kind.RETARGETER: 2, Kind.SOURCE: 3}
        return sorted(self.graph.order, key=lambda n: rank[self.graph.nodes[n].kind])

    def _start_all(self) -> None:
        for name in self._start_order():
            comp = self.graph.nodes[name]
            comp.start()
            self._started.append(name)
        for name in self.graph.order:
            comp = self.graph.nodes[name]
            if comp.blocking and not self.deterministic:
                self._thread_slots[name] = _ThreadSlot()
                th = threading.Thread(target=self._reader, args=(name, comp), name=f"orca-{name}", daemon=True)
                self._threads.append(th)
                th.start()

    def _shutdown(self) -> None:
        self._stop.set()
        errors: list[str] = []
        started = list(self._started)
        # 1. sinks to a safe state, first
        for name in started:
            comp = self.graph.nodes[name]
            if comp.kind is Kind.SINK:
                try:
                    comp.safe_stop()
                except Exception as e:  # noqa: BLE001 - keep shutting down the rest
                    errors.append(f"{comp.name}.safe_stop: {e}")
        # 2. every node stopped, reverse start order (sources first, recorders last); this also unblocks readers
        for name in reversed(started):
            comp = self.graph.nodes[name]
            try:
                comp.stop()
            except Exception as e:  # noqa: BLE001
                errors.append(f"{comp.name}.stop: {e}")
        for th in self._threads:
            th.join(timeout=1.0)
        self._started.clear()
        if errors and not self._stop_reason.startswith("error"):
            self._stop_reason += f" (shutdown problems: {'; '.join(errors)})"

    def _raise_priority(self) -> Callable[[], None]:
        """Run the loop thread under SCHED_FIFO where the OS allows it (Linux, root or CAP_SYS_NICE).

        Only the scheduler's own thread is raised; it sleeps between ticks, so other work still runs.
        """
        import os
        import warnings

        try:
            previous = os.sched_getscheduler(0), os.sched_getparam(0)
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(min(50, os.sched_get_priority_max(os.SCHED_FIFO))))
        except (AttributeError, OSError) as e:
            warnings.warn(f"pipeline.realtime: could not raise the scheduler's priority ({e}); running normally",
                          stacklevel=2)  # fmt: skip
            return lambda: None
        self.realtime_active = True

        def restore() -> None:
            try:
                os.sched_setscheduler(0, previous[0], previous[1])
            except OSError:
                pass

        return restore

    def _install_signals(self) -> Callable[[], None]:
        """SIGINT, SIGTERM, SIGHUP and SIGQUIT all stop the loop, so the sinks reach their safe state."""
        from orca.signals import install

        def handler(signum: int, _frame: object) -> None:
            if self._stop.is_set() and signum == signal.SIGINT:
                raise KeyboardInterrupt  # second Ctrl-C: stop waiting
            self.request_stop(f"{signal.Signals(signum).name} received")

        return install(handler)
