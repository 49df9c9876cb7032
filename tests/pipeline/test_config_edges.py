"""Config and status edges users hit: absurd rates, unknown policies, a retargeter dropped silently, `orca list`
defaults, a status line before the first frame, and the receive → motor-command latency in the report."""

from __future__ import annotations

import io
import threading
import time

import numpy as np
import pytest

from orca.config import compose
from orca.core.types import HandFrame, OrcaJointPositions
from orca.errors import ConfigError
from orca.pipeline import build_pipeline
from orca.pipeline.component import ComponentConfig, Retargeter, Sink, Source
from orca.pipeline.graph import build_graph
from orca.pipeline.scheduler import Scheduler


@pytest.mark.parametrize("rate", ["1e12", "20000", "inf", "nan"])
def test_an_absurd_tick_rate_is_refused(rate):
    with pytest.raises(ConfigError, match=r"pipeline.rate_hz: .*(at most|finite)"):
        build_pipeline(compose([f"pipeline.rate_hz={rate}"]))


def test_an_unknown_rom_policy_is_refused_even_in_range():
    with pytest.raises(ValueError, match="rom must be 'error' or 'clamp', not 'maybe'"):
        OrcaJointPositions.from_dict({"index_mcp": 0.1}, rom="maybe")  # type: ignore[arg-type]


def test_a_retargeter_asked_for_with_a_joint_source_is_not_dropped_silently():
    with pytest.raises(
        ConfigError, match=r"retargeter=keyvector has nothing to retarget: source 'poses' .*retargeter=none"
    ):
        build_pipeline(compose(["source=poses", "retargeter=keyvector", "sink=mock"]))
    p = build_pipeline(compose(["source=poses", "sink=mock"]))  # the default retargeter is left out, as before
    assert "retargeter" not in p.nodes


def test_orca_list_shows_default_factories_not_pydantic_internals():
    from orca.catalog import catalog, print_catalog

    fields = catalog("source")["source"]["manus"]["fields"]
    assert fields["glove_ids"][1] == {}
    from rich.console import Console

    buf = io.StringIO()
    print_catalog("source", console=Console(file=buf, width=300))
    text = buf.getvalue()
    assert "glove_ids: dict = {}" in text and "PydanticUndefined" not in text
    assert "path: str (required)" in text  # source=replay's path has no default


class _Frames(Source):
    """A blocking source of HandFrames received ``age_s`` before it hands them over (a network source)."""

    name = "frames"
    blocking = True
    outputs = {"hand": HandFrame}

    def __init__(self, ctx, age_s: float, first_after_s: float = 0.0) -> None:
        super().__init__(ComponentConfig(), ctx)
        self.age_s, self.first_after_s = age_s, first_after_s
        self._stopped = threading.Event()
        self._t0 = None

    def read(self):
        if self._t0 is None:
            self._t0 = self.ctx.now()
        if self._stopped.wait(0.01) or self.ctx.now() - self._t0 < self.first_after_s:
            return None
        from orca.teleop.landmarks import hand_frame
        from orca.teleop.simulate import mediapipe_local

        now = self.ctx.now()
        return {
            "hand": hand_frame(
                mediapipe_local(0.3), "right", source="t", source_time=now, receive_time=now - self.age_s
            )
        }

    def stop(self):
        self._stopped.set()


class _Open(Retargeter):
    name = "open"
    inputs = {"hand": HandFrame}
    outputs = {"joints": OrcaJointPositions}

    def __init__(self, ctx) -> None:
        super().__init__(ComponentConfig(), ctx)

    def step(self, inputs, t):
        return {"joints": OrcaJointPositions.from_dict({"index_mcp": 0.2})} if inputs.fresh("hand") else None


class _Motor(Sink):
    name = "motor"
    inputs = {"command": OrcaJointPositions}

    def __init__(self, ctx, delay_s: float) -> None:
        super().__init__(ComponentConfig(), ctx)
        self.delay_s = delay_s

    def step(self, inputs, t):
        if inputs.fresh("command"):
            time.sleep(self.delay_s)


def _graph(ctx, **nodes):
    for k, v in nodes.items():
        v.node_name = k
    return build_graph(nodes, rate_hz=100)


def test_the_report_measures_receive_to_motor_command_latency(ctx):
    from orca.pipeline.timing import RealClock

    ctx.clock = RealClock()
    g = _graph(ctx, source=_Frames(ctx, age_s=0.02), retargeter=_Open(ctx), sink=_Motor(ctx, delay_s=0.005))
    r = Scheduler(g, 100, clock=ctx.clock).run(duration_s=0.5)
    assert r.latency_count > 10
    # 20 ms in the source before the hand-off + 5 ms in the sink, plus scheduling
    assert 25.0 <= r.latency_p50_ms < 60.0 and r.latency_p99_ms >= r.latency_p50_ms
    from orca.pipeline.status import print_report, status_line

    assert "latency" in status_line(r)
    from rich.console import Console

    buf = io.StringIO()
    print_report(r, Console(file=buf, width=250))
    text = buf.getvalue()
    assert "receive → command" in text and "wait" in text  # the blocking source's column says what it times


def test_the_status_line_before_the_first_frame_says_so_not_nan(ctx):
    from orca.pipeline.status import status_line
    from orca.pipeline.timing import RealClock

    ctx.clock = RealClock()
    g = _graph(ctx, source=_Frames(ctx, age_s=0.0, first_after_s=10.0), retargeter=_Open(ctx), sink=_Motor(ctx, 0.0))
    sched = Scheduler(g, 100, clock=ctx.clock)
    seen: list[str] = []
    sched.on_status, sched.status_period_s = (lambda rep: seen.append(status_line(rep))), 0.1
    sched.run(duration_s=0.35)
    assert seen and all("nan" not in s.lower() for s in seen), seen
    assert "no frame yet" in seen[-1] or "–" in seen[-1]
    assert np.isnan(sched.report().latency_p50_ms)  # the report itself keeps NaN (no sample), the text does not
