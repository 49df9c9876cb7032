"""The pipeline runtime: components from the registry, a validated graph, one scheduler.

>>> from orca.config import compose
>>> from orca.pipeline import build_pipeline
>>> report = build_pipeline(compose(["source=poses", "sink=mock"])).run(max_ticks=10)
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from orca.errors import ConfigError
from orca.pipeline.component import Component, Kind, RunContext
from orca.pipeline.graph import Graph, GraphError, build_graph
from orca.pipeline.scheduler import PipelineError, RunReport, Scheduler
from orca.pipeline.settings import pipeline_settings

__all__ = [
    "Graph",
    "GraphError",
    "Pipeline",
    "PipelineError",
    "RunReport",
    "Scheduler",
    "build_pipeline",
    "make_component",
]


@dataclass
class Pipeline:
    """A validated graph plus its run settings; :meth:`run` executes it once."""

    graph: Graph
    context: RunContext
    rate_hz: float
    duration_s: float | None
    max_ticks: int | None
    deterministic: bool
    realtime: bool = False
    wake_on_input: bool = True
    config: Any = None

    def run(
        self,
        *,
        max_ticks: int | None = None,
        duration_s: float | None = None,
        on_status: Callable[[RunReport], None] | None = None,
    ) -> RunReport:
        sched = Scheduler(
            self.graph,
            self.rate_hz,
            deterministic=self.deterministic,
            clock=self.context.clock,
            on_status=on_status,
            realtime=self.realtime,
            wake_on_input=self.wake_on_input,
        )
        ticks = max_ticks if max_ticks is not None else self.max_ticks
        duration = duration_s if duration_s is not None else self.duration_s
        return sched.run(max_ticks=ticks, duration_s=duration)

    @property
    def nodes(self) -> dict[str, Component]:
        return self.graph.nodes


def make_component(group: str, params: Mapping[str, Any], ctx: RunContext) -> Component | None:
    """Construct the component a config group names (``type`` key), or None for ``type: none``."""
    from orca.config import validate_component_config
    from orca.pipeline import registry

    params = dict(params)
    missing = [k for k, v in params.items() if v == "???"]
    if missing:
        raise ConfigError(f"{group}.{missing[0]} is required: set {group}.{missing[0]}=<value> on the command line")
    name = params.pop("type", None)
    if name is None:
        raise ConfigError(f"{group} has no 'type': set {group}=<option> (see `orca list`)")
    if name == "none":
        return None
    # ``viz`` is a second recorder slot (a live view beside a file recorder)
    kind = Kind.RECORDER if group == "viz" else Kind(group) if group in Kind._value2member_map_ else Kind.SOURCE
    try:
        cls = registry.get(kind, str(name))
    except registry.UnknownComponentError as e:
        raise ConfigError(f"{group}.type: {e}") from None
    config = validate_component_config(group, cls, params)
    comp = cls(config, ctx)
    comp.node_name = group
    return comp


def _drop_idle_retargeter(nodes: dict[str, Component], chosen: bool = False) -> None:
    """Leave the default retargeter out when the source already gives joints (``orca run source=poses``).

    A retargeter none of whose inputs anybody produces has nothing to do; keeping it would only turn a config
    override into a wiring error.  When nothing else produces what it outputs either, it stays, so the user still
    gets the graph's error naming the fix.  A retargeter the user asked for (``retargeter=keyvector`` on the
    command line, ``chosen``) is never dropped silently: that is a ConfigError saying why and what to write.
    """
    ret = nodes.get("retargeter")
    if ret is None:
        return
    others = [c for n, c in nodes.items() if n != "retargeter"]
    produced = [t for c in others for t in c.output_ports().values()]
    fed = any(any(issubclass(t, p.type) for t in produced) for p in ret.input_ports().values())
    replaced = all(any(issubclass(t, out) for t in produced) for out in ret.output_ports().values())
    if not fed and replaced:
        if chosen:
            src = next((c for c in others if c.kind is Kind.SOURCE), None)
            what = f"source '{src.name}'" if src is not None else "the pipeline"
            raise ConfigError(
                f"retargeter={ret.name} has nothing to retarget: {what} already gives joint positions; drop "
                f"retargeter={ret.name} (or pass retargeter=none), or pick a hand-tracking source"
            )
        del nodes["retargeter"]


def build_pipeline(cfg: Any, *, output_dir: Path | None = None) -> Pipeline:
    """Components from a composed config, wired and validated; nothing is started."""
    from orca.config import NODE_GROUPS, load_hand, to_dict, was_chosen
    from orca.pipeline.timing import RealClock, SimClock

    p = pipeline_settings(to_dict(cfg.get("pipeline")))
    deterministic = p.deterministic
    rate_hz = p.rate_hz
    seed = cfg.get("seed", 0)
    try:
        seed = int(seed)
    except (TypeError, ValueError):
        raise ConfigError(f"seed: must be an integer (got {seed!r}), e.g. seed=0") from None
    ctx = RunContext(
        hand=load_hand(cfg),
        rate_hz=rate_hz,
        seed=seed,
        deterministic=deterministic,
        clock=SimClock() if deterministic else RealClock(),
        output_dir=Path(output_dir or p.output_dir),
        task=to_dict(cfg.get("task")),
    )
    nodes: dict[str, Component] = {}
    for group in NODE_GROUPS:
        if cfg.get(group) is None:
            continue
        comp = make_component(group, to_dict(cfg.get(group)), ctx)
        if comp is not None:
            nodes[group] = comp
    _drop_idle_retargeter(nodes, chosen=was_chosen(cfg, "retargeter"))
    if not any(c.kind is Kind.SOURCE for c in nodes.values()):
        raise GraphError("the pipeline has no source: set source=<option> (e.g. source=poses)")
    graph = build_graph(nodes, wiring=p.wiring, rate_hz=rate_hz)
    return Pipeline(
        graph=graph, context=ctx, rate_hz=rate_hz,
        duration_s=p.duration_s, max_ticks=p.max_ticks,
        deterministic=deterministic, realtime=p.realtime, wake_on_input=p.wake_on_input, config=cfg,
    )  # fmt: skip
